#include "trellis/segmenter/fast/VoxelCentroids.hpp"

#include <cmath>
#include <cstdint>

#include "trellis/segmenter/CellIndex.hpp"

namespace trellis::segmenter {

namespace {
struct Cell {  // 24 bytes: float sums are ample for a RANSAC input
  std::uint64_t key = ~0ull;  // ~0 = empty
  float x = 0, y = 0, z = 0;
  int count = 0;
};

// MurmurHash3's fmix64: every key bit reaches the low bits used as the slot (a single multiply
// left the slot blind to the z cell and clustered terrain scans into long probe chains).
std::uint64_t mix(std::uint64_t k) {
  k ^= k >> 33;
  k *= 0xff51afd7ed558ccdull;
  k ^= k >> 33;
  k *= 0xc4ceb9fe1a85ec53ull;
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
  // Reused per thread: a fresh multi-megabyte table per cloud costs more in page faults than
  // the whole pass (measured ~9 ms on terrain scans in a VM).
  thread_local std::vector<Cell> table;
  table.assign(capacity, Cell{});
  const std::size_t maskBits = capacity - 1;
  const float inverse = 1.0f / leaf;
  for (int id : ids) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(id)];
    // Leaf coordinates as pcl::VoxelGrid computes them (floor(p / leaf)), 21 bits per axis.
    const auto cell = [inverse](float v) {
      return static_cast<std::uint64_t>(cellIndex(v * inverse) + (1 << 20)) &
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
      centroids.emplace_back(c.x / static_cast<float>(c.count), c.y / static_cast<float>(c.count),
                             c.z / static_cast<float>(c.count));
}

}  // namespace trellis::segmenter
