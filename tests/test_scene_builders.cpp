// Scene builders and templates: member counts and bounding boxes, planar faces of flat profiles,
// labels on every triangle, per-cloud draws, sensor stances, and labels through Embree instances.
#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include <gtest/gtest.h>

#include "trellis/core/Rng.hpp"
#include "trellis/raycast/EmbreeScene.hpp"
#include "trellis/scene/Builders.hpp"
#include "trellis/scene/SceneExport.hpp"
#include "trellis/scene/SceneFile.hpp"
#include "trellis/scene/SensorPlacement.hpp"
#include "trellis/scene/TreeMesh.hpp"
#include "trellis/raycast/Scanner.hpp"
#include "trellis/scene/Truss.hpp"
#include "trellis/sensor/SensorFile.hpp"
#include "TempFolder.hpp"

namespace trellis {
namespace {

const std::string kSource = TRELLIS_SOURCE_DIR;

std::string writeTemp(const std::string& name, const std::string& text) {
  // One unique folder per test process (ctest -j runs many at once).
  static const std::filesystem::path dir = test::uniqueTempFolder("test-builders");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

struct Bounds {
  Eigen::Vector3f lo = Eigen::Vector3f::Constant(1e30f), hi = Eigen::Vector3f::Constant(-1e30f);
  void add(const TriangleMesh& m) {
    for (const auto& v : m.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
  }
};

TEST(Truss, OrthogonalCountsAndBounds) {
  TrussSpec spec;  // 2 x 2 x 3 cells, 2.0 m, 0.15 m
  const TrussGeometry g = trussGeometry(spec);
  EXPECT_EQ(g.joints.size(), 3u * 3u * 4u);
  EXPECT_EQ(g.bars.size(), 2u * 3 * 4 + 2u * 3 * 4 + 9u * 3);  // x, y, z bars
  Scene scene;
  Profile bar;
  bar.width = bar.depth = spec.barWidth;
  for (const auto& b : g.bars) {
    addMember(scene, b.from, b.to, bar, 0, {SemanticClass::kStructure, 0, 0.5f, b.part});
    EXPECT_NEAR((b.to - b.from).norm(), spec.nodeLength - spec.barWidth, 1e-9);
  }
  for (const auto& j : g.joints) addJoint(scene, j, spec.barWidth, Mat3::Identity(), {SemanticClass::kStructure, 0, 0.5f, 4});
  Bounds box;
  for (const auto& m : scene.meshes) box.add(m);
  EXPECT_NEAR(box.lo.x(), -2.075f, 1e-4f);
  EXPECT_NEAR(box.hi.y(), 2.075f, 1e-4f);
  EXPECT_NEAR(box.lo.z(), -0.075f, 1e-4f);
  EXPECT_NEAR(box.hi.z(), 6.075f, 1e-4f);
  EXPECT_EQ(scene.members.size(), g.bars.size());
  EXPECT_EQ(scene.solids.size(), g.bars.size() + g.joints.size());
}

TEST(Truss, CrossedAddsOneBracePerOuterFace) {
  TrussSpec spec;
  spec.bracing = Bracing::kDiagonal;
  const std::size_t orthogonal = trussGeometry(TrussSpec{}).bars.size();
  // 4 outer walls of 2 cells x 3 levels.
  EXPECT_EQ(trussGeometry(spec).bars.size(), orthogonal + 4u * 2 * 3);
  spec.bracing = Bracing::kX;
  EXPECT_EQ(trussGeometry(spec).bars.size(), orthogonal + 2u * 4 * 2 * 3);
  for (const auto& b : trussGeometry(spec).bars) {
    if (b.part == static_cast<std::uint32_t>(Part::kDiagonal)) {
      EXPECT_NEAR((b.to - b.from).norm(), spec.nodeLength * std::sqrt(2.0), 1e-9);
    }
  }
}

// Every triangle of a flat profile lies in one of a few planes, and each of those planes is
// either along the member axis or one of the two end caps.
TEST(Profiles, FlatProfilesHavePlanarFacesAndTheirEnvelope) {
  for (ProfileKind kind : {ProfileKind::kBox, ProfileKind::kHollowBox, ProfileKind::kIBeam, ProfileKind::kLAngle,
                           ProfileKind::kFlatBar}) {
    Profile p;
    p.kind = kind;
    p.width = 0.3;
    p.depth = kind == ProfileKind::kFlatBar ? 0.02 : 0.2;
    p.thickness = 0.01;
    const TriangleMesh m = profileMesh(p, 3.0, Pose::Identity(), {});
    ASSERT_FALSE(m.triangles.empty());
    Bounds b;
    b.add(m);
    EXPECT_NEAR(b.hi.x() - b.lo.x(), 3.0f, 1e-5f);
    EXPECT_NEAR(b.hi.y() - b.lo.y(), 0.3f, 1e-5f);
    EXPECT_NEAR(b.hi.z() - b.lo.z(), p.depth, 1e-5f);
    for (const auto& t : m.triangles) {
      const Eigen::Vector3f n = (m.vertices[static_cast<std::size_t>(t[1])] - m.vertices[static_cast<std::size_t>(t[0])])
                                    .cross(m.vertices[static_cast<std::size_t>(t[2])] - m.vertices[static_cast<std::size_t>(t[0])]);
      ASSERT_GT(n.norm(), 0) << "degenerate triangle";
      const Eigen::Vector3f u = n.normalized().cwiseAbs();
      // Flat-faced: every face normal is an axis of the section frame.
      EXPECT_NEAR(u.maxCoeff(), 1.0f, 1e-5f) << "profile " << static_cast<int>(kind);
    }
  }
}

TEST(Profiles, RoundTubeStaysWithinItsRadius) {
  Profile p;
  p.kind = ProfileKind::kRoundTube;
  p.width = p.depth = 0.1;
  p.thickness = 0.005;
  const TriangleMesh m = profileMesh(p, 1.0, Pose::Identity(), {});
  for (const auto& v : m.vertices) EXPECT_LE(std::hypot(v.y(), v.z()), 0.05f + 1e-6f);
  EXPECT_EQ(m.triangles.size(), 16u * 2 * 2 + 16u * 2 * 2);  // walls in and out, two ring caps
}

TEST(Trees, SpeciesDifferAndCarryTreeLabels) {
  const TreeShape oak = proceduralTree(TreeSpecies::kOak, 0);
  const TreeShape pine = proceduralTree(TreeSpecies::kPine, 0);
  Bounds o, p;
  for (const auto& m : oak.mesh.meshes) {
    o.add(m);
    EXPECT_EQ(m.surface.semantic, SemanticClass::kTree);
  }
  for (const auto& m : pine.mesh.meshes) p.add(m);
  EXPECT_GT(p.hi.z(), o.hi.z()) << "pines are taller";
  EXPECT_GT(o.hi.x() - o.lo.x(), p.hi.x() - p.lo.x()) << "oaks are broader";
  EXPECT_NEAR(o.lo.z(), 0.0f, 1e-5f);
}

std::vector<std::string> shippedScenes() {
  return {"eval_reticular", "eval_reticular_bare", "terrain_reticular", "train_parallelepipeds", "train_successor",
          "truss_orthogonal", "truss_crossed", "pylon", "climber_urdf", "crane_mast", "transmission_tower",
          "footbridge", "scaffolding"};
}

// Every triangle carries a class and an instance id; structure members have distinct ids.
TEST(ShippedScenes, EveryTriangleIsLabelled) {
  for (const auto& name : shippedScenes()) {
    const SceneTemplate t = loadSceneTemplate(kSource + "/scenes/" + name + ".yaml");
    const DrawnScene d = t.draw(3, 1);
    std::set<std::uint32_t> structureIds;
    std::size_t structureMeshes = 0;
    for (const auto& m : d.scene.worldMeshes()) {
      EXPECT_NE(m.surface.semantic, SemanticClass::kNone) << name;
      EXPECT_NE(m.surface.instance, 0u) << name;
      if (m.surface.semantic == SemanticClass::kStructure) {
        structureIds.insert(m.surface.instance);
        ++structureMeshes;
        EXPECT_NE(m.surface.part, 0u) << name << ": every member has a part id";
      }
    }
    EXPECT_EQ(structureIds.size(), structureMeshes) << name << ": one instance id per member";
  }
}

// Each shipped scene, scanned with the bundled OS1-128 over a few clouds, returns the classes it
// is meant to hold (and no others).
TEST(ShippedScenes, GenerateCloudsWithTheirClasses) {
  const Scanner scanner(loadSensorFile(kSource + "/sensors/os1-128.yaml"));
  const std::vector<std::pair<std::string, std::set<std::uint32_t>>> expected = {
      {"eval_reticular_bare", {1, 2}},  {"train_parallelepipeds", {1, 3, 4}}, {"truss_orthogonal", {1, 2, 4}},
      {"truss_crossed", {1, 2, 4}},     {"pylon", {1, 2, 4}},                 {"climber_urdf", {1, 2, 4, 5}},
      {"eval_reticular", {1, 2, 4}},    {"train_successor", {1, 3, 4}},       {"crane_mast", {1, 2, 4}},
      {"transmission_tower", {1, 2, 3, 4}}, {"footbridge", {1, 2, 3, 4, 6}}, {"scaffolding", {1, 2, 3, 6}}};
  for (const auto& [name, classes] : expected) {
    const SceneTemplate t = loadSceneTemplate(kSource + "/scenes/" + name + ".yaml");
    DrawnScene d = t.draw(1, 0, false);
    EmbreeScene embree(d.scene);
    std::set<std::uint32_t> seen;
    for (std::uint64_t cloud = 0; cloud < 3; ++cloud) {
      if (cloud > 0) {
        d = t.draw(1, cloud, false);
        embree.update(d.scene);
      }
      for (const auto& p : scanner.scan(embree, d.sensorPose, 1, cloud).points)
        if (std::isfinite(p.x)) seen.insert(p.label);
    }
    EXPECT_EQ(seen, classes) << name;
  }
}

TEST(SceneTemplate, DrawsArePureFunctionsOfSeedAndCloud) {
  const SceneTemplate t = loadSceneTemplate(kSource + "/scenes/train_parallelepipeds.yaml");
  EXPECT_FALSE(t.isStatic());
  const DrawnScene a = t.draw(9, 4), b = t.draw(9, 4), c = t.draw(9, 5);
  ASSERT_EQ(a.values.size(), b.values.size());
  for (std::size_t i = 0; i < a.values.size(); ++i) EXPECT_EQ(a.values[i].number, b.values[i].number);
  EXPECT_TRUE(a.sensorPose.isApprox(b.sensorPose));
  EXPECT_FALSE(a.sensorPose.isApprox(c.sensorPose));
  EXPECT_NE(formatDrawnValues(a.values), formatDrawnValues(c.values));
  // 20 boxes, each pushed at least 0.5 m off the sensor.
  std::size_t boxes = 0;
  for (const auto& m : a.scene.meshes) boxes += m.surface.semantic == SemanticClass::kParallelepiped;
  EXPECT_EQ(boxes, 20u);
  for (const auto& solid : a.scene.solids) {
    if (solid.halfExtents.x() >= 0.25 - 1e-9 && solid.halfExtents.x() <= 1.0 + 1e-9) {
      EXPECT_GE(solid.distance(a.sensorPose.translation()), 0.5 - 1e-6);
    }
  }
}

TEST(Params, DistributionsDrawWhatTheySay) {
  const Param uniform{Param::Kind::kUniform, 2, 4, {}, false};
  const Param count{Param::Kind::kUniform, 3, 7, {}, true};
  const Param normal{Param::Kind::kNormal, 1, 0.1, {}, false};
  const Param choice{Param::Kind::kChoice, 0, 0, {1.0, 1.5, 2.0}, false};
  CounterRng rng(3, 0, RngPurpose::kSceneDraw);
  double sum = 0, sumNormal = 0;
  std::set<double> counts;
  std::map<double, int> picks;
  constexpr int kDraws = 20000;
  for (int i = 0; i < kDraws; ++i) {
    const double u = uniform.draw(rng);
    ASSERT_TRUE(u >= 2 && u < 4);
    sum += u;
    const double c = count.draw(rng);
    ASSERT_EQ(c, std::floor(c));
    counts.insert(c);
    const double n = normal.draw(rng);
    ASSERT_TRUE(n >= 0.7 - 1e-12 && n <= 1.3 + 1e-12) << "clipped to mean +- 3 sd";
    sumNormal += n;
    ++picks[choice.draw(rng)];
  }
  EXPECT_NEAR(sum / kDraws, 3.0, 0.02);
  EXPECT_NEAR(sumNormal / kDraws, 1.0, 0.005);
  EXPECT_EQ(counts, (std::set<double>{3, 4, 5, 6, 7})) << "counts are inclusive of both ends";
  ASSERT_EQ(picks.size(), 3u);
  for (const auto& [value, n] : picks) EXPECT_NEAR(n, kDraws / 3.0, 300) << value;
}

TEST(SceneTemplate, FixedScenesAreStatic) {
  EXPECT_TRUE(loadSceneTemplate(kSource + "/scenes/eval_reticular_bare.yaml").isStatic());
  EXPECT_TRUE(loadSceneTemplate(kSource + "/scenes/terrain_reticular.yaml").isStatic());
  EXPECT_FALSE(loadSceneTemplate(kSource + "/scenes/truss_crossed.yaml").isStatic());
}

TEST(Parallelepipeds, NoOverlapMeansNoSharedVolume) {
  const std::string path = writeTemp("crowded.yaml", R"(objects:
  - type: parallelepipeds
    count: 40
    size: [{uniform: [0.5, 2.0]}, {uniform: [0.1, 0.5]}, {uniform: [0.1, 0.5]}]
    position: {uniform: [[-3, -3, 0], [3, 3, 2]]}
    no_overlap: true
sensor: {region: {min: [9, 9, 1], max: [9, 9, 1]}}
)");
  const DrawnScene d = loadSceneTemplate(path).draw(4, 0);
  ASSERT_GE(d.scene.solids.size(), 20u);
  CounterRng rng(1, 2, RngPurpose::kSceneDraw);
  for (std::size_t i = 0; i < d.scene.solids.size(); ++i) {
    const OrientedBox& a = d.scene.solids[i];
    for (std::size_t j = i + 1; j < d.scene.solids.size(); ++j) {
      ASSERT_FALSE(a.overlaps(d.scene.solids[j])) << i << " and " << j;
      // Independently of the SAT test: points inside a are never inside b.
      for (int k = 0; k < 200; ++k) {
        const Vec3 local(rng.uniform(-1, 1) * a.halfExtents.x(), rng.uniform(-1, 1) * a.halfExtents.y(),
                         rng.uniform(-1, 1) * a.halfExtents.z());
        ASSERT_FALSE(d.scene.solids[j].contains(a.pose * local, 0.0));
      }
    }
  }
  // Without no_overlap the same ranges do overlap.
  const std::string loose = writeTemp("loose.yaml", R"(objects:
  - type: parallelepipeds
    count: 40
    size: [{uniform: [0.5, 2.0]}, {uniform: [0.1, 0.5]}, {uniform: [0.1, 0.5]}]
    position: {uniform: [[-3, -3, 0], [3, 3, 2]]}
sensor: {region: {min: [9, 9, 1], max: [9, 9, 1]}}
)");
  const DrawnScene e = loadSceneTemplate(loose).draw(4, 0);
  bool any = false;
  for (std::size_t i = 0; i < e.scene.solids.size(); ++i)
    for (std::size_t j = i + 1; j < e.scene.solids.size(); ++j) any = any || e.scene.solids[i].overlaps(e.scene.solids[j]);
  EXPECT_TRUE(any);
}

TEST(SceneTemplate, CountsAsRangesStayInRange) {
  const SceneTemplate t = loadSceneTemplate(kSource + "/scenes/train_parallelepipeds.yaml");
  std::set<std::size_t> seen;
  for (std::uint64_t cloud = 0; cloud < 60; ++cloud) {
    const DrawnScene d = t.draw(1, cloud, false);
    std::set<std::uint32_t> trees;
    for (const auto& p : d.scene.placed)
      if (p.group->meshes.front().surface.semantic == SemanticClass::kTree) trees.insert(p.instance);
    ASSERT_GE(trees.size(), 6u);
    ASSERT_LE(trees.size(), 14u);
    seen.insert(trees.size());
  }
  EXPECT_GE(seen.size(), 5u) << "tree counts vary between clouds";
}

TEST(SensorPlacement, TenThousandStancesOnStructureNeverInsideASolid) {
  const SceneTemplate t = loadSceneTemplate(kSource + "/scenes/truss_crossed.yaml");
  const DrawnScene d = t.draw(2, 0, false);
  for (std::uint64_t i = 0; i < 10000; ++i) {
    const Pose pose = sampleSensorPose(d.scene, 5, i);
    const Vec3 p = pose.translation();
    for (const auto& solid : d.scene.solids) ASSERT_FALSE(solid.contains(p, 0.0)) << "pose " << i;
    // Standing on a face: some member's envelope is within mount height + jitter.
    double nearest = 1e9;
    for (const auto& solid : d.scene.solids) nearest = std::min(nearest, solid.distance(p));
    ASSERT_LE(nearest, 0.25 + 0.05 * std::sqrt(3.0) + 1e-6) << "pose " << i;
    ASSERT_NEAR(pose.linear().determinant(), 1.0, 1e-9);
  }
}

TEST(SensorPlacement, TiltedRotationsStayWithinTheCap) {
  for (std::uint64_t i = 0; i < 2000; ++i) {
    CounterRng rng(1, i, RngPurpose::kSensorPose);
    const Mat3 r = tiltedRotation(rng, 15.0);
    EXPECT_GE(r(2, 2), std::cos(15.0 * M_PI / 180.0) - 1e-9);
  }
}

// A ray down onto a placed (instanced) group reports the placement's instance id and the child
// mesh's class and part, and a world-frame normal.
TEST(EmbreeInstances, LabelsAndNormalsComeThroughInstances) {
  auto group = std::make_shared<MeshGroup>();
  group->meshes.push_back(boxMesh(Pose::Identity(), Vec3(1, 1, 1), {SemanticClass::kTree, 0, 0.5f, 7}));
  Scene scene;
  Eigen::Affine3d t = Eigen::Affine3d::Identity();
  t.translate(Vec3(5, 0, 0)).rotate(Eigen::AngleAxisd(0.3, Vec3::UnitX())).scale(Vec3(1, 1, 2));
  scene.placed.push_back({group, t, 42});
  scene.meshes.push_back(boxMesh(Pose::Identity(), Vec3(0.2, 0.2, 0.2), {SemanticClass::kGround, 3, 0.2f, 0}));
  EmbreeScene embree(scene);
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh{};
  rh.ray = {5, 0, 10, 0, 0, 0, -1, 0, 100, 0xFFFFFFFFu, 0, 0};
  rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree.handle(), &context, &rh);
  ASSERT_NE(rh.hit.geomID, RTC_INVALID_GEOMETRY_ID);
  const Surface& s = embree.surface(rh.hit.instID[0], rh.hit.geomID);
  EXPECT_EQ(s.semantic, SemanticClass::kTree);
  EXPECT_EQ(s.instance, 42u);
  EXPECT_EQ(s.part, 7u);
  const Eigen::Vector3f n = embree.worldNormal(rh.hit.instID[0], Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z)).normalized();
  EXPECT_NEAR(std::abs(n.z()), std::cos(0.3f), 1e-3f);
  // update() with a new placement keeps the child and moves the hit.
  scene.placed[0].transform = Eigen::Affine3d(Eigen::Translation3d(0, 5, 0));
  embree.update(scene);
  rh.ray = {0, 5, 10, 0, 0, 0, -1, 0, 100, 0xFFFFFFFFu, 0, 0};
  rh.hit.geomID = rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree.handle(), &context, &rh);
  ASSERT_NE(rh.hit.geomID, RTC_INVALID_GEOMETRY_ID);
  EXPECT_NEAR(rh.ray.tfar, 9.5f, 1e-4f);
  EXPECT_EQ(embree.surface(rh.hit.instID[0], rh.hit.geomID).instance, 42u);
}

TEST(SceneExport, PlyHeaderNamesTheVertexAndFaceLabels) {
  const SceneTemplate t = loadSceneTemplate(kSource + "/scenes/eval_reticular_bare.yaml");
  const std::string path = writeTemp("eval.ply", "");
  writeScenePly(path, t.draw(0, 0).scene);
  std::ifstream in(path, std::ios::binary);
  std::string header, line;
  while (std::getline(in, line) && line != "end_header") header += line + "\n";
  EXPECT_NE(header.find("element face 452"), std::string::npos) << header;
  EXPECT_NE(header.find("property uint label"), std::string::npos);
  EXPECT_NE(header.find("property uint instance"), std::string::npos);
  EXPECT_NE(header.find("property uint part"), std::string::npos);
  // CloudCompare loads vertex properties only, as scalar fields when named scalar_NAME.
  EXPECT_NE(header.find("property float z\nproperty uint scalar_label\nproperty uint scalar_instance\n"
                        "property uint scalar_part\n"
                        "element face"),
            std::string::npos)
      << header;
}

// Mesh files of several formats load through assimp, scaled and placed, with their labels.
TEST(MeshFiles, ObjStlAndPlyLoadWithLabels) {
  const std::string obj = writeTemp("tri.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 1 1 0\nf 1 2 3\nf 2 4 3\n");
  const std::string stl = writeTemp("tri.stl",
      "solid t\nfacet normal 0 0 1\nouter loop\nvertex 0 0 0\nvertex 1 0 0\nvertex 0 1 0\nendloop\nendfacet\nendsolid t\n");
  const std::string scene = writeTemp("meshes.yaml",
      "objects:\n"
      "  - {type: mesh, file: " + obj + ", class: other, part: 9, scale: [2, 2, 2], position: [10, 0, 0]}\n"
      "  - {type: mesh, file: " + stl + ", class: robot}\n"
      "  - {type: mesh, file: " + kSource + "/meshes/oak.ply, class: tree, rotation: uniform, count: 3, position: [0, 0, 0]}\n"
      "sensor: {region: {min: [5, 5, 5], max: [5, 5, 5]}}\n");
  const DrawnScene d = loadSceneTemplate(scene).draw(0, 0);
  ASSERT_EQ(d.scene.placed.size(), 5u);
  const std::vector<TriangleMesh> world = d.scene.worldMeshes();
  std::size_t objTriangles = 0, stlTriangles = 0, oakTriangles = 0;
  for (const auto& m : world) {
    if (m.surface.semantic == SemanticClass::kOther) {
      objTriangles += m.triangles.size();
      EXPECT_EQ(m.surface.part, 9u);
      for (const auto& v : m.vertices) EXPECT_GE(v.x(), 10.0f - 1e-5f);
      for (const auto& v : m.vertices) EXPECT_LE(v.x(), 12.0f + 1e-5f);
    }
    if (m.surface.semantic == SemanticClass::kRobot) stlTriangles += m.triangles.size();
    if (m.surface.semantic == SemanticClass::kTree) oakTriangles += m.triangles.size();
  }
  EXPECT_EQ(objTriangles, 2u);
  EXPECT_EQ(stlTriangles, 1u);
  EXPECT_EQ(oakTriangles, 3 * proceduralTree(TreeSpecies::kOak, 0).mesh.meshes[0].triangles.size() +
                              3 * proceduralTree(TreeSpecies::kOak, 0).mesh.meshes[1].triangles.size() +
                              3 * proceduralTree(TreeSpecies::kOak, 0).mesh.meshes[2].triangles.size());
}

// A terrain exported to PLY and read back as `ground: {type: mesh}` gives the same heights.
TEST(Terrain, AnyMeshCanBeTheGround) {
  const std::string terrain = writeTemp("terrain.yaml", R"(ground: {type: terrain, size: [40, 30], cells: [80, 60], amplitude: 1.5, wavelength: 12, seed: 4}
sensor: {region: {min: [0, 0, 2], max: [0, 0, 2]}, above_ground: true}
)");
  const Scene original = loadSceneFile(terrain);
  const std::string ply = writeTemp("terrain.ply", "");
  writeScenePly(ply, original);
  const std::string mesh = writeTemp("mesh-ground.yaml", "ground: {type: mesh, file: " + ply +
      ", resolution: 0.2, offset: [1, 2, 0.5], yaw_deg: 90}\nsensor: {region: {min: [0, 0, 2], max: [0, 0, 2]}, above_ground: true}\n");
  const DrawnScene d = loadSceneTemplate(mesh).draw(0, 0);
  ASSERT_EQ(d.scene.placed.size(), 1u);
  EXPECT_EQ(d.scene.placed[0].group->meshes.front().surface.semantic, SemanticClass::kGround);
  CounterRng rng(1, 1, RngPurpose::kSceneDraw);
  for (int k = 0; k < 200; ++k) {
    const double x = rng.uniform(-12, 12), y = rng.uniform(-12, 12);
    // Posed by yaw 90 then shifted: the world point (x, y) is the original's (y - 2, -(x - 1)).
    EXPECT_NEAR(d.scene.groundHeight(x, y), original.groundHeight(y - 2, -(x - 1)) + 0.5, 0.2);
  }
  EXPECT_NEAR(d.sensorPose.translation().z(), d.scene.groundHeight(0, 0) + 2, 1e-9);
}

TEST(Terrain, BumpsRaiseTheGround) {
  TerrainSpec flat;
  flat.amplitude = 0;
  TerrainSpec bumpy = flat;
  bumpy.bumps.push_back({5, -3, 2.0, 1.5});
  EXPECT_NEAR(TerrainHeight(bumpy)(5, -3) - TerrainHeight(flat)(5, -3), 2.0, 1e-9);
  EXPECT_NEAR(TerrainHeight(bumpy)(40, 40), TerrainHeight(flat)(40, 40), 1e-9);
}

// Every ```yaml example in scenes/README.md loads, draws and places its sensor, as a new user
// copying it would expect.
TEST(SceneFile, EveryReadmeExampleLoads) {
  std::ifstream in(kSource + "/scenes/README.md");
  std::stringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  int examples = 0;
  std::string portalPath;
  for (std::size_t at = text.find("```yaml\n"); at != std::string::npos; at = text.find("```yaml\n", at + 1)) {
    const std::size_t begin = at + 8, end = text.find("```", begin);
    const std::string example = text.substr(begin, end - begin);
    const std::string path = writeTemp("readme" + std::to_string(examples++) + ".yaml", example);
    if (example.rfind("name: portal\n", 0) == 0) portalPath = path;
    const SceneTemplate t = loadSceneTemplate(path);
    for (std::uint64_t cloud = 0; cloud < 5; ++cloud) EXPECT_GT(t.draw(1, cloud).scene.triangleCount(), 0u);
  }
  EXPECT_GE(examples, 2);
  // The portal: 3 members and 2 joints where they meet.
  ASSERT_FALSE(portalPath.empty());
  const Scene portal = loadSceneFile(portalPath);
  EXPECT_EQ(portal.members.size(), 3u);
  EXPECT_EQ(portal.solids.size(), 5u);
}

}  // namespace
}  // namespace trellis
