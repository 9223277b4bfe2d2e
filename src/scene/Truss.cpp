#include "trellis/scene/Truss.hpp"

#include "trellis/scene/Scene.hpp"

namespace trellis {

TrussGeometry trussGeometry(const TrussSpec& s) {
  TrussGeometry g;
  const double L = s.nodeLength, half = 0.5 * s.barWidth;
  auto node = [&](int i, int j, int k) {
    return Vec3((i - 0.5 * s.nx) * L, (j - 0.5 * s.ny) * L, k * L);
  };
  const auto vertical = static_cast<std::uint32_t>(Part::kVertical);
  const auto horizontal = static_cast<std::uint32_t>(Part::kHorizontal);
  const auto diagonal = static_cast<std::uint32_t>(Part::kDiagonal);
  for (int k = 0; k <= s.nz; ++k)
    for (int j = 0; j <= s.ny; ++j)
      for (int i = 0; i <= s.nx; ++i) {
        const Vec3 p = node(i, j, k);
        g.joints.push_back(p);
        if (i < s.nx) g.bars.push_back({p + Vec3(half, 0, 0), node(i + 1, j, k) - Vec3(half, 0, 0), horizontal});
        if (j < s.ny) g.bars.push_back({p + Vec3(0, half, 0), node(i, j + 1, k) - Vec3(0, half, 0), horizontal});
        if (k < s.nz) g.bars.push_back({p + Vec3(0, 0, half), node(i, j, k + 1) - Vec3(0, 0, half), vertical});
      }
  if (s.bracing == Bracing::kNone) return g;
  // One face per (column u along the face, level k); `a` and `b` are its lower corners.
  auto brace = [&](const Vec3& a, const Vec3& b, const Vec3& up, bool flip) {
    if (s.bracing == Bracing::kX || !flip) g.bars.push_back({a, b + up, diagonal});
    if (s.bracing == Bracing::kX || flip) g.bars.push_back({b, a + up, diagonal});
  };
  const Vec3 up(0, 0, L);
  for (int k = 0; k < s.nz; ++k) {
    for (int j = 0; j <= s.ny; ++j) {
      if (s.outerFacesOnly && j != 0 && j != s.ny) continue;
      for (int i = 0; i < s.nx; ++i) brace(node(i, j, k), node(i + 1, j, k), up, (i + k) % 2 == 1);
    }
    for (int i = 0; i <= s.nx; ++i) {
      if (s.outerFacesOnly && i != 0 && i != s.nx) continue;
      for (int j = 0; j < s.ny; ++j) brace(node(i, j, k), node(i, j + 1, k), up, (j + k) % 2 == 1);
    }
  }
  return g;
}

}  // namespace trellis
