#pragma once
// The reference implementation's stages: PCL classes over a dense pcl::PointXYZ cloud of the
// returns, subsets given as index lists into it.
#include <vector>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

#include "core/LabelledCloud.hpp"
#include "segmenter/GroundPlane.hpp"
#include "segmenter/SegmenterConfig.hpp"
#include "segmenter/StageClock.hpp"

namespace trellis::segmenter::reference {

using XyzCloud = pcl::PointCloud<pcl::PointXYZ>;

// pcl::SACSegmentation (SACMODEL_PLANE, SAC_RANSAC), or the improved area-weighted one-sided RANSAC.
// pixelSolidAngle: see fitGroundPlane (used by the improved, area-weighted score only).
PlaneFit groundPlane(const XyzCloud& voxels, const CoarseConfig& config, double pixelSolidAngle);
// pcl::NormalEstimation + pcl::RegionGrowing on cloud[nearGround]; members of clusters passing the
// PCA test are appended to `structure`. Marks normals, region_growing, cluster_test on the clock.
void fineStage(const XyzCloud& cloud, const std::vector<int>& nearGround, const FineConfig& config,
               std::vector<int>& structure, StageClock& clock);
// Improved: candidates that are not ground smoothly connected to the near-ground points.
std::vector<int> floodStage(const XyzCloud& cloud, const std::vector<int>& nearGround,
                            const std::vector<int>& candidates, const Eigen::Vector4f& ground, float band,
                            const FloodConfig& config);
// Improved: the candidates on lattice objects (LatticeObjects.hpp); origin maps cloud to input indices.
std::vector<int> objectStage(const LabelledCloud& in, const std::vector<int>& origin,
                             const std::vector<int>& candidates, const ObjectConfig& config);
// Improved: the structure plus near-ground points on steep surfaces grown from it (FeetConfig).
std::vector<int> feetStage(const XyzCloud& cloud, const std::vector<int>& nearGround,
                           const std::vector<int>& structure, const Eigen::Vector4f& ground, float band,
                           const FeetConfig& config);
// pcl::RadiusOutlierRemoval on cloud[candidates] (or its range-adaptive variant): the kept ones.
std::vector<int> densityStage(const XyzCloud& cloud, const std::vector<int>& candidates,
                              const DensityConfig& config, int columns);

}  // namespace trellis::segmenter::reference
