#pragma once
// Small geometric helpers both implementations share, so the stages they share agree bit for bit.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

// Covariance eigenvalues (ascending) of points[ids[0..count)], closed form (pcl::computeRoots).
void localEigenvalues(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                      float lambda[3]);

// Surface normal and PCL curvature lambda0 / (lambda0 + lambda1 + lambda2) of points[ids[..]],
// the same arithmetic as pcl::NormalEstimation (float, shifted by the first point, eigen33).
void localNormal(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                 Eigen::Vector3f& normal, float& curvature);

// The improved shape test (ShapeConfig) over candidates ids[0..m) whose k-nearest candidate
// lists are lists[c * stride ..][0..counts[c]) (point indices, self first). Returns, per
// candidate, 1 when its component is scattered (reject), else 0.
std::vector<std::uint8_t> scatteredComponents(const std::vector<Eigen::Vector3f>& points,
                                              const std::vector<int>& ids, const std::vector<int>& lists,
                                              const std::vector<int>& counts, int stride,
                                              const ShapeConfig& config);

// The improved ground flood (FloodConfig), shared by both implementations through two callables:
// neighboursOf(i, out) writes up to config.neighbours point indices and returns the count;
// normalOf(i) returns point i's unit normal (zero when undefined). Seeds are the near-ground
// points that are not structure; flooded candidates get structure[j] = 0.
template <typename NeighboursOf, typename NormalOf>
void floodGround(const std::vector<int>& seeds, const Eigen::Vector3f& groundNormal,
                 const FloodConfig& config, std::vector<std::uint8_t>& structure,
                 NeighboursOf neighboursOf, NormalOf normalOf) {
  const float slope = static_cast<float>(std::cos(config.maxSlopeDeg * M_PI / 180.0));
  const float smooth = static_cast<float>(std::cos(config.smoothnessDeg * M_PI / 180.0));
  std::vector<int> queue(seeds), list(static_cast<std::size_t>(config.neighbours));
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int count = neighboursOf(i, list.data());
    bool normalKnown = false;
    Eigen::Vector3f ni = Eigen::Vector3f::Zero();
    for (int m = 0; m < count; ++m) {
      const int j = list[static_cast<std::size_t>(m)];
      if (!structure[static_cast<std::size_t>(j)]) continue;  // not a candidate, or flooded
      if (!normalKnown) {
        ni = normalOf(i);
        normalKnown = true;
      }
      const Eigen::Vector3f nj = normalOf(j);
      if (std::fabs(nj.dot(groundNormal)) < slope || std::fabs(nj.dot(ni)) < smooth) continue;
      structure[static_cast<std::size_t>(j)] = 0;
      queue.push_back(j);
    }
  }
}

// The density filter's radius at a point: fixed, or (improved) grown with range so that
// "isolated" means the same number of scan pixels at every range.
inline float densityRadius(const DensityConfig& config, const Eigen::Vector3f& p, int columns) {
  if (!config.rangeAdaptive) return static_cast<float>(config.radius);
  const double spacing = 2.0 * M_PI / (columns > 0 ? columns : 512);
  return static_cast<float>(std::max(config.radius, config.rangeFactor * p.norm() * spacing));
}

inline int densityColumns(const DensityConfig& config, std::uint32_t width, bool organized) {
  if (config.columns > 0) return config.columns;
  return organized ? static_cast<int>(width) : 512;
}

}  // namespace trellis::segmenter
