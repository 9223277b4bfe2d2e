#include "trellis/segmenter/LocalShape.hpp"

#include <pcl/common/eigen.h>

namespace trellis::segmenter {

namespace {
// Covariance about the mean, accumulated relative to the first point for float accuracy; the
// mean goes to `mean`.
Eigen::Matrix3f covariance(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                           Eigen::Vector3f& mean) {
  const Eigen::Vector3f k = points[static_cast<std::size_t>(ids[0])];
  float sx = 0, sy = 0, sz = 0, xx = 0, xy = 0, xz = 0, yy = 0, yz = 0, zz = 0;
  for (int i = 0; i < count; ++i) {
    const Eigen::Vector3f d = points[static_cast<std::size_t>(ids[i])] - k;
    sx += d.x(); sy += d.y(); sz += d.z();
    xx += d.x() * d.x(); xy += d.x() * d.y(); xz += d.x() * d.z();
    yy += d.y() * d.y(); yz += d.y() * d.z(); zz += d.z() * d.z();
  }
  const float inv = 1.0f / static_cast<float>(count);
  sx *= inv; sy *= inv; sz *= inv;
  mean = k + Eigen::Vector3f(sx, sy, sz);
  Eigen::Matrix3f c;
  c(0, 0) = xx * inv - sx * sx;
  c(0, 1) = c(1, 0) = xy * inv - sx * sy;
  c(0, 2) = c(2, 0) = xz * inv - sx * sz;
  c(1, 1) = yy * inv - sy * sy;
  c(1, 2) = c(2, 1) = yz * inv - sy * sz;
  c(2, 2) = zz * inv - sz * sz;
  return c;
}
}  // namespace

void localNormal(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                 Eigen::Vector3f& normal, float& curvature) {
  Eigen::Vector3f centroid;
  localPlane(points, ids, count, normal, curvature, centroid);
}

void localPlane(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                Eigen::Vector3f& normal, float& curvature, Eigen::Vector3f& centroid) {
  const Eigen::Matrix3f c = covariance(points, ids, count, centroid);
  float eigenvalue = 0;
  pcl::eigen33(c, eigenvalue, normal);
  const float sum = c(0, 0) + c(1, 1) + c(2, 2);
  curvature = sum != 0 ? std::fabs(eigenvalue / sum) : 0.0f;
}

}  // namespace trellis::segmenter
