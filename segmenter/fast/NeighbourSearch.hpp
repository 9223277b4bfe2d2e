#pragma once
// The fast path's one neighbour structure per cloud, shared by normals, region growing, the
// improved floods and the density filter. Queries take a mask so each stage searches only its own subset
// (near-ground points, structure candidates) without building a structure per subset.
//   RangeImageNeighbours - organized scans, and dense clouds projected onto their grid (every
//                          point of a shared pixel counted): the pixel window around a point,
//                          3D distances.
//   KdTreeNeighbours     - any cloud (fast.project_dense off): one kd-tree over all returns.
// The fine stage's exact k nearest within a subset are ExactKnn's (ExactKnn.hpp).
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include <Eigen/Core>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/ScanGrid.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

class NeighbourSearch {
 public:
  virtual ~NeighbourSearch() = default;
  // Up to k nearest points j with mask[j] != 0; the first `sorted` of them are the `sorted`
  // nearest in order (i itself first when masked), the rest in any order. Returns the count
  // written to out. Not thread-safe (uses the object's scratch).
  virtual int nearest(int i, const std::uint8_t* mask, int k, int* out, int sorted) = 0;
  // Number of points j != i with mask[j] != 0 within radius of point i, counting stops at enough.
  virtual int countWithin(int i, const std::uint8_t* mask, float radius, int enough) = 0;
};

// Over the scan grid: an organized cloud (row-major, NaN = no return) or a dense one projected
// onto its grid (ScanGrid). Columns wrap around (360 deg).
std::unique_ptr<NeighbourSearch> makeRangeImageNeighbours(const LabelledCloud& cloud, const ScanGrid& grid,
                                                          const FastConfig& window);
// For any cloud; the tree holds every return once.
std::unique_ptr<NeighbourSearch> makeKdTreeNeighbours(const LabelledCloud& cloud);

}  // namespace trellis::segmenter
