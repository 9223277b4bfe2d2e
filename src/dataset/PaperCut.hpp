#pragma once
// The ICINCO 2023 authors' protocol: every cloud cut to a fixed number of points by dropping
// ground points only. Kept as an explicit, reproducible step because it skews every metric
// (ARCHITECTURE.md, "Scenes"): Trellis's own datasets keep the full scan.
#include <cstdint>

#include "trellis/core/Point.hpp"

namespace trellis {

struct PaperCutResult {
  Cloud cloud;                   // dense: returns only
  std::size_t droppedGround = 0; // ground returns removed
  bool reachedTarget = true;     // false when non-ground returns alone exceed the target
};

// Keeps every non-ground return and a uniformly random subset of ground returns so that the
// cloud holds `targetPoints` (or fewer, when it had fewer returns). Draws are keyed by
// (seed, cloudIndex), so the cut is reproducible.
PaperCutResult cutGroundToSize(const Cloud& cloud, std::size_t targetPoints, std::uint64_t seed,
                               std::uint64_t cloudIndex);

}  // namespace trellis
