// Parametric lattice families, each a few lines of YAML with every number a param: `mast` (or
// `tower`: triangular or square, tapering, X / K / zig-zag / diamond bracing, cross-arms),
// `truss_girder` (Warren, Pratt or Howe footbridge with deck frame and abutments) and `scaffold`
// (standards, ledgers, transoms, braces, boards). Members carry part ids by role (Scene.hpp).
#include <cmath>

#include "trellis/scene/Builders.hpp"
#include "trellis/scene/FrameObject.hpp"

namespace trellis {

namespace {

constexpr auto kLeg = static_cast<std::uint32_t>(Part::kVertical);
constexpr auto kStrut = static_cast<std::uint32_t>(Part::kHorizontal);
constexpr auto kBrace = static_cast<std::uint32_t>(Part::kDiagonal);

Profile makeProfile(ProfileKind kind, double width, double depth, double thickness) {
  Profile p;
  p.kind = kind;
  p.width = width;
  p.depth = depth;
  p.thickness = thickness;
  return p;
}

Profile roleProfile(YamlMap& map, const std::string& key, const Profile& fallback) {
  const YAML::Node n = map.child(key);
  return n ? readProfile(map, n, fallback) : fallback;
}

// A positive param (lengths), or a whole-number param in lo..hi (counts).
Param length(YamlMap& map, const std::string& key, double fallback) {
  Param p = param(map, key, fallback);
  requireAtLeast(map, key, p, 0.0, true);
  return p;
}
Param count(YamlMap& map, const std::string& key, double fallback, double lo, double hi) {
  Param p = param(map, key, fallback, true);
  requireAtLeast(map, key, p, lo, false);
  requireAtMost(map, key, p, hi);
  return p;
}

void add(FrameGeometry& g, const Vec3& from, const Vec3& to, const Profile& profile, std::uint32_t part,
         const Vec3& width, SemanticClass semantic = SemanticClass::kNone) {
  MemberSpec m;
  m.from = from;
  m.to = to;
  m.profile = profile;
  m.part = part;
  m.semantic = semantic;
  m.rollDeg = width.squaredNorm() > 0 ? rollForWidth(from, to, width) : 0.0;
  g.members.push_back(m);
}

// A member lying in a face with outward normal `out`: its width in the face, its depth inwards
// (an L-angle's heel on the outside, one leg flat in the face, the other pointing in).
Vec3 inFace(const Vec3& from, const Vec3& to, const Vec3& out) { return (to - from).normalized().cross(out); }

// The members shared by every family: pose, class, ground, joints.
class Family : public FrameObject {
 public:
  bool joints = false;

 protected:
  FrameGeometry drawGeometry(Drawer& drawer, Pose& frame) const override {
    FrameGeometry g = shape(drawer);
    frame = pose.draw(drawer);
    if (joints) g.joints = jointsWhereMembersMeet(g.members);
    return g;
  }
  virtual FrameGeometry shape(Drawer& drawer) const = 0;
};

void readCommon(YamlMap& map, const ReadContext& context, Family& f, bool feet) {
  f.pose = readPose(map);
  f.surface = {readClass(map, SemanticClass::kStructure), 0, readReflectivity(map, 0.45), 0};
  f.joints = map.boolean("joints", false);
  if (feet) readFrameGround(map, context, f);
  else f.onGround = readGroundRule(map, context, GroundRule::kRest, GroundRule::kNone);
}

// ---- mast / tower --------------------------------------------------------------------------

struct Arm {
  Param height, reach, depth;
};

class Mast : public Family {
 public:
  TextParam section, bracing;
  Param baseWidth, topWidth, height, panels;
  bool sameTop = true;  // top_width not given: no taper
  bool horizontals = true;
  Profile leg, brace, strut, arm;
  std::vector<Arm> arms;

 protected:
  bool shapeRandom() const override {
    bool armsRandom = false;
    for (const auto& a : arms) armsRandom = armsRandom || a.height.random() || a.reach.random() || a.depth.random();
    return section.random() || bracing.random() || baseWidth.random() || topWidth.random() || height.random() ||
           panels.random() || armsRandom;
  }

