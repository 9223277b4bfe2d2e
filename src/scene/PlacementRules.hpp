#pragma once
// Where the copies of a scattered object go (boxes of a set, trees, mesh copies): at a drawn
// distance and uniform bearing from a centre or from a named object, and never inside the
// keep-out zone of named objects (their bounding box in this cloud, grown by a margin).
#include <map>
#include <string>
#include <vector>

#include "trellis/scene/SceneReading.hpp"

namespace trellis {

struct PlacementRules {
  bool byDistance = false;
  Param distance = Param::fixed(0);
  Vec3 centre = Vec3::Zero();
  std::string around;  // a named object: the ring's centre is its bounding box's (x, y)
  std::vector<std::string> keepOut;
  double keepOutMargin = 0;

  // centre + distance at a uniform bearing (draws "distance" and "bearing_deg").
  Vec3 ringPoint(Drawer& drawer, const DrawState& state) const;
  // Whether `box` enters a keep-out zone.
  bool keptOut(const OrientedBox& box, const DrawState& state) const;
  bool any() const { return byDistance || !keepOut.empty(); }
};

// distance / centre / around (one of centre and around), as trees have always read distance and
// centre; the names are checked against earlier objects by the scene reader.
void readRing(YamlMap& map, PlacementRules& rules, ObjectTemplate& object);
// keep_out: [name, ...] and keep_out_margin.
void readKeepOut(YamlMap& map, PlacementRules& rules, ObjectTemplate& object);

// The bounding box, in the world, of a MeshGroup placed by `transform`, as an oriented box.
OrientedBox placedBounds(const MeshGroup& group, const Eigen::Affine3d& transform);

}  // namespace trellis
