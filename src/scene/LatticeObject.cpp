// `lattice`: members written one by one, from point to point or between named nodes, each with
// its own profile, size and roll; groups of members repeated along a vector (and turned about a
// vertical axis), mirrored across a plane, or reused by name from `patterns`; optional joint
// cubes close the nodes where members meet.
#include <cmath>
#include <map>

#include "trellis/scene/Builders.hpp"
#include "trellis/scene/FrameObject.hpp"
#include "trellis/scene/LatticeParts.hpp"

namespace trellis {

std::uint32_t partOf(const Vec3& from, const Vec3& to) {
  const double z = std::abs((to - from).normalized().z());
  if (z > 0.999) return static_cast<std::uint32_t>(Part::kVertical);
  if (z < 0.001) return static_cast<std::uint32_t>(Part::kHorizontal);
  return static_cast<std::uint32_t>(Part::kDiagonal);
}

const std::vector<PartRole>& partRoles() {
  static const std::vector<PartRole> roles = {
      {"vertical", 1},    {"leg", 1},          {"post", 1},          {"standard", 1}, {"horizontal", 2},
      {"strut", 2},       {"ledger", 2},       {"diagonal", 3},      {"brace", 3},    {"joint", 4},
      {"top_chord", 8},   {"bottom_chord", 9}, {"deck", 10},         {"transom", 11}, {"board", 12},
      {"abutment", 13},   {"arm", 14}};
  return roles;
}

MemberSpec transformMember(const MemberSpec& m, const Eigen::Affine3d& t) {
  MemberSpec out = m;
  // Copies land on a 1 nm grid, so the ends a turned or mirrored copy shares with another member
  // are the same point (for joints and for dropping coincident copies).
  auto snap = [](const Vec3& v) { return Vec3((v * 1e9).array().round() / 1e9); };
  out.from = snap(t * m.from);
  out.to = snap(t * m.to);
  if (t.linear().isIdentity(1e-15)) return out;
  Mat3 want = t.linear() * memberAxes(m.from, m.to, m.rollDeg);
  if (want.determinant() < 0) {
    // A mirror image: an L-angle's legs trade places (width <-> depth); the other sections are
    // symmetric about their width axis, so flipping the depth axis gives their image.
    if (m.profile.kind == ProfileKind::kLAngle) {
      want.col(1).swap(want.col(2));
      std::swap(out.profile.width, out.profile.depth);
    } else {
      want.col(2) = -want.col(2);
    }
  }
  // On a 1e-9 degree grid, as the ends: a quarter turn of a roll-0 member is roll 0 exactly, so a
  // file rewritten with repeat draws the very same meshes as one written member by member.
  out.rollDeg = std::round(rollForWidth(out.from, out.to, want.col(1)) * 1e9) / 1e9;
  return out;
}

namespace {

class LatticeObject : public FrameObject {
 public:
  FrameGeometry shape;

 protected:
  FrameGeometry drawGeometry(Drawer& drawer, Pose& frame) const override {
    frame = pose.draw(drawer);
    return shape;
  }
};

Eigen::Vector2d readSection(const YamlMap& map, const YAML::Node& n) {
  const std::vector<double> v = map.asNumbers(n, "section");
  if (v.size() != 2 || v[0] <= 0 || v[1] <= 0)
    map.fail(n, "'section' must be [width, depth] in metres, both positive");
  return {v[0], v[1]};
}

bool sameMember(const MemberSpec& a, const MemberSpec& b) {
  constexpr double kEps = 1e-9;
  return ((a.from - b.from).norm() < kEps && (a.to - b.to).norm() < kEps) ||
         ((a.from - b.to).norm() < kEps && (a.to - b.from).norm() < kEps);
}

// Reads member lists: plain members, and groups (members or a pattern, then mirror, repeat and
// offset) nested to any depth.
class MemberReader {
 public:
  MemberReader(YamlMap& lattice, const Profile& base) : lattice_(lattice), base_(base) {}

  void readNodes(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0) lattice_.fail(n, "'nodes' must be a mapping of name: [x, y, z]");
    for (const auto& entry : n) {
      const std::string name = entry.first.Scalar();
      nodes_[name] = lattice_.asVec3(entry.second, name);
      nodeNames_.push_back(name);
    }
  }

