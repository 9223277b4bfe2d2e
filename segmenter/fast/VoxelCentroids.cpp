#include "segmenter/fast/VoxelCentroids.hpp"

#include <cmath>
#include <cstdint>

namespace trellis::segmenter {

namespace {
struct Cell {
  std::uint64_t key = ~0ull;  // ~0 = empty
  double x = 0, y = 0, z = 0;
  int count = 0;
};

std::uint64_t mix(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  k ^= k >> 33;
  return k;
}
}  // namespace

void voxelCentroids(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& ids,
                    float leaf, std::vector<Eigen::Vector3f>& centroids) {
  centroids.clear();
  if (ids.empty()) return;
  std::size_t capacity = 16;
  while (capacity < 2 * ids.size()) capacity <<= 1;
  std::vector<Cell> table(capacity);
  const std::size_t maskBits = capacity - 1;
  const float inverse = 1.0f / leaf;
  for (int id : ids) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(id)];
    // Leaf coordinates as pcl::VoxelGrid computes them (floor(p / leaf)), 21 bits per axis.
    const auto cell = [inverse](float v) {
      return static_cast<std::uint64_t>(static_cast<std::int64_t>(std::floor(v * inverse)) + (1 << 20)) &
             0x1FFFFFull;
    };
    const std::uint64_t key = cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
    std::size_t slot = mix(key) & maskBits;
    while (table[slot].key != key && table[slot].key != ~0ull) slot = (slot + 1) & maskBits;
    Cell& c = table[slot];
    c.key = key;
    c.x += p.x();
    c.y += p.y();
    c.z += p.z();
    ++c.count;
  }
  centroids.reserve(ids.size());
  for (const Cell& c : table)
    if (c.count > 0)
      centroids.emplace_back(static_cast<float>(c.x / c.count), static_cast<float>(c.y / c.count),
                             static_cast<float>(c.z / c.count));
}

}  // namespace trellis::segmenter
