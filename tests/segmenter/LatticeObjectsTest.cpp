// The improved object test and feet growth on an analytic scan of bars, a beam, a bar lying on the
// ground and two tree crowns: lattice objects stay, crowns go; the lattice reaches into the
// near-ground band, the ground does not; organized and dense (projected) clouds agree.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "trellis/segmenter/LatticeObjects.hpp"
#include "trellis/segmenter/Segmenter.hpp"
#include "Backends.hpp"

using namespace trellis::segmenter;

namespace {
constexpr std::uint32_t kGround = 1, kStructure = 2, kTree = 4;

struct Kept {
  double structure = 0, tree = 0;  // fractions of the class's candidates kept
};

Kept keptFractions(const trellis::LabelledCloud& cloud, const std::vector<std::uint8_t>& candidate,
                   const std::vector<std::uint8_t>& keep) {
  double s = 0, sKept = 0, t = 0, tKept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!candidate[i]) continue;
    if (cloud.classes[i] == kStructure) {
      ++s;
      sKept += keep[i];
    } else if (cloud.classes[i] == kTree) {
      ++t;
      tKept += keep[i];
    }
  }
  return {sKept / s, tKept / t};
}

std::vector<std::uint8_t> offTheGround(const trellis::LabelledCloud& cloud) {
  std::vector<std::uint8_t> candidate(cloud.points.size(), 0);
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    candidate[i] = cloud.hasReturn(i) && cloud.classes[i] != kGround;
  return candidate;
}

// Kept shares of a lattice (structure) and of the class-6 clutter beside it, with bridge_gaps on
// and off.
struct KeptShares {
  double structure = 0, other = 0;
  std::size_t others = 0;
};
KeptShares keptWithGaps(const trellis::LabelledCloud& cloud, bool bridge) {
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  ObjectConfig config;
  config.bridgeGaps = bridge;
  const std::vector<std::uint8_t> kept = latticeObjects(cloud, scanGridOf(cloud, config), candidate, config);
  std::size_t structure = 0, structureKept = 0, other = 0, otherKept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!candidate[i]) continue;
    (cloud.classes[i] == kStructure ? structure : other) += 1;
    (cloud.classes[i] == kStructure ? structureKept : otherKept) += kept[i];
  }
  return {static_cast<double>(structureKept) / static_cast<double>(structure),
          static_cast<double>(otherKept) / static_cast<double>(other), other};
}
}  // namespace

TEST(LatticeObjects, KeepsBarsDropsCrowns) {
  const trellis::LabelledCloud cloud = trellis::test::scanBarsAndCrowns();
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  const Kept kept = keptFractions(cloud, candidate, latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, ObjectConfig{}));
  EXPECT_GT(kept.structure, 0.98);
  EXPECT_LT(kept.tree, 0.02);
}

// A wall (class other) just behind a post, and a concrete block beside the lattice: big flat things
// beside and under a lattice do not ride on its vote (they are surfaces: wide and flat, over
// 1 m^2), and the lattice keeps its own. (A member flush with a surface merges with it in the
// scan: segmenter/README.md, "ambiguous cases".)
TEST(LatticeObjects, SurfacesTouchingALatticeAreNotStructure) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes = trellis::test::barsAndBeam(ground);
  boxes.push_back({{2.3f, -1.5f, ground}, {2.6f, 0.6f, ground + 2.5f}, 6});         // wall behind the post at (2, 0.5)
  boxes.push_back({{3.0f, -4.0f, ground}, {4.0f, -2.6f, ground + 1.6f}, 6});        // block beside the lattice
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, -ground, 1);
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  const std::vector<std::uint8_t> kept = latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, ObjectConfig{});
  std::size_t structure = 0, structureKept = 0, other = 0, otherKept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!candidate[i]) continue;
    (cloud.classes[i] == kStructure ? structure : other) += 1;
    (cloud.classes[i] == kStructure ? structureKept : otherKept) += kept[i];
  }
  ASSERT_GT(other, 2000u);
  EXPECT_GT(static_cast<double>(structureKept), 0.97 * static_cast<double>(structure));
  EXPECT_LT(static_cast<double>(otherKept), 0.05 * static_cast<double>(other));
}

