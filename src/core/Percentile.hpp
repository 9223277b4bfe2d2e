#pragma once
// The one percentile definition every figure in Trellis uses (`trellis segment`'s median, the
// evaluator's p50/p90/p99, the benchmarks' medians), so that two reports of one sample agree.
#include <optional>
#include <vector>

namespace trellis {

// Linear interpolation between closest ranks (numpy's default): q in [0, 1] (clamped); the
// median of an even count is the mean of the middle two. nullopt when `values` is empty.
std::optional<double> percentile(std::vector<double> values, double q);

// percentile(values, 0.5); 0 for an empty sample.
double median(std::vector<double> values);

}  // namespace trellis
