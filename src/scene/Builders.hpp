#pragma once
#include <array>

// Geometry builders. Each appends meshes (and solids) to a Scene and hands out instance ids.
#include "scene/Scene.hpp"

namespace trellis {

// A closed box of full size `size` centred at pose (12 triangles, outward faces).
TriangleMesh boxMesh(const Pose& pose, const Vec3& size, const Surface& surface);

// A square-tiled flat ground of extent size.x() by size.y() at height z, centred on the origin.
void addGroundPlane(Scene& scene, const Eigen::Vector2d& size, double z, float reflectivity);

// Rolling terrain: a heightfield over size.x() by size.y() centred on the origin, cells.x() by
// cells.y() quads (two triangles each), height = baseZ + slope . (x, y) + seeded octave noise.
struct TerrainSpec {
  Eigen::Vector2d size{100.0, 100.0};
  Eigen::Vector2i cells{100, 100};
  double baseZ = 0.0;
  Eigen::Vector2d slope{0.0, 0.0};  // dz/dx, dz/dy
  double amplitude = 0.5;           // peak-to-peak of the first octave, metres
  double wavelength = 20.0;         // of the first octave, metres
  int octaves = 3;
  std::uint64_t seed = 0;
};

class TerrainHeight {
 public:
  explicit TerrainHeight(const TerrainSpec& spec);
  double operator()(double x, double y) const;

 private:
  TerrainSpec spec_;
  std::array<std::array<double, 3>, 16> waves_;  // direction x, y and phase, per wave
};

void addTerrain(Scene& scene, const TerrainSpec& spec, float reflectivity);

// A solid box (parallelepiped) with its own instance id; returns the id.
std::uint32_t addBox(Scene& scene, const Pose& pose, const Vec3& size, SemanticClass semantic,
                     float reflectivity);

// One straight lattice member of rectangular section from `from` to `to` (world frame). The
// section's width lies horizontal (or along x for vertical members), turned by `rollDeg` about
// the member's axis. Returns the member's instance id.
std::uint32_t addBoxMember(Scene& scene, const Vec3& from, const Vec3& to,
                           const Eigen::Vector2d& section, double rollDeg,
                           SemanticClass semantic, float reflectivity);

}  // namespace trellis
