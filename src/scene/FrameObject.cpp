#include "trellis/scene/FrameObject.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <tuple>

#include "trellis/scene/Builders.hpp"
#include "trellis/scene/LatticeParts.hpp"

namespace trellis {

std::vector<JointSpec> jointsWhereMembersMeet(const std::vector<MemberSpec>& members) {
  std::map<std::tuple<double, double, double>, std::pair<int, double>> ends;  // point -> (count, widest)
  for (const auto& m : members)
    for (const Vec3& end : {m.from, m.to}) {
      auto& e = ends[{end.x(), end.y(), end.z()}];
      ++e.first;
      e.second = std::max(e.second, std::max(m.profile.width, m.profile.depth));
    }
  std::vector<JointSpec> joints;
  for (const auto& [key, e] : ends)
    if (e.first >= 2) joints.push_back({Vec3(std::get<0>(key), std::get<1>(key), std::get<2>(key)), e.second});
  return joints;
}

double lowestClearance(const std::vector<TriangleMesh>& meshes, std::size_t first, const Scene& ground) {
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = first; i < meshes.size(); ++i)
    for (const auto& v : meshes[i].vertices)
      lowest = std::min(lowest, static_cast<double>(v.z()) - ground.surfaceAt(v.x(), v.y()));
  return std::isfinite(lowest) ? lowest : 0.0;
}

namespace {

// Bottom nodes in the object's frame: the lower ends of steep members (over 30 deg from level)
// within one section of the lowest such end, grouped by where they stand; the steepest member of
// each group is that node's foot.
std::vector<std::size_t> feetOf(const std::vector<MemberSpec>& members) {
  struct End {
    std::size_t member;
    Vec3 at;
    double steepness;
  };
  std::vector<End> ends;
  double lowest = std::numeric_limits<double>::infinity(), tolerance = 1e-6;
  for (std::size_t i = 0; i < members.size(); ++i) {
    const MemberSpec& m = members[i];
    const Vec3 d = (m.to - m.from).normalized();
    if (std::abs(d.z()) < 0.5) continue;
    ends.push_back({i, m.from.z() < m.to.z() ? m.from : m.to, std::abs(d.z())});
    lowest = std::min(lowest, ends.back().at.z());
    tolerance = std::max(tolerance, std::max(m.profile.width, m.profile.depth) + 1e-6);
  }
  std::vector<End> bottom;
  for (const End& e : ends) {
    if (e.at.z() > lowest + tolerance) continue;
    auto same = std::find_if(bottom.begin(), bottom.end(), [&](const End& b) {
      return (b.at.head<2>() - e.at.head<2>()).norm() <= tolerance;
    });
    if (same == bottom.end()) bottom.push_back(e);
    else if (e.steepness > same->steepness) *same = e;
  }
  std::vector<std::size_t> feet;
  for (const End& b : bottom) feet.push_back(b.member);
  return feet;
}

// Lengthens the member at its lower end, along its own axis, until that end's centre is on the
// ground (never shortens it).
void extendToGround(MemberSpec& m, const Pose& frame, const Scene& ground) {
  Vec3& lowerEnd = m.from.z() < m.to.z() ? m.from : m.to;
  const Vec3& upperEnd = m.from.z() < m.to.z() ? m.to : m.from;
  const Vec3 lower = frame * lowerEnd, down = (lower - frame * upperEnd).normalized();
  if (down.z() > -1e-6) return;
  // Fixed point of s = (z - ground(x(s), y(s))) / -dz: converges for members steeper than the
  // terrain, which feet are.
  double s = 0;
  for (int k = 0; k < 30; ++k) {
    const Vec3 p = lower + s * down;
    s = (lower.z() - ground.surfaceAt(p.x(), p.y())) / -down.z();
  }
  if (s > 0) lowerEnd = frame.inverse() * (lower + s * down);
}

}  // namespace

void FrameObject::build(Scene& scene, const Pose& frame, const FrameGeometry& g) const {
  for (const auto& m : g.members) {
    Surface own = surface;
    if (m.semantic != SemanticClass::kNone) own.semantic = m.semantic;
    own.part = m.part ? m.part : partOf(m.from, m.to);
    addMember(scene, frame * m.from, frame * m.to, m.profile, m.rollDeg, own);
  }
  for (const auto& j : g.joints) {
    Surface own = surface;
    own.part = static_cast<std::uint32_t>(Part::kJoint);
    addJoint(scene, frame * j.centre, j.side, frame.linear(), own);
  }
}

void FrameObject::draw(Scene& scene, Drawer& drawer, const DrawState&) const {
  Pose frame = Pose::Identity();
  FrameGeometry g = drawGeometry(drawer, frame);
  if (onGround != GroundRule::kNone && scene.groundHeight) {
    const Vec3 origin = frame.translation();
    if (onGround == GroundRule::kOrigin) {
      frame.translation().z() += scene.groundHeight(origin.x(), origin.y());
    } else {
      Scene probe;
      build(probe, frame, g);
      frame.translation().z() += origin.z() - lowestClearance(probe.meshes, 0, scene);
    }
    if (extendFeet)
      for (std::size_t i : feetOf(g.members)) extendToGround(g.members[i], frame, scene);
  }
  build(scene, frame, g);
}

void readFrameGround(YamlMap& map, const ReadContext& context, FrameObject& object) {
  object.onGround = readGroundRule(map, context, GroundRule::kRest, GroundRule::kNone);
  const YAML::Node feet = map.child("feet");
  if (!feet) return;
  const std::string word = feet.IsScalar() ? feet.Scalar() : "";
  if (word != "extend" && word != "rest") failUnknown(map, feet, "feet value", word, {"rest", "extend"});
  object.extendFeet = word == "extend";
  if (object.extendFeet && object.onGround == GroundRule::kNone)
    map.fail(feet, "'feet: extend' needs 'on_ground: true' (or rest, origin)");
}

}  // namespace trellis
