#pragma once
// Timing helpers shared by the benchmark subcommands: a monotonic clock and medians.
#include <algorithm>
#include <chrono>
#include <vector>

namespace trellis::cli {

inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

// Median of a non-empty sample (the mean of the middle two for an even count).
inline double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace trellis::cli
