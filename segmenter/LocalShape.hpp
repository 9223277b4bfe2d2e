#pragma once
// Small geometric helpers both implementations share, so the stages they share agree bit for bit.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

// Surface normal and PCL curvature lambda0 / (lambda0 + lambda1 + lambda2) of points[ids[..]],
// the same arithmetic as pcl::NormalEstimation (float, shifted by the first point, eigen33).
void localNormal(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                 Eigen::Vector3f& normal, float& curvature);

// Unit normals of any points, computed once per point on first use (the improved floods visit a
// small part of the cloud): nearest(i, out) writes point i's neighbours (at most `capacity`) and
// returns how many of them the normal uses; fewer than 3 give a zero normal.
template <typename Nearest>
class LazyNormals {
 public:
  LazyNormals(const std::vector<Eigen::Vector3f>& points, int capacity, Nearest nearest)
      : points_(points), nearest_(nearest), normals_(points.size()), known_(points.size(), 0),
        ids_(static_cast<std::size_t>(capacity)) {}
  const Eigen::Vector3f& operator()(int i) {
    const auto u = static_cast<std::size_t>(i);
    if (!known_[u]) {
      known_[u] = 1;
      normals_[u].setZero();
      const int n = nearest_(i, ids_.data());
      float curvature = 0;
      if (n >= 3) localNormal(points_, ids_.data(), n, normals_[u], curvature);
    }
    return normals_[u];
  }

 private:
  const std::vector<Eigen::Vector3f>& points_;
  Nearest nearest_;
  std::vector<Eigen::Vector3f> normals_;
  std::vector<std::uint8_t> known_;
  std::vector<int> ids_;
};

// Breadth-first flood shared by the improved floods: from `queue`, over neighboursOf(i, out)
// (writes up to `neighbours` point indices, returns the count); j is taken, and floods further,
// when take(i, j) says so (take marks j, so it is not taken twice).
template <typename NeighboursOf, typename Take>
void flood(std::vector<int> queue, int neighbours, NeighboursOf neighboursOf, Take take) {
  std::vector<int> list(static_cast<std::size_t>(neighbours));
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int count = neighboursOf(i, list.data());
    for (int m = 0; m < count; ++m)
      if (take(i, list[static_cast<std::size_t>(m)])) queue.push_back(list[static_cast<std::size_t>(m)]);
  }
}

// The ground flood starts from near-ground points in the outer half of the band (at `height`
// from the plane): terrain leaves the band through it, and the band's middle, most of the
// ground, has nothing but more band around it.
inline bool floodSeed(float height, float band) { return std::fabs(height) > 0.5f * band; }

// The improved ground flood (FloodConfig), shared by both implementations: normalOf(i) returns
// point i's unit normal (zero when undefined). Seeds are near-ground points that are not
// structure (floodSeed); flooded candidates get structure[j] = 0.
template <typename NeighboursOf, typename NormalOf>
void floodGround(const std::vector<int>& seeds, const Eigen::Vector3f& groundNormal,
                 const FloodConfig& config, std::vector<std::uint8_t>& structure,
                 NeighboursOf&& neighboursOf, NormalOf&& normalOf) {
  const float slope = static_cast<float>(std::cos(config.maxSlopeDeg * M_PI / 180.0));
  const float smooth = static_cast<float>(std::cos(config.smoothnessDeg * M_PI / 180.0));
  flood(seeds, config.neighbours, neighboursOf, [&](int i, int j) {
    if (!structure[static_cast<std::size_t>(j)]) return false;  // not a candidate, or flooded
    const Eigen::Vector3f nj = normalOf(j);
    if (std::fabs(nj.dot(groundNormal)) < slope || std::fabs(nj.dot(normalOf(i))) < smooth) return false;
    structure[static_cast<std::size_t>(j)] = 0;
    return true;
  });
}

// The improved feet growth (FeetConfig), shared by both implementations: from structure points
// within `reach` above the band, near-ground points on steep surfaces smoothly connected to them
// become structure. `height(i)` is the signed distance of point i to the ground plane.
template <typename NeighboursOf, typename NormalOf, typename Height>
void growFeet(const std::vector<int>& candidates, float band, const Eigen::Vector3f& groundNormal,
              const FeetConfig& config, const std::vector<std::uint8_t>& nearGround,
              std::vector<std::uint8_t>& structure, NeighboursOf&& neighboursOf, NormalOf&& normalOf,
              Height height) {
  const float steep = static_cast<float>(std::cos(config.minSteepDeg * M_PI / 180.0));
  const float smooth = static_cast<float>(std::cos(config.smoothnessDeg * M_PI / 180.0));
  std::vector<int> seeds;
  for (int i : candidates)
    if (structure[static_cast<std::size_t>(i)] && std::fabs(height(i)) <= band + config.reach) seeds.push_back(i);
  flood(seeds, config.neighbours, neighboursOf, [&](int i, int j) {
    const auto u = static_cast<std::size_t>(j);
    if (!nearGround[u] || structure[u]) return false;
    const Eigen::Vector3f nj = normalOf(j);
    if (nj.isZero() || std::fabs(nj.dot(groundNormal)) > steep || std::fabs(nj.dot(normalOf(i))) < smooth)
      return false;
    structure[u] = 1;
    return true;
  });
}

// The density filter's radius at a point: fixed, or (improved) grown with range so that
// "isolated" means the same number of scan pixels at every range (`columns` per revolution).
inline float densityRadius(const DensityConfig& config, const Eigen::Vector3f& p, int columns) {
  if (!config.rangeAdaptive) return static_cast<float>(config.radius);
  const double spacing = 2.0 * M_PI / columns;
  return static_cast<float>(std::max(config.radius, config.rangeFactor * p.norm() * spacing));
}

}  // namespace trellis::segmenter
