#include "trellis/segmenter/fast/FastBackend.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "trellis/segmenter/LocalShape.hpp"
#include "trellis/segmenter/fast/ExactKnn.hpp"
#include "trellis/segmenter/fast/VoxelCentroids.hpp"
#include "trellis/segmenter/reference/ReferenceBackend.hpp"

namespace trellis::segmenter::fast {

namespace {

FineArrays& threadFineArrays() {
  // One per thread, reused across clouds: no allocation (and no page faults) per cloud.
  thread_local FineArrays arrays;
  return arrays;
}

ExactKnn& threadExactKnn() {
  thread_local ExactKnn knn;  // as FineArrays: its buffers are reused across clouds
  return knn;
}

// The near-ground points by ascending curvature: an LSD radix sort (3 x 11 bits) of the float
// bit patterns, which order like the values for non-negative floats (+inf last). Linear time,
// stable, where std::sort of pairs was a tenth of the fast path.
std::vector<int> orderByCurvature(const std::vector<int>& nearIds, const std::vector<float>& curvature) {
  const std::size_t n = nearIds.size();
  std::vector<std::uint32_t> keys(n), keysOut(n);
  std::vector<int> ids(nearIds), idsOut(n);
  for (std::size_t m = 0; m < n; ++m) {
    const float c = std::max(0.0f, curvature[static_cast<std::size_t>(ids[m])]);
    std::memcpy(&keys[m], &c, 4);
  }
  for (int shift = 0; shift < 32; shift += 11) {
    std::size_t count[2049] = {};
    for (std::size_t m = 0; m < n; ++m) ++count[((keys[m] >> shift) & 0x7FF) + 1];
    for (std::size_t b = 1; b < 2049; ++b) count[b] += count[b - 1];
    for (std::size_t m = 0; m < n; ++m) {
      const std::size_t slot = count[(keys[m] >> shift) & 0x7FF]++;
      keysOut[slot] = keys[m];
      idsOut[slot] = ids[m];
    }
    keys.swap(keysOut);
    ids.swap(idsOut);
  }
  return ids;
}

}  // namespace

FastBackend::FastBackend(const LabelledCloud& cloud, const SegmenterConfig& config, const ScanGrid& grid,
                         const PointSets& sets)
    : cloud_(cloud), config_(config), grid_(grid), sets_(sets), rangeImage_(grid.organized || config.fast.projectDense),
      search_(rangeImage_ ? makeRangeImageNeighbours(cloud, grid, config.fast) : makeKdTreeNeighbours(cloud)),
      fine_(threadFineArrays()) {}

std::vector<Eigen::Vector3f> FastBackend::voxels(const PointSets& sets, float leaf) const {
  if (config_.fast.pclGround) return reference::pclVoxelCentroids(cloud_.points, sets.validIds, leaf);
  std::vector<Eigen::Vector3f> out;
  if (leaf > 0) {
    voxelCentroids(cloud_.points, sets.validIds, leaf, out);
  } else {
    out.reserve(sets.validIds.size());
    for (int i : sets.validIds) out.push_back(cloud_.points[static_cast<std::size_t>(i)]);
  }
  return out;
}

PlaneFit FastBackend::fitPlane(const std::vector<Eigen::Vector3f>& voxels, const CoarseConfig& config,
                               double solidAngle) const {
  if (config_.fast.pclGround) return reference::pclGroundPlane(voxels, config, solidAngle);
  return fitGroundPlane(voxels, config, solidAngle);
}

// Normals from the k nearest near-ground points; the first `neighbours` of the same list are kept
// for region growing (PCL's two kNN searches answered by one: a kd-tree's 10 nearest are the
// first 10 of its 30 nearest).
void FastBackend::normals(const PointSets& sets, const FineConfig& config) {
  const int k = config.normalsK;
  FineArrays& f = fine_;
  f.stride = std::min(config.neighbours, k);
  // Only the near-ground points' entries are ever read (their neighbours are near-ground points
  // too), so the arrays are sized, not filled: filling them cost more than the region growing.
  const std::size_t n = cloud_.points.size();
  f.normals.resize(n);
  f.curvature.resize(n);
  f.neighbours.resize(n * static_cast<std::size_t>(f.stride));
  f.neighbourCount.resize(n);
  std::vector<int> ids(static_cast<std::size_t>(k));
  const auto keep = [&](int i, int found) {
    const auto u = static_cast<std::size_t>(i);
    const int kept = std::min(found, f.stride);
    std::copy(ids.begin(), ids.begin() + kept, f.neighbours.begin() + static_cast<std::ptrdiff_t>(i) * f.stride);
    f.neighbourCount[u] = static_cast<std::uint8_t>(kept);
    // Fewer than 3 points span no plane: a zero normal joins no region, an infinite curvature
    // seeds last and never grows.
    f.normals[u].setZero();
    f.curvature[u] = std::numeric_limits<float>::infinity();
    if (found >= 3) localNormal(cloud_.points, ids.data(), found, f.normals[u], f.curvature[u]);
  };
  if (rangeImage_ && config_.fast.exactNeighbours) {
    // PCL's neighbourhoods: the exact k nearest within the subset, nearest first, so the
    // covariance also adds up in NormalEstimation's order.
    ExactKnn& knn = threadExactKnn();
    knn.index(cloud_.points, grid_, sets.nearIds);
    for (int i : knn.order()) keep(i, knn.nearest(i, k, ids.data()));
  } else {
    // The kd-tree answers exactly, nearest first; the range image's window gives its first k in
    // angular order.
    for (int i : sets.nearIds)
      keep(i, std::min(k, search_->nearest(i, sets.nearGround.data(), k, ids.data(), rangeImage_ ? 0 : k)));
  }
}

// pcl::RegionGrowing's algorithm exactly: seeds in order of curvature, breadth-first growth over
// each point's neighbour list, a neighbour joins if its normal is within the smoothness angle of
// the current point's and grows further if its curvature is under the threshold.
Clusters FastBackend::regionGrowing(const PointSets& sets, const FineConfig& config) {
  const FineArrays& f = fine_;
  const std::vector<int> order = orderByCurvature(sets.nearIds, f.curvature);
  std::vector<int> labels(cloud_.points.size(), -1);
  std::vector<int> sizes;
  const float cosine = static_cast<float>(std::cos(config.smoothnessDeg * M_PI / 180.0));
  const float curvatureLimit = static_cast<float>(config.curvatureThreshold);
  std::vector<int> queue(sets.nearIds.size());
  int region = 0;
  for (const int seed : order) {
    if (labels[static_cast<std::size_t>(seed)] != -1) continue;
    std::size_t head = 0, tail = 0;
    queue[tail++] = seed;
    labels[static_cast<std::size_t>(seed)] = region;
    int size = 1;
    while (head < tail) {
      const int current = queue[head++];
      const Eigen::Vector3f& normal = f.normals[static_cast<std::size_t>(current)];
      const int* list = f.neighbours.data() + static_cast<std::ptrdiff_t>(current) * f.stride;
      const int count = f.neighbourCount[static_cast<std::size_t>(current)];
      for (int m = 0; m < count; ++m) {
        const int j = list[m];
        if (labels[static_cast<std::size_t>(j)] != -1) continue;
        if (std::fabs(f.normals[static_cast<std::size_t>(j)].dot(normal)) < cosine) continue;
        labels[static_cast<std::size_t>(j)] = region;
        ++size;
        if (!(f.curvature[static_cast<std::size_t>(j)] > curvatureLimit)) queue[tail++] = j;
      }
    }
    sizes.push_back(size);
    ++region;
  }
  // Counting sort of the near-ground points by cluster, so each cluster is one contiguous run.
  Clusters clusters;
  clusters.start.assign(sizes.size() + 1, 0);
  for (std::size_t c = 0; c < sizes.size(); ++c) clusters.start[c + 1] = clusters.start[c] + sizes[c];
  clusters.members.resize(static_cast<std::size_t>(clusters.start.back()));
  std::vector<int> fill(clusters.start.begin(), clusters.start.end() - 1);
  for (int i : sets.nearIds) {
    const int c = labels[static_cast<std::size_t>(i)];
    if (c >= 0) clusters.members[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = i;
  }
  return clusters;
}

// The first k returns in the window's angular order, or with pool > k the k nearest in 3D of the
// first `pool` (which keeps a ground point's normal off the bar beside it).
int FastBackend::nearestReturns(int i, int k, int pool, int* out) {
  return std::min(k, search_->nearest(i, sets_.valid.data(), pool, out, pool > k ? k : 0));
}

std::vector<int> FastBackend::densityRejects(const PointSets& sets, const DensityConfig& config, int columns) {
  std::vector<int> rejected;  // applied after the pass: every point sees the same input set
  for (int i : sets.validIds) {
    if (!sets.structure[static_cast<std::size_t>(i)]) continue;
    const float radius = densityRadius(config, cloud_.points[static_cast<std::size_t>(i)], columns);
    if (search_->countWithin(i, sets.structure.data(), radius, config.minNeighbours) < config.minNeighbours)
      rejected.push_back(i);
  }
  return rejected;
}

}  // namespace trellis::segmenter::fast
