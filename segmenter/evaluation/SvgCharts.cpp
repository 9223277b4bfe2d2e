#include "trellis/segmenter/evaluation/SvgCharts.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "trellis/segmenter/evaluation/Format.hpp"

namespace trellis::eval {

namespace {

// 1, 2 or 5 times a power of ten at or above v, so axis ticks read naturally.
double niceCeiling(double v) {
  if (!(v > 0)) return 1.0;
  const double magnitude = std::pow(10.0, std::floor(std::log10(v)));
  for (const double step : {1.0, 2.0, 5.0, 10.0}) {
    if (step * magnitude >= v) return step * magnitude;
  }
  return 10.0 * magnitude;
}

std::string num(double v) { return formatFixed(v, 1); }

}  // namespace

std::string svgBarChart(const BarChartSpec& spec, int width, int height) {
  const double left = 52, right = 12, top = spec.series.size() > 1 ? 46 : 30;
  // Long category names (stage names) are slanted rather than left to overlap.
  std::size_t longestLabel = 0;
  for (const std::string& c : spec.categories) longestLabel = std::max(longestLabel, c.size());
  const double roughGroupW = (width - 64.0) / static_cast<double>(std::max<std::size_t>(1, spec.categories.size()));
  const bool slanted = 5.6 * static_cast<double>(longestLabel) > roughGroupW;  // ~5.6 px a char at 10 px
  const double slantDrop = slanted ? 3.4 * static_cast<double>(longestLabel) : 0.0;
  const double bottom = (spec.categoryNotes.empty() ? 44 : 58) + slantDrop;
  const double plotW = width - left - right, plotH = height - top - bottom;

  double dataMax = 0;
  for (const BarSeries& s : spec.series) {
    for (const Figure& v : s.values) {
      if (v) dataMax = std::max(dataMax, *v);
    }
  }
  // Counts (no decimals) get at least 0-5 so that every tick is a whole number.
  const bool counts = spec.valueDecimals == 0;
  const double yMax = spec.yMax.value_or(counts ? std::max(5.0, niceCeiling(dataMax)) : niceCeiling(dataMax));

  std::ostringstream svg;
  svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" class=\"chart\" width=\"" << width << "\" height=\""
      << height << "\" viewBox=\"0 0 " << width << ' ' << height << "\" font-family=\"sans-serif\">\n";
  svg << "<text x=\"" << width / 2 << "\" y=\"18\" text-anchor=\"middle\" font-size=\"14\" font-weight=\"bold\">"
      << htmlEscape(spec.title) << "</text>\n";

  // Legend, one entry per series.
  if (spec.series.size() > 1) {
    double x = left;
    for (const BarSeries& s : spec.series) {
      svg << "<rect x=\"" << num(x) << "\" y=\"28\" width=\"10\" height=\"10\" fill=\"" << s.colour << "\"/>"
          << "<text x=\"" << num(x + 14) << "\" y=\"37\" font-size=\"11\">" << htmlEscape(s.name) << "</text>\n";
      x += 24 + 7.0 * static_cast<double>(s.name.size());
    }
  }

  // Axes and horizontal grid.
  for (int t = 0; t <= 5; ++t) {
    const double value = yMax * t / 5.0;
    const double y = top + plotH - plotH * t / 5.0;
    svg << "<line x1=\"" << num(left) << "\" x2=\"" << num(left + plotW) << "\" y1=\"" << num(y) << "\" y2=\""
        << num(y) << "\" stroke=\"#e3e3e3\"/>"
        << "<text x=\"" << num(left - 4) << "\" y=\"" << num(y + 4) << "\" text-anchor=\"end\" font-size=\"10\">"
        << formatFixed(value, counts || yMax >= 5 ? 0 : 1) << "</text>\n";
  }
  svg << "<line x1=\"" << num(left) << "\" x2=\"" << num(left) << "\" y1=\"" << num(top) << "\" y2=\""
      << num(top + plotH) << "\" stroke=\"#555\"/>"
      << "<line x1=\"" << num(left) << "\" x2=\"" << num(left + plotW) << "\" y1=\"" << num(top + plotH)
      << "\" y2=\"" << num(top + plotH) << "\" stroke=\"#555\"/>\n";
  svg << "<text transform=\"translate(12," << num(top + plotH / 2) << ") rotate(-90)\" text-anchor=\"middle\" "
      << "font-size=\"11\">" << htmlEscape(spec.yLabel) << "</text>\n";

  const std::size_t nCat = spec.categories.size();
  const std::size_t nSeries = std::max<std::size_t>(1, spec.series.size());
  if (nCat == 0) {
    svg << "<text x=\"" << width / 2 << "\" y=\"" << num(top + plotH / 2)
        << "\" text-anchor=\"middle\" font-size=\"12\">no data</text>\n</svg>\n";
    return svg.str();
  }
  const double groupW = plotW / static_cast<double>(nCat);
  const double barW = groupW * 0.8 / static_cast<double>(nSeries);
  // Thin out labels when there are many categories (histogram bins) so they do not overlap.
  const std::size_t labelEvery = std::max<std::size_t>(1, static_cast<std::size_t>(std::ceil(static_cast<double>(nCat) * 40.0 / plotW)));
  for (std::size_t c = 0; c < nCat; ++c) {
    const double groupX = left + groupW * static_cast<double>(c);
    for (std::size_t s = 0; s < spec.series.size(); ++s) {
      const BarSeries& series = spec.series[s];
      const double x = groupX + groupW * 0.1 + barW * static_cast<double>(s);
      const Figure value = c < series.values.size() ? series.values[c] : std::nullopt;
      if (!value) {
        svg << "<text x=\"" << num(x + barW / 2) << "\" y=\"" << num(top + plotH - 3)
            << "\" text-anchor=\"middle\" font-size=\"8\" fill=\"#888\">n/a</text>\n";
        continue;
      }
      const double h = plotH * std::clamp(*value / yMax, 0.0, 1.0);
      svg << "<rect x=\"" << num(x) << "\" y=\"" << num(top + plotH - h) << "\" width=\"" << num(barW)
          << "\" height=\"" << num(h) << "\" fill=\"" << series.colour << "\"><title>" << htmlEscape(series.name)
          << " " << htmlEscape(spec.categories[c]) << ": " << formatFixed(*value, spec.valueDecimals)
          << "</title></rect>\n";
      if (spec.showValues && (spec.showZeroValues || *value != 0.0)) {
        svg << "<text x=\"" << num(x + barW / 2) << "\" y=\"" << num(top + plotH - h - 2)
            << "\" text-anchor=\"middle\" font-size=\"8\">" << formatFixed(*value, spec.valueDecimals)
            << "</text>\n";
      }
    }
    if (c % labelEvery == 0) {
      const double labelX = groupX + groupW / 2, labelY = top + plotH + 14;
      svg << "<text x=\"" << num(labelX) << "\" y=\"" << num(labelY) << "\" font-size=\"10\" ";
      if (slanted) {
        svg << "text-anchor=\"end\" transform=\"rotate(-35 " << num(labelX) << ' ' << num(labelY - 8) << ")\"";
      } else {
        svg << "text-anchor=\"middle\"";
      }
      svg << ">" << htmlEscape(spec.categories[c]) << "</text>\n";
      if (c < spec.categoryNotes.size()) {
        svg << "<text x=\"" << num(groupX + groupW / 2) << "\" y=\"" << num(top + plotH + 27 + slantDrop)
            << "\" text-anchor=\"middle\" font-size=\"9\" fill=\"#666\">" << htmlEscape(spec.categoryNotes[c])
            << "</text>\n";
      }
    }
  }
  svg << "</svg>\n";
  return svg.str();
}

std::string svgHistogram(const std::string& title, const std::vector<double>& values, double lo,
                         double hi, int bins, const std::string& xLabel, const std::string& colour,
                         int labelDecimals) {
  BarChartSpec spec;
  spec.title = title + " (" + std::to_string(values.size()) + " values; x: " + xLabel + ")";
  spec.yLabel = "count";
  spec.valueDecimals = 0;
  spec.showValues = bins <= 25;
  spec.showZeroValues = false;
  BarSeries series{xLabel, colour, std::vector<Figure>(static_cast<std::size_t>(bins), 0.0)};
  const double span = hi > lo ? hi - lo : 1.0;
  for (const double v : values) {
    const double t = (v - lo) / span * bins;
    const int bin = std::clamp(static_cast<int>(std::floor(t)), 0, bins - 1);
    *series.values[static_cast<std::size_t>(bin)] += 1.0;
  }
  for (int b = 0; b < bins; ++b) spec.categories.push_back(formatFixed(lo + span * b / bins, labelDecimals));
  spec.series.push_back(std::move(series));
  return svgBarChart(spec);
}

}  // namespace trellis::eval