  void readPatterns(const YAML::Node& n) {
    if (!n.IsMap() || n.size() == 0)
      lattice_.fail(n, "'patterns' must be a mapping of name: [members or groups], used as {pattern: name}");
    patterns_ = n;
    for (const auto& entry : n) patternNames_.push_back(entry.first.Scalar());
  }

  // Patterns no member uses are still read, so their mistakes show too.
  void checkPatterns() {
    if (!patterns_) return;
    for (const auto& entry : patterns_) {
      using_.push_back(entry.first.Scalar());
      readList(entry.second, entry.first.Scalar());
      using_.pop_back();
    }
  }

  std::vector<MemberSpec> readList(const YAML::Node& list, const std::string& what) {
    if (!list.IsSequence() || list.size() == 0)
      lattice_.fail(list, "'" + what + "' must be a non-empty list of {from, to} members or groups");
    std::vector<MemberSpec> out;
    for (const auto& item : list) {
      if (item.IsMap() && (item["members"] || item["pattern"])) {
        for (const MemberSpec& m : readGroup(item))
          if (std::none_of(out.begin(), out.end(), [&](const MemberSpec& o) { return sameMember(o, m); }))
            out.push_back(m);
      } else {
        out.push_back(readMember(item));
      }
    }
    return out;
  }

 private:
  Vec3 point(const YamlMap& member, const YAML::Node& n, const std::string& key) const {
    if (n.IsScalar()) {
      const auto found = nodes_.find(n.Scalar());
      if (found != nodes_.end()) return found->second;
      if (nodes_.empty())
        member.fail(n, "'" + key + "' must be [x, y, z], or a node name declared under the lattice's 'nodes'");
      failUnknown(member, n, "node", n.Scalar(), nodeNames_);
    }
    return member.asVec3(n, key);
  }

  MemberSpec readMember(const YAML::Node& n) {
    YamlMap member(n, lattice_.file(), "a lattice member");
    member.expectOnly({"from", "to", "section", "profile", "roll_deg", "part"});
    MemberSpec spec;
    spec.from = point(member, member.requireChild("from"), "from");
    spec.to = point(member, member.requireChild("to"), "to");
    if ((spec.to - spec.from).norm() < 1e-6) member.fail("a member's 'from' and 'to' must differ");
    spec.profile = base_;
    if (const YAML::Node own = member.child("section")) {
      const Eigen::Vector2d s = readSection(member, own);
      spec.profile.width = s.x();
      spec.profile.depth = s.y();
    }
    if (const YAML::Node own = member.child("profile")) spec.profile = readProfile(member, own, spec.profile);
    spec.rollDeg = member.number("roll_deg", 0.0);
    spec.part = readPart(member, 0);
    member.finish();
    return spec;
  }

  std::vector<MemberSpec> readGroup(const YAML::Node& n) {
    YamlMap group(n, lattice_.file(), "a member group");
    group.expectOnly({"members", "pattern", "offset", "repeat", "mirror"});
    std::vector<MemberSpec> items;
    if (group.has("members") && group.has("pattern"))
      group.fail(group.child("pattern"), "a group takes 'members' or 'pattern', not both");
    if (const YAML::Node list = group.child("members")) items = readList(list, "members");
    if (const YAML::Node name = group.child("pattern")) items = usePattern(group, name);
    if (const YAML::Node mirror = group.child("mirror")) addCopies(items, {mirrorOf(group, mirror)});
    if (const YAML::Node repeat = group.child("repeat")) addCopies(items, repeatOf(group, repeat));
    if (const YAML::Node offset = group.child("offset")) {
      Eigen::Affine3d shift = Eigen::Affine3d::Identity();
      shift.translate(group.asVec3(offset, "offset"));
      for (auto& m : items) m = transformMember(m, shift);
    }
    group.finish();
    return items;
  }

  std::vector<MemberSpec> usePattern(const YamlMap& group, const YAML::Node& name) {
    const std::string word = name.IsScalar() ? name.Scalar() : "";
    if (!patterns_ || !patterns_[word]) {
      if (patternNames_.empty()) group.fail(name, "'pattern: " + word + "' needs the lattice's 'patterns' to define it");
      failUnknown(group, name, "pattern", word, patternNames_);
    }
    if (std::find(using_.begin(), using_.end(), word) != using_.end())
      group.fail(name, "pattern '" + word + "' uses itself; a pattern may only use other patterns");
    using_.push_back(word);
    std::vector<MemberSpec> items = readList(patterns_[word], word);
    using_.pop_back();
    return items;
  }

