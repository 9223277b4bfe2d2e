// trellis evaluate: score a segmenter's predictions against truth clouds and write the metrics
// files, an HTML report and pictures (library: segmenter/evaluation/). Only this file prints.
#include <cstdio>
#include <iostream>
#include <memory>
#include <string>

#include "trellis/cli/Commands.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/segmenter/evaluation/Evaluation.hpp"
#include "trellis/segmenter/evaluation/EvaluationOutputs.hpp"
#include "trellis/segmenter/evaluation/Format.hpp"

namespace trellis::cli {

namespace {

struct EvaluateOptions {
  std::string truth;
  std::string pred;
  std::string out;
  std::string positive;  // empty: TRUTH/dataset.yaml's positive_classes, else structure
  double bandWidth = 5.0;
  std::size_t samples = 3;
};

std::string padded(const std::string& text, std::size_t width) {
  return text.size() >= width ? text : text + std::string(width - text.size(), ' ');
}

std::string figure(const eval::Figure& f) { return eval::formatFigure(f, 4, "n/a"); }

std::string macroFigure(const eval::MacroFigure& f) {
  std::string text = figure(f.mean);
  if (f.undefined > 0) text += " (" + std::to_string(f.undefined) + " undef)";
  return text;
}

void printSummary(const eval::EvaluationResult& r, const std::string& outDir) {
  const eval::BinaryMetrics micro = eval::metricsFrom(r.totals.confusion);
  const eval::Confusion& c = r.totals.confusion;
  std::string title = "trellis evaluate: " + std::to_string(r.clouds.size()) + " clouds" +
                      (r.truthManifest.empty() ? "" : " (those " + r.truthManifest + " lists)") + ", " +
                      std::to_string(r.totals.withReturn) + " points with a return";
  if (!r.segmenter.configName.empty()) title += ", config " + r.segmenter.configName;
  std::string positives;
  for (const std::string& name : r.config.positive.names()) positives += (positives.empty() ? "" : ",") + name;
  title += ", positive " + positives;
  std::cout << title << "\n"
            << "  TP " << c.tp << "  FP " << c.fp << "  TN " << c.tn << "  FN " << c.fn << "\n";
  const std::size_t w = 20;
  std::cout << "  " << padded("", 6) << padded("precision", w) << padded("recall", w) << padded("F1", w)
            << padded("IoU", w) << "accuracy\n";
  std::cout << "  " << padded("micro", 6) << padded(figure(micro.precision), w) << padded(figure(micro.recall), w)
            << padded(figure(micro.f1), w) << padded(figure(micro.iou), w) << figure(micro.accuracy) << "\n";
  std::cout << "  " << padded("macro", 6) << padded(macroFigure(r.macro.precision), w)
            << padded(macroFigure(r.macro.recall), w) << padded(macroFigure(r.macro.f1), w)
            << padded(macroFigure(r.macro.iou), w) << macroFigure(r.macro.accuracy) << "\n";
  if (!r.timing.empty()) {
    const eval::TimingStats& t = r.timing.front().stats;
    std::cout << "  segmenter total ms: mean " << eval::formatFigure(t.mean, 1, "n/a") << "  p50 "
              << eval::formatFigure(t.p50, 1, "n/a") << "  p90 " << eval::formatFigure(t.p90, 1, "n/a")
              << "  p99 " << eval::formatFigure(t.p99, 1, "n/a") << "  (" << t.count << " clouds)\n";
  } else {
    std::cout << "  segmenter time: no timings.csv in the prediction folder\n";
  }
  std::cout << "  wrote " << outDir << "/{per_cloud.csv,summary.json,report.html,pictures/}\n";
}

}  // namespace

void addEvaluateCommand(CLI::App& app) {
  auto options = std::make_shared<EvaluateOptions>();
  CLI::App* cmd = app.add_subcommand(
      "evaluate",
      "Score predictions against truth: per_cloud.csv, summary.json, report.html and pictures.\n"
      "Example: trellis evaluate --truth out/eval --pred out/pred --out out/report");
  cmd->add_option("--truth", options->truth,
                  "Truth folder: DIR/clouds/*.pcd (trellis generate) or DIR/*.pcd (any labelled layout)")
      ->required();
  cmd->add_option("--pred", options->pred,
                  "Prediction folder from trellis segment: clouds/<name>.pcd (x y z label), timings.csv, "
                  "segment.yaml")
      ->required();
  cmd->add_option("--out", options->out, "Output folder (created if needed)")->required();
  cmd->add_option("--positive", options->positive,
                  "True classes counted as structure: names or ids, e.g. structure,parallelepiped or 2,3 "
                  "(default: TRUTH/dataset.yaml's positive_classes, else structure)");
  cmd->add_option("--range-band", options->bandWidth, "Width of the range bands in m")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  cmd->add_option("--samples", options->samples, "Sample clouds pictured (worst, median, best F1)")
      ->capture_default_str()
      ->check(CLI::Range(0, 3));
  cmd->callback([options] {
    eval::EvaluationConfig config;
    config.truthDir = options->truth;
    config.predictionDir = options->pred;
    if (!options->positive.empty()) {
      config.positive = eval::PositiveClasses::parse(options->positive);
      config.positiveSource = "--positive";
    }
    config.rangeBandWidth = options->bandWidth;
    config.maxSampleClouds = options->samples;
    const eval::EvaluationResult result = eval::evaluateDataset(config);
    eval::writeEvaluationOutputs(result, options->out);
    printSummary(result, options->out);
  });
}

}  // namespace trellis::cli
