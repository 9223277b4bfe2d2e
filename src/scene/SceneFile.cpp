#include "scene/SceneFile.hpp"

#include <filesystem>

#include "core/Error.hpp"
#include "core/Yaml.hpp"
#include "scene/SceneReading.hpp"
#include "scene/UrdfMount.hpp"

namespace trellis {

namespace {

struct ObjectType {
  const char* name;
  ObjectReader read;
};

const std::vector<ObjectType>& objectTypes() {
  static const std::vector<ObjectType> types = {
      {"box", readBoxObject},   {"parallelepipeds", readParallelepipeds}, {"lattice", readLattice},
      {"truss", readTruss},     {"trees", readTrees},                     {"mesh", readMeshObject},
  };
  return types;
}

void readRegion(SensorPlacement& p, YamlMap& sensor) {
  const YAML::Node regionNode = sensor.requireChild("region");
  YamlMap region(regionNode, sensor.file(), "'region'");
  p.regionMin = region.requireVec3("min");
  p.regionMax = region.requireVec3("max");
  if ((p.regionMax - p.regionMin).minCoeff() < 0)
    region.fail(regionNode, "region 'max' must be >= 'min' in every axis");
  region.finish();
}

void readSensorPlacement(SceneTemplate& scene, YamlMap& sensor, const ReadContext& context) {
  SensorPlacement& p = scene.placement;
  const YAML::Node modeNode = sensor.child("placement");
  const std::string mode = sensor.text("placement", "free");
  if (mode == "free") {
    sensor.expectOnly({"placement", "region", "above_ground", "rotation", "rotation_deg", "max_tilt_deg",
                       "clearance", "urdf"});
    p.mode = PlacementMode::kFree;
    readRegion(p, sensor);
    p.aboveGround = sensor.boolean("above_ground", false);
  } else if (mode == "on_structure") {
    sensor.expectOnly({"placement", "mount_height", "jitter", "end_margin", "clearance", "urdf"});
    p.mode = PlacementMode::kOnStructure;
    p.mountHeight = sensor.number("mount_height", p.mountHeight);
    if (p.mountHeight < 0) sensor.fail(sensor.child("mount_height"), "'mount_height' must be >= 0 metres");
    p.jitter = sensor.number("jitter", 0.0);
    if (p.jitter < 0) sensor.fail(sensor.child("jitter"), "'jitter' must be >= 0 metres");
    p.endMargin = sensor.number("end_margin", p.endMargin);
    if (p.endMargin < 0 || p.endMargin >= 0.5)
      sensor.fail(sensor.child("end_margin"), "'end_margin' must be a fraction of the member's length in [0, 0.5)");
  } else {
    failUnknown(sensor, modeNode, "placement", mode, {"free", "on_structure"});
  }
  if (mode == "free") {
    const YAML::Node rotation = sensor.child("rotation");
    const std::string r = rotation ? rotation.Scalar() : "uniform";
    if (r == "uniform") {
      p.rotation = SensorRotation::kUniform;
    } else if (r == "upright") {
      p.rotation = SensorRotation::kUpright;
    } else if (r == "fixed") {
      p.rotation = SensorRotation::kFixed;
      p.fixedRotation = rotationFromDegrees(sensor.vec3("rotation_deg", Vec3::Zero()));
    } else if (r == "tilted") {
      p.rotation = SensorRotation::kTilted;
      p.maxTiltDeg = sensor.number("max_tilt_deg", 10.0);
      if (p.maxTiltDeg < 0 || p.maxTiltDeg > 180)
        sensor.fail(sensor.child("max_tilt_deg"), "'max_tilt_deg' must be within 0..180");
    } else {
      sensor.fail(rotation, "'rotation' must be uniform, upright, tilted or fixed, not '" + r + "'");
    }
    if (sensor.has("rotation_deg") && r != "fixed")
      sensor.fail(sensor.child("rotation_deg"), "'rotation_deg' needs 'rotation: fixed'");
    if (sensor.has("max_tilt_deg") && r != "tilted")
      sensor.fail(sensor.child("max_tilt_deg"), "'max_tilt_deg' needs 'rotation: tilted'");
  }
  p.clearance = sensor.number("clearance", 0.1);
  if (p.clearance < 0) sensor.fail(sensor.child("clearance"), "'clearance' must be >= 0");
  if (const YAML::Node urdf = sensor.child("urdf")) scene.mount = readUrdfMount(sensor, urdf, context);
  sensor.finish();
}

}  // namespace

SceneTemplate loadSceneTemplate(const std::string& path) {
  const YAML::Node root = loadYamlFile(path);
  YamlMap top(root, path, "the scene file");
  top.expectOnly({"name", "ground", "objects", "sensor"});
  ReadContext context{path, std::filesystem::path(path).parent_path().string()};
  SceneTemplate scene;
  scene.file = path;
  scene.name = top.text("name", path);
  try {
    if (const YAML::Node n = top.child("ground")) {
      YamlMap ground(n, path, "'ground'");
      scene.objects.push_back(readGround(ground, context));
    }
    if (const YAML::Node objects = top.child("objects")) {
      if (!objects.IsSequence()) top.fail(objects, "'objects' must be a list");
      std::vector<std::string> names;
      for (const auto& t : objectTypes()) names.push_back(t.name);
      std::size_t index = 0;
      for (const auto& objectNode : objects) {
        YamlMap object(objectNode, path, "an object");
        const std::string type = object.requireText("type");
        ObjectReader reader = nullptr;
        for (const auto& t : objectTypes())
          if (type == t.name) reader = t.read;
        if (!reader) failUnknown(object, object.child("type"), "object type", type, names);
        auto parsed = reader(object, context);
        parsed->label = "objects[" + std::to_string(index++) + "]";
        scene.objects.push_back(std::move(parsed));
      }
    }
    YamlMap sensor(top.requireChild("sensor"), path, "'sensor'");
    readSensorPlacement(scene, sensor, context);
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  top.finish();
  if (scene.objects.empty()) top.fail("the scene has no ground and no objects");
  return scene;
}

Scene loadSceneFile(const std::string& path) {
  const SceneTemplate scene = loadSceneTemplate(path);
  return scene.draw(0, 0, false, false).scene;
}

}  // namespace trellis
