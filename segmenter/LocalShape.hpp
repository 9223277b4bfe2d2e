#pragma once
// Small geometric helpers both implementations share, so the stages they share agree bit for bit.
#include <cmath>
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
