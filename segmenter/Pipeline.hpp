#pragma once
// The segmenter's pipeline, written once: stage order, enable flags, stage names, the ground
// split and the minimum-size rules. The two implementations are backends that differ only in how
// they find neighbours and which code computes the paper's stages (small_gicp's policy style):
//
//   Backend(cloud, config, grid, sets)    prepare: the backend's neighbour structure ("prepare")
//   voxels(sets, leaf)                    RANSAC input: voxel centroids of the returns
//   fitPlane(voxels, coarse, solidAngle)  the RANSAC plane
//   normals(sets, fine)                   normals of the near-ground points
//   regionGrowing(sets, fine)             clusters of the near-ground points (Clusters)
//   nearestReturns(i, k, pool, out)       up to k nearest returns of i, judged among `pool`
//                                         window candidates where the backend has windows
//   densityRejects(sets, density, cols)   structure points the radius filter rejects
//
// Every index a backend takes or returns is an input point index (pixel order), so masks need no
// translation between stages.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/ClusterShape.hpp"
#include "trellis/segmenter/GroundChoice.hpp"
#include "trellis/segmenter/GroundPlane.hpp"
#include "trellis/segmenter/LatticeObjects.hpp"
#include "trellis/segmenter/LocalShape.hpp"
#include "trellis/segmenter/ScanGrid.hpp"
#include "trellis/segmenter/Segmenter.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"
#include "trellis/segmenter/StageClock.hpp"

namespace trellis::segmenter {

// Which points are where in the pipeline, as masks and id lists over input points. One per
// thread, reused across clouds (assign/clear keep capacity: no allocation per cloud).
struct PointSets {
  std::vector<std::uint8_t> valid, nearGround, structure;
  std::vector<int> validIds, nearIds;

