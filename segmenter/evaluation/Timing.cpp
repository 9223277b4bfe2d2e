#include "trellis/segmenter/evaluation/Timing.hpp"

#include <algorithm>
#include <numeric>

namespace trellis::eval {

TimingStats timingStats(const std::vector<double>& values) {
  TimingStats stats;
  stats.count = values.size();
  if (values.empty()) return stats;
  stats.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  stats.p50 = percentile(values, 0.50);
  stats.p90 = percentile(values, 0.90);
  stats.p99 = percentile(values, 0.99);
  stats.min = *std::min_element(values.begin(), values.end());
  stats.max = *std::max_element(values.begin(), values.end());
  return stats;
}

}  // namespace trellis::eval
