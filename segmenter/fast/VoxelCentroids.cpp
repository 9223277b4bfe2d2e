#include "trellis/segmenter/fast/VoxelCentroids.hpp"

#include <cmath>
#include <cstdint>

#include "trellis/segmenter/CellIndex.hpp"

namespace trellis::segmenter {

namespace {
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

constexpr std::uint64_t kFree = ~0ull;

struct Cell {  // 24 bytes: float sums are ample for a RANSAC input
  std::uint64_t key = kFree;
  float x = 0, y = 0, z = 0;
  int count = 0;
};

// Reused per thread: a fresh multi-megabyte table per cloud costs more in page faults than the
// whole pass (measured ~9 ms on terrain scans in a VM). A cloud frees only the slots it used,
// and lists them from a bitmap (a bit per slot) in the table's order, so a 2048-column cloud no
// longer clears and scans 12 MB of cells.
struct Workspace {
  std::vector<Cell> table;
  std::vector<std::uint64_t> used;  // one bit per slot: occupied
};
}  // namespace

void voxelCentroids(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& ids,
                    float leaf, std::vector<Eigen::Vector3f>& centroids) {
  centroids.clear();
  if (ids.empty()) return;
  std::size_t capacity = 16;
  while (capacity < 2 * ids.size()) capacity <<= 1;
  thread_local Workspace w;
  if (w.table.size() != capacity) {
    w.table.assign(capacity, Cell{});
    w.used.assign((capacity + 63) / 64, 0);
  }
  const std::size_t maskBits = capacity - 1;
  const float inverse = 1.0f / leaf;
  std::size_t cells = 0;
  for (int id : ids) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(id)];
    // Leaf coordinates as pcl::VoxelGrid computes them (floor(p / leaf)), 21 bits per axis.
    const auto cell = [inverse](float v) {
      return static_cast<std::uint64_t>(cellIndex(v * inverse) + (1 << 20)) &
             0x1FFFFFull;
    };
    const std::uint64_t key = cell(p.x()) | (cell(p.y()) << 21) | (cell(p.z()) << 42);
    std::size_t slot = mix(key) & maskBits;
    while (w.table[slot].key != key && w.table[slot].key != kFree) slot = (slot + 1) & maskBits;
    Cell& c = w.table[slot];
    if (c.key == kFree) {
      c.key = key;
      w.used[slot / 64] |= 1ull << (slot % 64);
      ++cells;
    }
    c.x += p.x();
    c.y += p.y();
    c.z += p.z();
    ++c.count;
  }
  // In slot order, as the whole table was listed before (RANSAC's samples index this list);
  // each cell is freed once read.
  centroids.reserve(cells);
  for (std::size_t word = 0; word < w.used.size(); ++word) {
    for (std::uint64_t bits = w.used[word]; bits != 0; bits &= bits - 1) {
      Cell& c = w.table[word * 64 + static_cast<std::size_t>(__builtin_ctzll(bits))];
      centroids.emplace_back(c.x / static_cast<float>(c.count), c.y / static_cast<float>(c.count),
                             c.z / static_cast<float>(c.count));
      c = Cell{};
    }
    w.used[word] = 0;
  }
}

}  // namespace trellis::segmenter