// A crown grown into a lattice next to the sensor: one object with it, and more points than the
// whole lattice. The object fails its vote and is split where its points' neighbourhoods
// disagree, so the lattice stays and the crown goes (segmenter/README.md, rule 5).
TEST(LatticeObjects, ACrownGrownIntoALatticeDoesNotOutvoteIt) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes;
  for (const float y : {-1.5f, 0.0f, 1.5f})  // three posts 4 m out, two rails along them
    boxes.push_back({{3.9f, y - 0.1f, ground}, {4.1f, y + 0.1f, ground + 4.0f}});
  for (const float z : {1.0f, 2.8f}) boxes.push_back({{3.9f, -1.5f, ground + z}, {4.1f, 1.5f, ground + z + 0.2f}});
  // The first post runs through the crown's edge.
  const std::vector<trellis::test::Ball> crowns = {{{3.0f, -2.4f, ground + 2.0f}, 1.4f}};
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, crowns, -ground, 1);
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  std::size_t structure = 0, tree = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    structure += candidate[i] && cloud.classes[i] == kStructure;
    tree += candidate[i] && cloud.classes[i] == kTree;
  }
  ASSERT_GT(tree, structure);  // the crown would outvote the lattice
  const Kept kept = keptFractions(cloud, candidate, latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, ObjectConfig{}));
  EXPECT_GT(kept.structure, 0.9);
  EXPECT_LT(kept.tree, 0.05);
}

// A wall right beside the sensor (0.2 m off, as a scaffold's building is to a sensor on its
// boards), 4 m long, between the two posts of a frame whose beams run away from it: seen nearly
// edge-on, the wall's square metres in view cover pixels whose facing area (range^2 x solid
// angle) sums to under 1 m^2. Measured on the surface (the pixel steps' parallelogram) it is a surface, and the
// frame keeps its own vote instead of being outvoted by the wall it touches.
TEST(LatticeObjects, SurfacesSeenAtAGrazingAngleAreSurfaces) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes;
  boxes.push_back({{-2.0f, 0.2f, ground}, {2.0f, 0.5f, ground + 4.0f}, 6});  // the wall
  for (const float x : {-2.15f, 2.15f}) {
    boxes.push_back({{x - 0.05f, 0.25f, ground}, {x + 0.05f, 0.35f, ground + 3.5f}});    // posts at its ends
    boxes.push_back({{x - 0.05f, -3.05f, ground}, {x + 0.05f, -2.95f, ground + 3.5f}});  // and 3.3 m off
    boxes.push_back({{x - 0.05f, -2.95f, ground + 2.5f}, {x + 0.05f, 0.25f, ground + 2.6f}});  // beams
  }
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, -ground, 1);
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  const std::vector<std::uint8_t> kept = latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, ObjectConfig{});
  std::size_t structure = 0, structureKept = 0, wall = 0, wallKept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!candidate[i]) continue;
    (cloud.classes[i] == kStructure ? structure : wall) += 1;
    (cloud.classes[i] == kStructure ? structureKept : wallKept) += kept[i];
  }
  ASSERT_GT(wall, 2000u);
  ASSERT_GT(structure, 200u);
  EXPECT_GT(static_cast<double>(structureKept), 0.9 * static_cast<double>(structure));
  EXPECT_LT(static_cast<double>(wallKept), 0.05 * static_cast<double>(wall));
}

