#include "trellis/scene/Builders.hpp"

#include <cmath>

#include "trellis/core/Error.hpp"
#include "trellis/core/Rng.hpp"

namespace trellis {

TriangleMesh boxMesh(const Pose& pose, const Vec3& size, const Surface& surface) {
  TriangleMesh mesh;
  mesh.surface = surface;
  const Vec3 half = 0.5 * size;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner((i & 1 ? 1 : -1) * half.x(), (i & 2 ? 1 : -1) * half.y(),
                      (i & 4 ? 1 : -1) * half.z());
    mesh.vertices.push_back((pose * corner).cast<float>());
  }
  // Two triangles per face, wound counter-clockwise seen from outside.
  mesh.triangles = {{0, 2, 3}, {0, 3, 1}, {4, 5, 7}, {4, 7, 6}, {0, 1, 5}, {0, 5, 4},
                    {2, 6, 7}, {2, 7, 3}, {0, 4, 6}, {0, 6, 2}, {1, 3, 7}, {1, 7, 5}};
  return mesh;
}

void addGroundPlane(Scene& scene, const Eigen::Vector2d& size, double z, float reflectivity) {
  TriangleMesh mesh;
  mesh.surface = {SemanticClass::kGround, scene.nextInstance++, reflectivity};
  // 10 m tiles keep every triangle small relative to the scene, which keeps hit distances exact
  // in float even far from the origin.
  const int nx = std::max(1, static_cast<int>(std::ceil(size.x() / 10.0)));
  const int ny = std::max(1, static_cast<int>(std::ceil(size.y() / 10.0)));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i)
      mesh.vertices.emplace_back(static_cast<float>(-0.5 * size.x() + size.x() * i / nx),
                                 static_cast<float>(-0.5 * size.y() + size.y() * j / ny),
                                 static_cast<float>(z));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i;
      mesh.triangles.emplace_back(a, a + 1, a + nx + 2);
      mesh.triangles.emplace_back(a, a + nx + 2, a + nx + 1);
    }
  scene.meshes.push_back(std::move(mesh));
  scene.groundHeight = [z](double, double) { return z; };
}

TerrainHeight::TerrainHeight(const TerrainSpec& spec) : spec_(spec) {
  CounterRng rng(spec.seed, 0, RngPurpose::kSceneDraw);
  for (auto& w : waves_) {
    const double angle = rng.uniform(0, 2 * M_PI);
    w = {std::cos(angle), std::sin(angle), rng.uniform(0, 2 * M_PI)};
  }
}

double TerrainHeight::operator()(double x, double y) const {
  // Octaves of directional sine waves, each half the wavelength and amplitude of the last:
  // smooth, seeded and cheap, enough for rolling terrain.
  double height = spec_.baseZ + spec_.slope.x() * x + spec_.slope.y() * y;
  double amplitude = spec_.amplitude, wavenumber = 2 * M_PI / spec_.wavelength;
  for (int octave = 0; octave < spec_.octaves; ++octave) {
    for (int k = 0; k < 2; ++k) {
      const auto& w = waves_[static_cast<std::size_t>(2 * octave + k) % waves_.size()];
      height += 0.5 * amplitude * std::sin(wavenumber * (w[0] * x + w[1] * y) + w[2]);
    }
    amplitude *= 0.5;
    wavenumber *= 2;
  }
  for (const auto& [bx, by, h, radius] : spec_.bumps) {
    const double r2 = (x - bx) * (x - bx) + (y - by) * (y - by);
    if (r2 < 25 * radius * radius) height += h * std::exp(-0.5 * r2 / (radius * radius));
  }
  return height;
}

double TerrainSurface::vertex(int i, int j) const {
  // As terrainMesh places its vertices, float heights included.
  const double x = spec_.size.x() * (static_cast<double>(i) / spec_.cells.x() - 0.5);
  const double y = spec_.size.y() * (static_cast<double>(j) / spec_.cells.y() - 0.5);
  return static_cast<float>(height_(x, y));
}