  FrameGeometry shape(Drawer& drawer) const override {
    const int corners = drawer(section, "section") == "triangular" ? 3 : 4;
    const double base = drawer(baseWidth, "base_width");
    const double top = sameTop ? base : drawer(topWidth, "top_width");
    const double h = drawer(height, "height");
    const int n = static_cast<int>(drawer(panels, "panels"));
    const std::string& style = drawer(bracing, "bracing");
    // Corner k at level z: side w(z) tapering linearly, corners on the circumscribed circle.
    const double first = corners == 4 ? M_PI / 4 : M_PI / 2;
    auto side = [&](double z) { return base + (top - base) * z / h; };
    auto corner = [&](int k, double z) {
      const double r = side(z) / (2 * std::sin(M_PI / corners)), a = first + 2 * M_PI * k / corners;
      return Vec3(r * std::cos(a), r * std::sin(a), z);
    };
    auto level = [&](int i) { return h * i / n; };
    FrameGeometry g;
    for (int k = 0; k < corners; ++k)
      for (int i = 0; i < n; ++i) {
        const Vec3 a = corner(k, level(i)), b = corner(k, level(i + 1));
        // Heel outwards: the angle's legs lie in the two faces that meet at the leg.
        const Vec3 axis = (b - a).normalized();
        Vec3 out(a.x(), a.y(), 0);
        out = (out - out.dot(axis) * axis).normalized();
        add(g, a, b, leg, kLeg, (axis.cross(out) - out).normalized());
      }
    const bool struts = horizontals || style == "k";
    for (int k = 0; k < corners; ++k) {
      const int k2 = (k + 1) % corners;
      auto A = [&](int i) { return corner(k, level(i)); };
      auto B = [&](int i) { return corner(k2, level(i)); };
      const Vec3 out = (B(1) - A(0)).cross(A(1) - A(0)).normalized();  // the face's outward normal
      auto member = [&](const Vec3& p, const Vec3& q, std::uint32_t part, const Profile& profile) {
        add(g, p, q, profile, part, inFace(p, q, out));
      };
      for (int i = 1; struts && i <= n; ++i) member(A(i), B(i), kStrut, strut);
      for (int i = 0; i < n; ++i) {
        if (style == "x") {
          member(A(i), B(i + 1), kBrace, brace);
          member(B(i), A(i + 1), kBrace, brace);
        } else if (style == "zigzag") {
          if (i % 2 == 0) member(A(i), B(i + 1), kBrace, brace);
          else member(B(i), A(i + 1), kBrace, brace);
        } else if (style == "k") {
          const Vec3 mid = 0.5 * (A(i + 1) + B(i + 1));
          member(A(i), mid, kBrace, brace);
          member(B(i), mid, kBrace, brace);
        } else if (style == "diamond") {
          const Vec3 low = 0.5 * (A(i) + B(i)), high = 0.5 * (A(i + 1) + B(i + 1));
          const Vec3 left = 0.5 * (A(i) + A(i + 1)), right = 0.5 * (B(i) + B(i + 1));
          member(low, left, kBrace, brace);
          member(left, high, kBrace, brace);
          member(high, right, kBrace, brace);
          member(right, low, kBrace, brace);
        }
      }
    }
    for (std::size_t j = 0; j < arms.size(); ++j) {
      const std::string key = "arms[" + std::to_string(j) + "]";
      const double z = drawer(arms[j].height, (key + ".height").c_str());
      const double reach = drawer(arms[j].reach, (key + ".reach").c_str());
      const double depth = drawer(arms[j].depth, (key + ".depth").c_str());
      const auto armPart = static_cast<std::uint32_t>(Part::kArm);
      for (double sx : {1.0, -1.0}) {
        // From the mast's +x (or -x) face at z: two bottom chords and a top chord meet at the
        // tip; a tie closes the top across the face.
        const double w = side(z), wt = side(z + depth);
        const Vec3 tip(sx * (0.5 * w + reach), 0, z), root(sx * 0.5 * wt, 0, z + depth);
        const Vec3 up = Vec3::UnitZ();
        for (double sy : {1.0, -1.0}) add(g, Vec3(sx * 0.5 * w, sy * 0.5 * w, z), tip, arm, armPart, Vec3::Zero());
        add(g, root, tip, arm, armPart, (tip - root).normalized().cross(Vec3::UnitY()).cross(up).normalized());
        add(g, Vec3(sx * 0.5 * wt, 0.5 * wt, z + depth), Vec3(sx * 0.5 * wt, -0.5 * wt, z + depth), arm, armPart, Vec3::Zero());
      }
    }
    return g;
  }
};

// ---- truss girder ---------------------------------------------------------------------------

class Girder : public Family {
 public:
  TextParam pattern;
  Param span, depth, width, panels;
  bool deck = true, topBracing = true, abutments = false;
  Vec3Param abutmentSize = Vec3Param::fixed(Vec3(1.5, 3.5, 1.5));
  Profile chord, web, deckBeam;