// A post standing alone (a lamp post) is one straight member, not a lattice; the same post with an
// arm is kept; and a lone post the view cuts off at its top may be joined to the rest out of view.
TEST(LatticeObjects, LoneMembersAreNotLattices) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes = trellis::test::barsAndBeam(ground);
  boxes.push_back({{-0.1f, 4.9f, ground}, {0.1f, 5.1f, ground + 3.5f}, 6});  // lamp post, 5 m away, in view
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, -ground, 1);
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  for (const bool reject : {true, false}) {
    ObjectConfig config;
    config.rejectLoneMembers = reject;
    const std::vector<std::uint8_t> kept = latticeObjects(cloud, scanGridOf(cloud, config), candidate, config);
    std::size_t post = 0, postKept = 0, structure = 0, structureKept = 0;
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      if (!candidate[i]) continue;
      (cloud.classes[i] == kStructure ? structure : post) += 1;
      (cloud.classes[i] == kStructure ? structureKept : postKept) += kept[i];
    }
    ASSERT_GT(post, 100u);
    EXPECT_GT(static_cast<double>(structureKept), 0.98 * static_cast<double>(structure)) << reject;
    if (reject) {
      EXPECT_EQ(postKept, 0u);
    } else {
      EXPECT_EQ(postKept, post);
    }
  }
}

// A post carrying a slab on its top (a canopy; as a trunk carries its crown's flat facets, which
// the generator's low-poly crowns are): the slab is a surface and goes, and the post is one
// straight member on its own. Touching a surface does not excuse it from the lone-member test as
// the view's edge does (rule 9): it was kept, "cut" by the slab.
TEST(LatticeObjects, ALoneMemberTouchingASurfaceIsStillALoneMember) {
  const float ground = -1.8f;
  constexpr std::uint32_t kPost = 6, kSlab = 3;
  std::vector<trellis::test::Box> boxes = trellis::test::barsAndBeam(ground);
  boxes.push_back({{-0.075f, -5.075f, ground}, {0.075f, -4.925f, ground + 2.8f}, kPost});  // a post 5 m away
  boxes.push_back({{-1.5f, -6.5f, ground + 2.8f}, {1.5f, -3.5f, ground + 3.0f}, kSlab});      // a slab on it
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, -ground, 1);
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  const std::vector<std::uint8_t> kept = latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, ObjectConfig{});
  std::size_t structure = 0, structureKept = 0, post = 0, postKept = 0, slab = 0, slabKept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!candidate[i]) continue;
    const std::uint32_t c = cloud.classes[i];
    (c == kStructure ? structure : c == kPost ? post : slab) += 1;
    (c == kStructure ? structureKept : c == kPost ? postKept : slabKept) += kept[i];
  }
  ASSERT_GT(post, 100u);
  ASSERT_GT(slab, 1000u);
  EXPECT_GT(static_cast<double>(structureKept), 0.98 * static_cast<double>(structure));
  EXPECT_EQ(postKept, 0u);
  EXPECT_EQ(slabKept, 0u);
}

// A hoarding of boards (class other) 1.3 m in front of the sensor, fixed to a frame behind it:
// the 5 mm cracks between the boards show the ground through one pixel, so each board was a
// bounded 0.22 m run across - a flat bar, slender - and the boards passed with the frame. Bridged
// across the cracks the hoarding is wide every way, a surface.
TEST(LatticeObjects, BoardsACrackApartAreASurface) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes;
  for (int k = 0; k < 5; ++k) {  // boards 0.22 m tall, 5 mm apart, 10 mm thick, around the sensor's height
    const float z = -0.56f + 0.225f * static_cast<float>(k);
    boxes.push_back({{1.3f, -1.5f, z}, {1.31f, 1.5f, z + 0.22f}, 6});
  }
  // A building behind: no candidate, as the ground the cracks show in a scaffold deck.
  boxes.push_back({{6.0f, -6.0f, ground}, {6.3f, 6.0f, ground + 6.0f}, 1});
  for (const float y : {-1.4f, 0.0f, 1.4f}) boxes.push_back({{1.45f, y - 0.025f, ground}, {1.5f, y + 0.025f, 1.2f}});
  for (const float z : {0.6f, 1.1f}) boxes.push_back({{1.45f, -1.4f, z}, {1.5f, 1.4f, z + 0.05f}});
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, -ground, 1);
  const KeptShares off = keptWithGaps(cloud, false), on = keptWithGaps(cloud, true);
  ASSERT_GT(on.others, 2000u);
  EXPECT_GT(off.other, 0.2);  // without bridge_gaps the boards pass with the frame
  EXPECT_GT(on.structure, 0.9);
  EXPECT_LT(on.other, 0.05);
}

