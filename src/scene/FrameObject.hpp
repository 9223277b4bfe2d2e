#pragma once
// Objects made of straight members - lattices, trusses and the parametric families (masts,
// girders, scaffolds): the member list in the object's frame, joint cubes, and how the object
// meets the ground per cloud (resting on it, feet extended down to it).
#include <vector>

#include "trellis/scene/Profiles.hpp"
#include "trellis/scene/SceneReading.hpp"
#include "trellis/scene/SceneTemplate.hpp"

namespace trellis {

struct MemberSpec {
  Vec3 from = Vec3::Zero(), to = Vec3::Zero();  // object frame
  Profile profile;
  double rollDeg = 0;
  std::uint32_t part = 0;                         // 0: by direction (LatticeParts.hpp)
  SemanticClass semantic = SemanticClass::kNone;  // kNone: the object's class
};

struct JointSpec {
  Vec3 centre = Vec3::Zero();  // object frame
  double side = 0;
};

struct FrameGeometry {
  std::vector<MemberSpec> members;
  std::vector<JointSpec> joints;
};

// The member moved by `t` (a rigid motion or a mirror), its section turned with it: a mirrored
// L-angle becomes its mirror image (legs swapped), not a copy pointing the old way.
MemberSpec transformMember(const MemberSpec& m, const Eigen::Affine3d& t);

// A joint cube (side = widest member there) at every point where two or more members end, in
// the order of the points (x, then y, then z) so instance ids never depend on member order.
std::vector<JointSpec> jointsWhereMembersMeet(const std::vector<MemberSpec>& members);

// The lowest gap between any vertex of meshes[first..] and the ground surface under it
// (Scene::surfaceAt; negative: below it).
double lowestClearance(const std::vector<TriangleMesh>& meshes, std::size_t first, const Scene& ground);

// Moves `frame` so the object meets the ground by `rule`: kOrigin adds the ground height under
// the origin; kRest puts its lowest vertex (of meshes[first..]) `position z` above the ground.
class FrameObject : public ObjectTemplate {
 public:
  PoseParam pose;
  Surface surface;
  GroundRule onGround = GroundRule::kNone;
  bool extendFeet = false;  // with onGround: each bottom node's steepest member reaches the ground

  void draw(Scene& scene, Drawer& drawer, const DrawState& state) const override;
  bool random() const override { return pose.random() || shapeRandom(); }

 protected:
  // One draw's members and joints in the object's frame, and the frame (drawn by `pose` at the
  // point in the stream each object type has always drawn it).
  virtual FrameGeometry drawGeometry(Drawer& drawer, Pose& frame) const = 0;
  virtual bool shapeRandom() const { return false; }

 private:
  void build(Scene& scene, const Pose& frame, const FrameGeometry& g) const;
};

// Reads on_ground (and feet, for member objects) of lattices, trusses and families.
void readFrameGround(YamlMap& map, const ReadContext& context, FrameObject& object);

}  // namespace trellis
