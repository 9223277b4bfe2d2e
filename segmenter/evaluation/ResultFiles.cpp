#include "trellis/segmenter/evaluation/ResultFiles.hpp"

#include <sstream>

#include "trellis/io/Json.hpp"
#include "trellis/segmenter/evaluation/Format.hpp"

namespace trellis::eval {

namespace {

void writeConfusion(JsonWriter& json, const Confusion& c) {
  json.count("tp", c.tp).count("fp", c.fp).count("tn", c.tn).count("fn", c.fn);
}

void writeFigures(JsonWriter& json, const BinaryMetrics& m) {
  json.number("precision", m.precision).number("recall", m.recall).number("f1", m.f1).number("iou", m.iou)
      .number("accuracy", m.accuracy);
}

void writeMacroFigure(JsonWriter& json, const std::string& key, const MacroFigure& f) {
  json.beginObject(key).number("mean", f.mean).count("clouds_defined", f.defined)
      .count("clouds_undefined", f.undefined).end();
}

Figure share(std::uint64_t part, std::uint64_t whole) {
  if (whole == 0) return std::nullopt;
  return static_cast<double>(part) / static_cast<double>(whole);
}

}  // namespace

std::string birdsEyePicturePath(const SampleCloud& sample) { return "pictures/" + sample.name + "_birdseye.png"; }
std::string rangePicturePath(const SampleCloud& sample) { return "pictures/" + sample.name + "_range.png"; }
std::string classesPicturePath(const SampleCloud& sample) { return "pictures/" + sample.name + "_classes.png"; }

std::string rangeBandLabel(std::size_t band, double width) {
  const int decimals = width == static_cast<double>(static_cast<long>(width)) ? 0 : 1;
  return formatFixed(static_cast<double>(band) * width, decimals) + "-" +
         formatFixed(static_cast<double>(band + 1) * width, decimals) + " m";
}

std::string perCloudCsv(const EvaluationResult& result) {
  const std::vector<std::string> stages =
      result.segmenter.timings ? result.segmenter.timings->stages : std::vector<std::string>{};
  std::ostringstream csv;
  csv << "cloud,points,points_with_return,tp,fp,tn,fn,precision,recall,f1,iou,accuracy,total_ms";
  for (const std::string& stage : stages) csv << ',' << stage << "_ms";
  csv << '\n';
  for (std::size_t i = 0; i < result.clouds.size(); ++i) {
    const CloudScore& cloud = result.clouds[i];
    const Confusion& c = cloud.confusion;
    const BinaryMetrics m = cloud.metrics();
    csv << cloud.name << ',' << cloud.pixels << ',' << cloud.withReturn << ',' << c.tp << ',' << c.fp << ','
        << c.tn << ',' << c.fn;
    for (const Figure& f : {m.precision, m.recall, m.f1, m.iou, m.accuracy}) csv << ',' << formatFigure(f, 6, "");
    const StageTimes& times = result.cloudTimings[i];
    const auto msOf = [&](const std::string& stage) {
      const auto it = times.find(stage);
      return it == times.end() ? std::string() : formatFixed(it->second, 3);
    };
    csv << ',' << msOf("total");
    for (const std::string& stage : stages) csv << ',' << msOf(stage);
    csv << '\n';
  }
  return csv.str();
}

std::string summaryJson(const EvaluationResult& result) {
  const DatasetTotals& totals = result.totals;
  const EvaluationConfig& config = result.config;
  JsonWriter json;
  json.beginObject();
  json.text("tool", "trellis evaluate").count("format_version", 1);

  json.beginObject("config").text("truth", config.truthDir).text("pred", config.predictionDir);
  json.beginArray("positive_classes");
  for (const std::string& name : config.positive.names()) json.text("", name);
  json.end();
  json.text("positive_classes_from", config.positiveSource);
  json.number("range_band_m", config.rangeBandWidth, 3);
  json.text("segmenter_config_file", result.segmenter.configPath)
      .text("segmenter_config_name", result.segmenter.configName)
      // The variant is the config's name (hybrid, improved, ...): kept as its own key for
      // readers of format_version 1.
      .text("segmenter_variant", result.segmenter.configName)
      .text("segmenter_implementation", result.segmenter.configImplementation);
  json.end();

  json.count("clouds", result.clouds.size()).count("pixels", totals.pixels)
      .count("points_with_return", totals.withReturn);

  json.beginObject("micro");
  writeConfusion(json, totals.confusion);
  writeFigures(json, metricsFrom(totals.confusion));
  json.end();

  json.beginObject("macro");
  writeMacroFigure(json, "precision", result.macro.precision);
  writeMacroFigure(json, "recall", result.macro.recall);
  writeMacroFigure(json, "f1", result.macro.f1);
  writeMacroFigure(json, "iou", result.macro.iou);
  writeMacroFigure(json, "accuracy", result.macro.accuracy);
  json.end();

  json.beginArray("confusion_by_class");
  for (int id = 0; id < kClassCount; ++id) {
    const ClassOutcome& row = totals.byClass[static_cast<std::size_t>(id)];
    json.beginObject().count("id", static_cast<std::uint64_t>(id))
        .text("class", className(static_cast<SemanticClass>(id)))
        .boolean("positive", config.positive.contains(static_cast<std::uint32_t>(id)))
        .count("points", row.total()).count("predicted_structure", row.predictedStructure)
        .count("predicted_not", row.predictedNot).end();
  }
  json.end();

  json.beginArray("range_bands");
  for (std::size_t b = 0; b < totals.bands.size(); ++b) {
    const Confusion& c = totals.bands[b];
    json.beginObject().text("band", rangeBandLabel(b, config.rangeBandWidth))
        .number("from_m", static_cast<double>(b) * config.rangeBandWidth, 3)
        .number("to_m", static_cast<double>(b + 1) * config.rangeBandWidth, 3).count("points", c.total());
    writeConfusion(json, c);
    writeFigures(json, metricsFrom(c));
    json.end();
  }
  json.end();

  json.beginArray("false_positives_by_class");
  for (int id = 0; id < kClassCount; ++id) {
    if (config.positive.contains(static_cast<std::uint32_t>(id))) continue;
    const ClassOutcome& row = totals.byClass[static_cast<std::size_t>(id)];
    json.beginObject().text("class", className(static_cast<SemanticClass>(id)))
        .count("false_positives", row.predictedStructure)
        .number("share_of_false_positives", share(row.predictedStructure, totals.confusion.fp))
        .number("rate_in_class", share(row.predictedStructure, row.total())).end();
  }
  json.end();

  json.beginObject("class_balance").count("no_return_pixels", totals.pixels - totals.withReturn)
      .count("positive_points", totals.confusion.truePositives())
      .number("positive_share", share(totals.confusion.truePositives(), totals.withReturn));
  json.beginArray("classes");
  for (int id = 0; id < kClassCount; ++id) {
    const std::uint64_t points = totals.byClass[static_cast<std::size_t>(id)].total();
    json.beginObject().text("class", className(static_cast<SemanticClass>(id))).count("points", points)
        .number("share", share(points, totals.withReturn)).end();
  }
  json.end().end();

  if (result.segmenter.timings) {
    json.beginObject("timing").text("source", result.segmenter.timingsPath)
        .count("clouds_without_total", result.cloudsWithoutTiming);
    json.beginObject("stages");
    for (const StageTiming& stage : result.timing) {
      const TimingStats& s = stage.stats;
      json.beginObject(stage.stage).count("clouds", s.count).number("mean_ms", s.mean, 3)
          .number("p50_ms", s.p50, 3).number("p90_ms", s.p90, 3).number("p99_ms", s.p99, 3)
          .number("min_ms", s.min, 3).number("max_ms", s.max, 3).end();
    }
    json.end().end();
  } else {
    json.raw("timing", "null");
  }

  json.beginArray("samples");
  for (const SampleCloud& sample : result.samples) {
    json.beginObject().text("cloud", sample.name).text("why", sample.why).number("f1", sample.f1);
    json.text("birdseye_png", birdsEyePicturePath(sample));
    json.text("range_png", sample.organized() ? rangePicturePath(sample) : "");
    json.end();
  }
  json.end();
  json.end();
  return json.str();
}

}  // namespace trellis::eval
