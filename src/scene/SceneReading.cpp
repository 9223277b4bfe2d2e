#include "trellis/scene/SceneReading.hpp"

#include <cmath>
#include <filesystem>

#include "trellis/scene/SensorPlacement.hpp"

namespace trellis {

std::string ReadContext::resolve(const std::string& path) const {
  const std::filesystem::path p(path);
  return p.is_absolute() || dir.empty() ? path : (std::filesystem::path(dir) / p).string();
}

void ReadContext::reads(const std::string& path) const {
  if (inputFiles) inputFiles->push_back(path);
}

Mat3 rotationFromDegrees(const Vec3& rollPitchYawDeg) {
  const Vec3 r = rollPitchYawDeg * M_PI / 180.0;
  return (Eigen::AngleAxisd(r.z(), Vec3::UnitZ()) * Eigen::AngleAxisd(r.y(), Vec3::UnitY()) *
          Eigen::AngleAxisd(r.x(), Vec3::UnitX()))
      .matrix();
}

void failUnknown(const YamlMap& map, const YAML::Node& at, const std::string& what,
                 const std::string& word, const std::vector<std::string>& valid) {
  std::string list;
  for (const auto& v : valid) list += (list.empty() ? "" : ", ") + v;
  const std::string suggestion = nearestName(word, valid);
  map.fail(at, "unknown " + what + " '" + word + "'" +
                   (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") + "; " + what +
                   "s are " + list);
}

SemanticClass readClass(YamlMap& map, SemanticClass fallback) {
  const YAML::Node n = map.child("class");
  if (!n) return fallback;
  SemanticClass semantic;
  const std::string name = n.IsScalar() ? n.Scalar() : "";
  if (!parseClassName(name.c_str(), semantic) || semantic == SemanticClass::kNone)
    failUnknown(map, n, "class", name, {"ground", "structure", "parallelepiped", "tree", "robot", "other"});
  return semantic;
}

float readReflectivity(YamlMap& map, double fallback) {
  const YAML::Node n = map.child("reflectivity");
  const double value = n ? map.asNumber(n, "reflectivity") : fallback;
  if (value < 0 || value > 1) map.fail(n, "'reflectivity' must be within 0..1");
  return static_cast<float>(value);
}

std::uint32_t readPart(YamlMap& map, std::uint32_t fallback) {
  const YAML::Node n = map.child("part");
  if (!n) return fallback;
  const long long v = map.asInteger(n, "part");
  if (v < 0 || v > 0xFFFFFFFFLL) map.fail(n, "'part' must be a whole number >= 0");
  return static_cast<std::uint32_t>(v);
}

Pose PoseParam::draw(Drawer& drawer) const {
  Pose pose = Pose::Identity();
  pose.translation() = drawer(position, "position");
  pose.linear() = uniform ? uniformRotation(drawer.rng()) : rotationFromDegrees(drawer(rpyDeg, "rotation_deg"));
  return pose;
}

PoseParam readPose(YamlMap& map, const std::string& rotationDefault) {
  PoseParam p;
  p.position = vec3Param(map, "position", Vec3::Zero());
  p.rpyDeg = vec3Param(map, "rotation_deg", Vec3::Zero());
  const YAML::Node rotation = map.child("rotation");
  const std::string mode = rotation ? (rotation.IsScalar() ? rotation.Scalar() : "")
                                    : (map.has("rotation_deg") ? "rpy" : rotationDefault);
  if (mode == "uniform") {
    p.uniform = true;
    if (map.has("rotation_deg"))
      map.fail(map.child("rotation_deg"), "'rotation_deg' cannot go with 'rotation: uniform'; drop one");
  } else if (mode != "rpy") {
    map.fail(rotation, "'rotation' must be uniform (uniform on SO(3)) or rpy (use rotation_deg)");
  }
  return p;
}

GroundRule readGroundRule(YamlMap& map, const ReadContext& context, GroundRule trueMeans, GroundRule fallback,
                          bool legacy) {
  const YAML::Node n = map.child("on_ground");
  if (!n) return fallback;
  bool flag = false;
  GroundRule rule = GroundRule::kNone;
  if (!n.IsScalar()) map.fail(n, "'on_ground' must be true, false, rest or origin");
  const bool word = !YAML::convert<bool>::decode(n, flag);
  if (!word) rule = flag ? trueMeans : GroundRule::kNone;
  else if (n.Scalar() == "rest") rule = GroundRule::kRest;
  else if (n.Scalar() == "origin") rule = GroundRule::kOrigin;
  else failUnknown(map, n, "on_ground value", n.Scalar(), {"true", "false", "rest", "origin"});
  // Trees and meshes have always skipped `on_ground: true` without a ground; the new words say so.
  if (rule != GroundRule::kNone && (word || !legacy) && !context.hasGround)
    map.fail(n, "'on_ground' needs a 'ground' in the scene; add one or drop 'on_ground'");
  return rule;
}

Profile readProfile(YamlMap& map, const YAML::Node& n, const Profile& fallback) {
  Profile profile = fallback;
  if (n.IsScalar()) {
    if (!parseProfileName(n.Scalar(), profile.kind)) failUnknown(map, n, "profile", n.Scalar(), profileNames());
    return profile;
  }
  YamlMap p(n, map.file(), "'profile'");
  p.expectOnly({"type", "size", "thickness", "segments"});
  const YAML::Node type = p.requireChild("type");
  if (!type.IsScalar() || !parseProfileName(type.Scalar(), profile.kind))
    failUnknown(map, type, "profile", type.IsScalar() ? type.Scalar() : "", profileNames());
  if (const YAML::Node size = p.child("size")) {
    const std::vector<double> v = p.asNumbers(size, "size");
    if (v.size() != 2 || v[0] <= 0 || v[1] <= 0)
      p.fail(size, "'size' must be [width, depth] in metres, both positive");
    profile.width = v[0];
    profile.depth = v[1];
  }
  profile.thickness = p.number("thickness", profile.thickness);
  const double smaller = std::min(profile.width, profile.depth);
  const bool walled = profile.kind == ProfileKind::kHollowBox || profile.kind == ProfileKind::kIBeam ||
                      profile.kind == ProfileKind::kLAngle || profile.kind == ProfileKind::kRoundTube;
  if (walled && (profile.thickness <= 0 || profile.thickness * 2 > smaller + 1e-12))
    p.fail(p.child("thickness") ? p.child("thickness") : n,
           "'thickness' must be > 0 and at most half the smaller side of the section (" +
               std::to_string(smaller / 2) + " m)");
  profile.segments = static_cast<int>(p.integer("segments", profile.segments));
  if (profile.segments < 3 || profile.segments > 256)
    p.fail(p.child("segments"), "'segments' must be 3..256");
  p.finish();
  return profile;
}

}  // namespace trellis
