#include "segmenter/fast/FastSegmenter.hpp"
#include "segmenter/fast/FastStages.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>

#include "segmenter/ClusterShape.hpp"
#include "segmenter/GroundChoice.hpp"
#include "segmenter/GroundPlane.hpp"
#include "segmenter/LocalShape.hpp"
#include "segmenter/LatticeObjects.hpp"
#include "segmenter/StageClock.hpp"
#include "segmenter/fast/NeighbourSearch.hpp"
#include "segmenter/fast/VoxelCentroids.hpp"

namespace trellis::segmenter {

namespace fast {


// Normals from k nearest near-ground points; the first `neighbours` of the same list are kept for
// region growing (PCL's two kNN searches answered by one).
void normalsStage(const LabelledCloud& cloud, const FineConfig& config, bool exactNeighbours,
                  NeighbourSearch& search, Workspace& w) {
  const int k = config.normalsK;
  w.stride = std::min(config.neighbours, k);
  // Only the near-ground points' entries are ever read (their neighbours are near-ground points
  // too), so the arrays are sized, not filled: filling them cost more than the region growing.
  w.normals.resize(cloud.points.size());
  w.curvature.resize(cloud.points.size());
  w.neighbours.resize(cloud.points.size() * static_cast<std::size_t>(w.stride));
  w.neighbourCount.resize(cloud.points.size());
  // exact: the k 3D-nearest of twice as many window candidates, nearest first (closer to PCL's
  // kNN, ~3x the cost); else the first k in angular order.
  const int pool = exactNeighbours ? 2 * k : k;
  std::vector<int> ids(static_cast<std::size_t>(pool));
  for (int i : w.nearIds) {
    const int n = std::min(k, search.nearest(i, w.nearGround.data(), pool, ids.data(), exactNeighbours ? k : 0));
    const int kept = std::min(n, w.stride);
    std::copy(ids.begin(), ids.begin() + kept,
              w.neighbours.begin() + static_cast<std::ptrdiff_t>(i) * w.stride);
    w.neighbourCount[static_cast<std::size_t>(i)] = static_cast<std::uint8_t>(kept);
    // Fewer than 3 points span no plane: a zero normal joins no region, an infinite curvature
    // seeds last and never grows.
    w.normals[static_cast<std::size_t>(i)].setZero();
    w.curvature[static_cast<std::size_t>(i)] = std::numeric_limits<float>::infinity();
    if (n < 3) continue;
    localNormal(cloud.points, ids.data(), n, w.normals[static_cast<std::size_t>(i)],
                w.curvature[static_cast<std::size_t>(i)]);
  }
}

namespace {
// The near-ground points by ascending curvature: an LSD radix sort (3 x 11 bits) of the float
// bit patterns, which order like the values for non-negative floats (+inf last). Linear time,
// stable, where std::sort of pairs was a tenth of the fast path.
std::vector<int> orderByCurvature(const Workspace& w) {
  const std::size_t n = w.nearIds.size();
  std::vector<std::uint32_t> keys(n), keysOut(n);
  std::vector<int> ids(w.nearIds), idsOut(n);
  for (std::size_t m = 0; m < n; ++m) {
    const float c = std::max(0.0f, w.curvature[static_cast<std::size_t>(ids[m])]);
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

// pcl::RegionGrowing's algorithm exactly: seeds in order of curvature, breadth-first growth over
// each point's neighbour list, a neighbour joins if its normal is within the smoothness angle of
// the current point's and grows further if its curvature is under the threshold. Returns the
// cluster id per point (-1 = none) and the cluster count.
int regionGrowingStage(const FineConfig& config, Workspace& w, std::vector<int>& labels,
                       std::vector<int>& sizes) {
  const std::vector<int> order = orderByCurvature(w);
  labels.assign(w.curvature.size(), -1);
  sizes.clear();
  const float cosine = static_cast<float>(std::cos(config.smoothnessDeg * M_PI / 180.0));
  const float curvatureLimit = static_cast<float>(config.curvatureThreshold);
  std::vector<int> queue(w.nearIds.size());
  int region = 0;
  for (const int seed : order) {
    if (labels[static_cast<std::size_t>(seed)] != -1) continue;
    std::size_t head = 0, tail = 0;
    queue[tail++] = seed;
    labels[static_cast<std::size_t>(seed)] = region;
    int size = 1;
    while (head < tail) {
      const int current = queue[head++];
      const Eigen::Vector3f& normal = w.normals[static_cast<std::size_t>(current)];
      const int* list = w.neighbours.data() + static_cast<std::ptrdiff_t>(current) * w.stride;
      const int count = w.neighbourCount[static_cast<std::size_t>(current)];
      for (int m = 0; m < count; ++m) {
        const int j = list[m];
        if (labels[static_cast<std::size_t>(j)] != -1) continue;
        if (std::fabs(w.normals[static_cast<std::size_t>(j)].dot(normal)) < cosine) continue;
        labels[static_cast<std::size_t>(j)] = region;
        ++size;
        if (!(w.curvature[static_cast<std::size_t>(j)] > curvatureLimit)) queue[tail++] = j;
      }
    }
    sizes.push_back(size);
    ++region;
  }
  return region;
}

// PCA test of every cluster within the size limits; members of passing clusters -> structure.
void clusterTestStage(const LabelledCloud& cloud, const FineConfig& config, const std::vector<int>& labels,
                      const std::vector<int>& sizes, Workspace& w) {
  // Counting sort of the near-ground points by cluster, so each cluster is one contiguous run.
  std::vector<int> start(sizes.size() + 1, 0);
  for (std::size_t c = 0; c < sizes.size(); ++c) start[c + 1] = start[c] + sizes[c];
  std::vector<int> members(static_cast<std::size_t>(start.back()));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int i : w.nearIds) {
    const int c = labels[static_cast<std::size_t>(i)];
    if (c >= 0) members[static_cast<std::size_t>(fill[static_cast<std::size_t>(c)]++)] = i;
  }
  for (std::size_t c = 0; c < sizes.size(); ++c) {
    if (sizes[c] < config.minClusterSize || sizes[c] > config.maxClusterSize) continue;
    const int* run = members.data() + start[c];
    const ClusterShape shape = clusterShape(cloud.points, run, static_cast<std::size_t>(sizes[c]));
    if (!passesClusterTest(shape, config)) continue;
    for (int m = 0; m < sizes[c]; ++m) w.structure[static_cast<std::size_t>(run[m])] = 1;
  }
}

namespace {
// Normals of any returns from the window: the first k in angular order, or with pool > k the k
// nearest in 3D of the first `pool` (which keeps a ground point's normal off the bar beside it).
auto lazyNormals(const LabelledCloud& cloud, NeighbourSearch& search, const Workspace& w, int k, int pool) {
  pool = std::max(k, pool);
  const std::uint8_t* valid = w.valid.data();
  return LazyNormals(cloud.points, pool, [&search, valid, k, pool](int i, int* out) {
    return std::min(k, search.nearest(i, valid, pool, out, pool > k ? k : 0));
  });
}
}  // namespace

void floodStage(const LabelledCloud& cloud, const FloodConfig& config, const Eigen::Vector4f& ground, float band,
                NeighbourSearch& search, Workspace& w) {
  const Eigen::Vector3f groundNormal = ground.head<3>();
  std::vector<int> seeds;
  for (int i : w.nearIds)
    if (!w.structure[static_cast<std::size_t>(i)] &&
        floodSeed(ground.head<3>().dot(cloud.points[static_cast<std::size_t>(i)]) + ground[3], band))
      seeds.push_back(i);
  auto normals = lazyNormals(cloud, search, w, config.normalsK, config.normalsK);
  const auto neighboursOf = [&](int i, int* out) {
    return search.nearest(i, w.valid.data(), config.neighbours, out, 0);
  };
  floodGround(seeds, groundNormal, config, w.structure, neighboursOf, normals);
}

void objectStage(const LabelledCloud& cloud, const ObjectConfig& config, Workspace& w) {
  w.structure = latticeObjects(cloud, w.structure, config);
}

void feetStage(const LabelledCloud& cloud, const FeetConfig& config, const Eigen::Vector4f& ground, float band,
               NeighbourSearch& search, Workspace& w) {
  auto normals = lazyNormals(cloud, search, w, config.normalsK, 3 * config.normalsK);
  const auto neighboursOf = [&](int i, int* out) {
    return search.nearest(i, w.valid.data(), config.neighbours, out, 0);
  };
  const auto height = [&](int i) {
    return ground.head<3>().dot(cloud.points[static_cast<std::size_t>(i)]) + ground[3];
  };
  growFeet(w.validIds, band, ground.head<3>(), config, w.nearGround, w.structure, neighboursOf, normals, height);
}

void densityStage(const LabelledCloud& cloud, const DensityConfig& config, NeighbourSearch& search,
                  Workspace& w) {
  const int columns = densityColumns(config, cloud.width, cloud.organized());
  std::vector<int> rejected;  // applied after the pass: every point sees the same input set
  for (int i : w.validIds) {
    if (!w.structure[static_cast<std::size_t>(i)]) continue;
    const float radius = densityRadius(config, cloud.points[static_cast<std::size_t>(i)], columns);
    if (search.countWithin(i, w.structure.data(), radius, config.minNeighbours) < config.minNeighbours)
      rejected.push_back(i);
  }
  for (int i : rejected) w.structure[static_cast<std::size_t>(i)] = 0;
}

void initWorkspace(const LabelledCloud& cloud, Workspace& w) {
  const std::size_t n = cloud.points.size();
  // assign/clear keep the vectors' capacity, so a reused workspace allocates nothing.
  w.nearIds.clear();
  w.validIds.clear();
  w.stride = 0;
  w.valid.assign(n, 0);
  w.structure.assign(n, 0);
  w.validIds.reserve(n);
  for (std::size_t i = 0; i < n; ++i)
    if (cloud.hasReturn(i)) {
      w.valid[i] = 1;
      w.validIds.push_back(static_cast<int>(i));
    }
}

}  // namespace fast

using namespace fast;  // this file is the fast implementation

SegmentResult FastSegmenter::segment(const LabelledCloud& cloud) const {
  SegmentResult result;
  StageClock clock(result);
  const std::size_t n = cloud.points.size();
  // One workspace per thread, reused across clouds: no allocation (and no page faults) per cloud.
  thread_local Workspace w;
  initWorkspace(cloud, w);
  const bool organized = cloud.organized() && static_cast<std::size_t>(cloud.width) * cloud.height == n;
  std::unique_ptr<NeighbourSearch> search =
      organized ? makeRangeImageNeighbours(cloud, config_.fast) : makeKdTreeNeighbours(cloud);
  clock.mark("prepare");

  float band = 0;  // near-ground half band, m
  if (config_.coarse.enabled) {
    std::vector<Eigen::Vector3f> voxels;
    if (config_.coarse.voxelLeaf > 0) {
      voxelCentroids(cloud.points, w.validIds, static_cast<float>(config_.coarse.voxelLeaf), voxels);
    } else {
      voxels.reserve(w.validIds.size());
      for (int i : w.validIds) voxels.push_back(cloud.points[static_cast<std::size_t>(i)]);
    }
    clock.mark("voxel");
    const double solidAngle = pixelSolidAngle(organized ? cloud.width : 512);
    const GroundChoice ground =
        chooseGround(cloud, std::move(voxels), config_.coarse, config_.objects,
                     [&](const std::vector<Eigen::Vector3f>& v) { return fitGroundPlane(v, config_.coarse, solidAngle); });
    const PlaneFit& fit = ground.fit;
    clock.mark("ransac");
    result.groundFound = fit.found;
    result.ground = fit.plane;
    w.nearGround.assign(n, 0);
    band = ground.band;
    for (int i : w.validIds) {
      const float s = fit.plane.head<3>().dot(cloud.points[static_cast<std::size_t>(i)]) + fit.plane[3];
      if (fit.found && std::fabs(s) <= band) {
        w.nearGround[static_cast<std::size_t>(i)] = 1;
        w.nearIds.push_back(i);
      } else {
        w.structure[static_cast<std::size_t>(i)] = 1;
      }
    }
    clock.mark("split");
  } else {
    w.nearGround = w.valid;
    w.nearIds = w.validIds;
  }

  if (config_.fine.enabled &&
      w.nearIds.size() >= static_cast<std::size_t>(std::max(config_.fine.normalsK, 3))) {
    normalsStage(cloud, config_.fine, config_.fast.exactNeighbours, *search, w);
    clock.mark("normals");
    std::vector<int> labels, sizes;
    regionGrowingStage(config_.fine, w, labels, sizes);
    clock.mark("region_growing");
    clusterTestStage(cloud, config_.fine, labels, sizes, w);
    clock.mark("cluster_test");
  }
  if (config_.flood.enabled && result.groundFound) {
    floodStage(cloud, config_.flood, result.ground, band, *search, w);
    clock.mark("flood");
  }
  if (config_.objects.enabled) {
    objectStage(cloud, config_.objects, w);
    clock.mark("objects");
  }
  if (config_.feet.enabled && result.groundFound) {
    feetStage(cloud, config_.feet, result.ground, band, *search, w);
    clock.mark("feet");
  }
  if (config_.density.enabled) {
    densityStage(cloud, config_.density, *search, w);
    clock.mark("density");
  }
  result.structure = w.structure;  // a copy: the workspace keeps its buffers for the next cloud
  clock.finish();
  return result;
}

}  // namespace trellis::segmenter