 protected:
  bool shapeRandom() const override {
    return pattern.random() || span.random() || depth.random() || width.random() || panels.random() ||
           (abutments && abutmentSize.random());
  }

  FrameGeometry shape(Drawer& drawer) const override {
    const std::string& kind = drawer(pattern, "pattern");
    const double L = drawer(span, "span"), d = drawer(depth, "depth"), w = drawer(width, "width");
    const int n = static_cast<int>(drawer(panels, "panels"));
    const double p = L / n;
    const auto top = static_cast<std::uint32_t>(Part::kTopChord), bottom = static_cast<std::uint32_t>(Part::kBottomChord);
    const auto deckPart = static_cast<std::uint32_t>(Part::kDeck);
    FrameGeometry g;
    const bool warren = kind == "warren";
    auto b = [&](int i, double y) { return Vec3(-0.5 * L + i * p, y, 0); };
    auto t = [&](int i, double y) { return Vec3(-0.5 * L + (i + (warren ? 0.5 : 0.0)) * p, y, d); };
    const int tops = warren ? n : n + 1;
    for (double y : {0.5 * w, -0.5 * w}) {
      const Vec3 out(0, y > 0 ? 1 : -1, 0);  // each truss's outward side
      auto member = [&](const Vec3& a, const Vec3& c, std::uint32_t part, const Profile& profile) {
        add(g, a, c, profile, part, inFace(a, c, out));
      };
      for (int i = 0; i < n; ++i) member(b(i, y), b(i + 1, y), bottom, chord);
      for (int i = 0; i + 1 < tops; ++i) member(t(i, y), t(i + 1, y), top, chord);
      for (int i = 0; i < n; ++i) {
        if (warren) {
          member(b(i, y), t(i, y), kBrace, web);
          member(t(i, y), b(i + 1, y), kBrace, web);
        } else {
          // Pratt diagonals fall towards mid-span (in tension under load), Howe's rise to it.
          const bool left = 2 * i + 1 < n, pratt = kind == "pratt";
          if (left == pratt) member(t(i, y), b(i + 1, y), kBrace, web);
          else member(b(i, y), t(i + 1, y), kBrace, web);
        }
      }
      for (int i = 0; !warren && i <= n; ++i) member(b(i, y), t(i, y), kLeg, web);
    }
    for (int i = 0; deck && i <= n; ++i) add(g, b(i, 0.5 * w), b(i, -0.5 * w), deckBeam, deckPart, Vec3::Zero());
    for (int i = 0; deck && i < n; ++i)
      for (double y : {0.25 * w, -0.25 * w}) add(g, b(i, y), b(i + 1, y), deckBeam, deckPart, Vec3::Zero());
    for (int i = 0; topBracing && i < tops; ++i) add(g, t(i, 0.5 * w), t(i, -0.5 * w), web, kStrut, Vec3::Zero());
    if (abutments) {
      const Vec3 s = drawer(abutmentSize, "abutments.size");
      const Profile block = makeProfile(ProfileKind::kBox, s.y(), s.z(), 0.01);
      const double z = -0.5 * std::max(chord.width, chord.depth) - 0.5 * s.z();
      for (double sx : {-1.0, 1.0})
        add(g, Vec3(sx * 0.5 * L - 0.5 * s.x(), 0, z), Vec3(sx * 0.5 * L + 0.5 * s.x(), 0, z), block,
            static_cast<std::uint32_t>(Part::kAbutment), Vec3::Zero(), SemanticClass::kOther);
    }
    return g;
  }
};

// ---- scaffold -------------------------------------------------------------------------------

class Scaffold : public Family {
 public:
  Param bays, bayLength, width, lifts, liftHeight, boardWidth, boardThickness;
  bool braces = true;
  std::string boards = "all";  // all, top, none
  // The boards' class; kNone = the scaffold's own. A deck carried by the tubes is not built of
  // members, so a scene may label it apart (`boards_class: other`), as the footbridge's abutments.
  SemanticClass boardsClass = SemanticClass::kNone;
  Profile tube;

 protected:
  bool shapeRandom() const override {
    return bays.random() || bayLength.random() || width.random() || lifts.random() || liftHeight.random() ||
           boardWidth.random() || boardThickness.random();
  }

