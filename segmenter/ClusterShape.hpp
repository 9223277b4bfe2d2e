#pragma once
// The paper's per-cluster PCA test, shared by both implementations so they judge clusters alike.
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

struct ClusterShape {
  double lambda[3] = {0, 0, 0};  // covariance eigenvalues, ascending
  double extent[3] = {0, 0, 0};  // max - min of the points along each principal axis (same order)
  double ratio() const { return lambda[2] > 0 ? lambda[1] / lambda[2] : 1.0; }
  double module() const;         // the largest extent
};

// PCA of points[members[0..count)].
ClusterShape clusterShape(const std::vector<Eigen::Vector3f>& points, const int* members,
                          std::size_t count);

// ratio: lambda1/lambda2 <= maxRatio; module: largest extent < maxModule; hybrid: both.
bool passesClusterTest(const ClusterShape& shape, const FineConfig& config);

}  // namespace trellis::segmenter
