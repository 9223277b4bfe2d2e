#pragma once
// Finding and reading what `trellis evaluate` compares: truth clouds (any layout readLabelledCloud
// knows), the segmenter's predictions (x y z label, same pixels in the same order), and the
// segmenter's side files (timings.csv, segment.yaml).
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "segmenter/evaluation/Metrics.hpp"
#include "segmenter/evaluation/Timing.hpp"

namespace trellis::eval {

struct CloudPair {
  std::string name;            // basename without .pcd, e.g. "000042"
  std::string truthPath;
  std::string predictionPath;  // exists (checked by matchClouds)
};

// DIR/clouds/*.pcd, or DIR/*.pcd when DIR has no clouds/ folder; sorted by name.
std::vector<std::string> listPcdFiles(const std::string& dir);

// Pairs every truth cloud with PRED/clouds/<name>.pcd (or PRED/<name>.pcd when PRED has no clouds/
// folder). Throws trellis::Error naming the folder when there is no truth cloud, and naming the
// expected file when a prediction is missing.
std::vector<CloudPair> matchClouds(const std::string& truthDir, const std::string& predictionDir);

struct PredictedLabels {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint32_t> structure;  // per point: 1 = predicted structure, 0 = not
};

// Reads a prediction PCD with PCL; throws "PATH: ..." if unreadable or without a `label` field.
PredictedLabels readPredictedLabels(const std::string& path);

// TRUTH/dataset.yaml's `positive_classes` (names or ids), as `trellis generate` writes it; nullopt
// when there is no such file or key. `source` receives the file's path.
std::optional<PositiveClasses> readDatasetPositiveClasses(const std::string& truthDir, std::string& source);

// What the segmenter wrote beside its predictions; every part is optional.
struct SegmenterRun {
  std::optional<Timings> timings;  // PRED/timings.csv
  std::string timingsPath;
  std::string configPath;          // PRED/segment.yaml when present
  std::string configName;          // its `name`, if any
  std::string configVariant;       // its `variant` (top level, or one level down), if any
  std::string configImplementation;  // its `implementation` (e.g. reference, fast), if any
  std::string configText;          // the file itself, for the report
};
SegmenterRun readSegmenterRun(const std::string& predictionDir);

}  // namespace trellis::eval