// Objects are joined point to point within join_distance (0.3 m): a lamp post 0.32 m beside a
// lattice's last post, in the next 0.3 m cell, is its own object - a lone member, rejected. (Cells
// joined to their neighbours joined it to the lattice, which kept it.)
TEST(LatticeObjects, PiecesFartherApartThanTheJoinDistanceAreNotJoined) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes;
  for (const float y : {-1.5f, 0.0f, 1.5f})  // three posts 6 m out, clear of the view's bottom row
    boxes.push_back({{5.9f, y - 0.1f, ground}, {6.1f, y + 0.1f, ground + 4.0f}});
  for (const float z : {1.0f, 2.8f}) boxes.push_back({{5.9f, -1.5f, ground + z}, {6.1f, 1.5f, ground + z + 0.2f}});
  boxes.push_back({{5.91f, 1.92f, ground}, {6.09f, 2.09f, ground + 3.0f}, 6});  // the lamp post, class other
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, -ground, 1);
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  const std::vector<std::uint8_t> kept = latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, ObjectConfig{});
  std::size_t structure = 0, structureKept = 0, post = 0, postKept = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!candidate[i]) continue;
    (cloud.classes[i] == kStructure ? structure : post) += 1;
    (cloud.classes[i] == kStructure ? structureKept : postKept) += kept[i];
  }
  ASSERT_GT(post, 100u);
  EXPECT_GT(static_cast<double>(structureKept), 0.9 * static_cast<double>(structure));
  EXPECT_EQ(postKept, 0u);
}

// A crown grown into a lattice that outvotes it: a frame of five posts and three rails 5 m out,
// a 0.4 m box beam running away from the sensor along its foot (seen at a grazing angle, wide
// every way and not flat: no surface), and a 0.9 m crown against the middle post. The object
// passes and is not split, so the crown rode on it. Its wide patch spreads over the 0.9 m
// neighbourhoods both ways, the beam's stays within a member's section of its axis: the crown
// goes, the beam and the frame stay (segmenter/README.md, rule 5).
TEST(LatticeObjects, ACrownCarriedByAPassingLatticeIsNotStructure) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes;
  for (const float y : {-3.0f, -1.5f, 0.0f, 1.5f, 3.0f})
    boxes.push_back({{4.9f, y - 0.1f, ground}, {5.1f, y + 0.1f, ground + 4.0f}});
  for (const float z : {1.0f, 2.2f, 3.4f}) boxes.push_back({{4.9f, -3.0f, ground + z}, {5.1f, 3.0f, ground + z + 0.2f}});
  boxes.push_back({{0.8f, -3.5f, ground}, {5.1f, -3.1f, ground + 0.4f}});  // the heavy beam, 0.4 m
  const std::vector<trellis::test::Ball> crowns = {{{5.0f, 0.0f, ground + 2.8f}, 0.9f}};
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, crowns, -ground, 1);
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  std::size_t structure = 0, tree = 0, beam = 0, beamKept = 0;
  const std::vector<std::uint8_t> kept = latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, ObjectConfig{});
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!candidate[i]) continue;
    structure += cloud.classes[i] == kStructure;
    tree += cloud.classes[i] == kTree;
    if (cloud.classes[i] == kStructure && cloud.points[i].x() < 4.5f) {
      ++beam;
      beamKept += kept[i];
    }
  }
  ASSERT_GT(structure, tree);  // the lattice outvotes the crown
  ASSERT_GT(tree, 1000u);
  ASSERT_GT(beam, 500u);
  const Kept fractions = keptFractions(cloud, candidate, kept);
  EXPECT_GT(fractions.structure, 0.95);
  EXPECT_GT(static_cast<double>(beamKept), 0.95 * static_cast<double>(beam));
  EXPECT_LT(fractions.tree, 0.05);
}

