#include "trellis/segmenter/reference/ReferenceBackend.hpp"

#include <pcl/features/normal_3d.h>
#include <pcl/filters/radius_outlier_removal.h>
#include <pcl/filters/voxel_grid.h>
#include <pcl/sample_consensus/method_types.h>
#include <pcl/sample_consensus/model_types.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>
#include <pcl/segmentation/sac_segmentation.h>

#include "trellis/segmenter/LocalShape.hpp"

namespace trellis::segmenter::reference {

namespace {
std::vector<Eigen::Vector3f> asVectors(const XyzCloud& cloud) {
  std::vector<Eigen::Vector3f> v(cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) v[i] = cloud[i].getVector3fMap();
  return v;
}
}  // namespace

PlaneFit groundPlane(const XyzCloud& voxels, const CoarseConfig& config, double pixelSolidAngle) {
  if (config.oneSidedScore || config.areaWeighted) return fitGroundPlane(asVectors(voxels), config, pixelSolidAngle);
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
  fit.plane = {coefficients.values[0], coefficients.values[1], coefficients.values[2], coefficients.values[3]};
  fit.plane /= fit.plane.head<3>().norm();
  return fit;
}

ReferenceBackend::ReferenceBackend(const LabelledCloud& cloud, const SegmenterConfig&, const ScanGrid&,
                                   const PointSets& sets)
    : cloud_(cloud), returns_(std::make_shared<XyzCloud>()), local_(cloud.points.size(), -1) {
  returns_->reserve(sets.validIds.size());
  origin_.reserve(sets.validIds.size());
  for (int i : sets.validIds) {
    const Eigen::Vector3f& p = cloud.points[static_cast<std::size_t>(i)];
    local_[static_cast<std::size_t>(i)] = static_cast<int>(origin_.size());
    origin_.push_back(i);
    returns_->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
}

XyzCloud::Ptr ReferenceBackend::subset(const std::vector<int>& ids) const {
  auto out = std::make_shared<XyzCloud>();
  out->reserve(ids.size());
  for (int i : ids) out->push_back((*returns_)[static_cast<std::size_t>(local_[static_cast<std::size_t>(i)])]);
  return out;
}

std::vector<Eigen::Vector3f> pclVoxelCentroids(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& ids,
                                               float leaf) {
  auto cloud = std::make_shared<XyzCloud>();
  cloud->reserve(ids.size());
  for (int i : ids) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(i)];
    cloud->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  if (leaf <= 0) return asVectors(*cloud);
  XyzCloud out;
  pcl::VoxelGrid<pcl::PointXYZ> grid;
  grid.setLeafSize(leaf, leaf, leaf);
  grid.setInputCloud(cloud);
  grid.filter(out);
  return asVectors(out);
}

PlaneFit pclGroundPlane(const std::vector<Eigen::Vector3f>& voxels, const CoarseConfig& config, double solidAngle) {
  XyzCloud cloud;
  cloud.reserve(voxels.size());
  for (const auto& p : voxels) cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  return groundPlane(cloud, config, solidAngle);
}

std::vector<Eigen::Vector3f> ReferenceBackend::voxels(const PointSets& sets, float leaf) const {
  return pclVoxelCentroids(cloud_.points, sets.validIds, leaf);
}

PlaneFit ReferenceBackend::fitPlane(const std::vector<Eigen::Vector3f>& voxels, const CoarseConfig& config,
                                    double solidAngle) const {
  return pclGroundPlane(voxels, config, solidAngle);
}

void ReferenceBackend::normals(const PointSets& sets, const FineConfig& config) {
  near_ = subset(sets.nearIds);
  nearNormals_ = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> estimator;
  estimator.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  estimator.setKSearch(config.normalsK);
  estimator.setInputCloud(near_);
  estimator.compute(*nearNormals_);
}

Clusters ReferenceBackend::regionGrowing(const PointSets& sets, const FineConfig& config) {
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> growing;
  growing.setMinClusterSize(config.minClusterSize);
  growing.setMaxClusterSize(config.maxClusterSize);
  growing.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  growing.setNumberOfNeighbours(static_cast<unsigned int>(config.neighbours));
  growing.setInputCloud(near_);
  growing.setInputNormals(nearNormals_);
  growing.setSmoothnessThreshold(static_cast<float>(config.smoothnessDeg * M_PI / 180.0));
  growing.setCurvatureThreshold(static_cast<float>(config.curvatureThreshold));
  std::vector<pcl::PointIndices> found;
  growing.extract(found);
  Clusters clusters;
  for (const auto& cluster : found) {
    for (int m : cluster.indices) clusters.members.push_back(sets.nearIds[static_cast<std::size_t>(m)]);
    clusters.start.push_back(static_cast<int>(clusters.members.size()));
  }
  return clusters;
}

// Exact k nearest returns (a kd-tree has no window: `pool` does not apply).
int ReferenceBackend::nearestReturns(int i, int k, int, int* out) {
  if (!returnsTree_) {
    returnsTree_ = std::make_unique<pcl::KdTreeFLANN<pcl::PointXYZ>>();
    returnsTree_->setInputCloud(returns_);
  }
  const int n = returnsTree_->nearestKSearch(local_[static_cast<std::size_t>(i)], k, ids_, d2_);
  for (int m = 0; m < n; ++m) out[m] = origin_[static_cast<std::size_t>(ids_[static_cast<std::size_t>(m)])];
  return n;
}

std::vector<int> ReferenceBackend::densityRejects(const PointSets& sets, const DensityConfig& config, int columns) {
  std::vector<int> candidates;
  for (int i : sets.validIds)
    if (sets.structure[static_cast<std::size_t>(i)]) candidates.push_back(i);
  if (candidates.empty()) return {};
  const XyzCloud::Ptr points = subset(candidates);
  std::vector<int> kept;
  if (!config.rangeAdaptive) {
    pcl::RadiusOutlierRemoval<pcl::PointXYZ> filter;
    filter.setInputCloud(points);
    filter.setRadiusSearch(config.radius);
    filter.setMinNeighborsInRadius(config.minNeighbours);
    filter.filter(kept);
  } else {  // PCL's filter has one radius; same rule, per-point radius.
    pcl::KdTreeFLANN<pcl::PointXYZ> tree;
    tree.setInputCloud(points);
    std::vector<int> ids;
    std::vector<float> d2;
    for (std::size_t i = 0; i < points->size(); ++i) {
      const float radius = densityRadius(config, (*points)[i].getVector3fMap(), columns);
      if (tree.radiusSearch(static_cast<int>(i), radius, ids, d2) > config.minNeighbours)
        kept.push_back(static_cast<int>(i));
    }
  }
  std::vector<std::uint8_t> keep(candidates.size(), 0);
  for (int m : kept) keep[static_cast<std::size_t>(m)] = 1;
  std::vector<int> rejected;
  for (std::size_t m = 0; m < candidates.size(); ++m)
    if (!keep[m]) rejected.push_back(candidates[m]);
  return rejected;
}

}  // namespace trellis::segmenter::reference
