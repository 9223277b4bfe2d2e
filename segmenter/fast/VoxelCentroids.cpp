#include "trellis/segmenter/fast/VoxelCentroids.hpp"

#include <cmath>
#include <cstdint>
#include <vector>

#include "trellis/segmenter/CellIndex.hpp"

namespace trellis::segmenter {

namespace {
constexpr std::uint64_t kFree = ~0ull;

struct Sum {  // float sums are ample for a RANSAC input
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

// The open-addressing table's slots, reused per thread: a fresh multi-megabyte table per cloud
// costs more in page faults than the whole pass (measured ~9 ms on terrain scans in a VM). Only
// keys (8 bytes a slot) and cell numbers live in it, the sums in a compact array beside: the
// table had 24-byte slots, at 2048 columns 12 MB to clear and scan per cloud. Every slot is free
// between calls (the slots used are freed on the way out), so none is cleared per cloud.
struct Table {
  std::vector<std::uint64_t> keys;
  std::vector<int> cell;         // slot -> index into sums (valid where keys[slot] is not free)
  std::vector<std::size_t> used;  // per cell its slot, freed on the way out
  std::vector<Sum> sums;          // per cell, in order of first use
};
}  // namespace

void voxelCentroids(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& ids,
                    float leaf, std::vector<Eigen::Vector3f>& centroids) {
  centroids.clear();
  if (ids.empty()) return;
  std::size_t capacity = 16;
  while (capacity < 2 * ids.size()) capacity <<= 1;
  thread_local Table table;
  if (table.keys.size() != capacity) {
    table.keys.assign(capacity, kFree);
    table.cell.resize(capacity);
  }
  // At most one cell per point: sized once, then written through pointers (no growth checks).
  if (table.used.size() < ids.size()) {
    table.used.resize(ids.size());
    table.sums.resize(ids.size());
  }
  std::uint64_t* keys = table.keys.data();
  int* cellAt = table.cell.data();
  std::size_t* used = table.used.data();
  Sum* sums = table.sums.data();
  std::size_t cells = 0;
  struct Release {  // frees the slots taken, also if an allocation below throws
    std::uint64_t* keys;
    const std::size_t* used;
    const std::size_t& cells;
    ~Release() {
      for (std::size_t c = 0; c < cells; ++c) keys[used[c]] = kFree;
    }
  } release{keys, used, cells};
  const std::size_t maskBits = capacity - 1;
  const float inverse = 1.0f / leaf;
  std::uint64_t lastKey = kFree;
  Sum* last = nullptr;
  for (int id : ids) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(id)];
    // Leaf coordinates as pcl::VoxelGrid computes them (floor(p / leaf)), 21 bits per axis.
    const auto cell = [inverse](float v) {
      return static_cast<std::uint64_t>(cellIndex(v * inverse) + (1 << 20)) &
             0x1FFFFFull;
    };
    const std::uint64_t key = cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
    if (key != lastKey) {  // neighbouring returns often share a leaf: no lookup then
      std::size_t slot = mix(key) & maskBits;
      while (keys[slot] != key && keys[slot] != kFree) slot = (slot + 1) & maskBits;
      if (keys[slot] == kFree) {
        keys[slot] = key;
        used[cells] = slot;
        cellAt[slot] = static_cast<int>(cells);
        sums[cells++] = Sum{};
      }
      lastKey = key;
      last = sums + cellAt[slot];
    }
    last->x += p.x();
    last->y += p.y();
    last->z += p.z();
    ++last->count;
  }
  // In slot order, as the table's scan gave them (RANSAC's samples are drawn by index).
  centroids.reserve(cells);
  for (std::size_t slot = 0; slot < capacity; ++slot) {
    if (keys[slot] == kFree) continue;
    const Sum& c = sums[cellAt[slot]];
    centroids.emplace_back(c.x / static_cast<float>(c.count), c.y / static_cast<float>(c.count),
                           c.z / static_cast<float>(c.count));
  }
}

}  // namespace trellis::segmenter
