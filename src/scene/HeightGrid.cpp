#include "trellis/scene/HeightGrid.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "trellis/core/Error.hpp"

namespace trellis {

HeightGrid::HeightGrid(const MeshGroup& mesh, double cell) : cell_(cell) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(std::numeric_limits<float>::max()), hi = -lo;
  for (const auto& m : mesh.meshes)
    for (const auto& v : m.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  if (!(lo.x() <= hi.x())) throw Error("a ground mesh has no vertices");
  lowest_ = lo.z();
  origin_ = lo.head<2>().cast<double>();
  nx_ = std::max(1, static_cast<int>(std::ceil((hi.x() - lo.x()) / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil((hi.y() - lo.y()) / cell)));
  if (static_cast<double>(nx_) * ny_ > 4e7) throw Error("a ground mesh is too large for its height grid; raise 'resolution'");
  heights_.assign(static_cast<std::size_t>(nx_) * static_cast<std::size_t>(ny_), -std::numeric_limits<float>::infinity());
  // Rasterize each triangle: cell centres inside it (2D barycentric) take its interpolated z.
  for (const auto& m : mesh.meshes)
    for (const auto& t : m.triangles) {
      const Eigen::Vector3d a = m.vertices[static_cast<std::size_t>(t[0])].cast<double>();
      const Eigen::Vector3d b = m.vertices[static_cast<std::size_t>(t[1])].cast<double>();
      const Eigen::Vector3d c = m.vertices[static_cast<std::size_t>(t[2])].cast<double>();
      const double det = (b.x() - a.x()) * (c.y() - a.y()) - (c.x() - a.x()) * (b.y() - a.y());
      if (std::abs(det) < 1e-12) continue;  // vertical or degenerate: no height of its own
      const auto cellOf = [&](double v, double o, int n) {
        return std::clamp(static_cast<int>(std::floor((v - o) / cell_)), 0, n - 1);
      };
      const int i0 = cellOf(std::min({a.x(), b.x(), c.x()}), origin_.x(), nx_);
      const int i1 = cellOf(std::max({a.x(), b.x(), c.x()}), origin_.x(), nx_);
      const int j0 = cellOf(std::min({a.y(), b.y(), c.y()}), origin_.y(), ny_);
      const int j1 = cellOf(std::max({a.y(), b.y(), c.y()}), origin_.y(), ny_);
      for (int j = j0; j <= j1; ++j)
        for (int i = i0; i <= i1; ++i) {
          const double x = origin_.x() + (i + 0.5) * cell_, y = origin_.y() + (j + 0.5) * cell_;
          const double u = ((b.x() - x) * (c.y() - y) - (c.x() - x) * (b.y() - y)) / det;
          const double v = ((c.x() - x) * (a.y() - y) - (a.x() - x) * (c.y() - y)) / det;
          const double w = 1 - u - v;
          if (u < -1e-9 || v < -1e-9 || w < -1e-9) continue;
          float& h = heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)];
          h = std::max(h, static_cast<float>(u * a.z() + v * b.z() + w * c.z()));
        }
    }
}

double HeightGrid::operator()(double x, double y) const {
  const int i = static_cast<int>(std::floor((x - origin_.x()) / cell_));
  const int j = static_cast<int>(std::floor((y - origin_.y()) / cell_));
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return lowest_;
  const float h = heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)];
  return std::isfinite(h) ? h : lowest_;
}

double HeightGrid::at(int i, int j) const {
  if (i < 0 || j < 0 || i >= nx_ || j >= ny_) return std::numeric_limits<double>::quiet_NaN();
  const float h = heights_[static_cast<std::size_t>(j) * static_cast<std::size_t>(nx_) + static_cast<std::size_t>(i)];
  return std::isfinite(h) ? h : std::numeric_limits<double>::quiet_NaN();
}

double HeightGrid::interpolated(double x, double y) const {
  const double fx = (x - origin_.x()) / cell_ - 0.5, fy = (y - origin_.y()) / cell_ - 0.5;
  const int i = static_cast<int>(std::floor(fx)), j = static_cast<int>(std::floor(fy));
  const double u = fx - i, v = fy - j;
  const double h00 = at(i, j), h10 = at(i + 1, j), h01 = at(i, j + 1), h11 = at(i + 1, j + 1);
  if (!std::isfinite(h00 + h10 + h01 + h11)) return (*this)(x, y);
  return (1 - v) * ((1 - u) * h00 + u * h10) + v * ((1 - u) * h01 + u * h11);
}

}  // namespace trellis
