#pragma once
// The integer cell of a coordinate already divided by the cell size: floor(scaled), without a
// floor() call per axis (the object test and the voxel grid take three per point). Clamped to
// +-1e6 cells first, so a wild coordinate (a point at 1e30 m) lands in a far cell instead of
// overflowing the conversion; even at the smallest cell a config may ask (1 mm) that is 1 km,
// beyond any lidar return (the cloud reader already drops coordinates past 1e6 m).
#include <algorithm>
#include <cstdint>

namespace trellis::segmenter {

inline std::int64_t cellIndex(float scaled) {
  const float c = std::clamp(scaled, -1e6f, 1e6f);
  const auto truncated = static_cast<std::int64_t>(c);  // toward zero: one less below zero
  return truncated - (c < static_cast<float>(truncated));
}

}  // namespace trellis::segmenter
