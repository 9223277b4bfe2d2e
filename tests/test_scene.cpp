// Scene files, builders and sensor placement.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/core/Rng.hpp"
#include "trellis/scene/SceneFile.hpp"
#include "trellis/scene/SensorPlacement.hpp"
#include "TempFolder.hpp"

namespace trellis {
namespace {

const std::string kSource = TRELLIS_SOURCE_DIR;

std::string writeTemp(const std::string& name, const std::string& text) {
  // One unique folder per test process (ctest -j runs many at once).
  static const std::filesystem::path dir = test::uniqueTempFolder("test-scene");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(SceneFile, EvaluationStructureHasThePapersBars) {
  const Scene scene = loadSceneFile(kSource + "/scenes/eval_reticular_bare.yaml");
  ASSERT_TRUE(scene.groundHeight);
  EXPECT_EQ(scene.solids.size(), 21u);
  int posts = 0, beams = 0;
  for (const auto& mesh : scene.meshes) {
    if (mesh.surface.semantic == SemanticClass::kGround) continue;
    EXPECT_EQ(mesh.surface.semantic, SemanticClass::kStructure);
    Eigen::Vector3f lo = mesh.vertices[0], hi = mesh.vertices[0];
    for (const auto& v : mesh.vertices) {
      lo = lo.cwiseMin(v);
      hi = hi.cwiseMax(v);
    }
    const Eigen::Vector3f extent = hi - lo;
    const float longest = extent.maxCoeff();
    EXPECT_NEAR(longest, 4.0f, 1e-4f);
    EXPECT_NEAR(extent.sum() - longest, 0.4f, 1e-4f) << "a 0.2 x 0.2 section";
    if (extent.z() > 1) {
      ++posts;
      EXPECT_NEAR(lo.z(), 0.79f - 2.0f, 1e-4f);
    } else {
      ++beams;
    }
  }
  EXPECT_EQ(posts, 9);
  EXPECT_EQ(beams, 12);
  // Every member carries its own instance id.
  std::vector<std::uint32_t> ids;
  for (const auto& mesh : scene.meshes) ids.push_back(mesh.surface.instance);
  std::sort(ids.begin(), ids.end());
  EXPECT_EQ(std::unique(ids.begin(), ids.end()), ids.end());
}

TEST(SensorPlacement, TenThousandPosesNeverInsideASolid) {
  const Scene scene = loadSceneFile(kSource + "/scenes/eval_reticular_bare.yaml");
  for (std::uint64_t i = 0; i < 10000; ++i) {
    const Pose pose = sampleSensorPose(scene, 5, i);
    const Vec3 p = pose.translation();
    ASSERT_GT(p.z(), scene.groundHeight(p.x(), p.y()));
    for (const auto& solid : scene.solids) ASSERT_FALSE(solid.contains(p, 0.0)) << "pose " << i;
    ASSERT_TRUE(((p - scene.placement.regionMin).array() >= 0).all());
    ASSERT_TRUE(((scene.placement.regionMax - p).array() >= 0).all());
  }
}

TEST(SensorPlacement, UniformRotationsAreUniform) {
  // For R uniform on SO(3) each column is uniform on the sphere: every coordinate is uniform on
  // [-1, 1] (Archimedes), and E[R] = 0.
  constexpr int kDraws = 20000, kBins = 10;
  std::array<int, kBins> histogram{};
  Mat3 mean = Mat3::Zero();
  for (int i = 0; i < kDraws; ++i) {
    CounterRng rng(1, static_cast<std::uint64_t>(i), RngPurpose::kSensorPose);
    const Mat3 r = uniformRotation(rng);
    ASSERT_NEAR(r.determinant(), 1.0, 1e-9);
    mean += r / kDraws;
    const int bin = std::min(kBins - 1, static_cast<int>((r(2, 2) + 1) / 2 * kBins));
    ++histogram[static_cast<std::size_t>(bin)];
  }
  EXPECT_LT(mean.cwiseAbs().maxCoeff(), 0.03);
  // Chi-square with 9 degrees of freedom: 27.9 is the 0.1 % tail.
  double chi2 = 0;
  const double expected = static_cast<double>(kDraws) / kBins;
  for (int count : histogram) chi2 += (count - expected) * (count - expected) / expected;
  EXPECT_LT(chi2, 27.9);
}

TEST(SensorPlacement, ImpossibleRegionIsAClearError) {
  const std::string path = writeTemp("blocked.yaml",
      "ground: {z: 0}\nsensor:\n  region: {min: [0, 0, -2], max: [1, 1, -1]}\n");
  const Scene scene = loadSceneFile(path);
  EXPECT_THROW(sampleSensorPose(scene, 1, 0), Error);
}

struct BadScene {
  const char* name;
  const char* text;
  const char* expected;  // must appear in the message, after "FILE:"
};

class BadSceneFile : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneFile, NamesFileLineAndFix) {
  const BadScene& c = GetParam();
  const std::string path = writeTemp(std::string(c.name) + ".yaml", c.text);
  try {
    loadSceneFile(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
    EXPECT_NE(message.find(c.expected), std::string::npos) << message;
    EXPECT_EQ(message.find('\n'), std::string::npos) << "one line";
  }
}

std::string CaseName(const ::testing::TestParamInfo<BadScene>& param) { return param.param.name; }

INSTANTIATE_TEST_SUITE_P(
    Cases, BadSceneFile,
    ::testing::Values(
        BadScene{"syntax", "ground: {z: 0\nsensor: x\n", "YAML syntax error"},
        BadScene{"unknown_top", "grund: {z: 0}\n", ":1: unknown key 'grund' in the scene file (did you mean 'ground'?)"},
        BadScene{"unknown_ground", "ground:\n  z: 0\n  reflectivty: 0.3\nsensor: {region: {min: [0,0,1], max: [1,1,2]}}\n",
                 ":3: unknown key 'reflectivty' in 'ground' (did you mean 'reflectivity'?)"},
        BadScene{"no_sensor", "ground: {z: 0}\n", "needs the key 'sensor'"},
        BadScene{"bad_vec", "ground: {z: 0}\nsensor: {region: {min: [0, 0], max: [1, 1, 2]}}\n",
                 ":2: 'min' must be a list of 3 numbers"},
        BadScene{"bad_number", "ground: {z: low}\n", ":1: 'z' must be a number"},
        BadScene{"region_order", "ground: {z: 0}\nsensor: {region: {min: [0, 0, 3], max: [1, 1, 2]}}\n",
                 "'max' must be >= 'min'"},
        BadScene{"rotation", "ground: {z: 0}\nsensor: {region: {min: [0,0,1], max: [1,1,2]}, rotation: random}\n",
                 "'rotation' must be uniform, upright, tilted or fixed"},
        BadScene{"object_type", "objects:\n  - type: latice\n", ":2: unknown object type 'latice' (did you mean 'lattice'?)"},
        BadScene{"class", "objects:\n  - type: box\n    size: [1, 1, 1]\n    class: strucure\n",
                 ":4: unknown class 'strucure' (did you mean 'structure'?)"},
        BadScene{"box_size", "objects:\n  - type: box\n    size: [1, 0, 1]\n", ":3: 'size' must be positive"},
        BadScene{"no_members", "objects:\n  - type: lattice\n    members: []\n", ":3: 'members' must be a non-empty list"},
        BadScene{"member_key", "objects:\n  - type: lattice\n    members:\n      - {from: [0,0,0], too: [1,0,0]}\n",
                 ":4: unknown key 'too' in a lattice member (did you mean 'to'?)"},
        BadScene{"member_same", "objects:\n  - type: lattice\n    members:\n      - {from: [0,0,0], to: [0,0,0]}\n",
                 ":4: a member's 'from' and 'to' must differ"},
        BadScene{"section", "objects:\n  - type: lattice\n    section: [0.2]\n    members:\n      - {from: [0,0,0], to: [1,0,0]}\n",
                 ":3: 'section' must be [width, depth]"},
        BadScene{"reflectivity", "ground: {z: 0, reflectivity: 1.5}\n", "'reflectivity' must be within 0..1"},
        BadScene{"empty", "sensor: {region: {min: [0,0,1], max: [1,1,2]}}\n", "no ground and no objects"},
        BadScene{"not_map", "- a\n- b\n", "must be a mapping"},
        BadScene{"uniform_order", "objects:\n  - type: parallelepipeds\n    count: 3\n    size: [{uniform: [2, 1]}, 1, 1]\n    position: [0, 0, 0]\n",
                 ":4: 'size': uniform range [2, 1] has lo > hi; write [1, 2]"},
        BadScene{"distribution_typo", "objects:\n  - type: parallelepipeds\n    count: {unifrom: [1, 3]}\n    size: [1, 1, 1]\n    position: [0, 0, 0]\n",
                 ":3: 'count': unknown distribution 'unifrom' (did you mean 'uniform'?)"},
        BadScene{"normal_sd", "objects:\n  - type: box\n    size: [{normal: [1, -0.1]}, 1, 1]\n", ":3: 'size': normal sd must be >= 0"},
        BadScene{"normal_reaches_zero", "objects:\n  - type: box\n    size: [{normal: [0.3, 0.2]}, 1, 1]\n",
                 ":3: 'size' must be positive (> 0) over its whole range (its draws reach -0.3); normal draws span mean +- 3 sd"},
        BadScene{"uniform_arity", "objects:\n  - type: box\n    size: [{uniform: [1]}, 1, 1]\n", ":3: 'size': uniform takes two numbers, e.g. {uniform: [0.5, 2.0]}"},
        BadScene{"negative_count", "objects:\n  - type: parallelepipeds\n    count: -2\n    size: [1, 1, 1]\n    position: [0, 0, 0]\n",
                 ":3: 'count' must be >= 0"},
        BadScene{"wall_without_hollow", "objects:\n  - type: parallelepipeds\n    count: 2\n    size: [1, 1, 1]\n    position: [0, 0, 0]\n    wall: 0.01\n",
                 ":6: 'wall' needs 'hollow: true'"},
        BadScene{"missing_mesh", "objects:\n  - type: mesh\n    file: no-such-mesh.obj\n", "no-such-mesh.obj: mesh file not found; paths are relative to the scene file's folder"},
        BadScene{"profile_typo", "objects:\n  - type: lattice\n    profile: l_angel\n    members:\n      - {from: [0,0,0], to: [1,0,0]}\n",
                 ":3: unknown profile 'l_angel' (did you mean 'l_angle'?)"},
        BadScene{"thick_wall", "objects:\n  - type: lattice\n    profile: {type: hollow_box, size: [0.1, 0.1], thickness: 0.06}\n    members:\n      - {from: [0,0,0], to: [1,0,0]}\n",
                 ":3: 'thickness' must be > 0 and at most half the smaller side"},
        BadScene{"node_typo", "objects:\n  - type: lattice\n    nodes: {foot: [0, 0, 0], top: [0, 0, 3]}\n    members:\n      - {from: foot, to: topp}\n",
                 ":5: unknown node 'topp' (did you mean 'top'?)"},
        BadScene{"node_without_nodes", "objects:\n  - type: lattice\n    members:\n      - {from: foot, to: [0, 0, 1]}\n",
                 ":4: 'from' must be [x, y, z], or a node name declared under the lattice's 'nodes'"},
        BadScene{"truss_width", "objects:\n  - type: truss\n    node_length: 1.0\n    bar_width: 1.5\n",
                 ":4: 'bar_width' must stay below 'node_length'"},
        BadScene{"truss_style", "objects:\n  - type: truss\n    style: crosed\n", ":3: 'style': unknown value 'crosed' (did you mean 'crossed'?)"},
        BadScene{"truss_cells", "objects:\n  - type: truss\n    cells: [2, 0, 3]\n", ":3: 'cells' must each be 1..100"},
        BadScene{"species", "objects:\n  - type: trees\n    species: {choice: [oak, pin]}\n",
                 ":3: 'species': unknown value 'pin' (did you mean 'pine'?)"},
        BadScene{"placement", "ground: {z: 0}\nsensor:\n  placement: on_structur\n",
                 ":3: unknown placement 'on_structur' (did you mean 'on_structure'?)"},
        BadScene{"stance_region", "ground: {z: 0}\nsensor:\n  placement: on_structure\n  region: {min: [0,0,1], max: [1,1,2]}\n",
                 ":4: unknown key 'region' in 'sensor'"},
        BadScene{"terrain_key", "ground:\n  type: terrain\n  yaw_dg: 30\n", ":3: unknown key 'yaw_dg' in 'ground' (did you mean 'yaw_deg'?)"},
        BadScene{"ground_type", "ground: {type: terain}\n", ":1: unknown ground type 'terain' (did you mean 'terrain'?)"},
        BadScene{"ground_mesh", "ground:\n  type: mesh\n  file: hills.obj\n",
                 "hills.obj: mesh file not found; paths are relative to the scene file's folder"},
        BadScene{"bump_radius", "ground:\n  type: terrain\n  bumps:\n    - {at: [0, 0], height: 1, radius: 0}\n",
                 ":4: 'radius' must be > 0 metres"},
        BadScene{"tilt_without_mode", "ground: {z: 0}\nsensor:\n  region: {min: [0,0,1], max: [1,1,2]}\n  max_tilt_deg: 10\n",
                 ":4: 'max_tilt_deg' needs 'rotation: tilted'"},
        BadScene{"tab", "ground: {z: 0}\nobjects:\n\t- type: box\n", ":3: the file indents with a tab; YAML forbids tabs in indentation, indent with spaces"},
        BadScene{"merge_scalar", "ground: {z: 0, <<: 3}\n", ":1: '<<' merges mappings only: write '<<: *name' where '&name' anchors a mapping"},
        BadScene{"on_ground_word", "ground: {z: 0}\nobjects:\n  - type: lattice\n    on_ground: flat\n    members:\n      - {from: [0,0,0], to: [0,0,1]}\n", ":4: unknown on_ground value 'flat'"},
        BadScene{"on_ground_no_ground", "objects:\n  - type: lattice\n    on_ground: true\n    members:\n      - {from: [0,0,0], to: [0,0,1]}\n", ":3: 'on_ground' needs a 'ground' in the scene; add one or drop 'on_ground'"},
        BadScene{"feet_without_ground", "ground: {z: 0}\nobjects:\n  - type: lattice\n    feet: extend\n    members:\n      - {from: [0,0,0], to: [0,0,1]}\n", ":4: 'feet: extend' needs 'on_ground: true'"},
        BadScene{"feet_word", "ground: {z: 0}\nobjects:\n  - type: lattice\n    on_ground: true\n    feet: extended\n    members:\n      - {from: [0,0,0], to: [0,0,1]}\n", ":5: unknown feet value 'extended' (did you mean 'extend'?)"},
        BadScene{"above_and_on_ground", "ground: {z: 0}\nobjects:\n  - type: parallelepipeds\n    count: 3\n    size: [1, 1, 1]\n    position: [0, 0, 0]\n    above_ground: true\n    on_ground: rest\n",
                 ":8: 'above_ground: true' is 'on_ground: origin'; keep one of the two"},
        BadScene{"around_unknown", "objects:\n  - {type: lattice, name: tower, members: [{from: [0,0,0], to: [0,0,1]}]}\n  - type: parallelepipeds\n    count: 3\n    size: [1, 1, 1]\n    around: towr\n    distance: 3\n", ":6: no object above this one is named 'towr'; name it (name: towr) and list it before the objects that refer to it"},
        BadScene{"keep_out_unknown", "objects:\n  - {type: lattice, name: tower, members: [{from: [0,0,0], to: [0,0,1]}]}\n  - type: parallelepipeds\n    count: 3\n    size: [1, 1, 1]\n    position: [5, 0, 0]\n    keep_out: [tower, mast]\n", ":7: no object above this one is named 'mast'"},
        BadScene{"around_and_centre", "objects:\n  - {type: lattice, name: tower, members: [{from: [0,0,0], to: [0,0,1]}]}\n  - type: parallelepipeds\n    count: 3\n    size: [1, 1, 1]\n    around: tower\n    centre: [0, 0, 0]\n    distance: 3\n", ":6: give either 'centre' or 'around' (a named object), not both"},
        BadScene{"around_without_distance", "objects:\n  - {type: lattice, name: tower, members: [{from: [0,0,0], to: [0,0,1]}]}\n  - type: parallelepipeds\n    count: 3\n    size: [1, 1, 1]\n    around: tower\n", ":6: 'around' needs 'distance', e.g. distance: {uniform: [1, 6]}"},
        BadScene{"margin_without_keep_out", "objects:\n  - {type: lattice, name: tower, members: [{from: [0,0,0], to: [0,0,1]}]}\n  - type: parallelepipeds\n    count: 3\n    size: [1, 1, 1]\n    position: [5, 0, 0]\n    keep_out_margin: 1\n", ":7: 'keep_out_margin' needs 'keep_out: [name, ...]'"},
        BadScene{"same_name", "objects:\n  - {type: box, name: a, size: [1, 1, 1]}\n  - {type: box, name: a, size: [1, 1, 1]}\n",
                 ":3: two objects are named 'a'; names must differ"},
        BadScene{"pattern_unknown", "objects:\n  - type: lattice\n    patterns: {face: [{from: [0,0,0], to: [1,0,0]}]}\n    members:\n      - {pattern: fase}\n",
                 ":5: unknown pattern 'fase' (did you mean 'face'?)"},
        BadScene{"pattern_without_patterns", "objects:\n  - type: lattice\n    members:\n      - {pattern: face}\n", ":4: 'pattern: face' needs the lattice's 'patterns' to define it"},
        BadScene{"pattern_cycle", "objects:\n  - type: lattice\n    patterns: {face: [{pattern: face}]}\n    members:\n      - {pattern: face}\n",
                 ":3: pattern 'face' uses itself; a pattern may only use other patterns"},
        BadScene{"group_both", "objects:\n  - type: lattice\n    patterns: {face: [{from: [0,0,0], to: [1,0,0]}]}\n    members:\n      - {pattern: face, members: [{from: [0,0,0], to: [0,1,0]}]}\n",
                 ":5: a group takes 'members' or 'pattern', not both"},
        BadScene{"repeat_count", "objects:\n  - type: lattice\n    members:\n      - {members: [{from: [0,0,0], to: [1,0,0]}], repeat: {count: 0, step: [0, 0, 1]}}\n",
                 ":4: 'count' must be 1..1000 (copies, the group itself included)"},
        BadScene{"repeat_nowhere", "objects:\n  - type: lattice\n    members:\n      - {members: [{from: [0,0,0], to: [1,0,0]}], repeat: {count: 3}}\n",
                 ":4: 'repeat' needs a 'step' or a 'turn_deg', or every copy lands on the first"},
        BadScene{"repeat_key", "objects:\n  - type: lattice\n    members:\n      - {members: [{from: [0,0,0], to: [1,0,0]}], repeat: {count: 3, stp: [0, 0, 1]}}\n",
                 ":4: unknown key 'stp' in 'repeat' (did you mean 'step'?)"},
        BadScene{"mirror_word", "objects:\n  - type: lattice\n    members:\n      - {members: [{from: [0,0,0], to: [1,0,0]}], mirror: w}\n",
                 ":4: 'mirror' must be x, y or z"},
        BadScene{"group_key", "objects:\n  - type: lattice\n    members:\n      - {members: [{from: [0,0,0], to: [1,0,0]}], ofset: [0, 0, 1]}\n",
                 ":4: unknown key 'ofset' in a member group (did you mean 'offset'?)"},
        BadScene{"stance_object", "objects:\n  - {type: truss, name: tower}\nsensor:\n  placement: on_structure\n  members: {objects: [towr]}\n",
                 ":5: unknown object name 'towr' (did you mean 'tower'?)"},
        BadScene{"stance_role", "objects:\n  - {type: truss}\nsensor:\n  placement: on_structure\n  members: {roles: [lag]}\n",
                 ":5: unknown role 'lag' (did you mean 'leg'?)"},
        BadScene{"stance_orientation", "objects:\n  - {type: truss}\nsensor:\n  placement: on_structure\n  orientation: upright_\n",
                 ":5: unknown orientation 'upright_' (did you mean 'upright'?)"},
        BadScene{"mast_bracing", "objects:\n  - {type: mast, bracing: kk}\n", ":2: 'bracing': unknown value 'kk' (did you mean 'k'?)"},
        BadScene{"mast_panels", "objects:\n  - type: tower\n    panels: 0\n", ":3: 'panels' must be >= 1"},
        BadScene{"mast_width", "objects:\n  - type: mast\n    top_width: {uniform: [-1, 1]}\n", ":3: 'top_width' must be positive (> 0) over its whole range"},
        BadScene{"mast_arm", "objects:\n  - type: mast\n    height: 10\n    arms:\n      - {height: 9.5, reach: 3}\n",
                 ":5: an arm's 'height' + 'depth' must stay within the mast's 'height'"},
        BadScene{"mast_arm_key", "objects:\n  - type: mast\n    arms:\n      - {height: 5, rech: 3}\n", ":4: unknown key 'rech' in an arm (did you mean 'reach'?)"},
        BadScene{"mast_profile", "objects:\n  - type: mast\n    leg_profile: {type: l_angel}\n", ":3: unknown profile 'l_angel' (did you mean 'l_angle'?)"},
        BadScene{"girder_pattern", "objects:\n  - {type: truss_girder, pattern: prat}\n", ":2: 'pattern': unknown value 'prat' (did you mean 'pratt'?)"},
        BadScene{"girder_feet", "ground: {z: 0}\nobjects:\n  - type: truss_girder\n    on_ground: true\n    feet: extend\n",
                 ":5: unknown key 'feet' in an object"},
        BadScene{"girder_abutment", "objects:\n  - type: truss_girder\n    abutments: {size: [1, 0, 1]}\n", ":3: 'size' must be positive"},
        BadScene{"scaffold_boards", "objects:\n  - type: scaffold\n    boards: topp\n", ":3: unknown boards value 'topp' (did you mean 'top'?)"},
        BadScene{"scaffold_boards_class", "objects:\n  - type: scaffold\n    boards_class: othr\n",
                 ":3: unknown boards_class 'othr' (did you mean 'other'?)"},
        BadScene{"stance_members_empty", "objects:\n  - {type: truss}\nsensor:\n  placement: on_structure\n  members: {}\n",
                 ":5: 'members' needs 'parts', 'roles' or 'objects'"}),
    CaseName);

// URDF mounts: the file, the links and the joints named in the scene must exist and fit.
TEST(SceneFile, BadUrdfMountsNameFileLineAndFix) {
  const std::string urdf = kSource + "/meshes/climber.urdf";
  const std::string head = "objects:\n  - type: truss\nsensor:\n  placement: on_structure\n  urdf:\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"    file: /no/such.urdf\n", ":6: URDF file '/no/such.urdf' not found"},
      {"    file: " + urdf + "\n    lidar_link: lidar\n", ":7: unknown link 'lidar'"},
      {"    file: " + urdf + "\n    joints: {pann: 0.1}\n", ":7: unknown movable joint 'pann' (did you mean 'pan'?)"},
      {"    file: " + urdf + "\n    joints: {tilt: {uniform: [0, 1.0]}}\n", ":7: joint 'tilt' must stay within its URDF limits"},
  };
  int i = 0;
  for (const auto& [tail, expected] : cases) {
    const std::string path = writeTemp("urdf" + std::to_string(i++) + ".yaml", head + tail);
    try {
      loadSceneTemplate(path);
      ADD_FAILURE() << "expected an error for " << tail;
    } catch (const Error& e) {
      const std::string message = e.what();
      EXPECT_EQ(message.rfind(path + ":", 0), 0u) << message;
      EXPECT_NE(message.find(expected), std::string::npos) << message;
    }
  }
}

TEST(SceneFile, MissingFileNamesIt) {
  const std::string path = (std::filesystem::temp_directory_path() / "no-such-scene.yaml").string();
  try {
    loadSceneFile(path);
    FAIL();
  } catch (const Error& e) {
    EXPECT_EQ(std::string(e.what()), path + ": cannot open file");
  }
}

}  // namespace
}  // namespace trellis
