#pragma once
// Exact k nearest neighbours within a subset of a scan's points, nearest first: what a kd-tree
// over the subset answers (pcl::search::KdTree, which pcl::NormalEstimation and
// pcl::RegionGrowing use), from the scan grid the fast path already has instead of a tree.
//
// The subset is bucketed by tiles of the range image (8 rows x 4 columns), each with the box of
// its points. Collecting every point within R of p looks only at the tile rows whose points'
// elevations (seen from the beams' origin O, measured on the points, not taken from a beam table)
// reach the cone of half-angle asin(R / |p - O|) around p, at the tile columns whose points'
// azimuths reach asin(R / rho) around p's (rho: p's distance from the rotation axis), and of
// those only at the tiles whose box reaches the ball. Every bound holds whatever the grid's
// geometry, so the answer is exact for any points with pixels; the grid only makes it fast.
//
// Queries share work: a search around p caches the points within a margin over p's k-th
// distance, and the next query q (the next pixel in order(), a snake through each tile) takes its
// answer from the cache when k cached points lie within the cache's radius less |q - p| (all
// points that near q are cached). Only the candidates within the previous k-th distance plus the
// step are sorted, by a bucket sort on squared distance.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "trellis/segmenter/ScanGrid.hpp"

namespace trellis::segmenter {

class ExactKnn {
 public:
  // Indexes points[ids[..]] (ids distinct, each with a pixel in `grid`: organized clouds are their
  // own grid, dense ones use grid.pixelOf). The buffers are kept: reuse one object across clouds.
  void index(const std::vector<Eigen::Vector3f>& points, const ScanGrid& grid, const std::vector<int>& ids);

  // The subset, tile by tile: the order in which consecutive queries share the most work.
  const std::vector<int>& order() const { return order_; }

  // The k nearest subset points of subset point i (i itself first), nearest first, written to
  // out; returns how many (fewer than k only when the subset is smaller). Equal distances are
  // ordered by point index. Not thread-safe.
  int nearest(int i, int k, int* out);

  // Points whose azimuth strays too far from their column to be searched by tile (none in a
  // lidar scan); every query looks at them one by one.
  std::size_t strays() const { return strayIds_.size(); }

 private:
  struct Box {
    float lo[3], hi[3];
  };
  // Caches every subset point within `radius` of point i and returns how many there are.
  std::size_t collect(int i, float radius);
  std::size_t collectAll(int i, float radius2);
  void cache(std::size_t slot, int j, float d2);
  std::size_t answer(const Eigen::Vector3f& p, float cover2, std::size_t head);
  std::size_t answerCached(float cover2, std::size_t head);
  void sortHead(std::size_t n, std::size_t head, float farthest2);

  const std::vector<Eigen::Vector3f>* points_ = nullptr;
  const int* pixelOf_ = nullptr;  // null: organized, the point index is the pixel
  int columns_ = 0, rows_ = 0, tilesX_ = 0, tilesY_ = 0;
  double colStep_ = 0;
  float originZ_ = 0;  // O = (0, 0, originZ_): the beams' origin on the rotation axis
  std::size_t size_ = 0;

  std::vector<int> order_;                // subset ids, tile by tile (strays last)
  std::vector<int> tileStart_;            // tile t holds sorted entries [tileStart_[t], tileStart_[t + 1])
  std::vector<Box> boxes_;                // per tile
  std::vector<float> xs_, ys_, zs_;       // sorted entries, structure of arrays for the scan loop
  std::vector<int> ids_;
  std::vector<float> rowLo_, rowHi_;      // per tile row: range of sin(elevation) seen from O
  std::vector<float> upLo_, upHi_;        // extremes of rowLo_/rowHi_ over tile rows <= t
  std::vector<float> downLo_, downHi_;    // ... and over tile rows >= t
  std::vector<float> columnSlack_;        // per tile column: largest azimuth deviation from its columns, rad
  float maxColumnSlack_ = 0;
  std::vector<int> strayIds_;
  std::vector<std::uint8_t> stray_;       // per point of the cloud (only the subset's entries are set)
  double phase_ = 0;                      // azimuth of column c = phase_ + sign_ * c * colStep_
  int sign_ = 1;

  // Scratch of the current query and the previous one's answer.
  std::vector<std::uint64_t> keys_, sorted_;
  std::vector<std::uint32_t> keyBucket_, bucketStart_;
  std::vector<int> eligibleColumns_;
  std::vector<int> cellOf_, cellStart_;  // index(): each subset entry's cell (tile and snake step)
  std::vector<double> turnCos_, turnSin_;
  std::vector<float> columnCos_, columnSin_;
  // The cache: every subset point within cacheRadius_ of cacheCentre_ (the last collect).
  std::vector<float> cacheX_, cacheY_, cacheZ_, cacheD2_;
  std::vector<int> cacheIds_;
  std::size_t cacheSize_ = 0;
  Eigen::Vector3f cacheCentre_ = Eigen::Vector3f::Zero();
  float cacheRadius_ = 0;
  Eigen::Vector3f previousPoint_ = Eigen::Vector3f::Zero();
  int previousK_ = 0;
  float previousKth_ = 0;  // 0: no previous answer of k points
};

}  // namespace trellis::segmenter
