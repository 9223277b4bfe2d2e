#pragma once
// Procedural trees: trunk, branches and foliage as closed meshes (class tree, parts trunk,
// branch, foliage), in the tree's frame (base of the trunk at the origin, z up). A species preset
// fixes the proportions; the shape seed varies branch directions and crown lumps.
#include <cstdint>
#include <string>
#include <vector>

#include "trellis/scene/Scene.hpp"

namespace trellis {

enum class TreeSpecies { kOak, kPine };

const std::vector<std::string>& treeSpeciesNames();  // YAML names, in TreeSpecies order

struct TreeShape {
  MeshGroup mesh;
  double trunkRadius = 0;  // at the base
  double trunkHeight = 0;  // up to where the crown hides it
  // The crown's bounding box in the tree frame: a solid too, so no sensor starts inside foliage.
  Vec3 crownCentre = Vec3::Zero();
  Vec3 crownHalf = Vec3::Zero();
};

TreeShape proceduralTree(TreeSpecies species, std::uint64_t shapeSeed);

}  // namespace trellis
