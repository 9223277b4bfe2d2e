#pragma once
// The segmenter's own timings (DESIGN §6: segmenter alone, monotonic clock, no I/O, no warm-up),
// read from the long-format timings.csv `cloud,stage,ms` that `trellis segment` writes.
#include <map>
#include <optional>
#include <string>
#include <vector>

namespace trellis::eval {

// Stage name -> milliseconds, for one cloud. Stage "total" is the whole segmenter.
using StageTimes = std::map<std::string, double>;

struct Timings {
  std::map<std::string, StageTimes> byCloud;  // cloud basename (no .pcd) -> stages
  std::vector<std::string> stages;            // in order of first appearance, "total" excluded
};

// Throws trellis::Error "PATH:LINE: ..." on a malformed line. Repeated (cloud, stage) rows add up,
// so a segmenter may report a stage that runs in pieces.
Timings readTimingsCsv(const std::string& path);

// Linear interpolation between closest ranks (numpy's default): q in [0, 1]; nullopt when empty.
std::optional<double> percentile(std::vector<double> values, double q);

struct TimingStats {
  std::size_t count = 0;
  std::optional<double> mean, p50, p90, p99, min, max;
};
TimingStats timingStats(const std::vector<double>& values);

}  // namespace trellis::eval