double TerrainSurface::operator()(double x, double y) const {
  const int nx = spec_.cells.x(), ny = spec_.cells.y();
  const double fx = (x / spec_.size.x() + 0.5) * nx, fy = (y / spec_.size.y() + 0.5) * ny;
  if (fx < 0 || fy < 0 || fx > nx || fy > ny) return height_(x, y);
  const int i = std::min(nx - 1, static_cast<int>(fx)), j = std::min(ny - 1, static_cast<int>(fy));
  const double u = fx - i, v = fy - j;
  // Each quad is split along its (i, j) - (i + 1, j + 1) diagonal, as terrainMesh does.
  const double z00 = vertex(i, j), z11 = vertex(i + 1, j + 1);
  if (u >= v) return z00 + u * (vertex(i + 1, j) - z00) + v * (z11 - vertex(i + 1, j));
  return z00 + v * (vertex(i, j + 1) - z00) + u * (z11 - vertex(i, j + 1));
}

TriangleMesh terrainMesh(const TerrainSpec& spec, const Surface& surface) {
  const TerrainHeight height(spec);
  TriangleMesh mesh;
  mesh.surface = surface;
  const int nx = spec.cells.x(), ny = spec.cells.y();
  mesh.vertices.reserve(static_cast<std::size_t>((nx + 1) * (ny + 1)));
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = spec.size.x() * (static_cast<double>(i) / nx - 0.5);
      const double y = spec.size.y() * (static_cast<double>(j) / ny - 0.5);
      mesh.vertices.emplace_back(static_cast<float>(x), static_cast<float>(y),
                                 static_cast<float>(height(x, y)));
    }
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      const int a = j * (nx + 1) + i;
      mesh.triangles.emplace_back(a, a + 1, a + nx + 2);
      mesh.triangles.emplace_back(a, a + nx + 2, a + nx + 1);
    }
  return mesh;
}

std::uint32_t addBox(Scene& scene, const Pose& pose, const Vec3& size, SemanticClass semantic,
                     float reflectivity) {
  const std::uint32_t id = scene.nextInstance++;
  scene.meshes.push_back(boxMesh(pose, size, {semantic, id, reflectivity}));
  scene.solids.push_back({pose, 0.5 * size});
  return id;
}

Mat3 memberAxes(const Vec3& from, const Vec3& to, double rollDeg) {
  const Vec3 along = (to - from).normalized();
  // Horizontal members keep their width horizontal; vertical ones keep it along x.
  Vec3 across = std::abs(along.z()) > 0.999 ? Vec3(Vec3::UnitX() - along.x() * along)
                                            : Vec3(Vec3::UnitZ().cross(along));
  across.normalize();
  Mat3 axes;
  axes.col(0) = along;
  axes.col(1) = across;
  axes.col(2) = along.cross(across);
  return axes * Eigen::AngleAxisd(rollDeg * M_PI / 180.0, Vec3::UnitX()).matrix();
}

double rollForWidth(const Vec3& from, const Vec3& to, const Vec3& width) {
  const Mat3 base = memberAxes(from, to, 0);
  return std::atan2(width.dot(base.col(2)), width.dot(base.col(1))) * 180.0 / M_PI;
}

std::uint32_t addMember(Scene& scene, const Vec3& from, const Vec3& to, const Profile& profile,
                        double rollDeg, Surface surface) {
  const double length = (to - from).norm();
  if (!(length > 0)) throw Error("a lattice member has the same start and end point");
  Pose frame = Pose::Identity();
  frame.linear() = memberAxes(from, to, rollDeg);
  frame.translation() = from;
  surface.instance = scene.nextInstance++;
  scene.meshes.push_back(profileMesh(profile, length, frame, surface));
  Pose centre = frame;
  centre.translation() = 0.5 * (from + to);
  const Vec3 half(0.5 * length, 0.5 * profile.width, 0.5 * profile.depth);
  scene.solids.push_back({centre, half});
  Member member;
  member.from = from;
  member.axes = frame.linear();
  member.length = length;
  member.halfSection = {half.y(), half.z()};
  member.instance = surface.instance;
  member.part = surface.part;
  scene.members.push_back(member);
  return surface.instance;
}

std::uint32_t addJoint(Scene& scene, const Vec3& centre, double size, const Mat3& axes, Surface surface) {
  Pose pose = Pose::Identity();
  pose.linear() = axes;
  pose.translation() = centre;
  surface.instance = scene.nextInstance++;
  scene.meshes.push_back(boxMesh(pose, Vec3::Constant(size), surface));
  scene.solids.push_back({pose, Vec3::Constant(0.5 * size)});
  return surface.instance;
}

}  // namespace trellis
