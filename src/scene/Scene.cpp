#include "trellis/scene/Scene.hpp"

#include <algorithm>
#include <cmath>

namespace trellis {

bool OrientedBox::contains(const Vec3& p, double margin) const {
  const Vec3 local = pose.inverse() * p;
  return (local.cwiseAbs() - halfExtents).maxCoeff() < margin;
}

double OrientedBox::distance(const Vec3& p) const {
  const Vec3 local = pose.inverse() * p;
  return (local.cwiseAbs() - halfExtents).cwiseMax(0.0).norm();
}

bool OrientedBox::overlaps(const OrientedBox& b) const {
  // Separating-axis test: 3 + 3 face normals and 9 edge-pair cross products.
  const Mat3 ra = pose.linear(), rb = b.pose.linear();
  const Vec3 t = b.pose.translation() - pose.translation();
  auto separates = [&](const Vec3& axis) {
    if (axis.squaredNorm() < 1e-12) return false;
    double radiusA = 0, radiusB = 0;
    for (int k = 0; k < 3; ++k) {
      radiusA += halfExtents[k] * std::abs(ra.col(k).dot(axis));
      radiusB += b.halfExtents[k] * std::abs(rb.col(k).dot(axis));
    }
    return std::abs(t.dot(axis)) > radiusA + radiusB;
  };
  for (int i = 0; i < 3; ++i) {
    if (separates(ra.col(i)) || separates(rb.col(i))) return false;
    for (int j = 0; j < 3; ++j)
      if (separates(ra.col(i).cross(rb.col(j)))) return false;
  }
  return true;
}

bool SensorPlacement::allows(const Member& m) const {
  return (parts.empty() || std::find(parts.begin(), parts.end(), m.part) != parts.end()) &&
         (owners.empty() || std::find(owners.begin(), owners.end(), m.owner) != owners.end());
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
  for (const auto& p : placed)
    for (const auto& mesh : p.group->meshes) count += mesh.triangles.size();
  return count;
}

std::vector<TriangleMesh> Scene::worldMeshes() const {
  std::vector<TriangleMesh> out = meshes;
  for (const auto& p : placed) {
    const Eigen::Affine3f transform = p.transform.cast<float>();
    for (const auto& mesh : p.group->meshes) {
      TriangleMesh world = mesh;
      for (auto& v : world.vertices) v = transform * v;
      if (p.instance != 0) world.surface.instance = p.instance;
      out.push_back(std::move(world));
    }
  }
  return out;
}

Eigen::AlignedBox3d Scene::bounds(std::size_t firstMesh, std::size_t firstPlaced) const {
  Eigen::AlignedBox3d box;
  for (std::size_t i = firstMesh; i < meshes.size(); ++i)
    for (const auto& v : meshes[i].vertices) box.extend(v.cast<double>());
  for (std::size_t i = firstPlaced; i < placed.size(); ++i)
    for (const auto& mesh : placed[i].group->meshes)
      for (const auto& v : mesh.vertices) box.extend(placed[i].transform * v.cast<double>());
  return box;
}

}  // namespace trellis
