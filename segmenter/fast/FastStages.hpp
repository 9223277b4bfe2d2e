#pragma once
// The fast implementation's stages as functions over one plain workspace, indexed by
// input point (pixel) so masks and lists need no index translation.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "core/LabelledCloud.hpp"
#include "segmenter/SegmenterConfig.hpp"
#include "segmenter/fast/NeighbourSearch.hpp"

namespace trellis::segmenter::fast {

// Working arrays, indexed by input point (pixel); one per thread, reused from cloud to cloud.
struct Workspace {
  std::vector<std::uint8_t> valid, nearGround, structure;
  std::vector<int> validIds, nearIds;
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> curvature;
  std::vector<int> neighbours;       // region-growing lists, `stride` entries per point
  std::vector<std::uint8_t> neighbourCount;
  int stride = 0;
};

// Sizes the arrays for `cloud`: valid = has a return, nothing near ground or structure yet.
void initWorkspace(const LabelledCloud& cloud, Workspace& w);

// Normals (and PCL curvature) of the nearIds points from their k nearest near-ground points; the
// first `neighbours` entries of each list are kept for region growing.
void normalsStage(const LabelledCloud& cloud, const FineConfig& config, bool exactNeighbours,
                  NeighbourSearch& search, Workspace& w);
// pcl::RegionGrowing over the kept lists: cluster id per point (-1 = none), sizes per cluster.
int regionGrowingStage(const FineConfig& config, Workspace& w, std::vector<int>& labels,
                       std::vector<int>& sizes);
// PCA test of each cluster within the size limits; passing members set in w.structure.
void clusterTestStage(const LabelledCloud& cloud, const FineConfig& config,
                      const std::vector<int>& labels, const std::vector<int>& sizes, Workspace& w);
// Improved: clears w.structure where candidates are smoothly connected ground (FloodConfig).
void floodStage(const LabelledCloud& cloud, const FloodConfig& config, const Eigen::Vector4f& ground, float band,
                NeighbourSearch& search, Workspace& w);
// Improved: keeps w.structure only on lattice objects (LatticeObjects.hpp).
void objectStage(const LabelledCloud& cloud, const ObjectConfig& config, Workspace& w);
// Improved: grows w.structure into the near-ground band over steep surfaces (FeetConfig).
void feetStage(const LabelledCloud& cloud, const FeetConfig& config, const Eigen::Vector4f& ground, float band,
               NeighbourSearch& search, Workspace& w);
// Radius outlier removal on w.structure (validIds order; all points judged on the same input).
void densityStage(const LabelledCloud& cloud, const DensityConfig& config, NeighbourSearch& search,
                  Workspace& w);

}  // namespace trellis::segmenter::fast
