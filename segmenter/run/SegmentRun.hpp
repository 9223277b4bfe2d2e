#pragma once
// The run behind `trellis segment`: every cloud of a folder segmented in parallel (each cloud
// single-threaded), predictions, timings and the resolved config written as a prediction folder
// (io/PredictionFolder.hpp). Never prints; the CLI only parses arguments and reports.
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/Segmenter.hpp"

namespace trellis::segmenter {

struct SegmentRunOptions {
  std::string inputDir;   // IN/manifest.jsonl's clouds, else IN/clouds/*.pcd or IN/*.pcd (io/DatasetFolder.hpp)
  std::string outputDir;  // OUT/clouds/<name>.pcd, OUT/timings.csv, OUT/segment.yaml
  int threads = 0;        // clouds in parallel; 0 = all cores
};

struct CloudSegmentation {
  std::string name;  // file name without .pcd
  std::size_t points = 0;
  std::size_t structure = 0;       // points predicted structure
  std::vector<StageTime> stages;   // as timings.csv holds them
  double totalMs = 0;
};

struct SegmentRunResult {
  std::vector<CloudSegmentation> clouds;  // in file-name order
  double medianTotalMs = 0;  // core/Percentile's median of the totals, as timings.csv holds them
  ScanGeometry scan;         // what every cloud was given as cloud.scan (unknown without dataset.yaml)
  std::string scanSource;    // IN/dataset.yaml when the geometry came from it, else empty
  std::string cloudsManifest;  // IN/manifest.jsonl when the clouds read are the ones it lists
};

// The sensor grid of the clouds in `inputDir`: from IN/dataset.yaml (the sensor file recorded in
// it, in the recorded frame) when IN is a Trellis dataset; nullopt otherwise (e.g. the authors'
// files). Throws trellis::Error when dataset.yaml is there but unreadable.
std::optional<ScanGeometry> datasetScanGeometry(const std::string& inputDir);

// Each worker's first cloud is segmented twice and the second run recorded (warm-up), so first-
// touch page faults and lazy initialisation stay out of the timings. All or nothing: on any
// failure (a cloud, timings.csv or segment.yaml) the predictions already written are removed, and
// the folders the run made, and trellis::Error names the first failing cloud in name order.
SegmentRunResult segmentDataset(const Segmenter& segmenter, const SegmentRunOptions& options);

}  // namespace trellis::segmenter
