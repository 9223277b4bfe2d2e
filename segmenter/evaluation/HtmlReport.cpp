#include "trellis/segmenter/evaluation/HtmlReport.hpp"

#include <algorithm>
#include <sstream>

#include "trellis/segmenter/evaluation/Format.hpp"
#include "trellis/segmenter/evaluation/OutcomePictures.hpp"
#include "trellis/segmenter/evaluation/ResultFiles.hpp"
#include "trellis/segmenter/evaluation/SvgCharts.hpp"

namespace trellis::eval {

namespace {

constexpr const char* kStyle = R"(
body { font-family: sans-serif; margin: 24px; color: #222; max-width: 1150px; }
h1 { font-size: 22px; margin-bottom: 4px; } h2 { font-size: 17px; margin-top: 28px; border-bottom: 1px solid #ddd; }
table { border-collapse: collapse; margin: 8px 0; font-size: 13px; }
th, td { border: 1px solid #ccc; padding: 3px 8px; text-align: right; }
th { background: #f2f2f2; } td:first-child, th:first-child { text-align: left; }
.meta { color: #555; font-size: 13px; } .undef { color: #888; font-size: 11px; }
.charts { display: flex; flex-wrap: wrap; gap: 12px; } .chart { border: 1px solid #eee; }
.legend span { display: inline-block; margin-right: 14px; font-size: 13px; }
.legend i { display: inline-block; width: 12px; height: 12px; margin-right: 4px; vertical-align: middle; }
.sample img { border: 1px solid #ccc; image-rendering: pixelated; }
.birdseye { width: 600px; max-width: 100%; }
.range { width: 100%; max-width: 1100px; }
pre { background: #f7f7f7; padding: 8px; font-size: 12px; overflow: auto; max-height: 300px; }
)";

constexpr const char* kPrecisionColour = "#4477aa";
constexpr const char* kRecallColour = "#ee7733";
constexpr const char* kF1Colour = "#228833";

std::string cell(const Figure& f) { return "<td>" + formatFigure(f, 4, "n/a") + "</td>"; }

std::string macroCell(const MacroFigure& f) {
  std::string text = "<td>" + formatFigure(f.mean, 4, "n/a");
  if (f.undefined > 0) text += " <span class=\"undef\">(" + std::to_string(f.undefined) + " undefined)</span>";
  return text + "</td>";
}

std::string share(std::uint64_t part, std::uint64_t whole) {
  if (whole == 0) return "n/a";
  return formatFixed(100.0 * static_cast<double>(part) / static_cast<double>(whole), 1) + " %";
}

void summarySection(std::ostringstream& html, const EvaluationResult& r) {
  const BinaryMetrics micro = metricsFrom(r.totals.confusion);
  const Confusion& c = r.totals.confusion;
  html << "<h2>Summary</h2>\n<table id=\"summary\"><tr><th></th><th>Precision</th><th>Recall</th><th>F1</th>"
          "<th>IoU</th><th>Accuracy</th></tr>\n"
       << "<tr><td>micro (confusion summed over all clouds)</td>" << cell(micro.precision) << cell(micro.recall)
       << cell(micro.f1) << cell(micro.iou) << cell(micro.accuracy) << "</tr>\n"
       << "<tr><td>macro (mean of per-cloud figures)</td>" << macroCell(r.macro.precision)
       << macroCell(r.macro.recall) << macroCell(r.macro.f1) << macroCell(r.macro.iou)
       << macroCell(r.macro.accuracy) << "</tr></table>\n"
       << "<p class=\"meta\">Undefined = the figure is 0/0 in that cloud (e.g. precision when nothing was "
          "predicted structure); such clouds are left out of the macro mean and counted.</p>\n"
       << "<table id=\"confusion\"><tr><th>points with a return</th><th>TP</th><th>FP</th><th>TN</th><th>FN</th>"
          "</tr><tr><td>"
       << r.totals.withReturn << "</td><td>" << c.tp << "</td><td>" << c.fp << "</td><td>" << c.tn << "</td><td>"
       << c.fn << "</td></tr></table>\n";
}

void timingSection(std::ostringstream& html, const EvaluationResult& r) {
  html << "<h2>Segmenter time</h2>\n";
  if (r.timing.empty()) {
    html << "<p class=\"meta\">No timings.csv beside the predictions.</p>\n";
    return;
  }
  html << "<p class=\"meta\">From " << htmlEscape(r.segmenter.timingsPath)
       << " (segmenter alone, as it measured itself). Clouds without a total: " << r.cloudsWithoutTiming
       << ".</p>\n<table id=\"timing\"><tr><th>stage</th><th>clouds</th><th>mean ms</th><th>p50 ms</th>"
          "<th>p90 ms</th><th>p99 ms</th><th>max ms</th></tr>\n";
  for (const StageTiming& t : r.timing) {
    html << "<tr><td>" << htmlEscape(t.stage) << "</td><td>" << t.stats.count << "</td>";
    for (const Figure& f : {t.stats.mean, t.stats.p50, t.stats.p90, t.stats.p99, t.stats.max}) {
      html << "<td>" << formatFigure(f, 1, "n/a") << "</td>";
    }
    html << "</tr>\n";
  }
  html << "</table>\n";
}

void chartsSection(std::ostringstream& html, const EvaluationResult& r) {
  html << "<h2>Charts</h2>\n<div class=\"charts\">\n";
  std::vector<double> f1s;
  for (const CloudScore& cloud : r.clouds) {
    if (const Figure f1 = cloud.metrics().f1) f1s.push_back(*f1);
  }
  html << svgHistogram("Per-cloud F1", f1s, 0.0, 1.0, 20, "F1", kF1Colour, 2);

  BarChartSpec bands;
  bands.title = "Micro figures by range from the sensor";
  bands.yLabel = "figure";
  bands.yMax = 1.0;
  BarSeries p{"precision", kPrecisionColour, {}}, rc{"recall", kRecallColour, {}}, f{"F1", kF1Colour, {}};
  for (std::size_t b = 0; b < r.totals.bands.size(); ++b) {
    const Confusion& c = r.totals.bands[b];
    const BinaryMetrics m = metricsFrom(c);
    bands.categories.push_back(rangeBandLabel(b, r.config.rangeBandWidth));
    bands.categoryNotes.push_back(std::to_string(c.total()) + " pts");
    p.values.push_back(m.precision), rc.values.push_back(m.recall), f.values.push_back(m.f1);
  }
  bands.series = {p, rc, f};
  html << svgBarChart(bands);

  BarChartSpec fp;
  fp.title = "False positives by true class";
  fp.yLabel = "points";
  fp.valueDecimals = 0;
  BarSeries fpCounts{"false positives", cssColour(outcomeColour(Outcome::kFalsePositive)), {}};
  for (int id = 0; id < kClassCount; ++id) {
    if (r.config.positive.contains(static_cast<std::uint32_t>(id))) continue;
    const ClassOutcome& row = r.totals.byClass[static_cast<std::size_t>(id)];
    fp.categories.emplace_back(className(static_cast<SemanticClass>(id)));
    fp.categoryNotes.push_back(share(row.predictedStructure, row.total()) + " of class");
    fpCounts.values.emplace_back(static_cast<double>(row.predictedStructure));
  }
  fp.series = {fpCounts};
  html << svgBarChart(fp);

  if (!r.timing.empty()) {
    std::vector<double> totals;
    for (const StageTimes& times : r.cloudTimings) {
      const auto it = times.find("total");
      if (it != times.end()) totals.push_back(it->second);
    }
    const TimingStats& s = r.timing.front().stats;
    const double lo = s.min.value_or(0.0), hi = std::max(s.max.value_or(1.0), lo + 1.0);
    html << svgHistogram("Segmenter total time per cloud", totals, lo, hi, 20, "ms", "#aa3377", 0);

    BarChartSpec stages;
    stages.title = "Mean time by stage (total " + formatFigure(s.mean, 1, "n/a") + " ms)";
    stages.yLabel = "ms";
    stages.valueDecimals = 1;
    BarSeries means{"mean ms", "#66ccee", {}};
    for (const StageTiming& t : r.timing) {
      if (t.stage == "total") continue;  // it would dwarf the stages; it has its own histogram
      stages.categories.push_back(t.stage);
      means.values.push_back(t.stats.mean);
    }
    stages.series = {means};
    html << svgBarChart(stages);
  }
  html << "</div>\n";
}

void classSection(std::ostringstream& html, const EvaluationResult& r) {
  const DatasetTotals& t = r.totals;
  html << "<h2>Confusion by true class and class balance</h2>\n<table id=\"by-class\"><tr><th>true class</th>"
          "<th>positive</th><th>points</th><th>share of returns</th><th>predicted structure</th>"
          "<th>predicted not</th><th>share predicted structure</th></tr>\n";
  for (int id = 0; id < kClassCount; ++id) {
    const ClassOutcome& row = t.byClass[static_cast<std::size_t>(id)];
    html << "<tr><td>" << id << " " << className(static_cast<SemanticClass>(id)) << "</td><td>"
         << (r.config.positive.contains(static_cast<std::uint32_t>(id)) ? "yes" : "") << "</td><td>" << row.total()
         << "</td><td>" << share(row.total(), t.withReturn) << "</td><td>" << row.predictedStructure << "</td><td>"
         << row.predictedNot << "</td><td>" << share(row.predictedStructure, row.total()) << "</td></tr>\n";
  }
  html << "</table>\n<p class=\"meta\">Pixels without a return (not scored): " << (t.pixels - t.withReturn)
       << " of " << t.pixels << ".</p>\n";
}

std::string legend() {
  std::ostringstream html;
  html << "<p class=\"legend\">";
  const std::pair<Outcome, const char*> entries[] = {{Outcome::kTruePositive, "TP (structure, found)"},
                                                      {Outcome::kTrueNegative, "TN"},
                                                      {Outcome::kFalsePositive, "FP (said structure)"},
                                                      {Outcome::kFalseNegative, "FN (missed structure)"},
                                                      {Outcome::kNoReturn, "no return (range image)"}};
  for (const auto& [o, name] : entries) {
    html << "<span><i style=\"background:" << cssColour(outcomeColour(o)) << "\"></i>" << name << "</span>";
  }
  html << "</p>\n";
  return html.str();
}

std::string image(const PictureFiles& pictures, const std::string& path, const char* cssClass, const char* alt) {
  const auto it = pictures.find(path);
  if (it == pictures.end()) return "";
  return std::string("<img class=\"") + cssClass + "\" alt=\"" + alt + "\" title=\"" + htmlEscape(path) +
         "\" src=\"data:image/png;base64," + base64(it->second) + "\">";
}

void samplesSection(std::ostringstream& html, const EvaluationResult& r, const PictureFiles& pictures) {
  if (r.samples.empty()) return;
  html << "<h2>Sample clouds by outcome</h2>\n" << legend();
  for (const SampleCloud& s : r.samples) {
    html << "<div class=\"sample\"><h3>" << htmlEscape(s.why) << ": " << htmlEscape(s.name) << " (F1 "
         << formatFigure(s.f1, 4, "n/a") << ")</h3>\n<p class=\"meta\">Bird's-eye view (" << (s.worldAxes ? "world" : "sensor")
         << " x right, y up, sensor at the cross, rings every 5 m); also " << htmlEscape(birdsEyePicturePath(s)) << "</p>\n"
         << image(pictures, birdsEyePicturePath(s), "birdseye", "bird's-eye view") << "\n";
    html << "<p class=\"meta\">Truth by class beside the prediction, the same view; also "
         << htmlEscape(classesPicturePath(s)) << "</p>\n"
         << image(pictures, classesPicturePath(s), "birdseye", "truth and prediction by class") << "\n";
    if (s.organized()) {
      html << "<p class=\"meta\">Range image (" << s.height << " rows, row 0 = top beam, x " << s.width
           << " columns); also " << htmlEscape(rangePicturePath(s)) << "</p>\n"
           << image(pictures, rangePicturePath(s), "range", "range image") << "\n";
    }
    html << "</div>\n";
  }
}

void worstCloudsSection(std::ostringstream& html, const EvaluationResult& r) {
  std::vector<std::size_t> order(r.clouds.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  // Undefined F1 sorts first: those clouds deserve a look too.
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    return r.clouds[a].metrics().f1.value_or(-1.0) < r.clouds[b].metrics().f1.value_or(-1.0);
  });
  order.resize(std::min<std::size_t>(order.size(), 15));
  html << "<h2>Lowest-F1 clouds</h2>\n<p class=\"meta\">All clouds are in per_cloud.csv.</p>\n"
          "<table id=\"worst\"><tr><th>cloud</th><th>returns</th><th>TP</th><th>FP</th><th>TN</th><th>FN</th>"
          "<th>P</th><th>R</th><th>F1</th><th>IoU</th></tr>\n";
  for (const std::size_t i : order) {
    const CloudScore& cloud = r.clouds[i];
    const BinaryMetrics m = cloud.metrics();
    const Confusion& c = cloud.confusion;
    html << "<tr><td>" << htmlEscape(cloud.name) << "</td><td>" << cloud.withReturn << "</td><td>" << c.tp
         << "</td><td>" << c.fp << "</td><td>" << c.tn << "</td><td>" << c.fn << "</td>" << cell(m.precision)
         << cell(m.recall) << cell(m.f1) << cell(m.iou) << "</tr>\n";
  }
  html << "</table>\n";
}

}  // namespace

std::string base64(const std::vector<std::uint8_t>& bytes) {
  static constexpr char kAlphabet[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out;
  out.reserve((bytes.size() + 2) / 3 * 4);
  for (std::size_t i = 0; i < bytes.size(); i += 3) {
    const std::uint32_t a = bytes[i];
    const std::uint32_t b = i + 1 < bytes.size() ? bytes[i + 1] : 0u;
    const std::uint32_t c = i + 2 < bytes.size() ? bytes[i + 2] : 0u;
    const std::uint32_t triple = (a << 16) | (b << 8) | c;
    out += kAlphabet[(triple >> 18) & 63];
    out += kAlphabet[(triple >> 12) & 63];
    out += i + 1 < bytes.size() ? kAlphabet[(triple >> 6) & 63] : '=';
    out += i + 2 < bytes.size() ? kAlphabet[triple & 63] : '=';
  }
  return out;
}

std::string htmlReport(const EvaluationResult& r, const PictureFiles& pictures) {
  std::string title = "Trellis evaluation";
  if (!r.segmenter.configName.empty()) title += " - " + r.segmenter.configName;
  if (!r.segmenter.configImplementation.empty()) title += " (" + r.segmenter.configImplementation + ")";
  std::string positives;
  for (const std::string& name : r.config.positive.names()) positives += (positives.empty() ? "" : ", ") + name;

  std::ostringstream html;
  html << "<!DOCTYPE html>\n<html lang=\"en\"><head><meta charset=\"utf-8\"><title>" << htmlEscape(title)
       << "</title>\n<style>" << kStyle << "</style></head><body>\n<h1>" << htmlEscape(title) << "</h1>\n"
       << "<p class=\"meta\">Truth: " << htmlEscape(r.config.truthDir) << " &middot; predictions: "
       << htmlEscape(r.config.predictionDir) << " &middot; " << r.clouds.size() << " clouds &middot; "
       << r.totals.withReturn << " points with a return &middot; positive classes: " << htmlEscape(positives)
       << " (" << htmlEscape(r.config.positiveSource) << ")</p>\n";
  summarySection(html, r);
  timingSection(html, r);
  chartsSection(html, r);
  classSection(html, r);
  samplesSection(html, r, pictures);
  worstCloudsSection(html, r);
  if (!r.segmenter.configText.empty()) {
    html << "<h2>Segmenter configuration</h2>\n<details><summary>" << htmlEscape(r.segmenter.configPath)
         << "</summary><pre>" << htmlEscape(r.segmenter.configText.substr(0, 20000)) << "</pre></details>\n";
  }
  html << "</body></html>\n";
  return html.str();
}

}  // namespace trellis::eval
