// `trees` (procedural oak / pine, or any mesh, scattered on the ground) and `mesh` (a mesh file
// placed by scale, rotation and translation). Both place shared meshes by transform, so a fresh
// draw only moves Embree instances.
#include <cmath>

#include "trellis/core/Error.hpp"
#include "trellis/scene/MeshFile.hpp"
#include "trellis/scene/PlacementRules.hpp"
#include "trellis/scene/SceneReading.hpp"
#include "trellis/scene/TreeMesh.hpp"

namespace trellis {

namespace {

// A set of copies of shared meshes, each at a drawn position (or distance and bearing from a
// centre), scale and yaw, standing on the ground when asked.
class Scatter : public ObjectTemplate {
 public:
  std::vector<std::vector<std::shared_ptr<const MeshGroup>>> shapes;  // per option, its variants
  std::vector<double> trunkRadius, trunkHeight;                       // per option; 0 = no solid
  std::vector<std::vector<std::pair<Vec3, Vec3>>> crowns;            // per option and variant: centre, half
  TextParam option;  // which entry of `shapes` (species); one entry when a mesh file is given
  Param count = Param::fixed(1);
  PlacementRules rules;
  Vec3Param position = Vec3Param::fixed(Vec3::Zero());
  Vec3Param scale = Vec3Param::fixed(Vec3::Ones());
  PoseParam rotation;  // mesh: any rotation
  bool yawOnly = true; // trees: about z only, by yawDeg
  Param yawDeg{Param::Kind::kUniform, 0, 360, {}, false};
  GroundRule onGround = GroundRule::kOrigin;
  bool solid = false;  // mesh: its bounding box is a solid
  std::string copyName = "copies";

  bool random() const override {
    return option.random() || count.random() || rules.distance.random() || position.random() || scale.random() ||
           rotation.random() || (yawOnly && yawDeg.random()) || !rules.around.empty();
  }

  void draw(Scene& scene, Drawer& drawer, const DrawState& state) const override {
    const auto n = static_cast<int>(drawer(count, "count"));
    for (int j = 0; j < n; ++j) {
      Drawer copy = drawer.copy(static_cast<std::uint64_t>(j), copyName + "[" + std::to_string(j) + "]");
      // A copy inside a keep-out zone is drawn again from its stream, and dropped after 100 tries
      // (as boxes that overlap); without keep_out there is one draw, as there always was.
      const int attempts = rules.keepOut.empty() ? 1 : 100;
      for (int attempt = 0; attempt < attempts; ++attempt)
        if (drawCopy(scene, copy, state)) break;
    }
  }

