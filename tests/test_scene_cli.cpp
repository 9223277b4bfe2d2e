// `trellis validate`, `trellis scene export` and per-cloud scene draws through `trellis generate`.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "CliRunner.hpp"

namespace {

using namespace trellis::test;

fs::path sceneScratch(const std::string& name) { return scratch("scene-" + name); }

// Every scene in the repository, the validation suites under scenes/validation/ included (their
// generators write them; a change to the scene format must keep them readable).
TEST(ValidateCli, EveryShippedSceneValidates) {
  const fs::path dir = sceneScratch("validate");
  int scenes = 0;
  for (const auto& entry : fs::recursive_directory_iterator(kSource + "/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    ++scenes;
    const std::string relative = fs::relative(entry.path(), kSource).generic_string();
    const CliRun run = runTrellis("validate " + relative, dir);
    EXPECT_EQ(run.exitCode, 0) << relative << ": " << run.err;
    EXPECT_EQ(run.out.rfind(relative + ": ok", 0), 0u) << run.out;
  }
  EXPECT_GT(scenes, 30);  // the walk reached the suites
}

TEST(ValidateCli, BadSceneIsOneLineWithFileAndLine) {
  const fs::path dir = sceneScratch("validate-bad");
  std::ofstream(dir / "bad.yaml") << "objects:\n  - type: truss\n    style: crosed\nsensor: {placement: on_structure}\n";
  const CliRun run = runTrellis("validate " + (dir / "bad.yaml").string(), dir);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find((dir / "bad.yaml").string() + ":3: 'style': unknown value 'crosed' (did you mean 'crossed'?)"),
            std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST(SceneExportCli, WritesALabelledPly) {
  const fs::path dir = sceneScratch("export");
  const CliRun run = runTrellis("scene export scenes/truss_crossed.yaml --seed 1 --cloud 2 --values --out " +
                                 (dir / "scene.ply").string(), dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("\"objects[0].variant\""), std::string::npos) << run.out;
  const std::string ply = slurp(dir / "scene.ply");
  EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("property uint label\nproperty uint instance\nproperty uint part\nend_header\n"), std::string::npos);
}

TEST(SceneGroundHeightCli, PrintsTheHeightUnderAPoint) {
  const fs::path dir = sceneScratch("ground-height");
  std::ofstream(dir / "plane.yaml") << "ground: {z: 1.25}\nsensor: {region: {min: [0, 0, 2], max: [0, 0, 2]}}\n";
  std::ofstream(dir / "slope.yaml") << "ground: {type: terrain, size: [20, 20], cells: [20, 20], slope: [0.1, 0], amplitude: 0}\n"
                                       "sensor: {region: {min: [0, 0, 2], max: [0, 0, 2]}}\n";
  std::ofstream(dir / "none.yaml") << "objects: [{type: box, size: [1, 1, 1]}]\nsensor: {region: {min: [3, 3, 2], max: [3, 3, 2]}}\n";
  CliRun run = runTrellis("scene ground-height " + (dir / "plane.yaml").string() + " 3 -4", dir);
  EXPECT_EQ(run.exitCode, 0) << run.err;
  EXPECT_EQ(run.out, "1.2500\n");
  run = runTrellis("scene ground-height " + (dir / "slope.yaml").string() + " -5 2 --seed 3 --cloud 1", dir);
  EXPECT_EQ(run.out, "-0.5000\n") << run.err;
  run = runTrellis("scene ground-height " + (dir / "none.yaml").string() + " 0 0", dir);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find("none.yaml: the scene has no 'ground' to ask the height of"), std::string::npos) << run.err;
}

TEST(SceneRenderCli, WritesAPngAndRefusesBadOptionsInOneLine) {
  const fs::path dir = sceneScratch("render");
  const CliRun run = runTrellis("scene render scenes/footbridge.yaml --seed 2 --cloud 1 --color part --size 320x240 --out " +
                                 (dir / "bridge.png").string(), dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("320x240, coloured by part"), std::string::npos) << run.out;
  EXPECT_EQ(slurp(dir / "bridge.png").substr(0, 8), std::string("\x89PNG\r\n\x1a\n"));
  for (const auto& [options, expected] : std::vector<std::pair<std::string, std::string>>{
           {"--color kind", "--color must be class, instance or part, not 'kind'"},
           {"--camera 1,2,3", "--camera must be six numbers EX,EY,EZ,TX,TY,TZ"},
           {"--size 10x10", "--size must be WIDTHxHEIGHT, 16..8192 pixels each"}}) {
    const CliRun bad = runTrellis("scene render scenes/footbridge.yaml " + options + " --out " + (dir / "x.png").string(), dir);
    EXPECT_EQ(bad.exitCode, 1) << options;
    EXPECT_NE(bad.err.find(expected), std::string::npos) << bad.err;
    EXPECT_EQ(std::count(bad.err.begin(), bad.err.end(), '\n'), 1) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "x.png"));
  }
}