  void reset(const LabelledCloud& cloud) {
    const std::size_t n = cloud.points.size();
    valid.assign(n, 0);
    nearGround.assign(n, 0);
    structure.assign(n, 0);
    validIds.clear();
    nearIds.clear();
    validIds.reserve(n);
    for (std::size_t i = 0; i < n; ++i)
      if (cloud.hasReturn(i)) {
        valid[i] = 1;
        validIds.push_back(static_cast<int>(i));
      }
  }
};

// Region-growing clusters, members of cluster c at members[start[c] .. start[c + 1]).
struct Clusters {
  std::vector<int> members;
  std::vector<int> start{0};
  std::size_t count() const { return start.size() - 1; }
};

namespace pipeline {

// A stage that fits a surface to its neighbourhood needs at least this many points to run.
inline bool enoughFor(std::size_t points, int k) { return points >= static_cast<std::size_t>(std::max(k, 3)); }

// The paper's cluster test: members of clusters within the size limits that pass the PCA test
// become structure.
inline void clusterTestStage(const LabelledCloud& cloud, const FineConfig& config, const Clusters& clusters,
                             PointSets& sets) {
  for (std::size_t c = 0; c < clusters.count(); ++c) {
    const int size = clusters.start[c + 1] - clusters.start[c];
    if (size < config.minClusterSize || size > config.maxClusterSize) continue;
    const int* run = clusters.members.data() + clusters.start[c];
    if (!passesClusterTest(clusterShape(cloud.points, run, static_cast<std::size_t>(size)), config)) continue;
    for (int m = 0; m < size; ++m) sets.structure[static_cast<std::size_t>(run[m])] = 1;
  }
}

// Unit normals of returns, computed on first use from the k nearest of `pool` window candidates.
template <typename Backend>
auto lazyNormals(const LabelledCloud& cloud, Backend& backend, int k, int pool) {
  pool = std::max(k, pool);
  return LazyNormals(cloud.points, pool,
                     [&backend, k, pool](int i, int* out) { return backend.nearestReturns(i, k, pool, out); });
}

template <typename Backend>
void floodStage(const LabelledCloud& cloud, const FloodConfig& config, const Eigen::Vector4f& ground, float band,
                Backend& backend, PointSets& sets) {
  std::vector<int> seeds;
  for (int i : sets.nearIds)
    if (!sets.structure[static_cast<std::size_t>(i)] &&
        floodSeed(ground.head<3>().dot(cloud.points[static_cast<std::size_t>(i)]) + ground[3], band))
      seeds.push_back(i);
  auto normals = lazyNormals(cloud, backend, config.normalsK, config.normalsK);
  const auto neighbours = [&](int i, int* out) {
    return backend.nearestReturns(i, config.neighbours, config.neighbours, out);
  };
  floodGround(seeds, ground.head<3>(), config, band, sets.structure, neighbours, normals);
  if (config.groundCell > 0) {  // the ground seen through the lattice, and the flood from it
    seeds = groundSurface(cloud.points, sets.validIds, ground, band, config.groundCell, config.surfaceSigmas,
                          config.surfaceMaxSlopeDeg, sets.structure, normals);
    for (int i : seeds) sets.structure[static_cast<std::size_t>(i)] = 0;
    floodGround(seeds, ground.head<3>(), config, band, sets.structure, neighbours, normals);
  }
}

// The split's band from the ground's local roughness (CoarseConfig::localBand), measured on an
// even sample of the returns within the adaptive band (a few thousand already fix a median).
template <typename Backend>
float localBandStage(const LabelledCloud& cloud, const SegmenterConfig& config, const Eigen::Vector4f& ground,
                     float band, Backend& backend, const PointSets& sets) {
  constexpr std::size_t kSample = 2048;
  std::vector<int> near;
  for (int i : sets.validIds)
    if (std::fabs(ground.head<3>().dot(cloud.points[static_cast<std::size_t>(i)]) + ground[3]) <= band) near.push_back(i);
  std::vector<int> sample;
  const std::size_t step = std::max<std::size_t>(1, near.size() / kSample);
  for (std::size_t m = 0; m < near.size(); m += step) sample.push_back(near[m]);
  auto normals = lazyNormals(cloud, backend, config.flood.normalsK, config.flood.normalsK);
  return localGroundBand(sample, config.coarse, band, normals);
}

template <typename Backend>
void feetStage(const LabelledCloud& cloud, const FeetConfig& config, const Eigen::Vector4f& ground, float band,
               Backend& backend, PointSets& sets) {
  // A face's normal 2 cm above the ground must be its own: the nearest of a wider window.
  auto normals = lazyNormals(cloud, backend, config.normalsK, 3 * config.normalsK);
  const auto height = [&](int i) {
    return ground.head<3>().dot(cloud.points[static_cast<std::size_t>(i)]) + ground[3];
  };
  growFeet(sets.validIds, band, ground.head<3>(), config, sets.nearGround, sets.structure,
           [&](int i, int* out) { return backend.nearestReturns(i, config.neighbours, config.neighbours, out); },
           normals, height);
}

}  // namespace pipeline

template <typename Backend>
SegmentResult runPipeline(const SegmenterConfig& config, const LabelledCloud& cloud) {
  using namespace pipeline;
  SegmentResult result;
  StageClock clock(result);
  thread_local PointSets sets;
  sets.reset(cloud);
  const ScanGrid grid = scanGridOf(cloud, config.objects);
  Backend backend(cloud, config, grid, sets);
  // The range image the plane check and the object test vote on, built once for both.
  const bool votes = (config.coarse.enabled && config.coarse.rejectLatticePlanes) || config.objects.enabled;
  const ScanImage image = votes ? scanImageOf(cloud, grid) : ScanImage{};
  clock.mark("prepare");

  float band = 0;  // near-ground half band, m
  if (config.coarse.enabled) {
    std::vector<Eigen::Vector3f> voxels = backend.voxels(sets, static_cast<float>(config.coarse.voxelLeaf));
    clock.mark("voxel");
    const double solidAngle = grid.pixelSolidAngle();
    const GroundChoice ground =
        chooseGround(cloud, image, std::move(voxels), config.coarse, config.objects,
                     [&](const std::vector<Eigen::Vector3f>& v) { return backend.fitPlane(v, config.coarse, solidAngle); });
    clock.mark("ransac");
    result.groundFound = ground.fit.found;
    result.ground = ground.fit.plane;
    band = ground.band;
    const Eigen::Vector4f& plane = ground.fit.plane;
    if (config.coarse.localBand && ground.fit.found && enoughFor(sets.validIds.size(), config.flood.normalsK))
      band = localBandStage(cloud, config, plane, band, backend, sets);
    for (int i : sets.validIds) {
      const float s = plane.head<3>().dot(cloud.points[static_cast<std::size_t>(i)]) + plane[3];
      if (ground.fit.found && std::fabs(s) <= band) {
        sets.nearGround[static_cast<std::size_t>(i)] = 1;
        sets.nearIds.push_back(i);
      } else {
        sets.structure[static_cast<std::size_t>(i)] = 1;
      }
    }
    clock.mark("split");
  } else {  // "without coarse": the fine stage sees the whole cloud
    sets.nearGround = sets.valid;
    sets.nearIds = sets.validIds;
  }

  if (config.fine.enabled && enoughFor(sets.nearIds.size(), config.fine.normalsK)) {
    backend.normals(sets, config.fine);
    clock.mark("normals");
    const Clusters clusters = backend.regionGrowing(sets, config.fine);
    clock.mark("region_growing");
    clusterTestStage(cloud, config.fine, clusters, sets);
    clock.mark("cluster_test");
  }
  const bool floodsCanRun = result.groundFound && enoughFor(sets.validIds.size(), 0);
  if (config.flood.enabled && floodsCanRun && enoughFor(sets.validIds.size(), config.flood.normalsK)) {
    floodStage(cloud, config.flood, result.ground, band, backend, sets);
    clock.mark("flood");
  }
  if (config.objects.enabled) {
    sets.structure = latticeObjects(cloud, image, sets.structure, config.objects);
    clock.mark("objects");
  }
  if (config.feet.enabled && floodsCanRun && enoughFor(sets.validIds.size(), config.feet.normalsK)) {
    feetStage(cloud, config.feet, result.ground, band, backend, sets);
    clock.mark("feet");
  }
  if (config.density.enabled) {
    const int columns = config.density.columns > 0 ? config.density.columns : grid.columns;
    for (int i : backend.densityRejects(sets, config.density, columns)) sets.structure[static_cast<std::size_t>(i)] = 0;
    clock.mark("density");
  }
  result.structure = sets.structure;  // a copy: the sets keep their buffers for the next cloud
  clock.finish();
  return result;
}

}  // namespace trellis::segmenter