  FrameGeometry shape(Drawer& drawer) const override {
    const int nb = static_cast<int>(drawer(bays, "bays"));
    const double L = drawer(bayLength, "bay_length"), w = drawer(width, "width");
    const int nl = static_cast<int>(drawer(lifts, "lifts"));
    const double h = drawer(liftHeight, "lift_height");
    const double bw = drawer(boardWidth, "board_width"), bt = drawer(boardThickness, "board_thickness");
    auto at = [&](int i, double y, int k) { return Vec3((i - 0.5 * nb) * L, y, k * h); };
    FrameGeometry g;
    const Vec3 none = Vec3::Zero();
    for (int i = 0; i <= nb; ++i)
      for (double y : {-0.5 * w, 0.5 * w})
        for (int k = 0; k < nl; ++k) add(g, at(i, y, k), at(i, y, k + 1), tube, kLeg, none);
    for (int k = 1; k <= nl; ++k) {
      for (int i = 0; i < nb; ++i)
        for (double y : {-0.5 * w, 0.5 * w}) add(g, at(i, y, k), at(i + 1, y, k), tube, kStrut, none);
      for (int i = 0; i <= nb; ++i)
        add(g, at(i, -0.5 * w, k), at(i, 0.5 * w, k), tube, static_cast<std::uint32_t>(Part::kTransom), none);
    }
    // Façade braces on the outer (-y) face, bay by bay, alternating, one per lift.
    for (int k = 0; braces && k < nl; ++k)
      for (int i = 0; i < nb; ++i) {
        if ((i + k) % 2 == 0) add(g, at(i, -0.5 * w, k), at(i + 1, -0.5 * w, k + 1), tube, kBrace, none);
        else add(g, at(i + 1, -0.5 * w, k), at(i, -0.5 * w, k + 1), tube, kBrace, none);
      }
    // Boards across the width, lying on the transoms of every (or the top) lift.
    const int across = std::max(1, static_cast<int>(std::floor(w / bw + 1e-9)));
    const Profile board = makeProfile(ProfileKind::kBox, 0.98 * bw, bt, 0.01);
    for (int k = 1; boards != "none" && k <= nl; ++k) {
      if (boards == "top" && k != nl) continue;
      const double z = k * h + 0.5 * tube.width + 0.5 * bt;
      for (int i = 0; i < nb; ++i)
        for (int j = 0; j < across; ++j) {
          const double y = (j - 0.5 * (across - 1)) * bw;
          add(g, Vec3((i - 0.5 * nb) * L, y, z), Vec3((i + 1 - 0.5 * nb) * L, y, z), board,
              static_cast<std::uint32_t>(Part::kBoard), none, boardsClass);
        }
    }
    return g;
  }
};

}  // namespace

std::unique_ptr<ObjectTemplate> readMast(YamlMap& map, const ReadContext& context) {
  auto m = std::make_unique<Mast>();
  map.expectOnly({"type", "name", "section", "base_width", "top_width", "height", "panels", "bracing", "horizontals",
                  "leg_profile", "brace_profile", "strut_profile", "arm_profile", "arms", "joints", "position",
                  "rotation_deg", "rotation", "class", "reflectivity", "on_ground", "feet"});
  m->section = textParam(map, "section", "square", {"square", "triangular"});
  m->baseWidth = length(map, "base_width", 2.0);
  m->sameTop = !map.has("top_width");
  m->topWidth = length(map, "top_width", 2.0);
  m->height = length(map, "height", 12.0);
  m->panels = count(map, "panels", 6, 1, 200);
  m->bracing = textParam(map, "bracing", "x", {"x", "k", "zigzag", "diamond", "none"});
  m->horizontals = map.boolean("horizontals", true);
  m->leg = roleProfile(map, "leg_profile", makeProfile(ProfileKind::kLAngle, 0.1, 0.1, 0.008));
  m->brace = roleProfile(map, "brace_profile", makeProfile(ProfileKind::kLAngle, 0.06, 0.06, 0.005));
  m->strut = roleProfile(map, "strut_profile", m->brace);
  m->arm = roleProfile(map, "arm_profile", makeProfile(ProfileKind::kLAngle, 0.08, 0.08, 0.006));
  if (const YAML::Node arms = map.child("arms")) {
    if (!arms.IsSequence()) map.fail(arms, "'arms' must be a list of {height, reach, depth}");
    for (const auto& a : arms) {
      YamlMap arm(a, map.file(), "an arm");
      arm.expectOnly({"height", "reach", "depth"});
      Arm spec{requireParam(arm, "height"), requireParam(arm, "reach"), length(arm, "depth", 1.0)};
      requireAtLeast(arm, "height", spec.height, 0.0, false);
      requireAtLeast(arm, "reach", spec.reach, 0.0, true);
      if (spec.height.highest() + spec.depth.highest() > m->height.lowest())
        arm.fail(arm.child("height"), "an arm's 'height' + 'depth' must stay within the mast's 'height' over their whole ranges");
      m->arms.push_back(spec);
      arm.finish();
    }
  }
  readCommon(map, context, *m, true);
  map.finish({"type", "name"});
  return m;
}

std::unique_ptr<ObjectTemplate> readGirder(YamlMap& map, const ReadContext& context) {
  auto g = std::make_unique<Girder>();
  map.expectOnly({"type", "name", "pattern", "span", "depth", "width", "panels", "deck", "top_bracing", "abutments",
                  "chord_profile", "web_profile", "deck_profile", "joints", "position", "rotation_deg", "rotation",
                  "class", "reflectivity", "on_ground"});
  g->pattern = textParam(map, "pattern", "warren", {"warren", "pratt", "howe"});
  g->span = length(map, "span", 20.0);
  g->depth = length(map, "depth", 2.0);
  g->width = length(map, "width", 2.5);
  g->panels = count(map, "panels", 8, 1, 200);
  g->deck = map.boolean("deck", true);
  g->topBracing = map.boolean("top_bracing", true);
  if (const YAML::Node a = map.child("abutments")) {
    bool flag = false;
    if (a.IsScalar() && YAML::convert<bool>::decode(a, flag)) {
      g->abutments = flag;
    } else {
      YamlMap abut(a, map.file(), "'abutments'");
      abut.expectOnly({"size"});
      g->abutments = true;
      g->abutmentSize = readVec3Param(abut, abut.requireChild("size"), "size");
      requireAtLeast(abut, "size", g->abutmentSize, 0.0, true);
      abut.finish();
    }
  }
  g->chord = roleProfile(map, "chord_profile", makeProfile(ProfileKind::kHollowBox, 0.2, 0.2, 0.01));
  g->web = roleProfile(map, "web_profile", makeProfile(ProfileKind::kHollowBox, 0.12, 0.12, 0.008));
  g->deckBeam = roleProfile(map, "deck_profile", makeProfile(ProfileKind::kIBeam, 0.15, 0.25, 0.01));
  readCommon(map, context, *g, false);
  map.finish({"type", "name"});
  return g;
}

std::unique_ptr<ObjectTemplate> readScaffold(YamlMap& map, const ReadContext& context) {
  auto s = std::make_unique<Scaffold>();
  map.expectOnly({"type", "name", "bays", "bay_length", "width", "lifts", "lift_height", "braces", "boards",
                  "boards_class", "board_width", "board_thickness", "tube_profile", "joints", "position", "rotation_deg", "rotation",
                  "class", "reflectivity", "on_ground", "feet"});
  s->bays = count(map, "bays", 3, 1, 200);
  s->bayLength = length(map, "bay_length", 2.5);
  s->width = length(map, "width", 1.0);
  s->lifts = count(map, "lifts", 4, 1, 200);
  s->liftHeight = length(map, "lift_height", 2.0);
  s->braces = map.boolean("braces", true);
  s->boards = map.text("boards", "all");
  if (s->boards != "all" && s->boards != "top" && s->boards != "none")
    failUnknown(map, map.child("boards"), "boards value", s->boards, {"all", "top", "none"});
  if (const YAML::Node n = map.child("boards_class")) {
    const std::string name = n.IsScalar() ? n.Scalar() : "";
    if (!parseClassName(name.c_str(), s->boardsClass) || s->boardsClass == SemanticClass::kNone)
      failUnknown(map, n, "boards_class", name, {"ground", "structure", "parallelepiped", "tree", "robot", "other"});
  }
  s->boardWidth = length(map, "board_width", 0.225);
  s->boardThickness = length(map, "board_thickness", 0.038);
  s->tube = roleProfile(map, "tube_profile", makeProfile(ProfileKind::kRoundTube, 0.0483, 0.0483, 0.004));
  readCommon(map, context, *s, true);
  map.finish({"type", "name"});
  return s;
}

}  // namespace trellis
