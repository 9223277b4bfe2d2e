#include "trellis/scene/TreeMesh.hpp"

#include <array>
#include <cmath>
#include <map>

#include "trellis/core/Rng.hpp"
#include "trellis/scene/Primitives.hpp"

namespace trellis {

const std::vector<std::string>& treeSpeciesNames() {
  static const std::vector<std::string> names = {"oak", "pine"};
  return names;
}

namespace {

Surface treeSurface(Part part, float reflectivity) {
  return {SemanticClass::kTree, 0, reflectivity, static_cast<std::uint32_t>(part)};
}

}  // namespace

TreeShape proceduralTree(TreeSpecies species, std::uint64_t shapeSeed) {
  CounterRng rng(shapeSeed, static_cast<std::uint64_t>(species), RngPurpose::kSceneDraw, 0xF0E57);
  TreeShape tree;
  TriangleMesh trunk, branches, foliage;
  trunk.surface = treeSurface(Part::kTrunk, 0.3f);
  branches.surface = treeSurface(Part::kBranch, 0.3f);
  foliage.surface = treeSurface(Part::kFoliage, 0.45f);
  if (species == TreeSpecies::kOak) {
    // A broad crown on a short trunk: ~8 m tall, crown ~7 m across.
    tree.trunkRadius = 0.25;
    tree.trunkHeight = 3.0;
    addFrustum(trunk, Vec3::Zero(), Vec3(0, 0, 4.0), 0.25, 0.15, 10);
    const int count = 5;
    for (int i = 0; i < count; ++i) {
      const double azimuth = 2 * M_PI * (i + rng.uniform(-0.2, 0.2)) / count;
      const double rise = rng.uniform(0.6, 1.0);
      const Vec3 start(0, 0, rng.uniform(2.6, 3.6));
      const Vec3 end = start + 2.6 * Vec3(std::cos(azimuth), std::sin(azimuth), rise).normalized() * 1.3;
      addFrustum(branches, start, end, 0.09, 0.04, 6);
      addBlob(foliage, end + Vec3(0, 0, 0.4), Vec3::Constant(rng.uniform(1.3, 1.8)), 0.15, rng);
    }
    addBlob(foliage, Vec3(0, 0, 5.8), Vec3(2.0, 2.0, 1.6), 0.15, rng);
  } else {
    // A tall narrow cone of tiers on a long trunk: ~12 m tall, ~4.5 m across at the base.
    tree.trunkRadius = 0.2;
    tree.trunkHeight = 3.0;
    addFrustum(trunk, Vec3::Zero(), Vec3(0, 0, 11.0), 0.2, 0.05, 8);
    const int tiers = 4;
    for (int i = 0; i < tiers; ++i) {
      const double base = 2.5 + 2.1 * i;
      const double radius = (2.3 - 0.45 * i) * rng.uniform(0.9, 1.1);
      const Vec3 lean(rng.uniform(-0.1, 0.1), rng.uniform(-0.1, 0.1), 0);
      addFrustum(foliage, Vec3(0, 0, base) + lean, Vec3(0, 0, base + 3.2) + lean, radius, 0.0, 12);
    }
    // Stubs of branches below the crown, where the trunk shows.
    for (int i = 0; i < 4; ++i) {
      const double azimuth = rng.uniform(0, 2 * M_PI);
      const Vec3 start(0, 0, rng.uniform(1.6, 2.5));
      addFrustum(branches, start, start + Vec3(std::cos(azimuth), std::sin(azimuth), 0.3) * 0.8, 0.04, 0.015, 5);
    }
  }
  Eigen::Vector3f lo = foliage.vertices.front(), hi = lo;
  for (const auto& v : foliage.vertices) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  tree.crownCentre = (0.5 * (lo + hi)).cast<double>();
  tree.crownHalf = (0.5 * (hi - lo)).cast<double>();
  tree.mesh.name = treeSpeciesNames()[static_cast<std::size_t>(species)];
  tree.mesh.meshes = {std::move(trunk), std::move(branches), std::move(foliage)};
  return tree;
}

}  // namespace trellis
