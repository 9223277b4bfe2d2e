#pragma once
// The reference backend of the pipeline (Pipeline.hpp): PCL's own classes, as the authors ran
// them, over a dense pcl::PointXYZ cloud of the returns: pcl::VoxelGrid, pcl::SACSegmentation
// (SACMODEL_PLANE, RANSAC, optimized coefficients), pcl::NormalEstimation, pcl::RegionGrowing,
// pcl::RadiusOutlierRemoval, each stage with its own kd-tree; the improved floods query one
// pcl::KdTreeFLANN over all returns (exact k nearest).
#include <memory>
#include <vector>

#include <pcl/kdtree/kdtree_flann.h>
#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/GroundPlane.hpp"
#include "trellis/segmenter/Pipeline.hpp"
#include "trellis/segmenter/ScanGrid.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter::reference {

using XyzCloud = pcl::PointCloud<pcl::PointXYZ>;

// pcl::SACSegmentation (SACMODEL_PLANE, SAC_RANSAC), or the improved area-weighted one-sided
// RANSAC (not in PCL). pixelSolidAngle: see fitGroundPlane.
PlaneFit groundPlane(const XyzCloud& voxels, const CoarseConfig& config, double pixelSolidAngle);

// pcl::VoxelGrid centroids of points[ids] (in PCL's order), and pcl::SACSegmentation (or the
// improved score) on them: the reference's coarse split, which the fast backend can also take
// (fast.pcl_ground) so that both implementations fit the same plane.
std::vector<Eigen::Vector3f> pclVoxelCentroids(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& ids,
                                               float leaf);
PlaneFit pclGroundPlane(const std::vector<Eigen::Vector3f>& voxels, const CoarseConfig& config, double solidAngle);

class ReferenceBackend {
 public:
  ReferenceBackend(const LabelledCloud& cloud, const SegmenterConfig& config, const ScanGrid& grid,
                   const PointSets& sets);

  std::vector<Eigen::Vector3f> voxels(const PointSets& sets, float leaf) const;
  PlaneFit fitPlane(const std::vector<Eigen::Vector3f>& voxels, const CoarseConfig& config, double solidAngle) const;
  void normals(const PointSets& sets, const FineConfig& config);
  Clusters regionGrowing(const PointSets& sets, const FineConfig& config);
  int nearestReturns(int i, int k, int pool, int* out);
  std::vector<int> densityRejects(const PointSets& sets, const DensityConfig& config, int columns);

 private:
  XyzCloud::Ptr subset(const std::vector<int>& ids) const;

  const LabelledCloud& cloud_;
  XyzCloud::Ptr returns_;      // the returns only, as the authors' clouds were dense
  std::vector<int> local_;     // input index -> index in returns_ (-1 = no return)
  std::vector<int> origin_;    // index in returns_ -> input index
  XyzCloud::Ptr near_;         // the near-ground points, for the fine stage
  pcl::PointCloud<pcl::Normal>::Ptr nearNormals_;
  std::unique_ptr<pcl::KdTreeFLANN<pcl::PointXYZ>> returnsTree_;  // built on the floods' first query
  std::vector<int> ids_;
  std::vector<float> d2_;
};

}  // namespace trellis::segmenter::reference
