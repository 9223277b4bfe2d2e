// The ground: a flat plane, a heightfield terrain, or any mesh file; terrain and mesh are built
// once and re-posed per draw (shift and yaw) as one shared mesh, so a fresh draw never rebuilds
// their BVH.
#include <cmath>
#include <functional>

#include "trellis/core/Error.hpp"
#include "trellis/scene/Builders.hpp"
#include "trellis/scene/HeightGrid.hpp"
#include "trellis/scene/MeshFile.hpp"
#include "trellis/scene/SceneReading.hpp"

namespace trellis {

namespace {

class GroundObject : public ObjectTemplate {
 public:
  bool terrain = false;  // terrain or mesh: a shared, re-posable mesh
  Eigen::Vector2d size{100.0, 100.0};
  double z = 0;
  float reflectivity = 0.2f;
  TerrainSpec spec;
  std::shared_ptr<const MeshGroup> mesh;  // the terrain, in its own frame
  std::function<double(double, double)> localHeight;  // its height, in its own frame
  std::function<double(double, double)> localSurface;  // the mesh's own height, in its own frame
  Vec3Param offset = Vec3Param::fixed(Vec3::Zero());
  Param yawDeg = Param::fixed(0);

  bool random() const override { return offset.random() || yawDeg.random(); }

