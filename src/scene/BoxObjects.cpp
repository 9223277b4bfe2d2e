// `box` (one parallelepiped) and `parallelepipeds` (a randomized set of them, the paper's
// training clutter: ARCHITECTURE.md, "Scenes").
#include <cmath>

#include "trellis/scene/Builders.hpp"
#include "trellis/scene/PlacementRules.hpp"
#include "trellis/scene/SceneReading.hpp"

namespace trellis {

namespace {

TriangleMesh parallelepipedMesh(const Pose& pose, const Vec3& size, double wall, const Surface& surface) {
  if (wall <= 0) {
    TriangleMesh mesh = boxMesh(pose, size, surface);
    return mesh;
  }
  // A hollow box: a rectangular tube along x, open at both ends, walls `wall` thick.
  Profile tube;
  tube.kind = ProfileKind::kHollowBox;
  tube.width = size.y();
  tube.depth = size.z();
  tube.thickness = std::min(wall, 0.45 * std::min(size.y(), size.z()));
  Pose start = pose;
  start.translation() = pose * Vec3(-0.5 * size.x(), 0, 0);
  return profileMesh(tube, size.x(), start, surface);
}

// Moves a box (centre and axes in `box`) so it meets the ground by `rule`; with kRest its
// lowest corner ends the drawn centre z above the ground under that corner.
void meetGround(OrientedBox& box, GroundRule rule, const Scene& scene) {
  if (rule == GroundRule::kNone || !scene.groundHeight) return;
  const Vec3 centre = box.pose.translation();
  if (rule == GroundRule::kOrigin) {
    box.pose.translation().z() += scene.groundHeight(centre.x(), centre.y());
    return;
  }
  double lowest = 1e300;
  for (int i = 0; i < 8; ++i) {
    const Vec3 corner = box.pose * Vec3((i & 1 ? 1 : -1) * box.halfExtents.x(), (i & 2 ? 1 : -1) * box.halfExtents.y(),
                                        (i & 4 ? 1 : -1) * box.halfExtents.z());
    lowest = std::min(lowest, corner.z() - scene.surfaceAt(corner.x(), corner.y()));
  }
  box.pose.translation().z() += centre.z() - lowest;
}

class BoxObject : public ObjectTemplate {
 public:
  PoseParam pose;
  Vec3Param size;
  Surface surface;
  GroundRule onGround = GroundRule::kNone;
  bool random() const override { return pose.random() || size.random(); }
  void draw(Scene& scene, Drawer& drawer, const DrawState&) const override {
    Pose p = pose.draw(drawer);
    const Vec3 s = drawer(size, "size");
    if (onGround != GroundRule::kNone) {
      OrientedBox placed{p, 0.5 * s};
      meetGround(placed, onGround, scene);
      p = placed.pose;
    }
    Surface own = surface;
    own.instance = scene.nextInstance++;
    scene.meshes.push_back(boxMesh(p, s, own));
    scene.solids.push_back({p, 0.5 * s});
  }
};

class Parallelepipeds : public ObjectTemplate {
 public:
  Param count;
  Vec3Param size, position;
  PoseParam rotation;  // only its rotation part is used
  GroundRule onGround = GroundRule::kNone;  // above_ground: kOrigin
  PlacementRules rules;
  double wall = 0;  // > 0: hollow, walls this thick
  bool noOverlap = false;
  double sensorClearance = 0;
  Surface surface;

  bool random() const override {
    return count.random() || size.random() || position.random() || rotation.random() || rules.any();
  }
  bool afterSensor() const override { return sensorClearance > 0; }

