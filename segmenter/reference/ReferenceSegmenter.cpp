#include "segmenter/reference/ReferenceSegmenter.hpp"
#include "segmenter/reference/ReferenceStages.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "segmenter/ClusterShape.hpp"
#include "segmenter/GroundChoice.hpp"
#include "segmenter/GroundPlane.hpp"
#include "segmenter/LocalShape.hpp"
#include "segmenter/LatticeObjects.hpp"
#include "segmenter/StageClock.hpp"

namespace trellis::segmenter {

namespace reference {

namespace {
XyzCloud::Ptr subset(const XyzCloud& cloud, const std::vector<int>& ids) {
  auto out = std::make_shared<XyzCloud>();
  out->reserve(ids.size());
  for (int i : ids) out->push_back(cloud[static_cast<std::size_t>(i)]);
  return out;
}

std::vector<Eigen::Vector3f> asVectors(const XyzCloud& cloud) {
  std::vector<Eigen::Vector3f> v(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) v[i] = cloud[i].getVector3fMap();
  return v;
}
}  // namespace

// RANSAC on the voxel cloud; the paper's plane, or the improved area-weighted one-sided choice
// (not in PCL).
PlaneFit groundPlane(const XyzCloud& voxels, const CoarseConfig& config, double pixelSolidAngle) {
  if (config.oneSidedScore || config.areaWeighted)
    return fitGroundPlane(asVectors(voxels), config, pixelSolidAngle);
  PlaneFit fit;
  if (voxels.size() < 3) return fit;
  pcl::SACSegmentation<pcl::PointXYZ> sac;
  sac.setOptimizeCoefficients(config.optimizeCoefficients);
  sac.setModelType(pcl::SACMODEL_PLANE);
  sac.setMethodType(pcl::SAC_RANSAC);
  sac.setMaxIterations(config.iterations);
  sac.setDistanceThreshold(config.distance);
  sac.setInputCloud(std::make_shared<XyzCloud>(voxels));
  pcl::PointIndices inliers;
  pcl::ModelCoefficients coefficients;
  sac.segment(inliers, coefficients);
  if (coefficients.values.size() != 4 || inliers.indices.empty()) return fit;
  fit.found = true;
  fit.inliers = static_cast<int>(inliers.indices.size());
  fit.plane = {coefficients.values[0], coefficients.values[1], coefficients.values[2],
               coefficients.values[3]};
  fit.plane /= fit.plane.head<3>().norm();
  return fit;
}

// Region growing on the near-ground points; members of passing clusters -> structure.
void fineStage(const XyzCloud& cloud, const std::vector<int>& nearGround, const FineConfig& config,
               std::vector<int>& structure, StageClock& clock) {
  if (nearGround.size() < static_cast<std::size_t>(std::max(config.normalsK, 3))) return;
  const XyzCloud::Ptr near = subset(cloud, nearGround);
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  auto tree = std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimator;
  estimator.setSearchMethod(tree);
  estimator.setKSearch(config.normalsK);
  estimator.setInputCloud(near);
  estimator.compute(*normals);
  clock.mark("normals");

  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setMinClusterSize(config.minClusterSize);
  growing.setMaxClusterSize(config.maxClusterSize);
  growing.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  growing.setNumberOfNeighbours(static_cast<unsigned int>(config.neighbours));
  growing.setInputCloud(near);
  growing.setInputNormals(normals);
  growing.setSmoothnessThreshold(static_cast<float>(config.smoothnessDeg * M_PI / 180.0));
  growing.setCurvatureThreshold(static_cast<float>(config.curvatureThreshold));
  std::vector<pcl::PointIndices> clusters;
  growing.extract(clusters);
  clock.mark("region_growing");

  const std::vector<Eigen::Vector3f> nearPoints = asVectors(*near);
  for (const auto& cluster : clusters) {
    const ClusterShape shape = clusterShape(nearPoints, cluster.indices.data(), cluster.indices.size());
    if (!passesClusterTest(shape, config)) continue;
    for (int i : cluster.indices) structure.push_back(nearGround[static_cast<std::size_t>(i)]);
  }
  clock.mark("cluster_test");
}

namespace {
// One kd-tree over all returns (the improved floods cross subsets), with unit normals from the
// k nearest returns computed once per point on first use.
class ReturnsIndex {
 public:
  explicit ReturnsIndex(const XyzCloud& cloud) : points_(asVectors(cloud)) {
    tree_.setInputCloud(std::make_shared<XyzCloud>(cloud));
  }
  int nearest(int i, int k, int* out) {
    const int n = tree_.nearestKSearch(i, k, ids_, d2_);
    std::copy(ids_.begin(), ids_.begin() + n, out);
    return n;
  }
  // Normals from the k nearest returns, computed on first use.
  auto normals(int k) {
    return LazyNormals(points_, k, [this, k](int i, int* out) { return nearest(i, k, out); });
  }

