// Scene files, builders and sensor placement.
#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "core/Rng.hpp"
#include "scene/SceneFile.hpp"
#include "scene/SensorPlacement.hpp"

namespace trellis {
namespace {

const std::string kSource = TRELLIS_SOURCE_DIR;

std::string writeTemp(const std::string& name, const std::string& text) {
  const auto dir = std::filesystem::temp_directory_path() / "trellis-test-scene";
  std::filesystem::create_directories(dir);
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

TEST(SceneFile, EvaluationStructureHasThePapersBars) {
  const Scene scene = loadSceneFile(kSource + "/scenes/eval_reticular.yaml");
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
  const Scene scene = loadSceneFile(kSource + "/scenes/eval_reticular.yaml");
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
                 "'rotation' must be uniform, upright or fixed"},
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
        BadScene{"not_map", "- a\n- b\n", "must be a mapping"}),
    CaseName);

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
