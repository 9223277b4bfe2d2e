// `truss`: a parametric truss (Truss.hpp) whose cells, node length, bar width, bracing and pose
// may each be drawn afresh per cloud; or one of listed [node_length, bar_width] variants.
#include <cmath>

#include "trellis/scene/FrameObject.hpp"
#include "trellis/scene/Truss.hpp"

namespace trellis {

namespace {

// `single_diagonal` says what `crossed` always meant (one diagonal per braced face); `crossed`
// stays accepted, as files written before the new word still mean the same truss.
const std::vector<std::string> kStyles = {"orthogonal", "single_diagonal", "crossed", "x_braced"};

class TrussObject : public FrameObject {
 public:
  Param nx, ny, nz, nodeLength, barWidth;
  std::vector<std::pair<double, double>> variants;  // [node length, bar width], picked uniformly
  TextParam style;
  bool outerFacesOnly = true;
  bool joints = true;
  Profile profile;        // kind; its size follows the bar width
  double thickness = 0;   // walls of hollow profiles; 0 = a tenth of the bar width

 protected:
  bool shapeRandom() const override {
    return nx.random() || ny.random() || nz.random() || nodeLength.random() || barWidth.random() ||
           variants.size() > 1 || style.random();
  }

  FrameGeometry drawGeometry(Drawer& drawer, Pose& frame) const override {
    TrussSpec spec;
    spec.nx = static_cast<int>(drawer(nx, "cells.x"));
    spec.ny = static_cast<int>(drawer(ny, "cells.y"));
    spec.nz = static_cast<int>(drawer(nz, "cells.z"));
    if (variants.empty()) {
      spec.nodeLength = drawer(nodeLength, "node_length");
      spec.barWidth = drawer(barWidth, "bar_width");
    } else {
      Param pick;
      pick.kind = Param::Kind::kChoice;
      for (std::size_t i = 0; i < variants.size(); ++i) pick.choices.push_back(static_cast<double>(i));
      const auto i = static_cast<std::size_t>(drawer(pick, "variant"));
      spec.nodeLength = variants[i].first;
      spec.barWidth = variants[i].second;
    }
    const std::string& kind = drawer(style, "style");
    spec.bracing = kind == "crossed" || kind == "single_diagonal" ? Bracing::kDiagonal
                   : kind == "x_braced"                           ? Bracing::kX
                                                                  : Bracing::kNone;
    spec.outerFacesOnly = outerFacesOnly;
    frame = pose.draw(drawer);
    Profile bar = profile;
    bar.width = bar.depth = spec.barWidth;
    bar.thickness = std::min(thickness > 0 ? thickness : 0.1 * spec.barWidth, 0.45 * spec.barWidth);
    const TrussGeometry t = trussGeometry(spec);
    FrameGeometry g;
    for (const auto& b : t.bars) {
      MemberSpec m;
      m.from = b.from;
      m.to = b.to;
      m.profile = bar;
      m.part = b.part;
      g.members.push_back(m);
    }
    if (joints)
      for (const auto& j : t.joints) g.joints.push_back({j, spec.barWidth});
    return g;
  }
};

}  // namespace

std::unique_ptr<ObjectTemplate> readTruss(YamlMap& map, const ReadContext& context) {
  auto t = std::make_unique<TrussObject>();
  map.expectOnly({"type", "name", "style", "cells", "node_length", "bar_width", "variants", "braced_faces",
                  "joints", "profile", "position", "rotation_deg", "rotation", "class", "reflectivity",
                  "on_ground", "feet"});
  t->style = textParam(map, "style", "orthogonal", kStyles);
  const YAML::Node cells = map.child("cells");
  if (cells) {
    if (!cells.IsSequence() || cells.size() != 3)
      map.fail(cells, "'cells' must be [nx, ny, nz], each a whole number or a distribution such as {uniform: [1, 3]}");
    t->nx = readParam(map, cells[0], "cells", true);
    t->ny = readParam(map, cells[1], "cells", true);
    t->nz = readParam(map, cells[2], "cells", true);
    for (const Param* p : {&t->nx, &t->ny, &t->nz})
      if (p->lowest() < 1 || p->highest() > 100) map.fail(cells, "'cells' must each be 1..100 over their whole range");
  } else {
    t->nx = Param::fixed(2);
    t->ny = Param::fixed(2);
    t->nz = Param::fixed(3);
  }
  if (const YAML::Node v = map.child("variants")) {
    if (map.has("node_length") || map.has("bar_width"))
      map.fail(v, "'variants' replaces 'node_length' and 'bar_width'; keep one or the other");
    if (!v.IsSequence() || v.size() == 0)
      map.fail(v, "'variants' must be a list of [node_length, bar_width], e.g. [[2.0, 0.15], [1.5, 0.10]]");
    for (const auto& item : v) {
      const std::vector<double> pair = map.asNumbers(item, "variants");
      if (pair.size() != 2 || pair[0] <= 0 || pair[1] <= 0 || pair[1] >= pair[0])
        map.fail(item, "each variant must be [node_length, bar_width], both > 0 and the width below the length");
      t->variants.emplace_back(pair[0], pair[1]);
    }
  }
  t->nodeLength = param(map, "node_length", 2.0);
  requireAtLeast(map, "node_length", t->nodeLength, 0.0, true);
  t->barWidth = param(map, "bar_width", 0.15);
  requireAtLeast(map, "bar_width", t->barWidth, 0.0, true);
  if (t->barWidth.highest() >= t->nodeLength.lowest())
    map.fail(map.child("bar_width") ? map.child("bar_width") : map.node(),
             "'bar_width' must stay below 'node_length' over their whole ranges, or the bars vanish inside the joints");
  const std::string faces = map.text("braced_faces", "outer");
  if (faces != "outer" && faces != "all") failUnknown(map, map.child("braced_faces"), "braced_faces value", faces, {"outer", "all"});
  t->outerFacesOnly = faces == "outer";
  t->joints = map.boolean("joints", true);
  if (const YAML::Node n = map.child("profile")) {
    Profile fallback;
    fallback.thickness = 0.01;
    t->profile = readProfile(map, n, fallback);
    if (n.IsMap() && n["size"]) map.fail(n["size"], "a truss profile takes its size from 'bar_width'; drop 'size'");
    if (n.IsMap() && n["thickness"]) t->thickness = t->profile.thickness;
  }
  t->pose = readPose(map);
  t->surface = {readClass(map, SemanticClass::kStructure), 0, readReflectivity(map, 0.45), 0};
  readFrameGround(map, context, *t);
  map.finish({"type", "name"});
  return t;
}

}  // namespace trellis