  void draw(Scene& scene, Drawer& drawer, const DrawState& state) const override {
    const auto n = static_cast<int>(drawer(count, "count"));
    std::vector<OrientedBox> placed;
    for (int j = 0; j < n; ++j) {
      Drawer box = drawer.copy(static_cast<std::uint64_t>(j), "boxes[" + std::to_string(j) + "]");
      // Overlapping draws are redrawn from the same stream; after many failures the box is
      // dropped rather than the scene failing, and the count drawn stays in the record.
      for (int attempt = 0; attempt < 100; ++attempt) {
        OrientedBox candidate;
        const Vec3 s = box(size, "size");
        candidate.halfExtents = 0.5 * s;
        candidate.pose.translation() = rules.byDistance ? rules.ringPoint(box, state) : box(position, "position");
        if (onGround == GroundRule::kOrigin && scene.groundHeight)
          candidate.pose.translation().z() += scene.groundHeight(candidate.pose.translation().x(),
                                                                 candidate.pose.translation().y());
        candidate.pose.linear() = rotation.draw(box).linear();
        if (onGround == GroundRule::kRest) meetGround(candidate, onGround, scene);
        if (state.sensorPose) pushOff(candidate, state.sensorPose->translation());
        bool clash = rules.keptOut(candidate, state);
        if (noOverlap)
          for (const auto& other : placed) clash = clash || candidate.overlaps(other);
        if (clash) continue;
        placed.push_back(candidate);
        Surface own = surface;
        own.instance = scene.nextInstance++;
        scene.meshes.push_back(parallelepipedMesh(candidate.pose, s, wall, own));
        scene.solids.push_back(candidate);
        break;
      }
    }
  }

 private:
  // Moves the box straight away from the sensor until its surface is sensorClearance off it.
  void pushOff(OrientedBox& box, const Vec3& sensor) const {
    for (int step = 0; step < 50; ++step) {
      const double gap = box.distance(sensor);
      if (gap >= sensorClearance) return;
      Vec3 away = box.pose.translation() - sensor;
      if (away.norm() < 1e-9) away = Vec3::UnitX();
      box.pose.translation() += away.normalized() * (sensorClearance - gap + 1e-3);
    }
  }
};

}  // namespace

std::unique_ptr<ObjectTemplate> readBoxObject(YamlMap& map, const ReadContext& context) {
  auto box = std::make_unique<BoxObject>();
  map.expectOnly({"type", "name", "size", "position", "rotation_deg", "rotation", "class", "reflectivity", "on_ground"});
  box->pose = readPose(map);
  box->size = readVec3Param(map, map.requireChild("size"), "size");
  requireAtLeast(map, "size", box->size, 0.0, true);
  box->surface = {readClass(map, SemanticClass::kParallelepiped), 0, readReflectivity(map, 0.5), 0};
  box->onGround = readGroundRule(map, context, GroundRule::kRest, GroundRule::kNone);
  map.finish({"type", "name"});
  return box;
}

std::unique_ptr<ObjectTemplate> readParallelepipeds(YamlMap& map, const ReadContext& context) {
  auto set = std::make_unique<Parallelepipeds>();
  map.expectOnly({"type", "name", "count", "size", "position", "rotation", "rotation_deg", "above_ground", "hollow",
                  "wall", "no_overlap", "sensor_clearance", "class", "reflectivity", "on_ground", "distance",
                  "centre", "around", "keep_out", "keep_out_margin"});
  set->count = requireParam(map, "count", true);
  requireAtLeast(map, "count", set->count, 0, false);
  requireAtMost(map, "count", set->count, 100000);
  set->size = readVec3Param(map, map.requireChild("size"), "size");
  requireAtLeast(map, "size", set->size, 0.0, true);
  readRing(map, set->rules, *set);
  if (!set->rules.byDistance)
    set->position = readVec3Param(map, map.requireChild("position"), "position");
  readKeepOut(map, set->rules, *set);
  set->rotation = readPose(map, "uniform");
  if (map.has("above_ground") && map.has("on_ground"))
    map.fail(map.child("on_ground"), "'above_ground: true' is 'on_ground: origin'; keep one of the two");
  set->onGround = map.boolean("above_ground", false) ? GroundRule::kOrigin : GroundRule::kNone;
  set->onGround = readGroundRule(map, context, GroundRule::kRest, set->onGround);
  const bool hollow = map.boolean("hollow", false);
  set->wall = map.number("wall", 0.02);
  if (set->wall <= 0) map.fail(map.child("wall"), "'wall' must be > 0 metres");
  if (!hollow) {
    if (map.has("wall")) map.fail(map.child("wall"), "'wall' needs 'hollow: true'");
    set->wall = 0;
  }
  set->noOverlap = map.boolean("no_overlap", false);
  set->sensorClearance = map.number("sensor_clearance", 0.0);
  if (set->sensorClearance < 0) map.fail(map.child("sensor_clearance"), "'sensor_clearance' must be >= 0 metres");
  set->surface = {readClass(map, SemanticClass::kParallelepiped), 0, readReflectivity(map, 0.5), 0};
  map.finish({"type", "name"});
  return set;
}

}  // namespace trellis
