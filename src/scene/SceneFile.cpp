#include "scene/SceneFile.hpp"

#include <cmath>

#include "core/Error.hpp"
#include "core/Yaml.hpp"
#include "scene/Builders.hpp"

namespace trellis {

namespace {

const std::vector<std::string> kObjectTypes = {"box", "lattice"};

Mat3 rotationFromDegrees(const Vec3& rollPitchYawDeg) {
  const Vec3 r = rollPitchYawDeg * M_PI / 180.0;
  // Extrinsic x-y-z (roll, then pitch, then yaw), as URDF's rpy.
  return (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(r.x(), Vec3::UnitX()))
      .matrix();
}

Pose readPlacement(YamlMap& map) {
  Pose pose = Pose::Identity();
  pose.translation() = map.vec3("position", Vec3::Zero());
  pose.linear() = rotationFromDegrees(map.vec3("rotation_deg", Vec3::Zero()));
  return pose;
}

SemanticClass readClass(YamlMap& map, SemanticClass fallback) {
  const YAML::Node n = map.child("class");
  if (!n) return fallback;
  SemanticClass semantic;
  const std::string name = n.IsScalar() ? n.Scalar() : "";
  if (!parseClassName(name.c_str(), semantic) || semantic == SemanticClass::kNone) {
    const std::vector<std::string> names = {"ground", "structure", "parallelepiped", "tree",
                                            "robot", "other"};
    const std::string suggestion = nearestName(name, names);
    map.fail(n, "unknown class '" + name + "'" +
                    (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                    "; classes are ground, structure, parallelepiped, tree, robot, other");
  }
  return semantic;
}

float readReflectivity(YamlMap& map, double fallback) {
  const YAML::Node n = map.child("reflectivity");
  const double value = n ? map.asNumber(n, "reflectivity") : fallback;
  if (value < 0 || value > 1) map.fail(n, "'reflectivity' must be within 0..1");
  return static_cast<float>(value);
}

Vec3 readPositiveSize(YamlMap& map, const std::string& key) {
  const YAML::Node n = map.requireChild(key);
  const Vec3 size = map.asVec3(n, key);
  if (size.minCoeff() <= 0) map.fail(n, "'" + key + "' must be positive in every axis");
  return size;
}

Eigen::Vector2d readSection(YamlMap& map, const YAML::Node& n) {
  const std::vector<double> v = map.asNumbers(n, "section");
  if (v.size() != 2 || v[0] <= 0 || v[1] <= 0)
    map.fail(n, "'section' must be [width, depth] in metres, both positive");
  return {v[0], v[1]};
}

void readGround(Scene& scene, YamlMap& ground) {
  const std::string type = ground.text("type", "plane");
  const std::vector<double> size = ground.numbers("size", {100.0, 100.0});
  if (size.size() != 2 || size[0] <= 0 || size[1] <= 0)
    ground.fail(ground.child("size"), "'size' must be [x, y] in metres, both positive");
  const double z = ground.number("z", 0.0);
  const float reflectivity = readReflectivity(ground, 0.2);
  if (type == "plane") {
    addGroundPlane(scene, {size[0], size[1]}, z, reflectivity);
  } else if (type == "terrain") {
    TerrainSpec spec;
    spec.size = {size[0], size[1]};
    spec.baseZ = z;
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
    addTerrain(scene, spec, reflectivity);
  } else {
    ground.fail(ground.child("type"), "ground type '" + type + "' is unknown; use plane or terrain");
  }
  ground.finish();
}

void readBox(Scene& scene, YamlMap& box) {
  const Pose pose = readPlacement(box);
  const Vec3 size = readPositiveSize(box, "size");
  addBox(scene, pose, size, readClass(box, SemanticClass::kParallelepiped),
         readReflectivity(box, 0.5));
  box.finish({"type"});
}

void readLattice(Scene& scene, YamlMap& lattice) {
  const Pose pose = readPlacement(lattice);
  const SemanticClass semantic = readClass(lattice, SemanticClass::kStructure);
  const float reflectivity = readReflectivity(lattice, 0.45);
  const YAML::Node sectionNode = lattice.child("section");
  const Eigen::Vector2d section = sectionNode ? readSection(lattice, sectionNode) : Eigen::Vector2d(0.2, 0.2);
  const YAML::Node members = lattice.requireChild("members");
  if (!members.IsSequence() || members.size() == 0)
    lattice.fail(members, "'members' must be a non-empty list of {from, to}");
  for (const auto& memberNode : members) {
    YamlMap member(memberNode, lattice.file(), "a lattice member");
    member.expectOnly({"from", "to", "section", "roll_deg"});
    const Vec3 from = pose * member.requireVec3("from");
    const Vec3 to = pose * member.requireVec3("to");
    if ((to - from).norm() < 1e-6) member.fail("a member's 'from' and 'to' must differ");
    const YAML::Node own = member.child("section");
    addBoxMember(scene, from, to, own ? readSection(member, own) : section,
                 member.number("roll_deg", 0.0), semantic, reflectivity);
    member.finish();
  }
  lattice.finish({"type"});
}

void readSensorPlacement(Scene& scene, YamlMap& sensor) {
  SensorPlacement& p = scene.placement;
  const YAML::Node regionNode = sensor.requireChild("region");
  YamlMap region(regionNode, sensor.file(), "'region'");
  p.regionMin = region.requireVec3("min");
  p.regionMax = region.requireVec3("max");
  if ((p.regionMax - p.regionMin).minCoeff() < 0)
    region.fail(regionNode, "region 'max' must be >= 'min' in every axis");
  region.finish();
  const YAML::Node rotation = sensor.child("rotation");
  const std::string mode = rotation ? rotation.Scalar() : "uniform";
  if (mode == "uniform") {
    p.rotation = SensorRotation::kUniform;
  } else if (mode == "upright") {
    p.rotation = SensorRotation::kUpright;
  } else if (mode == "fixed") {
    p.rotation = SensorRotation::kFixed;
    p.fixedRotation = rotationFromDegrees(sensor.vec3("rotation_deg", Vec3::Zero()));
  } else {
    sensor.fail(rotation, "'rotation' must be uniform, upright or fixed, not '" + mode + "'");
  }
  p.clearance = sensor.number("clearance", 0.1);
  if (p.clearance < 0) sensor.fail(sensor.child("clearance"), "'clearance' must be >= 0");
  sensor.finish({"rotation_deg"});
}

}  // namespace

Scene loadSceneFile(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  YamlMap top(root, path, "the scene file");
  top.expectOnly({"name", "ground", "objects", "sensor"});
  Scene scene;
  scene.name = top.text("name", path);
  try {
    if (const YAML::Node n = top.child("ground")) {
      YamlMap ground(n, path, "'ground'");
      readGround(scene, ground);
    }
    if (const YAML::Node objects = top.child("objects")) {
      if (!objects.IsSequence()) top.fail(objects, "'objects' must be a list");
      for (const auto& objectNode : objects) {
        YamlMap object(objectNode, path, "an object");
        const std::string type = object.requireText("type");
        if (type == "box") {
          readBox(scene, object);
        } else if (type == "lattice") {
          readLattice(scene, object);
        } else {
          const std::string suggestion = nearestName(type, kObjectTypes);
          object.fail(object.child("type"),
                      "unknown object type '" + type + "'" +
                          (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                          "; types are box, lattice");
        }
      }
    }
    YamlMap sensor(top.requireChild("sensor"), path, "'sensor'");
    readSensorPlacement(scene, sensor);
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  top.finish();
  if (scene.meshes.empty()) top.fail("the scene has no ground and no objects");
  return scene;
}

}  // namespace trellis