 private:
  bool drawCopy(Scene& scene, Drawer& copy, const DrawState& state) const {
    {
      const std::string& word = copy(option, "species");
      std::size_t which = 0;
      while (option.options.size() > 1 && option.options[which] != word) ++which;
      const auto& variants = shapes[which];
      const auto variant = static_cast<std::size_t>(copy.rng().uniform() * static_cast<double>(variants.size()));
      Vec3 at = rules.byDistance ? rules.ringPoint(copy, state) : copy(position, "position");
      if (onGround == GroundRule::kOrigin && scene.groundHeight) at.z() += scene.groundHeight(at.x(), at.y());
      const Vec3 s = copy(scale, "scale");
      Mat3 r;
      if (yawOnly) r = Eigen::AngleAxisd(copy(yawDeg, "yaw_deg") * M_PI / 180.0, Vec3::UnitZ()).matrix();
      else r = rotation.draw(copy).linear();
      const auto& shape = variants[std::min(variant, variants.size() - 1)];
      Eigen::Affine3d transform = Eigen::Affine3d::Identity();
      transform.translate(at).rotate(r).scale(s);
      if (onGround == GroundRule::kRest && scene.groundHeight) {
        double lowest = 1e300;
        for (const auto& mesh : shape->meshes)
          for (const auto& v : mesh.vertices) {
            const Vec3 w = transform * v.cast<double>();
            lowest = std::min(lowest, w.z() - scene.surfaceAt(w.x(), w.y()));
          }
        at.z() += at.z() - lowest;
        transform = Eigen::Affine3d::Identity();
        transform.translate(at).rotate(r).scale(s);
      }
      if (rules.keptOut(placedBounds(*shape, transform), state)) return false;
      const std::uint32_t id = scene.nextInstance++;
      scene.placed.push_back({shape, transform, id});
      if (trunkRadius[which] > 0) {
        OrientedBox trunk;
        trunk.pose.linear() = r;
        trunk.pose.translation() = at + r * Vec3(0, 0, 0.5 * trunkHeight[which] * s.z());
        trunk.halfExtents = Vec3(trunkRadius[which] * s.x(), trunkRadius[which] * s.y(), 0.5 * trunkHeight[which] * s.z());
        scene.solids.push_back(trunk);
        const auto& [crownCentre, crownHalf] = crowns[which][std::min(variant, variants.size() - 1)];
        OrientedBox crown;
        crown.pose.linear() = r;
        crown.pose.translation() = at + r * crownCentre.cwiseProduct(s);
        crown.halfExtents = crownHalf.cwiseProduct(s);
        scene.solids.push_back(crown);
      } else if (solid) {
        scene.solids.push_back(placedBounds(*variants.front(), transform));
      }
    }
    return true;
  }
};

void readScale(YamlMap& map, Scatter& s) {
  const YAML::Node n = map.child("scale");
  if (!n) return;
  if (n.IsSequence()) {
    s.scale = readVec3Param(map, n, "scale");
  } else {
    const Param uniform = readParam(map, n, "scale");
    s.scale = {{uniform, uniform, uniform}};
    // One draw for all three axes: the same stream value, as the axes share the distribution.
    if (uniform.random()) map.fail(n, "a random 'scale' needs one distribution per axis: [sx, sy, sz]");
  }
  requireAtLeast(map, "scale", s.scale, 0.0, true);
}

void readWhere(YamlMap& map, Scatter& s) {
  readRing(map, s.rules, s);
  if (!s.rules.byDistance) s.position = vec3Param(map, "position", Vec3::Zero());
  readKeepOut(map, s.rules, s);
  s.count = param(map, "count", 1, true);
  requireAtLeast(map, "count", s.count, 0, false);
  requireAtMost(map, "count", s.count, 100000);
}

}  // namespace

std::unique_ptr<ObjectTemplate> readTrees(YamlMap& map, const ReadContext& context) {
  auto s = std::make_unique<Scatter>();
  map.expectOnly({"type", "name", "species", "mesh", "variants", "count", "distance", "centre", "around",
                  "position", "scale", "on_ground", "reflectivity", "yaw_deg", "keep_out", "keep_out_margin"});
  s->copyName = "trees";
  if (map.has("yaw_deg")) s->yawDeg = param(map, "yaw_deg", 0.0);
  const int variants = static_cast<int>(map.integer("variants", 3));
  if (variants < 1 || variants > 16) map.fail(map.child("variants"), "'variants' must be 1..16 shapes per species");
  if (const YAML::Node meshNode = map.child("mesh")) {
    if (map.has("species")) map.fail(meshNode, "give either 'species' (procedural) or 'mesh' (a file), not both");
    const std::string path = context.resolve(meshNode.Scalar());
    context.reads(path);
    try {
      s->shapes.push_back({loadMeshFile(path, {SemanticClass::kTree, 0, readReflectivity(map, 0.4), 0})});
    } catch (const Error& e) {
      map.fail(meshNode, std::string(e.what()) + "; paths are relative to the scene file's folder");
    }
    s->option = {{"mesh"}};
    s->trunkRadius.push_back(0);
    s->trunkHeight.push_back(0);
  } else {
    s->option = textParam(map, "species", "oak", treeSpeciesNames());
    for (const auto& name : treeSpeciesNames()) {
      const auto species = name == "oak" ? TreeSpecies::kOak : TreeSpecies::kPine;
      std::vector<std::shared_ptr<const MeshGroup>> shapes;
      std::vector<std::pair<Vec3, Vec3>> crowns;
      TreeShape shape;
      for (int v = 0; v < variants; ++v) {
        shape = proceduralTree(species, static_cast<std::uint64_t>(v));
        shapes.push_back(std::make_shared<MeshGroup>(shape.mesh));
        crowns.emplace_back(shape.crownCentre, shape.crownHalf);
      }
      s->shapes.push_back(shapes);
      s->crowns.push_back(crowns);
      s->trunkRadius.push_back(shape.trunkRadius);
      s->trunkHeight.push_back(shape.trunkHeight);
    }
    // Keep only the species that can be drawn, in the option's order.
    std::vector<std::vector<std::shared_ptr<const MeshGroup>>> kept;
    std::vector<double> radius, height;
    std::vector<std::vector<std::pair<Vec3, Vec3>>> crowns;
    for (const auto& word : s->option.options) {
      const std::size_t i = word == "oak" ? 0 : 1;
      kept.push_back(s->shapes[i]);
      crowns.push_back(s->crowns[i]);
      radius.push_back(s->trunkRadius[i]);
      height.push_back(s->trunkHeight[i]);
    }
    s->shapes = kept;
    s->trunkRadius = radius;
    s->trunkHeight = height;
    s->crowns = crowns;
    // Procedural trees carry bark 0.3 and foliage 0.45 unless one reflectivity is asked for.
    if (map.has("reflectivity")) {
      const float reflectivity = readReflectivity(map, 0.4);
      for (auto& options : s->shapes)
        for (auto& shape : options) {
          auto own = std::make_shared<MeshGroup>(*shape);
          for (auto& mesh : own->meshes) mesh.surface.reflectivity = reflectivity;
          shape = own;
        }
    }
  }
  readWhere(map, *s);
  readScale(map, *s);
  s->onGround = readGroundRule(map, context, GroundRule::kOrigin, GroundRule::kOrigin, true);
  map.finish({"type", "name"});
  return s;
}

std::unique_ptr<ObjectTemplate> readMeshObject(YamlMap& map, const ReadContext& context) {
  auto s = std::make_unique<Scatter>();
  map.expectOnly({"type", "name", "file", "class", "reflectivity", "part", "count", "distance", "centre", "around",
                  "position", "scale", "rotation", "rotation_deg", "on_ground", "solid", "keep_out", "keep_out_margin"});
  s->copyName = "meshes";
  const YAML::Node fileNode = map.requireChild("file");
  const Surface surface{readClass(map, SemanticClass::kOther), 0, readReflectivity(map, 0.5), readPart(map, 0)};
  const std::string path = context.resolve(fileNode.Scalar());
  context.reads(path);
  try {
    s->shapes.push_back({loadMeshFile(path, surface)});
  } catch (const Error& e) {
    map.fail(fileNode, std::string(e.what()) + "; paths are relative to the scene file's folder");
  }
  s->option = {{"mesh"}};
  s->trunkRadius.push_back(0);
  s->trunkHeight.push_back(0);
  readWhere(map, *s);
  readScale(map, *s);
  s->rotation = readPose(map);
  s->yawOnly = false;
  s->onGround = readGroundRule(map, context, GroundRule::kOrigin, GroundRule::kNone, true);
  s->solid = map.boolean("solid", false);
  map.finish({"type", "name"});
  return s;
}

}  // namespace trellis
