#pragma once
// The segmenter's own timings (ARCHITECTURE.md, "Evaluation": the segmenter alone, monotonic
// clock, no I/O, no warm-up), as timings.csv holds them (io/PredictionFolder.hpp), summarised.
#include <cstddef>
#include <optional>
#include <vector>

#include "trellis/core/Percentile.hpp"
#include "trellis/io/PredictionFolder.hpp"

namespace trellis::eval {

struct TimingStats {
  std::size_t count = 0;
  std::optional<double> mean, p50, p90, p99, min, max;  // p50 etc.: core/Percentile.hpp's definition
};
TimingStats timingStats(const std::vector<double>& values);

}  // namespace trellis::eval
