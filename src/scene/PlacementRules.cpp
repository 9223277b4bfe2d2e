#include "trellis/scene/PlacementRules.hpp"

#include <cmath>

namespace trellis {

namespace {
const Param kBearing{Param::Kind::kUniform, 0, 360, {}, false};
}  // namespace

Vec3 PlacementRules::ringPoint(Drawer& drawer, const DrawState& state) const {
  Vec3 at = centre;
  if (!around.empty() && state.named) {
    const auto found = state.named->find(around);
    if (found != state.named->end()) at = Vec3(found->second.center().x(), found->second.center().y(), 0);
  }
  const double r = drawer(distance, "distance");
  const double bearing = drawer(kBearing, "bearing_deg") * M_PI / 180.0;
  return at + Vec3(r * std::cos(bearing), r * std::sin(bearing), 0);
}

bool PlacementRules::keptOut(const OrientedBox& box, const DrawState& state) const {
  if (keepOut.empty() || !state.named) return false;
  for (const auto& name : keepOut) {
    const auto found = state.named->find(name);
    if (found == state.named->end() || found->second.isEmpty()) continue;
    OrientedBox zone;
    zone.pose.translation() = found->second.center();
    zone.halfExtents = 0.5 * found->second.sizes() + Vec3::Constant(keepOutMargin);
    if (zone.overlaps(box)) return true;
  }
  return false;
}

void readRing(YamlMap& map, PlacementRules& rules, ObjectTemplate& object) {
  if (map.has("distance") && map.has("position"))
    map.fail(map.child("position"), "give either 'distance' (from 'centre' or 'around') or 'position', not both");
  if (map.has("centre") && map.has("around"))
    map.fail(map.child("around"), "give either 'centre' or 'around' (a named object), not both");
  if ((map.has("centre") || map.has("around")) && !map.has("distance"))
    map.fail(map.has("centre") ? map.child("centre") : map.child("around"),
             "'" + std::string(map.has("centre") ? "centre" : "around") + "' needs 'distance', e.g. distance: {uniform: [1, 6]}");
  if (!map.has("distance")) return;
  rules.byDistance = true;
  rules.distance = requireParam(map, "distance");
  requireAtLeast(map, "distance", rules.distance, 0.0, false);
  rules.centre = map.vec3("centre", Vec3::Zero());
  if (const YAML::Node n = map.child("around")) {
    if (!n.IsScalar()) map.fail(n, "'around' must be the name of an object above this one");
    rules.around = n.Scalar();
    object.references.push_back({rules.around, where(map.file(), n)});
  }
}

void readKeepOut(YamlMap& map, PlacementRules& rules, ObjectTemplate& object) {
  if (const YAML::Node n = map.child("keep_out")) {
    if (!n.IsSequence() || n.size() == 0) map.fail(n, "'keep_out' must be a list of object names, e.g. [tower]");
    for (const auto& name : n) {
      if (!name.IsScalar()) map.fail(name, "'keep_out' must be a list of object names, e.g. [tower]");
      rules.keepOut.push_back(name.Scalar());
      object.references.push_back({name.Scalar(), where(map.file(), name)});
    }
  }
  rules.keepOutMargin = map.number("keep_out_margin", 0.0);
  if (rules.keepOutMargin < 0) map.fail(map.child("keep_out_margin"), "'keep_out_margin' must be >= 0 metres");
  if (map.has("keep_out_margin") && rules.keepOut.empty())
    map.fail(map.child("keep_out_margin"), "'keep_out_margin' needs 'keep_out: [name, ...]'");
}

OrientedBox placedBounds(const MeshGroup& group, const Eigen::Affine3d& transform) {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = -lo;
  for (const auto& mesh : group.meshes)
    for (const auto& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  // Rotation and per-axis scale: the box's axes are the rotation's, its extents scaled.
  const Mat3 linear = transform.linear();
  Mat3 rotation = linear;
  for (int k = 0; k < 3; ++k) rotation.col(k).normalize();
  OrientedBox box;
  box.pose.linear() = rotation;
  box.pose.translation() = transform * (0.5 * (lo + hi)).cast<double>();
  for (int k = 0; k < 3; ++k) box.halfExtents[k] = 0.5 * (hi - lo).cast<double>()[k] * linear.col(k).norm();
  return box;
}

}  // namespace trellis