 private:
  pcl::KdTreeFLANN<pcl::PointXYZ> tree_;
  std::vector<Eigen::Vector3f> points_;
  std::vector<int> ids_;
  std::vector<float> d2_;
};

std::vector<std::uint8_t> maskOf(std::size_t size, const std::vector<int>& ids) {
  std::vector<std::uint8_t> mask(size, 0);
  for (int i : ids) mask[static_cast<std::size_t>(i)] = 1;
  return mask;
}

std::vector<int> idsOf(const std::vector<std::uint8_t>& mask) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < mask.size(); ++i)
    if (mask[i]) ids.push_back(static_cast<int>(i));
  return ids;
}
}  // namespace

std::vector<int> floodStage(const XyzCloud& cloud, const std::vector<int>& nearGround,
                            const std::vector<int>& candidates, const Eigen::Vector4f& ground, float band,
                            const FloodConfig& config) {
  if (cloud.size() < static_cast<std::size_t>(config.normalsK)) return candidates;
  const Eigen::Vector3f groundNormal = ground.head<3>();
  std::vector<std::uint8_t> structure = maskOf(cloud.size(), candidates);
  std::vector<int> seeds;
  for (int i : nearGround)
    if (!structure[static_cast<std::size_t>(i)] &&
        floodSeed(groundNormal.dot(cloud[static_cast<std::size_t>(i)].getVector3fMap()) + ground[3], band))
      seeds.push_back(i);
  ReturnsIndex index(cloud);
  auto normals = index.normals(config.normalsK);
  floodGround(seeds, groundNormal, config, structure,
              [&](int i, int* out) { return index.nearest(i, config.neighbours, out); }, normals);
  return idsOf(structure);
}

std::vector<int> objectStage(const LabelledCloud& in, const std::vector<int>& origin,
                             const std::vector<int>& candidates, const ObjectConfig& config) {
  std::vector<std::uint8_t> candidate(in.points.size(), 0);
  for (int i : candidates) candidate[static_cast<std::size_t>(origin[static_cast<std::size_t>(i)])] = 1;
  const std::vector<std::uint8_t> keep = latticeObjects(in, candidate, config);
  std::vector<int> kept;
  for (int i : candidates)
    if (keep[static_cast<std::size_t>(origin[static_cast<std::size_t>(i)])]) kept.push_back(i);
  return kept;
}

std::vector<int> feetStage(const XyzCloud& cloud, const std::vector<int>& nearGround,
                           const std::vector<int>& structureIds, const Eigen::Vector4f& ground, float band,
                           const FeetConfig& config) {
  if (cloud.size() < static_cast<std::size_t>(config.normalsK)) return structureIds;
  std::vector<std::uint8_t> structure = maskOf(cloud.size(), structureIds);
  const std::vector<std::uint8_t> near = maskOf(cloud.size(), nearGround);
  ReturnsIndex index(cloud);
  auto normals = index.normals(config.normalsK);
  growFeet(structureIds, band, ground.head<3>(), config, near, structure,
           [&](int i, int* out) { return index.nearest(i, config.neighbours, out); }, normals,
           [&](int i) { return ground.head<3>().dot(cloud[static_cast<std::size_t>(i)].getVector3fMap()) + ground[3]; });
  return idsOf(structure);
}

