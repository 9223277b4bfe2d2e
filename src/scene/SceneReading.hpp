#pragma once
// Pieces every object reader of a scene file shares: labels, materials, poses and profiles, each
// read with "FILE:LINE: what is wrong (the fix)" errors.
#include <memory>
#include <string>
#include <vector>

#include "trellis/core/Yaml.hpp"
#include "trellis/scene/Param.hpp"
#include "trellis/scene/Profiles.hpp"
#include "trellis/scene/SceneTemplate.hpp"

namespace trellis {

struct ReadContext {
  std::string file;  // the scene file, for messages
  std::string dir;   // its folder: relative mesh and URDF paths start here
  bool hasGround = false;  // the file has a 'ground' (drawn first, so objects may stand on it)
  // Where the other files the scene reads are recorded (meshes, URDFs): a dataset made from it
  // counts them by their contents, as it counts the scene file's text.
  std::vector<std::string>* inputFiles = nullptr;
  // A path as written in the file, resolved against the scene's folder.
  std::string resolve(const std::string& path) const;
  // Records `path` (as resolved) as one of the scene's input files.
  void reads(const std::string& path) const;
};

// Extrinsic x-y-z (roll, then pitch, then yaw) in degrees, as URDF's rpy.
Mat3 rotationFromDegrees(const Vec3& rollPitchYawDeg);

SemanticClass readClass(YamlMap& map, SemanticClass fallback);
float readReflectivity(YamlMap& map, double fallback);
std::uint32_t readPart(YamlMap& map, std::uint32_t fallback);

// position [x, y, z] and rotation_deg [roll, pitch, yaw], each number possibly a distribution;
// or `rotation: uniform` for a rotation uniform on SO(3).
struct PoseParam {
  Vec3Param position = Vec3Param::fixed(Vec3::Zero());
  Vec3Param rpyDeg = Vec3Param::fixed(Vec3::Zero());
  bool uniform = false;
  bool random() const { return uniform || position.random() || rpyDeg.random(); }
  Pose draw(Drawer& drawer) const;
};
PoseParam readPose(YamlMap& map, const std::string& rotationDefault = "rpy");

// How an object meets the ground, per cloud (`on_ground`).
enum class GroundRule {
  kNone,    // as placed
  kOrigin,  // the frame origin's z is measured from the ground under it
  kRest,    // lowered or raised until its lowest vertex is `position z` above the ground
};
// on_ground: false, true, origin or rest; `trueMeans` is what `true` says for this object type;
// `legacy`: the type had on_ground before (trees, meshes), whose `true` never needed a ground.
GroundRule readGroundRule(YamlMap& map, const ReadContext& context, GroundRule trueMeans, GroundRule fallback,
                          bool legacy = false);

// `profile: {type: l_angle, size: [w, d], thickness: t, segments: n}` or just `profile: i_beam`
// (then size comes from `section` or `fallback`).
Profile readProfile(YamlMap& map, const YAML::Node& n, const Profile& fallback);

// An error for an unknown word, with the nearest valid one suggested.
[[noreturn]] void failUnknown(const YamlMap& map, const YAML::Node& at, const std::string& what,
                              const std::string& word, const std::vector<std::string>& valid);

// Object readers, one per `type:`; each checks its keys and returns the template.
using ObjectReader = std::unique_ptr<ObjectTemplate> (*)(YamlMap&, const ReadContext&);
std::unique_ptr<ObjectTemplate> readBoxObject(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readParallelepipeds(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readLattice(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readTruss(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readMast(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readGirder(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readScaffold(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readTrees(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readMeshObject(YamlMap& map, const ReadContext& context);
std::unique_ptr<ObjectTemplate> readGround(YamlMap& map, const ReadContext& context);

}  // namespace trellis
