// `trellis validate`, `trellis scene export` and per-cloud scene draws through `trellis generate`.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

namespace {

namespace fs = std::filesystem;
const std::string kSource = TRELLIS_SOURCE_DIR;
const std::string kTrellis = TRELLIS_BINARY;

struct CliRun {
  int exitCode;
  std::string out;
  std::string err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

fs::path scratch(const std::string& name) {
  const fs::path dir = fs::temp_directory_path() / ("trellis-scene-cli-" + name);
  fs::remove_all(dir);
  fs::create_directories(dir);
  return dir;
}

CliRun trellis(const std::string& args, const fs::path& dir) {
  const std::string command = "cd '" + kSource + "' && '" + kTrellis + "' " + args + " > '" +
                              (dir / "stdout").string() + "' 2> '" + (dir / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), slurp(dir / "stdout"), slurp(dir / "stderr")};
}

TEST(ValidateCli, EveryShippedSceneValidates) {
  const fs::path dir = scratch("validate");
  for (const auto& entry : fs::directory_iterator(kSource + "/scenes")) {
    if (entry.path().extension() != ".yaml") continue;
    const std::string relative = "scenes/" + entry.path().filename().string();
    const CliRun run = trellis("validate " + relative, dir);
    EXPECT_EQ(run.exitCode, 0) << relative << ": " << run.err;
    EXPECT_EQ(run.out.rfind(relative + ": ok", 0), 0u) << run.out;
  }
}

TEST(ValidateCli, BadSceneIsOneLineWithFileAndLine) {
  const fs::path dir = scratch("validate-bad");
  std::ofstream(dir / "bad.yaml") << "objects:\n  - type: truss\n    style: crosed\nsensor: {placement: on_structure}\n";
  const CliRun run = trellis("validate " + (dir / "bad.yaml").string(), dir);
  EXPECT_EQ(run.exitCode, 1);
  EXPECT_NE(run.err.find((dir / "bad.yaml").string() + ":3: 'style': unknown value 'crosed' (did you mean 'crossed'?)"),
            std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST(SceneExportCli, WritesALabelledPly) {
  const fs::path dir = scratch("export");
  const CliRun run = trellis("scene export scenes/truss_crossed.yaml --seed 1 --cloud 2 --values --out " +
                                 (dir / "scene.ply").string(), dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("\"objects[0].variant\""), std::string::npos) << run.out;
  const std::string ply = slurp(dir / "scene.ply");
  EXPECT_EQ(ply.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(ply.find("property uint label\nproperty uint instance\nproperty uint part\nend_header\n"), std::string::npos);
}

TEST(GenerateCli, RandomScenesAreDrawnPerCloudAndReproducible) {
  const fs::path dir = scratch("draws");
  const std::string base = "generate --scene scenes/train_parallelepipeds.yaml --count 3 --seed 5 ";
  ASSERT_EQ(trellis(base + "--threads 1 --out " + (dir / "a").string(), dir).exitCode, 0);
  ASSERT_EQ(trellis(base + "--threads 2 --out " + (dir / "b").string(), dir).exitCode, 0);
  for (const char* name : {"000000", "000001", "000002"}) {
    EXPECT_EQ(slurp(dir / "a" / "clouds" / (std::string(name) + ".pcd")),
              slurp(dir / "b" / "clouds" / (std::string(name) + ".pcd"))) << name;
    EXPECT_EQ(slurp(dir / "a" / "draws" / (std::string(name) + ".yaml")),
              slurp(dir / "b" / "draws" / (std::string(name) + ".yaml"))) << name;
  }
  const std::string first = slurp(dir / "a" / "draws" / "000000.yaml");
  EXPECT_NE(first, slurp(dir / "a" / "draws" / "000001.yaml")) << "a fresh scene per cloud";
  EXPECT_NE(first.find("\"objects[0].boxes[19].size.x\""), std::string::npos) << first;
}

}  // namespace
