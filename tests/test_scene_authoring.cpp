// Scene authoring: objects standing on the ground (on_ground, feet), placement rings and keep-out
// zones of named objects, repetition in lattices (repeat, mirror, patterns, YAML merge keys), the
// parametric lattice families, and sensor stances restricted to some members.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/raycast/EmbreeScene.hpp"
#include "trellis/scene/Builders.hpp"
#include "trellis/scene/PlacementRules.hpp"
#include "trellis/scene/SceneFile.hpp"
#include "trellis/scene/SensorPlacement.hpp"
#include "TempFolder.hpp"

namespace trellis {
namespace {

const std::string kSource = TRELLIS_SOURCE_DIR;

std::string writeTemp(const std::string& name, const std::string& text) {
  // One unique folder per test process (ctest -j runs many at once).
  static const std::filesystem::path dir = test::uniqueTempFolder("test-authoring");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The height of what a ray straight down from high above (x, y) hits (the meshes as the
// scanner sees them, not the ground-height function).
double surfaceBelow(const EmbreeScene& embree, double x, double y) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray = {static_cast<float>(x), static_cast<float>(y), 500, 0, 0, 0, -1, 0, 2000, 0xFFFFFFFFu, 0, 0};
  rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree.handle(), &context, &rh);
  return rh.hit.geomID == RTC_INVALID_GEOMETRY_ID ? -1e9 : 500.0 - rh.ray.tfar;
}

Scene groundOf(const Scene& scene) {
  Scene ground;
  for (const auto& m : scene.meshes)
    if (m.surface.semantic == SemanticClass::kGround) ground.meshes.push_back(m);
  for (const auto& p : scene.placed)
    if (p.group->meshes.front().surface.semantic == SemanticClass::kGround) ground.placed.push_back(p);
  return ground;
}

struct Lowest {
  double gap = 1e9;  // vertex z minus ground height there
  Eigen::Vector3f at = Eigen::Vector3f::Zero();
};

Lowest lowestOf(const Scene& scene, SemanticClass semantic) {
  Lowest l;
  for (const auto& m : scene.worldMeshes()) {
    if (m.surface.semantic != semantic) continue;
    for (const auto& v : m.vertices) {
      const double gap = v.z() - scene.surfaceAt(v.x(), v.y());
      if (gap < l.gap) l = {gap, v};
    }
  }
  return l;
}

const char* kSlopedTerrain =
    "ground: {type: terrain, size: [80, 80], cells: [160, 160], slope: [0.12, -0.05], amplitude: 0.8, "
    "wavelength: 15, seed: 3, yaw_deg: {uniform: [0, 360]}}\n";

// on_ground: the lowest vertex of a lattice, a truss and a box rests on the terrain, per cloud,
// within 1 cm both of the ground height and of the terrain mesh a ray hits.
TEST(OnGround, LatticesTrussesAndBoxesRestOnTerrain) {
  const std::string path = writeTemp("rest.yaml", std::string(kSlopedTerrain) + R"(objects:
  - type: lattice
    on_ground: true
    position: [{uniform: [-10, 10]}, {uniform: [-10, 10]}, 0]
    rotation_deg: [0, 0, {uniform: [0, 360]}]
    profile: {type: l_angle, size: [0.1, 0.1], thickness: 0.008}
    nodes: {a: [1.5, 1.5, 0], b: [-1.5, 1.5, 0], c: [-1.5, -1.5, 0], d: [1.5, -1.5, 0], top: [0, 0, 5]}
    members: [{from: a, to: top}, {from: b, to: top}, {from: c, to: top}, {from: d, to: top}]
  - type: truss
    class: other
    on_ground: true
    cells: [2, 1, 2]
    position: [{uniform: [15, 25]}, 0, -3]
  - type: box
    on_ground: true
    size: [2, 1, 0.5]
    position: [-20, 5, 0]
    rotation: uniform
sensor: {region: {min: [0, 0, 30], max: [0, 0, 30]}}
)");
  const SceneTemplate t = loadSceneTemplate(path);
  for (std::uint64_t cloud = 0; cloud < 20; ++cloud) {
    const DrawnScene d = t.draw(7, cloud, false, false);
    const EmbreeScene ground(groundOf(d.scene));
    for (SemanticClass c : {SemanticClass::kStructure, SemanticClass::kParallelepiped}) {
      const Lowest l = lowestOf(d.scene, c);
      EXPECT_NEAR(l.gap, 0.0, 1e-3) << "cloud " << cloud;
      EXPECT_NEAR(l.at.z(), surfaceBelow(ground, l.at.x(), l.at.y()), 0.01) << "cloud " << cloud;
    }
    // The truss asked for position z -3: its lowest vertex 3 m under the ground.
    EXPECT_NEAR(lowestOf(d.scene, SemanticClass::kOther).gap, -3.0, 1e-3);
  }
}

// feet: extend - every leg reaches the local ground under it, however the terrain slopes.
TEST(OnGround, FeetExtendToTheLocalGround) {
  const std::string path = writeTemp("feet.yaml", std::string(kSlopedTerrain) + R"(objects:
  - type: lattice
    on_ground: true
    feet: extend
    position: [{uniform: [-10, 10]}, {uniform: [-10, 10]}, 0]
    nodes: {a: [2, 2, 0], b: [-2, 2, 0], c: [-2, -2, 0], d: [2, -2, 0], A: [1, 1, 6], B: [-1, 1, 6], C: [-1, -1, 6], D: [1, -1, 6]}
    members:
      - {from: a, to: A, part: 1}
      - {from: b, to: B, part: 1}
      - {from: c, to: C, part: 1}
      - {from: d, to: D, part: 1}
      - {from: a, to: B}
      - {from: A, to: B}
sensor: {region: {min: [0, 0, 30], max: [0, 0, 30]}}
)");
  const SceneTemplate t = loadSceneTemplate(path);
  for (std::uint64_t cloud = 0; cloud < 20; ++cloud) {
    const DrawnScene d = t.draw(3, cloud, false, false);
    const EmbreeScene ground(groundOf(d.scene));
    int legs = 0;
    double spread = 0;
    for (const auto& m : d.scene.members) {
      const Vec3 end = m.from.z() < (m.from + m.length * m.axes.col(0)).z() ? m.from : Vec3(m.from + m.length * m.axes.col(0));
      if (m.part != 1) continue;  // the legs
      ++legs;
      EXPECT_NEAR(end.z(), d.scene.surfaceAt(end.x(), end.y()), 1e-4) << "cloud " << cloud;
      EXPECT_NEAR(end.z(), surfaceBelow(ground, end.x(), end.y()), 0.01) << "cloud " << cloud;
      spread = std::max(spread, m.length);
    }
    EXPECT_EQ(legs, 4);
    EXPECT_GT(spread, std::sqrt(36.0 + 2.0) + 0.05) << "some leg was lengthened";
  }
}

TEST(OnGround, ParallelepipedsAndMeshesRestOnAMeshGround) {
  const std::string terrain = writeTemp("hill.obj", "v -20 -20 0\nv 20 -20 4\nv 20 20 8\nv -20 20 4\nf 1 2 3\nf 1 3 4\n");
  const std::string fixed = writeTemp("mesh-rest2.yaml", "ground: {type: mesh, file: " + terrain + ", resolution: 0.05}\n" +
      "objects:\n  - {type: parallelepipeds, count: 30, size: [{uniform: [0.3, 2]}, {uniform: [0.3, 1]}, {uniform: [0.3, 1]}], "
      "position: {uniform: [[-15, -15, 0], [15, 15, 0]]}, on_ground: rest}\n"
      "  - {type: mesh, file: " + kSource + "/meshes/oak.ply, class: other, count: 5, "
      "position: {uniform: [[-15, -15, 0], [15, 15, 0]]}, rotation: uniform, on_ground: rest}\n"
      "sensor: {region: {min: [0, 0, 30], max: [0, 0, 30]}}\n");
  const SceneTemplate t = loadSceneTemplate(fixed);
  for (std::uint64_t cloud = 0; cloud < 5; ++cloud) {
    const DrawnScene d = t.draw(2, cloud, false, false);
    // Each box rests on its own lowest corner: every box's lowest gap is 0 (the plane is exact).
    for (const auto& m : d.scene.meshes) {
      if (m.surface.semantic != SemanticClass::kParallelepiped) continue;
      double gap = 1e9;
      for (const auto& v : m.vertices) gap = std::min(gap, v.z() - d.scene.surfaceAt(v.x(), v.y()));
      EXPECT_NEAR(gap, 0.0, 0.01);
    }
    for (const auto& p : d.scene.placed) {
      if (p.group->meshes.front().surface.semantic != SemanticClass::kOther) continue;
      double gap = 1e9;
      for (const auto& m : p.group->meshes)
        for (const auto& v : m.vertices) {
          const Vec3 w = p.transform * v.cast<double>();
          gap = std::min(gap, w.z() - d.scene.surfaceAt(w.x(), w.y()));
        }
      EXPECT_NEAR(gap, 0.0, 0.01);
    }
  }
}

// Boxes, trees and mesh copies ringed around a named lattice never enter its keep-out zone (its
// bounding box grown by the margin), over 1,000 draws, and stay at the drawn distance.
TEST(Placement, KeepOutIsNeverViolatedOver1000Draws) {
  const std::string path = writeTemp("keepout.yaml", "ground: {type: plane, size: [80, 80]}\nobjects:\n"
      "  - type: lattice\n    name: tower\n    position: [{uniform: [-3, 3]}, {uniform: [-3, 3]}, 0]\n"
      "    rotation_deg: [0, 0, {uniform: [0, 90]}]\n"
      "    nodes: {a: [2, 2, 0], b: [-2, 2, 0], c: [-2, -2, 0], d: [2, -2, 0], top: [0, 0, 8]}\n"
      "    members: [{from: a, to: top}, {from: b, to: top}, {from: c, to: top}, {from: d, to: top}]\n"
      "  - type: parallelepipeds\n    count: 12\n    size: [{uniform: [0.4, 3]}, {uniform: [0.1, 0.5]}, {uniform: [0.1, 0.5]}]\n"
      "    around: tower\n    distance: {uniform: [1, 6]}\n    keep_out: [tower]\n    keep_out_margin: 0.5\n    on_ground: true\n"
      "  - type: trees\n    count: 4\n    around: tower\n    distance: {uniform: [2, 10]}\n    keep_out: [tower]\n"
      "    keep_out_margin: 0.3\n    scale: [0.4, 0.4, 0.4]\n"
      "  - type: mesh\n    file: " + kSource + "/meshes/oak.ply\n    class: other\n    count: 2\n"
      "    around: tower\n    distance: {uniform: [3, 8]}\n    keep_out: [tower]\n    scale: [0.3, 0.3, 0.3]\n"
      "sensor: {region: {min: [30, 30, 1], max: [30, 30, 1]}}\n");
  const SceneTemplate t = loadSceneTemplate(path);
  std::size_t boxes = 0, copies = 0;
  for (std::uint64_t cloud = 0; cloud < 1000; ++cloud) {
    const DrawnScene d = t.draw(11, cloud, false, false);
    Eigen::AlignedBox3d tower;
    for (const auto& m : d.scene.meshes)
      if (m.surface.semantic == SemanticClass::kStructure)
        for (const auto& v : m.vertices) tower.extend(v.cast<double>());
    auto zone = [&](double margin) {
      OrientedBox z;
      z.pose.translation() = tower.center();
      z.halfExtents = 0.5 * tower.sizes() + Vec3::Constant(margin - 1e-9);
      return z;
    };
    for (const auto& m : d.scene.meshes) {
      if (m.surface.semantic != SemanticClass::kParallelepiped) continue;
      ++boxes;
      for (const auto& v : m.vertices) ASSERT_FALSE(zone(0.5).contains(v.cast<double>(), 0.0)) << "cloud " << cloud;
      Eigen::Vector3d c = Eigen::Vector3d::Zero();
      for (const auto& v : m.vertices) c += v.cast<double>() / static_cast<double>(m.vertices.size());
      const double r = (c - tower.center()).head<2>().norm();
      ASSERT_GE(r, 1.0 - 1e-6);
      ASSERT_LE(r, 6.0 + 1e-6);
    }
    for (const auto& p : d.scene.placed) {
      const SemanticClass c = p.group->meshes.front().surface.semantic;
      if (c != SemanticClass::kTree && c != SemanticClass::kOther) continue;
      ++copies;
      ASSERT_FALSE(zone(c == SemanticClass::kTree ? 0.3 : 0.0).overlaps(placedBounds(*p.group, p.transform))) << "cloud " << cloud;
    }
  }
  EXPECT_GT(boxes, 1000u * 8) << "most boxes find room";
  EXPECT_GT(copies, 1000u * 4);
}

// Repetition: a panel repeated up a mast and its faces turned about the axis; a mirrored L-angle
// is the mirror image of the original (not a copy pointing the old way).
TEST(Repetition, RepeatTurnAndMirrorPlaceExactCopies) {
  const std::string path = writeTemp("repeat.yaml", R"(objects:
  - type: lattice
    joints: true
    profile: {type: l_angle, size: [0.08, 0.05], thickness: 0.006}
    patterns:
      face:
        - {from: [1, 1, 0], to: [1, 1, 2]}
        - {from: [1, 1, 0], to: [-1, 1, 2]}
        - {from: [1, 1, 2], to: [-1, 1, 2]}
    members:
      - pattern: face
        repeat: {count: 4, turn_deg: 90}
        offset: [0, 0, 0]
      - members:
          - pattern: face
            repeat: {count: 4, turn_deg: 90}
        repeat: {count: 3, step: [0, 0, 2]}
        offset: [0, 0, 10]
      - members: [{from: [3, 0, 0], to: [3, 2, 1], roll_deg: 30}]
        mirror: x
sensor: {region: {min: [9, 9, 1], max: [9, 9, 1]}}
)");
  const Scene scene = loadSceneFile(path);
  // 4 faces x 3 members (each corner leg belongs to one face), 3 such rings higher up, 2 mirrored.
  EXPECT_EQ(scene.members.size(), 12u + 36u + 2u);
  // Copy k of the first face's first member is that member turned k x 90 deg.
  auto verticesOf = [&](std::size_t member) {
    std::vector<Eigen::Vector3f> v = scene.meshes[member].vertices;
    return v;
  };
  for (std::size_t k = 1; k < 4; ++k) {
    const Eigen::Matrix3f turn = Eigen::AngleAxisf(static_cast<float>(static_cast<double>(k) * M_PI / 2), Eigen::Vector3f::UnitZ()).matrix();
    const auto a = verticesOf(0), b = verticesOf(3 * k);
    ASSERT_EQ(a.size(), b.size());
    for (std::size_t i = 0; i < a.size(); ++i) EXPECT_LT((turn * a[i] - b[i]).norm(), 1e-5f) << k << " " << i;
  }
  // The mirrored member's walls are the original's mirrored across x = 0 (as sets of vertices:
  // the walls come first, 4 per section edge; the end caps may be triangulated differently).
  auto walls = [&](std::size_t member) {
    std::vector<Eigen::Vector3f> v = verticesOf(member);
    v.resize(6 * 4);
    return v;
  };
  const auto original = walls(48), mirrored = walls(49);
  for (const auto& v : original) {
    const Eigen::Vector3f image(-v.x(), v.y(), v.z());
    const bool found = std::any_of(mirrored.begin(), mirrored.end(), [&](const Eigen::Vector3f& w) { return (w - image).norm() < 1e-5f; });
    EXPECT_TRUE(found) << v.transpose();
  }
  // Joints where copies meet: the turned faces share their corners.
  std::size_t joints = 0;
  for (const auto& m : scene.meshes) joints += m.surface.part == static_cast<std::uint32_t>(Part::kJoint);
  EXPECT_EQ(joints, 8u + 16u);
}

// A turned copy of a member is the very member written out: same vertices to the bit, so files
// rewritten with repeat keep their clouds (scenes/pylon.yaml was).
TEST(Repetition, TurnedCopiesEqualMembersWrittenOut) {
  const std::string head = "objects:\n  - type: lattice\n    profile: {type: l_angle, size: [0.12, 0.1], thickness: 0.01}\n"
                           "    nodes: {a: [3, 3, 0], b: [-3, 3, 0], c: [-3, -3, 0], d: [3, -3, 0], A: [2.2, 2.2, 6], B: [-2.2, 2.2, 6],"
                           " C: [-2.2, -2.2, 6], D: [2.2, -2.2, 6]}\n    members:\n";
  const std::string tail = "sensor: {region: {min: [9, 9, 9], max: [9, 9, 9]}}\n";
  const Scene written = loadSceneFile(writeTemp("written.yaml", head +
      "      - {from: a, to: A}\n      - {from: b, to: B}\n      - {from: c, to: C}\n      - {from: d, to: D}\n"
      "      - {from: a, to: B}\n      - {from: b, to: C}\n      - {from: c, to: D}\n      - {from: d, to: A}\n" + tail));
  const Scene turned = loadSceneFile(writeTemp("turned.yaml", head +
      "      - {members: [{from: a, to: A}], repeat: {count: 4, turn_deg: 90}}\n"
      "      - {members: [{from: a, to: B}], repeat: {count: 4, turn_deg: 90}}\n" + tail));
  ASSERT_EQ(written.meshes.size(), turned.meshes.size());
  for (std::size_t i = 0; i < written.meshes.size(); ++i) EXPECT_EQ(written.meshes[i].vertices, turned.meshes[i].vertices) << i;
}

TEST(Repetition, MergeKeysExpandAsYamlSays) {
  const std::string path = writeTemp("merge.yaml", R"(objects:
  - type: lattice
    members:
      - &leg {from: [0, 0, 0], to: [0, 0, 3], profile: {type: round_tube, size: [0.1, 0.1], thickness: 0.005}}
      - {<<: *leg, from: [2, 0, 0], to: [2, 0, 3]}
      - <<: [*leg]
        to: [0, 0, 2]
sensor: {region: {min: [9, 9, 1], max: [9, 9, 1]}}
)");
  const Scene scene = loadSceneFile(path);
  ASSERT_EQ(scene.members.size(), 3u);
  EXPECT_NEAR(scene.members[1].from.x(), 2.0, 1e-12);
  EXPECT_NEAR(scene.members[1].halfSection.x(), 0.05, 1e-12) << "the profile came through the merge";
  EXPECT_NEAR(scene.members[2].length, 2.0, 1e-12) << "the map's own keys win";
}

// `single_diagonal` is the clear word for what `crossed` always drew; both draw the same truss.
TEST(Truss, SingleDiagonalIsWhatCrossedAlwaysMeant) {
  auto meshesOf = [](const std::string& style) {
    const std::string path = writeTemp("style-" + style + ".yaml", "objects:\n  - {type: truss, style: " + style +
                                                                         "}\nsensor: {region: {min: [9, 9, 9], max: [9, 9, 9]}}\n");
    return loadSceneFile(path).meshes;
  };
  const auto crossed = meshesOf("crossed"), single = meshesOf("single_diagonal"), x = meshesOf("x_braced");
  ASSERT_EQ(crossed.size(), single.size());
  for (std::size_t i = 0; i < crossed.size(); ++i) EXPECT_EQ(crossed[i].vertices, single[i].vertices);
  EXPECT_EQ(x.size(), crossed.size() + 24u) << "X-bracing has both diagonals of each of the 24 braced faces";
}

// on_structure restricted to some members, and the three orientation rules.
TEST(Stances, MembersFilterAndOrientations) {
  const std::string head = R"(ground: {z: 0}
objects:
  - type: lattice
    name: mast
    nodes: {a: [0, 0, 0], b: [0, 0, 6], c: [3, 0, 6]}
    members: [{from: a, to: b}, {from: b, to: c}]
  - type: truss
    name: other
    position: [10, 0, 0]
sensor:
  placement: on_structure
)";
  for (const std::string orientation : {"face_normal", "upright", "uniform"}) {
    const std::string path = writeTemp("stance-" + orientation + ".yaml",
        head + "  members: {objects: [mast], roles: [vertical]}\n  orientation: " + orientation + "\n");
    const DrawnScene d = loadSceneTemplate(path).draw(1, 0, false, false);
    double minUp = 1, maxUp = -1;
    for (std::uint64_t i = 0; i < 500; ++i) {
      const Pose pose = sampleSensorPose(d.scene, 3, i);
      // Always on the vertical member of the mast: within its mount height of x = y = 0.
      ASSERT_LT(pose.translation().head<2>().norm(), std::hypot(0.1 + 0.3, 0.1) + 1e-6);
      ASSERT_GT(pose.translation().z(), 0.5);
      ASSERT_LT(pose.translation().z(), 5.5);
      const double up = pose.linear().col(2).z();
      minUp = std::min(minUp, up);
      maxUp = std::max(maxUp, up);
    }
    if (orientation == "face_normal") {
      EXPECT_LT(maxUp, 1e-9) << "on a vertical member the body lies on its side";
    } else if (orientation == "upright") {
      EXPECT_GT(minUp, 1 - 1e-9);
    } else {
      EXPECT_TRUE(minUp < -0.5 && maxUp > 0.5);
    }
  }
  // By part id and object: the horizontal bars of the truss only.
  const std::string path = writeTemp("stance-parts.yaml", head + "  members: {parts: [2], objects: [other]}\n");
  const DrawnScene d = loadSceneTemplate(path).draw(1, 0, false, false);
  for (std::uint64_t i = 0; i < 300; ++i) EXPECT_GT(sampleSensorPose(d.scene, 3, i).translation().x(), 5.0);
  // A filter no member of this draw passes is one clear error, not a pose somewhere else.
  const std::string none = writeTemp("stance-none.yaml", head + "  members: {parts: [7]}\n");
  const DrawnScene e = loadSceneTemplate(none).draw(1, 0, false, false);
  try {
    sampleSensorPose(e.scene, 3, 0);
    FAIL() << "expected an error";
  } catch (const Error& error) {
    EXPECT_NE(std::string(error.what()).find("no member matches the sensor's 'members'"), std::string::npos) << error.what();
  }
}

// The orientation facts scenes/README.md states, each pinned on a member's mesh.
bool hasVertex(const TriangleMesh& m, const Eigen::Vector3f& p) {
  return std::any_of(m.vertices.begin(), m.vertices.end(), [&](const Eigen::Vector3f& v) { return (v - p).norm() < 1e-5f; });
}

Scene oneMember(const std::string& member, const std::string& lattice = "") {
  static int n = 0;
  return loadSceneFile(writeTemp("orientation" + std::to_string(n++) + ".yaml",
                                 "objects:\n  - type: lattice\n" + lattice + "    members:\n      - " + member +
                                     "\nsensor: {region: {min: [9, 9, 9], max: [9, 9, 9]}}\n"));
}

TEST(ProfileOrientation, LAngleHeelAndLegsFollowTheMemberFrame) {
  const std::string l = "profile: {type: l_angle, size: [0.1, 0.06], thickness: 0.01}";
  // Level along +x: width +y (left), depth up; heel at y = -w/2, z = -d/2, legs along +y and +z.
  const Scene x = oneMember("{from: [0, 0, 0], to: [2, 0, 0], " + l + "}");
  const TriangleMesh& mx = x.meshes[0];
  EXPECT_TRUE(hasVertex(mx, {0, -0.05f, -0.03f})) << "heel";
  EXPECT_TRUE(hasVertex(mx, {0, 0.05f, -0.03f})) << "end of the width leg";
  EXPECT_TRUE(hasVertex(mx, {0, -0.05f, 0.03f})) << "end of the depth leg";
  for (const auto& v : mx.vertices) EXPECT_FALSE(v.y() > -0.04f + 1e-4f && v.z() > -0.02f + 1e-4f) << "the open quadrant";
  // Level along +y: the width axis is -x (still the member's left).
  EXPECT_TRUE(hasVertex(oneMember("{from: [0, 0, 0], to: [0, 2, 0], " + l + "}").meshes[0], {0.05f, 0, -0.03f}));
  // Vertical going up: width +x, depth +y, so the heel is at -x -y; going down the depth is -y.
  EXPECT_TRUE(hasVertex(oneMember("{from: [0, 0, 0], to: [0, 0, 2], " + l + "}").meshes[0], {-0.05f, -0.03f, 0}));
  EXPECT_TRUE(hasVertex(oneMember("{from: [0, 0, 2], to: [0, 0, 0], " + l + "}").meshes[0], {-0.05f, 0.03f, 2}));
  // Positive roll turns the width axis towards the depth axis: roll 90 on +x puts the heel at
  // y = +d/2, z = -w/2 (counter-clockwise seen from the far end, where +y is right).
  EXPECT_TRUE(hasVertex(oneMember("{from: [0, 0, 0], to: [2, 0, 0], roll_deg: 90, " + l + "}").meshes[0], {0, 0.03f, -0.05f}));
  EXPECT_TRUE(hasVertex(oneMember("{from: [0, 0, 0], to: [2, 0, 0], roll_deg: 180, " + l + "}").meshes[0], {0, 0.05f, 0.03f}));
  // A vertical member going up, roll 90: counter-clockwise seen from above, heel to +x -y.
  EXPECT_TRUE(hasVertex(oneMember("{from: [0, 0, 0], to: [0, 0, 2], roll_deg: 90, " + l + "}").meshes[0], {0.03f, -0.05f, 0}));
}

TEST(ProfileOrientation, IBeamStandsAsAnIOnALevelMember) {
  const std::string i = "profile: {type: i_beam, size: [0.2, 0.3], thickness: 0.02}";
  const TriangleMesh level = oneMember("{from: [0, 0, 0], to: [3, 0, 0], " + i + "}").meshes[0];
  // Flanges 0.2 wide along y at z = +-0.15; the web (0.02 thick) along z at y = 0.
  for (float y : {-0.1f, 0.1f})
    for (float z : {-0.15f, 0.15f}) EXPECT_TRUE(hasVertex(level, {0, y, z}));
  EXPECT_TRUE(hasVertex(level, {0, 0.01f, 0.13f}));
  for (const auto& v : level.vertices) EXPECT_FALSE(std::abs(v.y()) > 0.01f + 1e-4f && std::abs(v.z()) < 0.13f - 1e-4f);
  // Vertical going up: flanges parallel to x at y = +-0.15.
  const TriangleMesh post = oneMember("{from: [0, 0, 0], to: [0, 0, 3], " + i + "}").meshes[0];
  EXPECT_TRUE(hasVertex(post, {0.1f, 0.15f, 0}));
  EXPECT_TRUE(hasVertex(post, {-0.1f, -0.15f, 0}));
}

TEST(ProfileOrientation, WhichSizeWins) {
  // The lattice's section sizes a named profile; a member's section resizes it; a member's
  // profile map without size takes the member's section; thickness comes from the lattice's map.
  const std::string lattice = "    section: [0.3, 0.1]\n    profile: i_beam\n";
  EXPECT_NEAR(oneMember("{from: [0, 0, 0], to: [1, 0, 0]}", lattice).members[0].halfSection.x(), 0.15, 1e-12);
  const Scene own = oneMember("{from: [0, 0, 0], to: [1, 0, 0], section: [0.2, 0.2], profile: {type: box}}", lattice);
  EXPECT_NEAR(own.members[0].halfSection.x(), 0.1, 1e-12);
  EXPECT_NEAR(own.members[0].halfSection.y(), 0.1, 1e-12);
  const std::string hollow = "    profile: {type: hollow_box, size: [0.2, 0.2], thickness: 0.02}\n";
  const Scene resized = oneMember("{from: [0, 0, 0], to: [1, 0, 0], section: [0.1, 0.1]}", hollow);
  EXPECT_NEAR(resized.members[0].halfSection.x(), 0.05, 1e-12);
  EXPECT_TRUE(hasVertex(resized.meshes[0], {0, 0.03f, 0.03f})) << "the 0.02 wall kept at the new size";
  const Scene sized = oneMember("{from: [0, 0, 0], to: [1, 0, 0], profile: {type: hollow_box, size: [0.4, 0.4]}}", hollow);
  EXPECT_TRUE(hasVertex(sized.meshes[0], {0, 0.18f, 0.18f})) << "thickness inherited from the lattice's profile";
}

// ---- parametric families ----

std::map<std::uint32_t, int> partCounts(const Scene& scene) {
  std::map<std::uint32_t, int> counts;
  for (const auto& m : scene.members) ++counts[m.part];
  return counts;
}

Scene family(const std::string& object, const std::string& ground = "") {
  static int n = 0;
  return loadSceneFile(writeTemp("family" + std::to_string(n++) + ".yaml",
                                 ground + "objects:\n  - " + object + "\nsensor: {region: {min: [40, 40, 9], max: [40, 40, 9]}}\n"));
}

TEST(Families, MastBracingsHaveTheirMembers) {
  const int n = 6;
  auto members = [&](const std::string& keys) {
    return partCounts(family("{type: mast, panels: " + std::to_string(n) + ", " + keys + "}"));
  };
  // Square: 4 legs per panel, a strut per face at every panel top, braces per face and panel.
  EXPECT_EQ(members("bracing: x"), (std::map<std::uint32_t, int>{{1, 4 * n}, {2, 4 * n}, {3, 8 * n}}));
  EXPECT_EQ(members("bracing: zigzag, section: triangular"), (std::map<std::uint32_t, int>{{1, 3 * n}, {2, 3 * n}, {3, 3 * n}}));
  EXPECT_EQ(members("bracing: k, horizontals: false"), (std::map<std::uint32_t, int>{{1, 4 * n}, {2, 4 * n}, {3, 8 * n}}))
      << "K-bracing keeps the struts its braces meet";
  EXPECT_EQ(members("bracing: diamond, horizontals: false"), (std::map<std::uint32_t, int>{{1, 4 * n}, {3, 16 * n}}));
  EXPECT_EQ(members("bracing: none, arms: [{height: 9, reach: 3}]"),
            (std::map<std::uint32_t, int>{{1, 4 * n}, {2, 4 * n}, {14, 8}}));
}

TEST(Families, MastTapersAndTurnsItsLegHeelsOutwards) {
  const Scene tapered = family("{type: mast, base_width: 3, top_width: 1, height: 10, panels: 5}");
  Eigen::AlignedBox3f top, bottom;
  for (const auto& mesh : tapered.meshes)
    for (const auto& v : mesh.vertices) (v.z() > 9.9f ? top : bottom).extend(v);
  EXPECT_NEAR(top.max().x(), 0.5f, 0.12f);
  EXPECT_NEAR(bottom.max().x(), 1.5f, 0.12f);
  // A straight mast: the vertex of a leg farthest from the mast's axis is the heel, one half
  // diagonal of the 0.1 m envelope beyond the leg's axis.
  const Scene straight = family("{type: mast, base_width: 2, height: 6, panels: 2, bracing: none, horizontals: false}");
  for (std::size_t i = 0; i < straight.members.size(); ++i) {
    const Member& m = straight.members[i];
    double farthest = 0;
    for (const auto& v : straight.meshes[i].vertices) farthest = std::max(farthest, std::hypot(static_cast<double>(v.x()), static_cast<double>(v.y())));
    EXPECT_NEAR(farthest, m.from.head<2>().norm() + 0.05 * std::sqrt(2.0), 1e-5) << "leg " << i;
  }
}

TEST(Families, GirderPatternsBraceAsTheirNamesSay) {
  const int n = 8;
  const Scene warren = family("{type: truss_girder, pattern: warren, panels: 8, span: 16}");
  EXPECT_EQ(partCounts(warren), (std::map<std::uint32_t, int>{{2, n}, {3, 4 * n}, {8, 2 * (n - 1)}, {9, 2 * n}, {10, n + 1 + 2 * n}}));
  for (const std::string kind : {"pratt", "howe"}) {
    const Scene g = family("{type: truss_girder, pattern: " + kind + ", panels: 8, span: 16, deck: false, top_bracing: false}");
    EXPECT_EQ(partCounts(g), (std::map<std::uint32_t, int>{{1, 2 * (n + 1)}, {3, 2 * n}, {8, 2 * n}, {9, 2 * n}})) << kind;
    for (const auto& m : g.members) {
      if (m.part != 3) continue;
      const Vec3 a = m.from, b = m.from + m.length * m.axes.col(0);
      const Vec3& high = a.z() > b.z() ? a : b;
      const Vec3& low = a.z() > b.z() ? b : a;
      // Pratt's diagonals fall towards mid-span: their top end is the one nearer an abutment.
      const bool topOutside = std::abs(high.x()) > std::abs(low.x());
      EXPECT_EQ(topOutside, kind == "pratt") << kind << " at x " << 0.5 * (a.x() + b.x());
    }
  }
  // Abutments: two blocks of class other under the chord ends, resting on the ground.
  const Scene bridge = family("{type: truss_girder, span: 12, panels: 6, abutments: {size: [1, 3, 1.5]}, on_ground: true}",
                              "ground: {type: terrain, size: [40, 40], cells: [80, 80], slope: [0.05, 0], amplitude: 0.2}\n");
  int blocks = 0;
  for (const auto& mesh : bridge.meshes) {
    if (mesh.surface.part != static_cast<std::uint32_t>(Part::kAbutment)) continue;
    ++blocks;
    EXPECT_EQ(mesh.surface.semantic, SemanticClass::kOther);
  }
  EXPECT_EQ(blocks, 2);
  EXPECT_NEAR(lowestOf(bridge, SemanticClass::kOther).gap, 0.0, 1e-3);
}

TEST(Families, ScaffoldHasStandardsLedgersTransomsBracesBoards) {
  const int bays = 3, lifts = 4, across = 4;  // 1.0 m wide: four 0.225 m boards
  const Scene s = family("{type: scaffold, bays: 3, lifts: 4, width: 1.0}");
  EXPECT_EQ(partCounts(s), (std::map<std::uint32_t, int>{{1, 2 * (bays + 1) * lifts}, {2, 2 * bays * lifts},
                                                         {3, bays * lifts}, {11, (bays + 1) * lifts},
                                                         {12, across * bays * lifts}}));
  EXPECT_EQ(partCounts(family("{type: scaffold, bays: 3, lifts: 4, boards: top, braces: false}"))[12], across * bays);
}

TEST(Families, ScaffoldBoardsMayHaveTheirOwnClass) {
  for (const auto& [keys, boardClass] : {std::pair{std::string(""), SemanticClass::kStructure},
                                         std::pair{std::string(", boards_class: other"), SemanticClass::kOther}}) {
    int boards = 0;
    for (const auto& mesh : family("{type: scaffold, bays: 2, lifts: 2" + keys + "}").meshes) {
      const bool board = mesh.surface.part == static_cast<std::uint32_t>(Part::kBoard);
      boards += board ? 1 : 0;
      EXPECT_EQ(mesh.surface.semantic, board ? boardClass : SemanticClass::kStructure) << keys;
    }
    EXPECT_GT(boards, 0);
  }
}

TEST(Families, EveryNumberMayBeDrawnPerCloud) {
  const std::string path = writeTemp("family-random.yaml", R"(objects:
  - {type: mast, panels: {uniform: [3, 9]}, height: {uniform: [8, 14]}, bracing: {choice: [x, k]}, section: {choice: [square, triangular]}}
sensor: {region: {min: [40, 40, 9], max: [40, 40, 9]}}
)");
  const SceneTemplate t = loadSceneTemplate(path);
  EXPECT_FALSE(t.isStatic());
  std::set<std::size_t> sizes;
  for (std::uint64_t cloud = 0; cloud < 20; ++cloud) {
    const DrawnScene d = t.draw(1, cloud);
    sizes.insert(d.scene.members.size());
    EXPECT_NE(formatDrawnValues(d.values).find("\"objects[0].panels\""), std::string::npos);
  }
  EXPECT_GT(sizes.size(), 4u);
}

TEST(Ambiguous, MarkedObjectsListTheirOwnInstancesOnly) {
  // The marked objects are the only ones of class other, so their instances are known from the meshes.
  const std::string path = writeTemp("ambiguous.yaml", "ground: {type: plane, size: [40, 40]}\nobjects:\n"
      "  - type: lattice\n    nodes: {a: [0, 0, 0], b: [0, 0, 4], c: [2, 0, 4]}\n"
      "    members: [{from: a, to: b}, {from: b, to: c}]\n"
      "  - type: box\n    class: other\n    ambiguous: true\n    size: [0.03, 0.03, 6]\n    position: [3, 0, 3]\n"
      "  - type: parallelepipeds\n    count: {uniform: [2, 5]}\n    size: [0.5, 0.5, 0.5]\n"
      "    position: {uniform: [[-9, -9, 0.3], [9, -5, 0.3]]}\n"
      "  - type: parallelepipeds\n    class: other\n    ambiguous: true\n    count: {uniform: [1, 4]}\n"
      "    size: [0.3, 0.1, 2]\n    position: {uniform: [[-9, 5, 1], [9, 9, 1]]}\n"
      "sensor: {region: {min: [10, 10, 1], max: [10, 10, 1]}}\n");
  const SceneTemplate t = loadSceneTemplate(path);
  for (std::uint64_t cloud = 0; cloud < 5; ++cloud) {
    const DrawnScene d = t.draw(3, cloud, false, false);
    std::set<std::uint32_t> other;
    for (const auto& m : d.scene.meshes)
      if (m.surface.semantic == SemanticClass::kOther) other.insert(m.surface.instance);
    EXPECT_GE(other.size(), 2u);
    EXPECT_EQ(std::vector<std::uint32_t>(other.begin(), other.end()), d.ambiguousInstances) << "cloud " << cloud;
  }
  // Without the key nothing is listed.
  const std::string plain = writeTemp("plain.yaml", "objects:\n  - type: box\n    class: other\n    size: [1, 1, 1]\n"
      "sensor: {region: {min: [5, 5, 1], max: [5, 5, 1]}}\n");
  EXPECT_TRUE(loadSceneTemplate(plain).draw(3, 0, false, false).ambiguousInstances.empty());
  const std::string bad = writeTemp("bad-ambiguous.yaml", "objects:\n  - type: box\n    ambiguous: maybe\n"
      "    size: [1, 1, 1]\nsensor: {region: {min: [5, 5, 1], max: [5, 5, 1]}}\n");
  try {
    loadSceneTemplate(bad);
    ADD_FAILURE() << "expected an error for ambiguous: maybe";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(":3:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("'ambiguous' must be true or false"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trellis