std::vector<int> densityStage(const XyzCloud& cloud, const std::vector<int>& candidates,
                              const DensityConfig& config, int columns) {
  if (candidates.empty()) return candidates;
  const XyzCloud::Ptr points = subset(cloud, candidates);
  std::vector<int> keptLocal;
  if (!config.rangeAdaptive) {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> filter;
    filter.setInputCloud(points);
    filter.setRadiusSearch(config.radius);
    filter.setMinNeighborsInRadius(config.minNeighbours);
    filter.filter(keptLocal);
  } else {  // PCL's filter has one radius; same rule, per-point radius.
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(points);
    std::vector<int> ids;
    std::vector<float> d2;
    for (std::size_t i = 0; i < points->size(); ++i) {
      const float radius = densityRadius(config, (*points)[i].getVector3fMap(), columns);
      if (tree.radiusSearch(static_cast<int>(i), radius, ids, d2) > config.minNeighbours)
        keptLocal.push_back(static_cast<int>(i));
    }
  }
  std::vector<int> kept;
  kept.reserve(keptLocal.size());
  for (int i : keptLocal) kept.push_back(candidates[static_cast<std::size_t>(i)]);
  return kept;
}

}  // namespace reference

using namespace reference;  // this file is the reference implementation

SegmentResult ReferenceSegmenter::segment(const LabelledCloud& in) const {
  SegmentResult result;
  result.structure.assign(in.points.size(), 0);
  StageClock clock(result);
  XyzCloud cloud;  // the returns only, as the authors' clouds were dense
  std::vector<int> origin;
  cloud.reserve(in.points.size());
  origin.reserve(in.points.size());
  for (std::size_t i = 0; i < in.points.size(); ++i) {
    if (!in.hasReturn(i)) continue;
    const Eigen::Vector3f& p = in.points[i];
    cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
    origin.push_back(static_cast<int>(i));
  }
  clock.mark("prepare");

  std::vector<int> nearGround, structure;
  float band = 0;  // near-ground half band, m
  if (config_.coarse.enabled) {
    auto voxels = std::make_shared<XyzCloud>();
    if (config_.coarse.voxelLeaf > 0) {
      pcl::VoxelGrid<pcl::PointXYZ> grid;
      const float leaf = static_cast<float>(config_.coarse.voxelLeaf);
      grid.setLeafSize(leaf, leaf, leaf);
      grid.setInputCloud(std::make_shared<XyzCloud>(cloud));
      grid.filter(*voxels);
    } else {
      *voxels = cloud;
    }
    clock.mark("voxel");
    const double solidAngle = pixelSolidAngle(in.organized() ? in.width : 512);
    const GroundChoice ground = chooseGround(in, asVectors(*voxels), config_.coarse, config_.objects,
                                             [&](const std::vector<Eigen::Vector3f>& v) {
                                               XyzCloud remaining;
                                               for (const auto& p : v) remaining.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
                                               return groundPlane(remaining, config_.coarse, solidAngle);
                                             });
    const PlaneFit& fit = ground.fit;
    clock.mark("ransac");
    result.groundFound = fit.found;
    result.ground = fit.plane;
    band = ground.band;
    for (std::size_t i = 0; i < cloud.size(); ++i) {
      const float s = fit.plane.head<3>().dot(cloud[i].getVector3fMap()) + fit.plane[3];
      (fit.found && std::fabs(s) <= band ? nearGround : structure)
          .push_back(static_cast<int>(i));
    }
    clock.mark("split");
  } else {
    nearGround.resize(cloud.size());
    for (std::size_t i = 0; i < cloud.size(); ++i) nearGround[i] = static_cast<int>(i);
  }
  if (config_.fine.enabled) fineStage(cloud, nearGround, config_.fine, structure, clock);
  if (config_.flood.enabled && result.groundFound) {
    structure = floodStage(cloud, nearGround, structure, result.ground, band, config_.flood);
    clock.mark("flood");
  }
  if (config_.objects.enabled) {
    structure = objectStage(in, origin, structure, config_.objects);
    clock.mark("objects");
  }
  if (config_.feet.enabled && result.groundFound) {
    structure = feetStage(cloud, nearGround, structure, result.ground, band, config_.feet);
    clock.mark("feet");
  }
  if (config_.density.enabled) {
    structure = densityStage(cloud, structure, config_.density,
                             densityColumns(config_.density, in.width, in.organized()));
    clock.mark("density");
  }
  for (int i : structure) result.structure[static_cast<std::size_t>(origin[static_cast<std::size_t>(i)])] = 1;
  clock.finish();
  return result;
}

}  // namespace trellis::segmenter