  static void addCopies(std::vector<MemberSpec>& items, const std::vector<Eigen::Affine3d>& copies) {
    const std::size_t originals = items.size();
    for (const auto& t : copies)
      for (std::size_t i = 0; i < originals; ++i) {
        const MemberSpec copy = transformMember(items[i], t);
        if (std::none_of(items.begin(), items.end(), [&](const MemberSpec& o) { return sameMember(o, copy); }))
          items.push_back(copy);
      }
  }

  static Eigen::Affine3d mirrorOf(const YamlMap& group, const YAML::Node& n) {
    Vec3 normal = Vec3::UnitX(), point = Vec3::Zero();
    if (n.IsScalar()) {
      const std::string axis = n.Scalar();
      if (axis == "x") normal = Vec3::UnitX();
      else if (axis == "y") normal = Vec3::UnitY();
      else if (axis == "z") normal = Vec3::UnitZ();
      else group.fail(n, "'mirror' must be x, y or z (the plane through the origin normal to that axis) or {normal: [x, y, z], point: [x, y, z]}");
    } else {
      YamlMap m(n, group.file(), "'mirror'");
      m.expectOnly({"normal", "point"});
      normal = m.requireVec3("normal");
      point = m.vec3("point", Vec3::Zero());
      if (normal.norm() < 1e-9) m.fail(m.child("normal"), "'normal' must not be [0, 0, 0]");
      m.finish();
    }
    normal.normalize();
    Eigen::Affine3d t = Eigen::Affine3d::Identity();
    t.linear() = Mat3::Identity() - 2 * normal * normal.transpose();
    t.translation() = 2 * normal.dot(point) * normal;
    return t;
  }

  static std::vector<Eigen::Affine3d> repeatOf(const YamlMap& group, const YAML::Node& n) {
    YamlMap r(n, group.file(), "'repeat'");
    r.expectOnly({"count", "step", "turn_deg", "about"});
    const long long count = r.asInteger(r.requireChild("count"), "count");
    if (count < 1 || count > 1000) r.fail(r.child("count"), "'count' must be 1..1000 (copies, the group itself included)");
    const Vec3 step = r.vec3("step", Vec3::Zero());
    const double turn = r.number("turn_deg", 0.0);
    const std::vector<double> about = r.numbers("about", {0.0, 0.0});
    if (about.size() != 2) r.fail(r.child("about"), "'about' must be [x, y], the vertical axis 'turn_deg' turns about");
    if (step.norm() < 1e-12 && turn == 0 && count > 1)
      r.fail(n, "'repeat' needs a 'step' or a 'turn_deg', or every copy lands on the first");
    r.finish();
    std::vector<Eigen::Affine3d> copies;
    const Vec3 axis(about[0], about[1], 0);
    for (long long k = 1; k < count; ++k) {
      Eigen::Affine3d t = Eigen::Affine3d::Identity();
      t.translate(static_cast<double>(k) * step + axis)
          .rotate(Eigen::AngleAxisd(static_cast<double>(k) * turn * M_PI / 180.0, Vec3::UnitZ()))
          .translate(-axis);
      copies.push_back(t);
    }
    return copies;
  }

  YamlMap& lattice_;
  Profile base_;
  std::map<std::string, Vec3> nodes_;
  std::vector<std::string> nodeNames_;
  YAML::Node patterns_;
  std::vector<std::string> patternNames_;
  std::vector<std::string> using_;
};

}  // namespace

std::unique_ptr<ObjectTemplate> readLattice(YamlMap& lattice, const ReadContext& context) {
  auto object = std::make_unique<LatticeObject>();
  lattice.expectOnly({"type", "name", "position", "rotation_deg", "rotation", "class", "reflectivity", "section",
                      "profile", "nodes", "members", "joints", "patterns", "on_ground", "feet"});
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
  MemberReader reader(lattice, base);
  if (const YAML::Node n = lattice.child("nodes")) reader.readNodes(n);
  if (const YAML::Node n = lattice.child("patterns")) reader.readPatterns(n);
  object->shape.members = reader.readList(lattice.requireChild("members"), "members");
  reader.checkPatterns();
  if (lattice.boolean("joints", false)) object->shape.joints = jointsWhereMembersMeet(object->shape.members);
  readFrameGround(lattice, context, *object);
  lattice.finish({"type", "name"});
  return object;
}

}  // namespace trellis
