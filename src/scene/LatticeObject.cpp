// `lattice`: members written one by one, from point to point or between named nodes, each with
// its own profile, size and roll; optional joint cubes close the nodes where members meet.
#include <cmath>
#include <map>
#include <tuple>

#include "scene/Builders.hpp"
#include "scene/LatticeParts.hpp"
#include "scene/SceneReading.hpp"

namespace trellis {

std::uint32_t partOf(const Vec3& from, const Vec3& to) {
  const double z = std::abs((to - from).normalized().z());
  if (z > 0.999) return static_cast<std::uint32_t>(Part::kVertical);
  if (z < 0.001) return static_cast<std::uint32_t>(Part::kHorizontal);
  return static_cast<std::uint32_t>(Part::kDiagonal);
}

namespace {

struct MemberSpec {
  Vec3 from, to;  // lattice frame
  Profile profile;
  double rollDeg = 0;
  std::uint32_t part = 0;  // 0: by direction
};

class LatticeObject : public ObjectTemplate {
 public:
  PoseParam pose;
  Surface surface;
  std::vector<MemberSpec> members;
  std::vector<std::pair<Vec3, double>> joints;  // centre (lattice frame) and cube side

  bool random() const override { return pose.random(); }

  void draw(Scene& scene, Drawer& drawer, const DrawState&) const override {
    const Pose frame = pose.draw(drawer);
    for (const auto& m : members) {
      Surface own = surface;
      own.part = m.part ? m.part : partOf(m.from, m.to);
      addMember(scene, frame * m.from, frame * m.to, m.profile, m.rollDeg, own);
    }
    for (const auto& [centre, side] : joints) {
      Surface own = surface;
      own.part = static_cast<std::uint32_t>(Part::kJoint);
      addJoint(scene, frame * centre, side, frame.linear(), own);
    }
  }
};

Eigen::Vector2d readSection(const YamlMap& map, const YAML::Node& n) {
  const std::vector<double> v = map.asNumbers(n, "section");
  if (v.size() != 2 || v[0] <= 0 || v[1] <= 0)
    map.fail(n, "'section' must be [width, depth] in metres, both positive");
  return {v[0], v[1]};
}

}  // namespace

std::unique_ptr<ObjectTemplate> readLattice(YamlMap& lattice, const ReadContext&) {
  auto object = std::make_unique<LatticeObject>();
  lattice.expectOnly({"type", "position", "rotation_deg", "rotation", "class", "reflectivity", "section",
                      "profile", "nodes", "members", "joints"});
  object->pose = readPose(lattice);
  object->surface = {readClass(lattice, SemanticClass::kStructure), 0, readReflectivity(lattice, 0.45), 0};
  Profile base;
  base.width = base.depth = 0.2;
  if (const YAML::Node n = lattice.child("section")) {
    const Eigen::Vector2d s = readSection(lattice, n);
    base.width = s.x();
    base.depth = s.y();
  }
  if (const YAML::Node n = lattice.child("profile")) base = readProfile(lattice, n, base);

  std::map<std::string, Vec3> nodes;
  std::vector<std::string> nodeNames;
  if (const YAML::Node n = lattice.child("nodes")) {
    if (!n.IsMap() || n.size() == 0) lattice.fail(n, "'nodes' must be a mapping of name: [x, y, z]");
    for (const auto& entry : n) {
      const std::string name = entry.first.Scalar();
      nodes[name] = lattice.asVec3(entry.second, name);
      nodeNames.push_back(name);
    }
  }
  auto point = [&](const YamlMap& member, const YAML::Node& n, const std::string& key) -> Vec3 {
    if (n.IsScalar()) {
      const auto found = nodes.find(n.Scalar());
      if (found != nodes.end()) return found->second;
      if (nodes.empty())
        member.fail(n, "'" + key + "' must be [x, y, z], or a node name declared under the lattice's 'nodes'");
      failUnknown(member, n, "node", n.Scalar(), nodeNames);
    }
    return member.asVec3(n, key);
  };

  const YAML::Node membersNode = lattice.requireChild("members");
  if (!membersNode.IsSequence() || membersNode.size() == 0)
    lattice.fail(membersNode, "'members' must be a non-empty list of {from, to}");
  std::map<std::tuple<double, double, double>, std::pair<int, double>> ends;  // node -> (count, widest)
  for (const auto& memberNode : membersNode) {
    YamlMap member(memberNode, lattice.file(), "a lattice member");
    member.expectOnly({"from", "to", "section", "profile", "roll_deg", "part"});
    MemberSpec spec;
    spec.from = point(member, member.requireChild("from"), "from");
    spec.to = point(member, member.requireChild("to"), "to");
    if ((spec.to - spec.from).norm() < 1e-6) member.fail("a member's 'from' and 'to' must differ");
    spec.profile = base;
    if (const YAML::Node own = member.child("section")) {
      const Eigen::Vector2d s = readSection(member, own);
      spec.profile.width = s.x();
      spec.profile.depth = s.y();
    }
    if (const YAML::Node own = member.child("profile")) spec.profile = readProfile(member, own, spec.profile);
    spec.rollDeg = member.number("roll_deg", 0.0);
    spec.part = readPart(member, 0);
    member.finish();
    for (const Vec3& end : {spec.from, spec.to}) {
      auto& e = ends[{end.x(), end.y(), end.z()}];
      ++e.first;
      e.second = std::max(e.second, std::max(spec.profile.width, spec.profile.depth));
    }
    object->members.push_back(spec);
  }
  if (lattice.boolean("joints", false))
    for (const auto& [key, e] : ends)
      if (e.first >= 2)
        object->joints.emplace_back(Vec3(std::get<0>(key), std::get<1>(key), std::get<2>(key)), e.second);
  lattice.finish({"type"});
  return object;
}

}  // namespace trellis
