#pragma once
// Finding and reading what `trellis evaluate` compares, each through the module that owns its
// format: truth clouds (io/DatasetFolder's listing, io/CloudReader), the segmenter's predictions
// and side files (io/PredictionFolder: prediction PCDs, timings.csv, segment.yaml), and the
// dataset's own binary task (io/DatasetFolder: dataset.yaml's positive_classes).
#include <optional>
#include <string>
#include <vector>

#include "trellis/io/PredictionFolder.hpp"
#include "trellis/segmenter/evaluation/Metrics.hpp"
#include "trellis/segmenter/evaluation/Timing.hpp"

namespace trellis::eval {

struct CloudPair {
  std::string name;            // basename without .pcd, e.g. "000042"
  std::string truthPath;
  std::string predictionPath;  // exists (checked by matchClouds)
};

// Pairs every truth cloud (io/DatasetFolder.hpp's listing: TRUTH/manifest.jsonl's clouds when
// there is one) with PRED/clouds/<name>.pcd (or PRED/<name>.pcd when PRED has no clouds/ folder).
// Throws trellis::Error naming the folder when there is no truth cloud, and naming the expected
// file when a prediction is missing. `truthManifest` receives the manifest's path, or "".
std::vector<CloudPair> matchClouds(const std::string& truthDir, const std::string& predictionDir,
                                   std::string& truthManifest);

// TRUTH/dataset.yaml's `positive_classes`, as `trellis generate` writes it; nullopt when there is
// no such file. `source` receives the file's path.
std::optional<PositiveClasses> readDatasetPositiveClasses(const std::string& truthDir, std::string& source);

// What the segmenter wrote beside its predictions; every part is optional.
struct SegmenterRun {
  std::optional<Timings> timings;    // PRED/timings.csv
  std::string timingsPath;
  std::string configPath;            // PRED/segment.yaml when present
  std::string configName;            // its `name`: the variant (hybrid, improved, ...), if any
  std::string configImplementation;  // its `implementation` (reference, fast), if any
  std::string configText;            // the file itself, for the report
};
SegmenterRun readSegmenterRun(const std::string& predictionDir);

}  // namespace trellis::eval
