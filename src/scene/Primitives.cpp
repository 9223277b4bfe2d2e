#include "trellis/scene/Primitives.hpp"

#include <array>
#include <cmath>
#include <map>

namespace trellis {

namespace {
int addVertex(TriangleMesh& mesh, const Vec3& v) {
  mesh.vertices.push_back(v.cast<float>());
  return static_cast<int>(mesh.vertices.size() - 1);
}

}  // namespace

// A capped frustum from a (radius ra) to b (radius rb); rb = 0 makes a cone.
void addFrustum(TriangleMesh& mesh, const Vec3& a, const Vec3& b, double ra, double rb, int segments) {
  const Vec3 axis = (b - a).normalized();
  const Vec3 u = (std::abs(axis.z()) < 0.9 ? Vec3::UnitZ() : Vec3::UnitX()).cross(axis).normalized();
  const Vec3 w = axis.cross(u);
  const int base = static_cast<int>(mesh.vertices.size());
  for (int i = 0; i < segments; ++i) {
    const double t = 2 * M_PI * i / segments;
    const Vec3 radial = std::cos(t) * u + std::sin(t) * w;
    addVertex(mesh, a + ra * radial);
    addVertex(mesh, b + rb * radial);
  }
  const int ca = addVertex(mesh, a), cb = addVertex(mesh, b);
  for (int i = 0; i < segments; ++i) {
    const int j = (i + 1) % segments;
    const int a0 = base + 2 * i, b0 = a0 + 1, a1 = base + 2 * j, b1 = a1 + 1;
    mesh.triangles.emplace_back(a0, a1, b1);
    mesh.triangles.emplace_back(a0, b1, b0);
    mesh.triangles.emplace_back(ca, a1, a0);
    mesh.triangles.emplace_back(cb, b0, b1);
  }
}

// A lumpy ball: an icosahedron subdivided once (80 faces), radii jittered by +-`lumpiness`.
void addBlob(TriangleMesh& mesh, const Vec3& centre, const Vec3& radii, double lumpiness, CounterRng& rng) {
  const double g = (1 + std::sqrt(5.0)) / 2;
  std::vector<Vec3> v = {{-1, g, 0}, {1, g, 0}, {-1, -g, 0}, {1, -g, 0}, {0, -1, g}, {0, 1, g},
                         {0, -1, -g}, {0, 1, -g}, {g, 0, -1}, {g, 0, 1}, {-g, 0, -1}, {-g, 0, 1}};
  std::vector<std::array<int, 3>> f = {{0, 11, 5}, {0, 5, 1},  {0, 1, 7},   {0, 7, 10}, {0, 10, 11},
                                       {1, 5, 9},  {5, 11, 4}, {11, 10, 2}, {10, 7, 6}, {7, 1, 8},
                                       {3, 9, 4},  {3, 4, 2},  {3, 2, 6},   {3, 6, 8},  {3, 8, 9},
                                       {4, 9, 5},  {2, 4, 11}, {6, 2, 10},  {8, 6, 7},  {9, 8, 1}};
  for (auto& p : v) p.normalize();
  std::map<std::pair<int, int>, int> midpoints;
  auto midpoint = [&](int a, int b) {
    const auto key = std::minmax(a, b);
    const auto found = midpoints.find(key);
    if (found != midpoints.end()) return found->second;
    v.push_back((v[static_cast<std::size_t>(a)] + v[static_cast<std::size_t>(b)]).normalized());
    return midpoints[key] = static_cast<int>(v.size() - 1);
  };
  std::vector<std::array<int, 3>> fine;
  for (const auto& t : f) {
    const int ab = midpoint(t[0], t[1]), bc = midpoint(t[1], t[2]), ca = midpoint(t[2], t[0]);
    fine.push_back({t[0], ab, ca});
    fine.push_back({t[1], bc, ab});
    fine.push_back({t[2], ca, bc});
    fine.push_back({ab, bc, ca});
  }
  const int base = static_cast<int>(mesh.vertices.size());
  for (const auto& p : v)
    addVertex(mesh, centre + (1 + rng.uniform(-lumpiness, lumpiness)) * p.cwiseProduct(radii));
  for (const auto& t : fine) mesh.triangles.emplace_back(base + t[0], base + t[1], base + t[2]);
}

}  // namespace trellis
