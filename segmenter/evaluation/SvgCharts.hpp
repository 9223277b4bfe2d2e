#pragma once
// Small inline-SVG bar charts for the HTML report: no scripts, no external files, so the report
// opens anywhere (including headless Chromium in CI).
#include <optional>
#include <string>
#include <vector>

#include "trellis/segmenter/evaluation/Metrics.hpp"

namespace trellis::eval {

struct BarSeries {
  std::string name;
  std::string colour;          // CSS colour
  std::vector<Figure> values;  // one per category; nullopt is drawn as "n/a"
};

struct BarChartSpec {
  std::string title;
  std::string yLabel;
  std::vector<std::string> categories;
  std::vector<std::string> categoryNotes;  // optional second label line (e.g. point counts)
  std::vector<BarSeries> series;
  std::optional<double> yMax;  // fixed top (1.0 for figures); else the data's maximum
  int valueDecimals = 2;
  bool showValues = true;      // print each bar's value above it
  bool showZeroValues = true;  // false for histograms, where empty bins would only add noise
};

std::string svgBarChart(const BarChartSpec& spec, int width = 560, int height = 300);

// Counts of values in `bins` equal bins over [lo, hi] (values outside are clamped into the ends).
std::string svgHistogram(const std::string& title, const std::vector<double>& values, double lo,
                         double hi, int bins, const std::string& xLabel, const std::string& colour,
                         int labelDecimals);

}  // namespace trellis::eval
