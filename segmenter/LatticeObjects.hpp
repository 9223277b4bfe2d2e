#pragma once
// Improved only: the lattice test per object. A lattice is built of slender members, so nearly
// every point of it lies on a surface that is at most a member wide in some direction across the
// scan (a post is narrow across, a beam narrow along the post, a joint narrow along a diagonal);
// a tree crown, a trunk's thick base, a wall or a hillside is wide in every direction. Judged per
// connected object rather than per point, so a crown's rim or a lattice joint does not decide
// alone; an object that fails (a lattice joined to a crown that outnumbers it) is split where its
// points' neighbourhoods disagree, and each part decides on its own. Works on the scan as a range image: organized clouds as they are, dense ones (e.g. the
// authors' 25k-point files) projected onto the sensor's rows and columns first.
#include <cstdint>
#include <vector>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/ScanGrid.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

// The scan as a range image, built once per cloud and shared by every vote on it (the plane
// check's, one per candidate plane, and the object test's): which point sits in each pixel, and
// each return's range.
struct ScanImage {
  int width = 0, height = 0;
  std::vector<int> point;   // pixel -> point index, -1 = empty
  std::vector<int> owner;   // point -> the point holding its pixel (itself, or the nearer one); dense only
  std::vector<float> range;  // per point: |p| for a return, else 0
  double rowStep = 0, colStep = 0;  // rad
  // An empty pixel of an organized scan is a ray without a return: sky, or beyond the range. In
  // a projected dense cloud it may just as well be a point someone dropped (the authors cut the
  // ground to 25k points), so it says nothing.
  bool emptyIsSky = true;
  bool organized = true;     // pixel i holds point i (else a dense cloud projected: pixelOf)
  std::vector<int> pixelOf;  // projected dense clouds: point -> pixel (empty when organized)
  // An organized cloud's point holds its own pixel: its owner is `point` (no copy of it).
  int ownerOf(std::size_t i) const { return organized ? point[i] : owner[i]; }
  int rowOf(int i) const {
    return (pixelOf.empty() ? i : pixelOf[static_cast<std::size_t>(i)]) / width;
  }
};

// The image of `cloud` on `grid` (a dense cloud's points as projected there).
ScanImage scanImageOf(const LabelledCloud& cloud, const ScanGrid& grid);

// For each point of `cloud`: 1 where candidate[i] is set and i's connected object is mostly
// slender (ObjectConfig), else 0. `candidate` has one entry per point.
std::vector<std::uint8_t> latticeObjects(const LabelledCloud& cloud, const ScanImage& image,
                                         const std::vector<std::uint8_t>& candidate,
                                         const ObjectConfig& config);
std::vector<std::uint8_t> latticeObjects(const LabelledCloud& cloud, const ScanGrid& grid,
                                         const std::vector<std::uint8_t>& candidate,
                                         const ObjectConfig& config);

// The share of the seen points in `mask` (slender, or wide along rows and columns) that are
// slender (0 when none is seen): near 0 for the ground, near 1 for a face of a lattice.
double slenderShare(const LabelledCloud& cloud, const ScanImage& image, const std::vector<std::uint8_t>& mask,
                    const ObjectConfig& config);
double slenderShare(const LabelledCloud& cloud, const ScanGrid& grid, const std::vector<std::uint8_t>& mask,
                    const ObjectConfig& config);

}  // namespace trellis::segmenter
