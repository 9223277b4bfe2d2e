#pragma once
// The fast backend of the pipeline (Pipeline.hpp): flat per-pixel arrays and ONE neighbour
// structure per cloud (the range image of the scan, a dense cloud projected onto its grid; a
// kd-tree with fast.project_dense off) that every stage queries with its own mask. The fine
// stage's exact k nearest (ExactKnn, on the same grid) are computed once for the normals and
// their first entries reused by region growing.
#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Core>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/GroundPlane.hpp"
#include "trellis/segmenter/Pipeline.hpp"
#include "trellis/segmenter/ScanGrid.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"
#include "trellis/segmenter/fast/NeighbourSearch.hpp"

namespace trellis::segmenter::fast {

// The fine stage's working arrays, indexed by input point; one per thread, reused across clouds.
struct FineArrays {
  std::vector<Eigen::Vector3f> normals;
  std::vector<float> curvature;
  std::vector<int> neighbours;  // region-growing lists, `stride` entries per point
  std::vector<std::uint8_t> neighbourCount;
  int stride = 0;
};

class FastBackend {
 public:
  FastBackend(const LabelledCloud& cloud, const SegmenterConfig& config, const ScanGrid& grid, const PointSets& sets);

  std::vector<Eigen::Vector3f> voxels(const PointSets& sets, float leaf) const;
  PlaneFit fitPlane(const std::vector<Eigen::Vector3f>& voxels, const CoarseConfig& config, double solidAngle) const;
  void normals(const PointSets& sets, const FineConfig& config);
  Clusters regionGrowing(const PointSets& sets, const FineConfig& config);
  int nearestReturns(int i, int k, int pool, int* out);
  std::vector<int> densityRejects(const PointSets& sets, const DensityConfig& config, int columns);

 private:
  const LabelledCloud& cloud_;
  const SegmenterConfig& config_;
  const ScanGrid& grid_;
  const PointSets& sets_;
  const bool rangeImage_;  // search_ walks the range image (else it is a kd-tree)
  std::unique_ptr<NeighbourSearch> search_;
  FineArrays& fine_;
};

}  // namespace trellis::segmenter::fast
