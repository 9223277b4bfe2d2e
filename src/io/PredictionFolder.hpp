#pragma once
// A prediction folder, as `trellis segment` writes it and `trellis evaluate` reads it:
//   PRED/clouds/<name>.pcd  binary PCD, fields x y z label (float x3, uint32), the input cloud's
//                           width, height and point order; label 1 = structure, 0 = not
//                           (no-return points keep NaN coordinates and label 0)
//   PRED/timings.csv        long format `cloud,stage,ms`: every stage of every cloud, then its
//                           `total` (the segmenter alone, steady clock, no I/O)
//   PRED/segment.yaml       the resolved segmenter config: a config `trellis segment` reads back
// The writers and the readers of the three side by side. (The config's YAML itself is the
// segmenter's, SegmenterConfig.hpp; this module only stores it and reads its name.)
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "trellis/core/LabelledCloud.hpp"

namespace trellis {

inline constexpr const char* kTimingsFile = "timings.csv";
inline constexpr const char* kSegmentYamlFile = "segment.yaml";

// labels[i] is written for point i (1 = structure); atomically. Throws trellis::Error.
void writePredictionCloud(const std::string& path, const LabelledCloud& cloud, const std::vector<std::uint8_t>& labels);

struct PredictedLabels {
  std::uint32_t width = 0;
  std::uint32_t height = 0;
  std::vector<std::uint32_t> structure;  // per point: 1 = predicted structure, 0 = not
};
// Any PCD with a numeric `label` field of values 0 and 1 (other segmenters' output reads too).
// Throws "PATH: ..." when unreadable, without a label field, or with another label value.
PredictedLabels readPredictionCloud(const std::string& path);

// One cloud's stage times in the order they ran; `total` is written after them.
struct CloudTimes {
  std::string cloud;  // file name without .pcd
  std::vector<std::pair<std::string, double>> stages;  // stage, ms
  double totalMs = 0;
};
// The value timings.csv holds for `ms` (4 decimals), so that a figure computed before writing
// equals the one computed from the file.
double asWrittenInTimings(double ms);
std::string formatTimingsCsv(const std::vector<CloudTimes>& clouds);
void writeTimingsCsv(const std::filesystem::path& dir, const std::vector<CloudTimes>& clouds);

// Stage name -> ms for one cloud; stage "total" is the whole segmenter.
using StageTimes = std::map<std::string, double>;
struct Timings {
  std::map<std::string, StageTimes> byCloud;  // cloud name (no .pcd) -> stages
  std::vector<std::string> stages;            // in order of first appearance, "total" excluded
};
// Throws trellis::Error "PATH:LINE: ..." on a malformed line. Repeated (cloud, stage) rows add
// up, so a segmenter may report a stage that runs in pieces; "NAME.pcd" is read as NAME.
Timings readTimingsCsv(const std::string& path);

// segment.yaml: the config text as the segmenter wrote it (SegmenterConfig's toYaml), behind
// a comment line saying what the file is.
void writeSegmentYaml(const std::filesystem::path& dir, const std::string& configYaml);
struct SegmentYaml {
  std::string name;            // the config's `name` (the variant: hybrid, improved, ...), if any
  std::string implementation;  // its `implementation` (reference, fast), if any
  std::string text;            // the whole file
};
// Throws trellis::Error "PATH:LINE: ..." when the file is not YAML.
SegmentYaml readSegmentYaml(const std::string& path);

}  // namespace trellis
