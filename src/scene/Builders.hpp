#pragma once
#include <array>
#include <vector>

// Geometry builders. Each appends meshes (and solids) to a Scene and hands out instance ids.
#include "trellis/scene/Profiles.hpp"
#include "trellis/scene/Scene.hpp"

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
  // Gaussian bumps (negative height: hollows): centre x, y, height at the centre, radius (sigma).
  std::vector<std::array<double, 4>> bumps;
};

class TerrainHeight {
 public:
  explicit TerrainHeight(const TerrainSpec& spec);
  double operator()(double x, double y) const;

 private:
  TerrainSpec spec_;
  std::array<std::array<double, 3>, 16> waves_;  // direction x, y and phase, per wave
};

// The height of terrainMesh(spec) itself: the triangles' planes, not the function they sample
// (the two differ by up to curvature x cell^2 / 8); the function outside the mesh.
class TerrainSurface {
 public:
  explicit TerrainSurface(const TerrainSpec& spec) : spec_(spec), height_(spec) {}
  double operator()(double x, double y) const;

 private:
  double vertex(int i, int j) const;
  TerrainSpec spec_;
  TerrainHeight height_;
};

// The terrain's mesh in its own frame (for placing one shared terrain by transform).
TriangleMesh terrainMesh(const TerrainSpec& spec, const Surface& surface);

// A solid box (parallelepiped) with its own instance id; returns the id.
std::uint32_t addBox(Scene& scene, const Pose& pose, const Vec3& size, SemanticClass semantic,
                     float reflectivity);


// The frame of a member from `from` to `to`: columns along it, section width, section depth.
// The width lies horizontal (to the left of the member seen from above; along +x for vertical
// members), the depth then points up (+y for members going up); rollDeg turns both about the
// member's axis, right-handed (positive roll turns the width towards the depth).
Mat3 memberAxes(const Vec3& from, const Vec3& to, double rollDeg);

// The roll that puts a member's section width along `width` (projected normal to its axis).
double rollForWidth(const Vec3& from, const Vec3& to, const Vec3& width);

// A member of any profile with its own instance id (returned), its envelope as a solid and a
// Member record (for sensors standing on it). `surface.instance` is ignored.
std::uint32_t addMember(Scene& scene, const Vec3& from, const Vec3& to, const Profile& profile,
                        double rollDeg, Surface surface);

// A joint cube of side `size` at `centre` with the axes `axes`, its own instance id (returned).
std::uint32_t addJoint(Scene& scene, const Vec3& centre, double size, const Mat3& axes, Surface surface);

}  // namespace trellis
