#include "trellis/segmenter/ClusterShape.hpp"

#include <algorithm>
#include <limits>

#include <Eigen/Eigenvalues>

namespace trellis::segmenter {

double ClusterShape::module() const { return std::max({extent[0], extent[1], extent[2]}); }

ClusterShape clusterShape(const std::vector<Eigen::Vector3f>& points, const int* members,
                          std::size_t count) {
  ClusterShape shape;
  if (count == 0) return shape;
  // Double precision: clusters are few and may hold 25k points far from the origin.
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < count; ++i) mean += points[static_cast<std::size_t>(members[i])].cast<double>();
  mean /= static_cast<double>(count);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d d = points[static_cast<std::size_t>(members[i])].cast<double>() - mean;
    cov.noalias() += d * d.transpose();
  }
  cov /= static_cast<double>(count);
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(cov);
  const Eigen::Matrix3d axes = solver.eigenvectors();  // columns, eigenvalues ascending
  double lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {
    shape.lambda[a] = std::max(0.0, solver.eigenvalues()[a]);
    lo[a] = std::numeric_limits<double>::max();
    hi[a] = std::numeric_limits<double>::lowest();
  }
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d p = axes.transpose() * (points[static_cast<std::size_t>(members[i])].cast<double>() - mean);
    for (int a = 0; a < 3; ++a) {
      lo[a] = std::min(lo[a], p[a]);
      hi[a] = std::max(hi[a], p[a]);
    }
  }
  for (int a = 0; a < 3; ++a) shape.extent[a] = hi[a] - lo[a];
  return shape;
}

bool passesClusterTest(const ClusterShape& shape, const FineConfig& config) {
  const bool ratioOk = shape.ratio() <= config.maxRatio;
  const bool moduleOk = shape.module() < config.maxModule;
  switch (config.test) {
    case ClusterTest::kRatio: return ratioOk;
    case ClusterTest::kModule: return moduleOk;
    case ClusterTest::kHybrid: return ratioOk && moduleOk;
  }
  return false;
}

}  // namespace trellis::segmenter
