#pragma once
// One evaluation run: every truth cloud scored against its prediction, the dataset figures, the
// segmenter's timings, and a few sample clouds kept point by point for the report's pictures.
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trellis/segmenter/evaluation/EvaluationInputs.hpp"
#include "trellis/segmenter/evaluation/Metrics.hpp"
#include "trellis/segmenter/evaluation/Timing.hpp"

namespace trellis::eval {

struct EvaluationConfig {
  std::string truthDir;
  std::string predictionDir;
  PositiveClasses positive;      // {structure} unless chosen, or taken from TRUTH/dataset.yaml
  // Who chose `positive`: "default" lets evaluateDataset take TRUTH/dataset.yaml's
  // positive_classes when present (replacing this with that file's path); anything else, e.g.
  // "--positive", is kept as given.
  std::string positiveSource = "default";
  double rangeBandWidth = 5.0;   // m
  std::size_t maxSampleClouds = 3;  // worst, median and best F1
};

// A cloud kept whole for pictures.
struct SampleCloud {
  std::string name;
  std::string why;  // "worst F1", "median F1", ...
  Figure f1;
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<Eigen::Vector3f> points;
  std::vector<Outcome> outcomes;
  std::vector<std::uint32_t> truthClasses;  // SemanticClass per point
  // The rotation of world from the cloud's frame, from TRUTH/manifest.jsonl's pose when there is
  // one (so bird's-eye views show world axes); identity otherwise (sensor axes).
  Mat3 worldRotation = Mat3::Identity();
  bool worldAxes = false;
  bool organized() const { return height > 1; }
};

struct StageTiming {
  std::string stage;  // "total" first, then the segmenter's stages in its own order
  TimingStats stats;
};

struct EvaluationResult {
  EvaluationConfig config;
  std::vector<CloudScore> clouds;        // in truth-file order
  std::vector<StageTimes> cloudTimings;  // parallel to clouds; empty maps without timings.csv
  DatasetTotals totals;
  MacroMetrics macro;
  SegmenterRun segmenter;
  std::vector<StageTiming> timing;       // empty without timings.csv
  std::size_t cloudsWithoutTiming = 0;   // truth clouds with no `total` row
  std::vector<SampleCloud> samples;
  std::string truthManifest;  // TRUTH/manifest.jsonl when the truth clouds are the ones it lists
};

// Reads and scores everything; throws trellis::Error naming the offending file. Clouds are scored
// in parallel, and when several fail the first in name order is the one reported.
EvaluationResult evaluateDataset(const EvaluationConfig& config);

// The same arithmetic on clouds already in memory (tests, other front ends).
EvaluationResult summarize(EvaluationConfig config, std::vector<CloudScore> clouds,
                           SegmenterRun segmenter);

// Indices of the worst, median and best clouds by F1 (undefined F1 skipped), distinct, at most max.
std::vector<std::pair<std::size_t, std::string>> pickSampleClouds(const std::vector<CloudScore>& clouds,
                                                                  std::size_t max);

}  // namespace trellis::eval