  void draw(Scene& scene, Drawer& drawer, const DrawState&) const override {
    if (!terrain) {
      addGroundPlane(scene, size, z, reflectivity);
      return;
    }
    const Vec3 shift = drawer(offset, "offset");
    const double yaw = drawer(yawDeg, "yaw_deg") * M_PI / 180.0;
    Eigen::Affine3d transform = Eigen::Affine3d::Identity();
    transform.translate(shift).rotate(Eigen::AngleAxisd(yaw, Vec3::UnitZ()));
    scene.placed.push_back({mesh, transform, scene.nextInstance++});
    const Eigen::Affine3d inverse = transform.inverse();
    // Shift and yaw only, so the height under (x, y) is the terrain's at the un-posed point.
    scene.groundHeight = [height = localHeight, inverse, dz = shift.z()](double x, double y) {
      const Vec3 local = inverse * Vec3(x, y, 0);
      return height(local.x(), local.y()) + dz;
    };
    scene.surfaceHeight = [height = localSurface, inverse, dz = shift.z()](double x, double y) {
      const Vec3 local = inverse * Vec3(x, y, 0);
      return height(local.x(), local.y()) + dz;
    };
  }
};

}  // namespace

std::unique_ptr<ObjectTemplate> readGround(YamlMap& ground, const ReadContext& context) {
  auto g = std::make_unique<GroundObject>();
  g->label = "ground";
  const YAML::Node typeNode = ground.child("type");
  const std::string type = ground.text("type", "plane");
  if (type != "plane" && type != "terrain" && type != "mesh")
    failUnknown(ground, typeNode, "ground type", type, {"plane", "terrain", "mesh"});
  g->terrain = type != "plane";
  if (type == "mesh") {
    ground.expectOnly({"type", "file", "scale", "resolution", "reflectivity", "offset", "yaw_deg"});
    const YAML::Node fileNode = ground.requireChild("file");
    const float reflectivity = readReflectivity(ground, 0.2);
    const double scale = ground.number("scale", 1.0);
    if (scale <= 0) ground.fail(ground.child("scale"), "'scale' must be > 0");
    const double resolution = ground.number("resolution", 0.25);
    if (resolution <= 0) ground.fail(ground.child("resolution"), "'resolution' must be > 0 metres");
    try {
      const std::string path = context.resolve(fileNode.Scalar());
      context.reads(path);
      auto group = std::make_shared<MeshGroup>(*loadMeshFile(path, {SemanticClass::kGround, 0, reflectivity, 0}));
      for (auto& m : group->meshes)
        for (auto& v : m.vertices) v *= static_cast<float>(scale);
      const auto grid = std::make_shared<const HeightGrid>(*group, resolution);
      g->localHeight = [grid](double x, double y) { return (*grid)(x, y); };
      g->localSurface = [grid](double x, double y) { return grid->interpolated(x, y); };
      g->mesh = group;
    } catch (const Error& e) {
      ground.fail(fileNode, std::string(e.what()) + "; paths are relative to the scene file's folder");
    }
    g->offset = vec3Param(ground, "offset", Vec3::Zero());
    g->yawDeg = param(ground, "yaw_deg", 0.0);
    ground.finish();
    return g;
  }
  if (g->terrain)
    ground.expectOnly({"type", "size", "z", "reflectivity", "cells", "slope", "amplitude", "wavelength",
                       "octaves", "seed", "offset", "yaw_deg", "bumps"});
  else
    ground.expectOnly({"type", "size", "z", "reflectivity"});
  const std::vector<double> size = ground.numbers("size", {100.0, 100.0});
  if (size.size() != 2 || size[0] <= 0 || size[1] <= 0)
    ground.fail(ground.child("size"), "'size' must be [x, y] in metres, both positive");
  g->size = {size[0], size[1]};
  g->z = ground.number("z", 0.0);
  g->reflectivity = readReflectivity(ground, 0.2);
  if (g->terrain) {
    TerrainSpec& spec = g->spec;
    spec.size = g->size;
    spec.baseZ = g->z;
    const std::vector<double> cells = ground.numbers("cells", {100, 100});
    if (cells.size() != 2 || cells[0] < 1 || cells[1] < 1 || cells[0] * cells[1] > 2.5e7 ||
        cells[0] != std::floor(cells[0]) || cells[1] != std::floor(cells[1]))
      ground.fail(ground.child("cells"), "'cells' must be [nx, ny], whole numbers >= 1, at most 25M cells");
    spec.cells = {static_cast<int>(cells[0]), static_cast<int>(cells[1])};
    const std::vector<double> slope = ground.numbers("slope", {0.0, 0.0});
    if (slope.size() != 2) ground.fail(ground.child("slope"), "'slope' must be [dz/dx, dz/dy]");
    spec.slope = {slope[0], slope[1]};
    spec.amplitude = ground.number("amplitude", spec.amplitude);
    spec.wavelength = ground.number("wavelength", spec.wavelength);
    if (spec.amplitude < 0 || spec.wavelength <= 0)
      ground.fail("terrain needs amplitude >= 0 and wavelength > 0");
    spec.octaves = static_cast<int>(ground.integer("octaves", spec.octaves));
    if (spec.octaves < 0 || spec.octaves > 8) ground.fail(ground.child("octaves"), "'octaves' must be 0..8");
    spec.seed = static_cast<std::uint64_t>(ground.integer("seed", 0));
    if (const YAML::Node bumps = ground.child("bumps")) {
      if (!bumps.IsSequence()) ground.fail(bumps, "'bumps' must be a list of {at: [x, y], height: h, radius: r}");
      for (const auto& b : bumps) {
        YamlMap bump(b, ground.file(), "a bump");
        bump.expectOnly({"at", "height", "radius"});
        const YAML::Node at = bump.requireChild("at");
        const std::vector<double> xy = bump.asNumbers(at, "at");
        if (xy.size() != 2) bump.fail(at, "'at' must be [x, y]");
        const double height = bump.requireNumber("height");
        const double radius = bump.requireNumber("radius");
        if (radius <= 0) bump.fail(bump.child("radius"), "'radius' must be > 0 metres");
        spec.bumps.push_back({xy[0], xy[1], height, radius});
        bump.finish();
      }
    }
    g->offset = vec3Param(ground, "offset", Vec3::Zero());
    g->yawDeg = param(ground, "yaw_deg", 0.0);
    auto group = std::make_shared<MeshGroup>();
    group->name = "terrain";
    group->meshes.push_back(terrainMesh(spec, {SemanticClass::kGround, 0, g->reflectivity, 0}));
    g->mesh = group;
    g->localHeight = TerrainHeight(spec);
    g->localSurface = TerrainSurface(spec);
  }
  ground.finish();
  return g;
}

}  // namespace trellis