TEST(GenerateCli, RandomScenesAreDrawnPerCloudAndReproducible) {
  const fs::path dir = sceneScratch("draws");
  const std::string base = "generate --scene scenes/train_parallelepipeds.yaml --count 3 --seed 5 ";
  ASSERT_EQ(runTrellis(base + "--threads 1 --out " + (dir / "a").string(), dir).exitCode, 0);
  ASSERT_EQ(runTrellis(base + "--threads 2 --out " + (dir / "b").string(), dir).exitCode, 0);
  for (const char* name : {"000000", "000001", "000002"})
    EXPECT_EQ(slurp(dir / "a" / "clouds" / (std::string(name) + ".pcd")),
              slurp(dir / "b" / "clouds" / (std::string(name) + ".pcd"))) << name;
  // The manifest records what each cloud's scene drew, one JSON line per cloud.
  const std::string manifest = slurp(dir / "a" / "manifest.jsonl");
  EXPECT_EQ(manifest, slurp(dir / "b" / "manifest.jsonl"));
  std::istringstream lines(manifest);
  std::string first, second;
  std::getline(lines, first);
  std::getline(lines, second);
  const auto draws = [](const std::string& line) { return line.substr(line.find("\"draws\"")); };
  EXPECT_NE(draws(first), draws(second)) << "a fresh scene per cloud";
  EXPECT_NE(first.find("\"objects[0].boxes[19].size.x\": "), std::string::npos) << first;
}

// A robot whose joints `extra` appends to a two-link chain; the scene mounts the lidar on it.
std::string robotUrdf(const std::string& extra, const std::string& axis = "0 0 1") {
  return "<robot name=\"r\">\n  <link name=\"base_link\"/>\n  <link name=\"lidar_link\"/>\n"
         "  <joint name=\"pan\" type=\"revolute\"><parent link=\"base_link\"/><child link=\"lidar_link\"/>"
         "<axis xyz=\"" + axis + "\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>\n" +
         extra + "</robot>\n";
}

CliRun validateUrdfScene(const fs::path& dir, const std::string& urdf) {
  std::ofstream(dir / "robot.urdf") << urdf;
  std::ofstream(dir / "scene.yaml") << "objects:\n  - type: truss\nsensor:\n  placement: on_structure\n  urdf:\n"
                                       "    file: robot.urdf\n";
  return runTrellis("validate " + (dir / "scene.yaml").string(), dir);
}

void expectOneLine(const CliRun& run, const std::string& expected) {
  EXPECT_EQ(run.exitCode, 1) << run.err;
  EXPECT_NE(run.err.find(expected), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

// Issue 12: a loop of joints beside the tree hung `validate` and `generate` forever.
TEST(ValidateCli, UrdfWithALoopOfJointsIsOneLine) {
  const fs::path dir = sceneScratch("urdf-cycle");
  const std::string loop =
      "  <link name=\"a\"/>\n  <link name=\"b\"/>\n"
      "  <joint name=\"ab\" type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint>\n"
      "  <joint name=\"ba\" type=\"fixed\"><parent link=\"b\"/><child link=\"a\"/></joint>\n";
  expectOneLine(validateUrdfScene(dir, robotUrdf(loop)), "is on a loop of joints; a URDF must be a tree");
}

// A zero axis made the sensor pose no rotation (det 0.985).
TEST(ValidateCli, UrdfJointWithAZeroAxisIsOneLine) {
  const fs::path dir = sceneScratch("urdf-axis");
  expectOneLine(validateUrdfScene(dir, robotUrdf("", "0 0 0")), "joint 'pan' has a zero axis");
}

// urdfdom's own stderr lines (3-5 per failure) are kept from the terminal; the first one is the
// reason in our one line.
TEST(ValidateCli, UrdfdomsReasonIsInTheOneLine) {
  const fs::path dir = sceneScratch("urdf-reason");
  const CliRun run = validateUrdfScene(dir, "<robot name=\"r\"><joint name=\"j\" type=\"bogus\"/></robot>\n");
  expectOneLine(run, "robot.urdf' is not a valid URDF: ");
  EXPECT_EQ(run.err.find("urdfdom could not parse it"), std::string::npos) << run.err;
}

// Non-finite vertices reached the scene (assimp drops NaN vertices of PLY and STL itself, but a
// coordinate beyond float's range reads as infinity).
TEST(ValidateCli, MeshWithANonFiniteVertexIsOneLine) {
  const fs::path dir = sceneScratch("mesh-inf");
  std::ofstream(dir / "bad.obj") << "v 0 0 0\nv 1 0 1e39\nv 0 1 0\nf 1 2 3\n";
  std::ofstream(dir / "scene.yaml") << "objects:\n  - type: mesh\n    file: bad.obj\n    class: tree\n"
                                       "    position: [0, 0, 0]\nsensor:\n  region: {min: [-3, -3, 1], max: [3, 3, 2]}\n";
  expectOneLine(runTrellis("validate " + (dir / "scene.yaml").string(), dir),
                "bad.obj: vertex 1 of mesh 0 is not finite (NaN or infinite coordinates)");
}

// A folder where a file belongs read "internal error: basic_filebuf::underflow".
TEST(ValidateCli, FolderPassedAsTheSceneIsOneLine) {
  const fs::path dir = sceneScratch("folder");
  fs::create_directory(dir / "scene.yaml");
  expectOneLine(runTrellis("validate " + (dir / "scene.yaml").string(), dir), "scene.yaml: is a folder, not a file");
}

}  // namespace
