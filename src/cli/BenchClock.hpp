#pragma once
// Timing helpers shared by the benchmark subcommands: a monotonic clock, and medians by Trellis's
// one percentile definition (trellis::median, core/Percentile.hpp).
#include <chrono>

#include "trellis/core/Percentile.hpp"

namespace trellis::cli {

inline double millisecondsSince(std::chrono::steady_clock::time_point start) {
  return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
}

}  // namespace trellis::cli
