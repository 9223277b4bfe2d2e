#include "trellis/scene/SceneFile.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "trellis/core/Error.hpp"
#include "trellis/core/Yaml.hpp"
#include "trellis/scene/LatticeParts.hpp"
#include "trellis/scene/SceneReading.hpp"
#include "trellis/scene/UrdfMount.hpp"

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
      {"mast", readMast},       {"tower", readMast},                      {"truss_girder", readGirder},
      {"scaffold", readScaffold},
  };
  return types;
}

// yaml-cpp reports a tab in the indentation as an unrelated error ("illegal map value"); when a
// file fails to parse, the first line indented with a tab is named instead.
YAML::Node loadSceneYaml(const std::string& path) {
  try {
    return loadYamlFile(path);
  } catch (const Error&) {
    std::ifstream in(path);
    std::string line;
    for (int number = 1; std::getline(in, line); ++number) {
      const std::size_t text = line.find_first_not_of(" \t");
      const std::size_t tab = line.find('\t');
      if (tab != std::string::npos && (text == std::string::npos || tab < text))
        throw Error(path + ":" + std::to_string(number) +
                    ": the file indents with a tab; YAML forbids tabs in indentation, indent with spaces");
    }
    throw;
  }
}

// YAML merge keys (`<<: *anchor`, `<<: [*a, *b]`): yaml-cpp 0.7 reads `<<` as a plain key, so
// they are expanded here - keys of the map itself win, then earlier sources over later ones.
void expandMergeKeys(YAML::Node node, const std::string& file, int depth = 0) {
  if (depth > 64) throw Error(where(file, node) + ": YAML nested deeper than 64 levels (a merge key that includes itself?)");
  if (node.IsSequence()) {
    for (YAML::Node child : node) expandMergeKeys(child, file, depth + 1);
    return;
  }
  if (!node.IsMap()) return;
  const YAML::Node& constNode = node;
  if (const YAML::Node merge = constNode["<<"]) {
    std::vector<YAML::Node> sources;
    if (merge.IsSequence())
      for (const YAML::Node& item : merge) sources.push_back(item);
    else
      sources.push_back(merge);
    for (YAML::Node source : sources) {
      if (!source.IsMap())
        throw Error(where(file, source) + ": '<<' merges mappings only: write '<<: *name' where '&name' anchors a mapping");
      expandMergeKeys(source, file, depth + 1);
    }
    node.remove("<<");
    for (const YAML::Node& source : sources)
      for (const auto& entry : source)
        if (!constNode[entry.first.Scalar()]) node.force_insert(entry.first, entry.second);
  }
  for (auto entry : node) expandMergeKeys(entry.second, file, depth + 1);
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

// `members: {parts: [1, 3], roles: [leg, brace], objects: [tower]}`: the members a stance may use.
void readStanceMembers(SensorPlacement& p, YamlMap& sensor, const SceneTemplate& scene) {
  const YAML::Node n = sensor.child("members");
  if (!n) return;
  YamlMap members(n, sensor.file(), "'members'");
  members.expectOnly({"parts", "roles", "objects"});
  if (const YAML::Node parts = members.child("parts")) {
    if (!parts.IsSequence() || parts.size() == 0) members.fail(parts, "'parts' must be a list of part ids, e.g. [1, 3]");
    for (const auto& id : parts) {
      const long long v = members.asInteger(id, "parts");
      if (v < 0 || v > 0xFFFFFFFFLL) members.fail(id, "'parts' must be whole numbers >= 0");
      p.parts.push_back(static_cast<std::uint32_t>(v));
    }
  }
  if (const YAML::Node roles = members.child("roles")) {
    if (!roles.IsSequence() || roles.size() == 0) members.fail(roles, "'roles' must be a list of role words, e.g. [leg, brace]");
    std::vector<std::string> words;
    for (const auto& r : partRoles()) words.push_back(r.word);
    for (const auto& word : roles) {
      const std::string w = word.IsScalar() ? word.Scalar() : "";
      const auto found = std::find_if(partRoles().begin(), partRoles().end(), [&](const PartRole& r) { return w == r.word; });
      if (found == partRoles().end()) failUnknown(members, word, "role", w, words);
      p.parts.push_back(found->part);
    }
  }
  if (const YAML::Node objects = members.child("objects")) {
    if (!objects.IsSequence() || objects.size() == 0)
      members.fail(objects, "'objects' must be a list of object names, e.g. [tower]");
    std::vector<std::string> names;
    for (const auto& o : scene.objects)
      if (!o->name.empty()) names.push_back(o->name);
    for (const auto& name : objects) {
      const std::string w = name.IsScalar() ? name.Scalar() : "";
      std::size_t i = 0;
      while (i < scene.objects.size() && scene.objects[i]->name != w) ++i;
      if (i == scene.objects.size()) {
        if (names.empty()) members.fail(name, "no object is named '" + w + "'; give the object 'name: " + w + "'");
        failUnknown(members, name, "object name", w, names);
      }
      p.owners.push_back(static_cast<std::uint32_t>(i + 1));
    }
  }
  if (!members.has("parts") && !members.has("roles") && !members.has("objects"))
    members.fail(n, "'members' needs 'parts', 'roles' or 'objects'");
  members.finish();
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
    sensor.expectOnly({"placement", "mount_height", "jitter", "end_margin", "clearance", "urdf", "members",
                       "orientation"});
    p.mode = PlacementMode::kOnStructure;
    readStanceMembers(p, sensor, scene);
    if (const YAML::Node o = sensor.child("orientation")) {
      const std::string word = o.IsScalar() ? o.Scalar() : "";
      if (word == "face_normal") p.orientation = StanceOrientation::kFaceNormal;
      else if (word == "upright") p.orientation = StanceOrientation::kUpright;
      else if (word == "uniform") p.orientation = StanceOrientation::kUniform;
      else failUnknown(sensor, o, "orientation", word, {"face_normal", "upright", "uniform"});
    }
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
  YAML::Node root = loadSceneYaml(path);
  expandMergeKeys(root, path);
  YamlMap top(root, path, "the scene file");
  top.expectOnly({"name", "ground", "objects", "sensor"});
  ReadContext context{path, std::filesystem::path(path).parent_path().string(), top.has("ground")};
  SceneTemplate scene;
  scene.file = path;
  context.inputFiles = &scene.inputFiles;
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
      for (const YAML::Node& listed : objects) {
        // `ambiguous` goes with any object type, so it is taken off the node before the type's
        // reader checks its keys (a const lookup: operator[] on a non-const node would add it).
        YAML::Node objectNode = listed;
        bool ambiguous = false;
        if (const YAML::Node flag = static_cast<const YAML::Node&>(objectNode)["ambiguous"]) {
          if (!flag.IsScalar() || !YAML::convert<bool>::decode(flag, ambiguous))
            YamlMap(objectNode, path, "an object").fail(flag, "'ambiguous' must be true or false");
          objectNode.remove("ambiguous");
        }
        YamlMap object(objectNode, path, "an object");
        const std::string type = object.requireText("type");
        ObjectReader reader = nullptr;
        for (const auto& t : objectTypes())
          if (type == t.name) reader = t.read;
        if (!reader) failUnknown(object, object.child("type"), "object type", type, names);
        const YAML::Node nameNode = object.child("name");
        auto parsed = reader(object, context);
        parsed->label = "objects[" + std::to_string(index++) + "]";
        parsed->ambiguous = ambiguous;
        if (nameNode) {
          if (!nameNode.IsScalar() || nameNode.Scalar().empty()) object.fail(nameNode, "'name' must be a word");
          parsed->name = nameNode.Scalar();
          for (const auto& other : scene.objects)
            if (other->name == parsed->name)
              object.fail(nameNode, "two objects are named '" + parsed->name + "'; names must differ");
        }
        // Named objects are drawn before the objects placed around them or kept out of them.
        for (const auto& [name, at] : parsed->references) {
          // (C++17 lambdas cannot capture a structured binding; clang refuses it.)
          const std::string& named = name;
          const auto earlier = std::find_if(scene.objects.begin(), scene.objects.end(),
                                            [&](const auto& o) { return o->name == named; });
          if (earlier == scene.objects.end())
            throw Error(at + ": no object above this one is named '" + name + "'; name it (name: " + name +
                        ") and list it before the objects that refer to it");
          if ((*earlier)->afterSensor() && !parsed->afterSensor())
            throw Error(at + ": '" + name + "' is drawn after the sensor (sensor_clearance) and this object before it; "
                        "drop its sensor_clearance or give this object one");
        }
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
  std::sort(scene.inputFiles.begin(), scene.inputFiles.end());
  scene.inputFiles.erase(std::unique(scene.inputFiles.begin(), scene.inputFiles.end()), scene.inputFiles.end());
  return scene;
}

Scene loadSceneFile(const std::string& path) {
  const SceneTemplate scene = loadSceneTemplate(path);
  return scene.draw(0, 0, false, false).scene;
}

}  // namespace trellis
