#pragma once
// RANSAC ground plane over flat arrays, with PCL's semantics (3-point samples, inlier count,
// adaptive stop at 0.99 confidence, least-squares refinement on the inliers) and, optionally, the
// improved one-sided score.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

struct PlaneFit {
  bool found = false;
  Eigen::Vector4f plane = Eigen::Vector4f::Zero();  // unit normal, n.p + d = 0
  int inliers = 0;
  int iterations = 0;
};

// Fits the ground plane to `points` (NaN-free). The normal is oriented so that most points lie
// on its positive side (above the ground). Deterministic for a given seed.
// With config.areaWeighted, `pixelSolidAngle` (sr) converts range to the area a sample covers.
PlaneFit fitGroundPlane(const std::vector<Eigen::Vector3f>& points, const CoarseConfig& config,
                        double pixelSolidAngle = 0.0, std::uint64_t seed = 12345);

// The band hypotheses are scored in: score_distance under the improved score, else distance.
inline float scoreBand(const CoarseConfig& config) {
  return static_cast<float>(config.oneSidedScore && config.scoreDistance > 0 ? config.scoreDistance
                                                                             : config.distance);
}

// The near-ground half band for `plane` over all returns (see CoarseConfig::adaptiveBand).
float nearGroundBand(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector4f& plane,
                     const CoarseConfig& config);

// Least-squares plane through points[indices] (smallest PCA axis), PCL's optimizeModelCoefficients.
Eigen::Vector4f refinePlane(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& indices);

}  // namespace trellis::segmenter
