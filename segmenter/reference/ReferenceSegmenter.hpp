#pragma once
// The authors' pipeline with PCL's own classes, stage by stage: pcl::VoxelGrid, pcl::SACSegmentation
// (SACMODEL_PLANE, RANSAC, optimized coefficients), pcl::NormalEstimation, pcl::RegionGrowing,
// Eigen PCA, pcl::RadiusOutlierRemoval. Each stage builds its own kd-tree, as the authors' did.
#include "segmenter/Segmenter.hpp"

namespace trellis::segmenter {

class ReferenceSegmenter : public Segmenter {
 public:
  using Segmenter::Segmenter;
  SegmentResult segment(const LabelledCloud& cloud) const override;
};

}  // namespace trellis::segmenter
