#include "trellis/dataset/PaperCut.hpp"

#include <cmath>
#include <numeric>
#include <vector>

#include "trellis/core/Rng.hpp"
#include "trellis/core/Types.hpp"

namespace trellis {

PaperCutResult cutGroundToSize(const Cloud& cloud, std::size_t targetPoints, std::uint64_t seed,
                               std::uint64_t cloudIndex) {
  const auto ground = static_cast<std::uint32_t>(SemanticClass::kGround);
  std::vector<std::size_t> groundIndices;
  std::size_t returns = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    if (!std::isfinite(cloud[i].x)) continue;
    ++returns;
    if (cloud[i].label == ground) groundIndices.push_back(i);
  }
  PaperCutResult result;
  const std::size_t others = returns - groundIndices.size();
  std::size_t dropCount = returns > targetPoints ? returns - targetPoints : 0;
  if (dropCount > groundIndices.size()) {
    dropCount = groundIndices.size();
    result.reachedTarget = false;
  }
  // Partial Fisher-Yates: the first dropCount entries become a uniform random subset.
  CounterRng rng(seed, cloudIndex, RngPurpose::kPaperCut);
  for (std::size_t k = 0; k < dropCount; ++k) {
    const std::size_t remaining = groundIndices.size() - k;
    const auto pick = k + static_cast<std::size_t>(rng.uniform() * static_cast<double>(remaining));
    std::swap(groundIndices[k], groundIndices[std::min(pick, groundIndices.size() - 1)]);
  }
  std::vector<bool> dropped(cloud.size(), false);
  for (std::size_t k = 0; k < dropCount; ++k) dropped[groundIndices[k]] = true;

  result.cloud.reserve(others + groundIndices.size() - dropCount);
  for (std::size_t i = 0; i < cloud.size(); ++i)
    if (std::isfinite(cloud[i].x) && !dropped[i]) result.cloud.push_back(cloud[i]);
  result.cloud.width = static_cast<std::uint32_t>(result.cloud.size());
  result.cloud.height = 1;
  result.cloud.is_dense = true;
  result.droppedGround = dropCount;
  return result;
}

}  // namespace trellis
