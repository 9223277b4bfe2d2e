#include "scene/Scene.hpp"

namespace trellis {

bool OrientedBox::contains(const Vec3& p, double margin) const {
  const Vec3 local = pose.inverse() * p;
  return (local.cwiseAbs() - halfExtents).maxCoeff() < margin;
}

bool Scene::blocked(const Vec3& p, double clearance) const {
  if (groundHeight && p.z() < groundHeight(p.x(), p.y()) + clearance) return true;
  for (const auto& solid : solids)
    if (solid.contains(p, clearance)) return true;
  return false;
}

std::size_t Scene::triangleCount() const {
  std::size_t count = 0;
  for (const auto& mesh : meshes) count += mesh.triangles.size();
  return count;
}

}  // namespace trellis