TEST(LatticeObjects, WideObjectsFailWhateverTheirRange) {
  // With a 10 m "member" width crowns pass as lattice; with 5 cm the 0.2 m bars fail.
  const trellis::LabelledCloud cloud = trellis::test::scanBarsAndCrowns();
  const std::vector<std::uint8_t> candidate = offTheGround(cloud);
  ObjectConfig wide;
  wide.maxMemberWidth = 10.0;
  EXPECT_GT(keptFractions(cloud, candidate, latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, wide)).tree, 0.5);
  ObjectConfig narrow;
  narrow.maxMemberWidth = 0.05;
  EXPECT_LT(keptFractions(cloud, candidate, latticeObjects(cloud, scanGridOf(cloud, ObjectConfig{}), candidate, narrow)).structure, 0.5);
}

TEST(LatticeObjects, DenseCloudsAreProjectedFirst) {
  // The same returns in shuffled order as a height-1 cloud (the authors' files) decide the same.
  const trellis::LabelledCloud organized = trellis::test::scanBarsAndCrowns();
  trellis::LabelledCloud dense;
  dense.labels = organized.labels;
  for (std::size_t i = 0; i < organized.points.size(); ++i) {
    if (!organized.hasReturn(i)) continue;
    dense.points.push_back(organized.points[i]);
    dense.classes.push_back(organized.classes[i]);
  }
  std::vector<std::size_t> order(dense.points.size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = i;
  std::shuffle(order.begin(), order.end(), std::mt19937(5));
  trellis::LabelledCloud shuffled = dense;
  for (std::size_t i = 0; i < order.size(); ++i) {
    shuffled.points[i] = dense.points[order[i]];
    shuffled.classes[i] = dense.classes[order[i]];
  }
  shuffled.width = static_cast<std::uint32_t>(shuffled.points.size());
  shuffled.height = 1;
  const std::vector<std::uint8_t> candidate = offTheGround(shuffled);
  const Kept kept = keptFractions(shuffled, candidate, latticeObjects(shuffled, scanGridOf(shuffled, ObjectConfig{}), candidate, ObjectConfig{}));
  EXPECT_GT(kept.structure, 0.97);
  EXPECT_LT(kept.tree, 0.03);
}

TEST(LatticeObjects, EmptyDenseCloudsHaveNoObjects) {
  // No points, but a whole grid to project onto (the config's): the walks see empty lines only.
  trellis::LabelledCloud empty;
  empty.height = 1;
  const ScanGrid grid = scanGridOf(empty, ObjectConfig{});
  ASSERT_GT(grid.rows * grid.columns, 0);
  EXPECT_TRUE(latticeObjects(empty, grid, {}, ObjectConfig{}).empty());
  EXPECT_EQ(slenderShare(empty, grid, {}, ObjectConfig{}), 0.0);
}

class Feet : public ::testing::TestWithParam<Implementation> {};

TEST_P(Feet, LatticeReachesIntoTheBandGroundDoesNot) {
  const trellis::LabelledCloud cloud = trellis::test::scanBarsAndCrowns();
  const float groundZ = -1.8f, band = 0.3f;  // a rough-terrain band: bar feet are seen from ~4 m on
  const Eigen::Vector4f plane(0, 0, 1, -groundZ);
  SegmenterConfig config;
  config.feet.enabled = true;

  PointSets sets;
  sets.reset(cloud);
  std::size_t barsInBand = 0;
  for (int i : sets.validIds) {
    const auto u = static_cast<std::size_t>(i);
    const bool near = cloud.points[u].z() - groundZ <= band;
    const bool lattice = cloud.classes[u] == kStructure;
    sets.nearGround[u] = near;
    sets.structure[u] = !near && lattice;  // as after the object test
    if (near) sets.nearIds.push_back(i);
    barsInBand += near && lattice;
  }
  ASSERT_GT(barsInBand, 100u);  // the feet and the lying bar
  trellis::test::withBackend(GetParam(), cloud, config, sets, [&](auto& backend) {
    pipeline::feetStage(cloud, config.feet, plane, band, backend, sets);
  });
  std::size_t barsGrown = 0, groundGrown = 0;
  for (int i : sets.nearIds) {
    const auto u = static_cast<std::size_t>(i);
    barsGrown += sets.structure[u] && cloud.classes[u] == kStructure;
    groundGrown += sets.structure[u] && cloud.classes[u] == kGround;
  }
  EXPECT_GT(static_cast<double>(barsGrown), 0.6 * static_cast<double>(barsInBand));
  EXPECT_LT(groundGrown, barsGrown / 10);
}

INSTANTIATE_TEST_SUITE_P(Backends, Feet, trellis::test::kImplementations, trellis::test::implementationLabel);

TEST(Improved, SeparatesLatticeFromCrownsInBothImplementations) {
  const trellis::LabelledCloud cloud = trellis::test::scanBarsAndCrowns();
  SegmenterConfig config = loadSegmenterConfig(std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs/improved.yaml");
  double f1[2] = {0, 0};
  int k = 0;
  for (const Implementation implementation : {Implementation::kReference, Implementation::kFast}) {
    config.implementation = implementation;
    f1[k++] = trellis::test::structureF1(cloud, makeSegmenter(config)->segment(cloud).structure);
  }
  EXPECT_GT(f1[0], 0.98);
  EXPECT_GT(f1[1], 0.98);
  EXPECT_NEAR(f1[0], f1[1], 0.005);
}

// A lamp's board fixed to the front of a frame's rails: 0.8 x 0.8 m, flat, facing the sensor 5 m
// off. Its 0.64 m^2 are under a surface's 1 m^2, so it joined the frame's object and rode on its
// vote (all of it kept). It is bigger than a node of members meeting in one plane (0.56 m^2 at 0.4 m members) and
// spreads both ways beyond a member's section: a flat board, not structure (its rim, not wide,
// still rides: ~19 %). The frame - posts, rails and a 0.4 m box beam running towards the sensor,
// whose flank is flat but within a member's section of its axis - stays (segmenter/README.md,
// rule 8).
TEST(LatticeObjects, AFlatBoardCarriedByAPassingLatticeIsNotStructure) {
  const float ground = -1.8f;
  std::vector<trellis::test::Box> boxes;
  for (const float y : {-3.0f, -1.5f, 0.0f, 1.5f, 3.0f})
    boxes.push_back({{4.9f, y - 0.1f, ground}, {5.1f, y + 0.1f, ground + 4.0f}});
  for (const float z : {1.0f, 2.2f, 3.4f}) boxes.push_back({{4.9f, -3.0f, ground + z}, {5.1f, 3.0f, ground + z + 0.2f}});
  boxes.push_back({{4.85f, 0.35f, ground + 1.3f}, {4.9f, 1.15f, ground + 2.1f}, 6});  // the board, on the rails
  boxes.push_back({{3.0f, -2.9f, ground + 3.6f}, {4.9f, -2.5f, ground + 4.0f}});  // a 0.4 m beam towards the sensor
  const trellis::LabelledCloud cloud = trellis::test::scanScene(boxes, {}, -ground, 1);
  const KeptShares kept = keptWithGaps(cloud, true);
  ASSERT_GT(kept.others, 300u);
  EXPECT_GT(kept.structure, 0.95);
  EXPECT_LT(kept.other, 0.2);
}
