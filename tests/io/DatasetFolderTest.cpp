// dataset.yaml and the cloud listing (io/DatasetFolder.hpp): what the writer writes, the reader
// reads back as the same struct, field by field; bad files are one FILE:LINE error.
#include <fstream>

#include <gtest/gtest.h>

#include "TempFolder.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/DatasetFolder.hpp"

using namespace trellis;
namespace fs = std::filesystem;

namespace {

// Every field away from its default, and texts that need care in YAML.
DatasetInfo expectedInfo() {
  DatasetInfo d;
  d.tool = "trellis 9.8.7";
  d.scenePath = "scenes/eval_reticular.yaml";
  d.sceneName = "a \"quoted\" scene: with colon";
  d.sensorPath = "/abs/sensors/os1-128 calibrated.yaml";
  d.sensorName = "OS1-128 (calibrated unit 992008000494, 512x10)";
  d.seed = 18446744073709551615ull;  // the largest seed
  d.count = 904;
  d.frame = "lidar";
  d.layout = "dense";
  d.columnOrder = "staggered";
  d.encoding = "binary_compressed";
  d.kitti = true;
  d.previews = true;
  d.positiveClasses = {SemanticClass::kStructure, SemanticClass::kParallelepiped};
  d.sceneFile = "# a scene\nground: {z: 0}\n\nsensor:\n  region: {min: [0, 0, 1], max: [1, 1, 2]}\n";
  d.sensorFile = "  leading spaces: kept\n\n\n";  // starts with a space, ends in blank lines
  d.sensorMetadataFile = "{\"beam_altitude_angles\": [1, 2]}";  // no final newline
  d.sceneInputs = {{"../meshes/oak.ply", std::string(64, 'a')}, {"my tree: v2.obj", std::string(64, 'b')}};
  return d;
}

void expectSame(const DatasetInfo& read, const DatasetInfo& expected) {
  EXPECT_EQ(read.tool, expected.tool);
  EXPECT_EQ(read.scenePath, expected.scenePath);
  EXPECT_EQ(read.sceneName, expected.sceneName);
  EXPECT_EQ(read.sensorPath, expected.sensorPath);
  EXPECT_EQ(read.sensorName, expected.sensorName);
  EXPECT_EQ(read.seed, expected.seed);
  EXPECT_EQ(read.count, expected.count);
  EXPECT_EQ(read.frame, expected.frame);
  EXPECT_EQ(read.layout, expected.layout);
  EXPECT_EQ(read.columnOrder, expected.columnOrder);
  EXPECT_EQ(read.encoding, expected.encoding);
  EXPECT_EQ(read.kitti, expected.kitti);
  EXPECT_EQ(read.previews, expected.previews);
  EXPECT_EQ(read.positiveClasses, expected.positiveClasses);
  EXPECT_EQ(read.sceneFile, expected.sceneFile);
  EXPECT_EQ(read.sensorFile, expected.sensorFile);
  EXPECT_EQ(read.sensorMetadataFile, expected.sensorMetadataFile);
  ASSERT_EQ(read.sceneInputs.size(), expected.sceneInputs.size());
  for (std::size_t i = 0; i < read.sceneInputs.size(); ++i) {
    EXPECT_EQ(read.sceneInputs[i].path, expected.sceneInputs[i].path);
    EXPECT_EQ(read.sceneInputs[i].sha256, expected.sceneInputs[i].sha256);
  }
  EXPECT_TRUE(read == expected);
}

}  // namespace

TEST(DatasetFolder, DatasetYamlRoundTripsEveryField) {
  const fs::path dir = test::uniqueTempFolder("dataset-yaml");
  const DatasetInfo expected = expectedInfo();
  writeDatasetYaml(dir, expected);
  const std::optional<DatasetInfo> read = readDatasetInfo(dir);
  ASSERT_TRUE(read.has_value());
  expectSame(*read, expected);
  // A pure function of the struct: what merge rewrites equals what generate wrote.
  EXPECT_EQ(formatDatasetYaml(*read), readWholeFile((dir / kDatasetYamlFile).string()));
}

TEST(DatasetFolder, DefaultsRoundTripAndKeepGeneratesLayout) {
  DatasetInfo expected;
  expected.tool = "trellis 0.1.0";
  expected.scenePath = "scenes/eval_reticular.yaml";
  expected.sceneName = "eval";
  expected.sensorPath = "sensors/os1-128.yaml";
  expected.sensorName = "OS1-128 (nominal)";
  expected.seed = 3;
  expected.count = 5;
  expected.sceneFile = "ground: {z: 0}\n";
  expected.sensorFile = "name: s\n";
  const std::string text = formatDatasetYaml(expected);
  // The layout `trellis generate` has always written (readers outside Trellis may rely on it).
  EXPECT_EQ(text,
            "# Written by trellis generate. Cloud i is a pure function of (scene, sensor, seed, i).\n"
            "tool: trellis 0.1.0\nscene: scenes/eval_reticular.yaml\nscene_name: \"eval\"\n"
            "sensor: sensors/os1-128.yaml\nsensor_name: \"OS1-128 (nominal)\"\nseed: 3\ncount: 5\n"
            "frame: sensor\nlayout: organized\ncolumn_order: destaggered\nencoding: binary\nkitti: false\n"
            "previews: false\nclasses:\n  0: none\n  1: ground\n  2: structure\n  3: parallelepiped\n"
            "  4: tree\n  5: robot\n  6: other\npositive_classes: [structure]\n"
            "# The scene and sensor files as they were read:\n"
            "scene_file: |\n  ground: {z: 0}\n  \nsensor_file: |\n  name: s\n  \n");
  const fs::path dir = test::uniqueTempFolder("dataset-yaml-defaults");
  writeFileAtomically((dir / kDatasetYamlFile).string(), text);
  expectSame(readDatasetYaml((dir / kDatasetYamlFile).string()), expected);
}

TEST(DatasetFolder, EveryKeyIsOptionalAndUnknownKeysAreErrors) {
  const fs::path dir = test::uniqueTempFolder("dataset-yaml-keys");
  const std::string path = (dir / kDatasetYamlFile).string();
  std::ofstream(path) << "positive_classes: [2, parallelepiped]\n";
  const DatasetInfo read = readDatasetYaml(path);
  EXPECT_EQ(read.positiveClasses, (std::vector<SemanticClass>{SemanticClass::kStructure, SemanticClass::kParallelepiped}));
  EXPECT_EQ(read.frame, "sensor");

  const auto expectError = [&](const std::string& text, const std::string& needle) {
    std::ofstream(path) << text;
    try {
      readDatasetYaml(path);
      ADD_FAILURE() << "expected an error for " << text;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError("seed: 1\ncuont: 2\n", path + ":2: unknown key 'cuont' in dataset.yaml (did you mean 'count'?)");
  expectError("positive_classes: [structure, trees]\n", path + ":1: positive_classes: 'trees'");
  expectError("positive_classes: [none]\n", "positive_classes: 'none'");
  expectError("frame: world\n", path + ":1: 'frame' must be one of sensor, lidar");
  expectError("seed: -1\n", path + ":1: 'seed' must be a whole number");
  expectError("classes: {0: none, 1: ground, 2: tree}\n", "differs from Trellis's class ids");
  EXPECT_FALSE(readDatasetInfo(test::uniqueTempFolder("dataset-yaml-none")).has_value());
}

TEST(DatasetFolder, CloudsAreListedFromCloudsFolderElseTheFolder) {
  const fs::path dataset = test::uniqueTempFolder("listing-dataset");
  fs::create_directories(dataset / kCloudsFolder);
  for (const char* name : {"000001.pcd", "000000.pcd", ".000002.pcd.tmp123", "notes.txt"})
    std::ofstream(dataset / kCloudsFolder / name) << "x";
  std::ofstream(dataset / "stray.pcd") << "x";  // beside clouds/: not a cloud of the dataset
  fs::create_directories(dataset / kCloudsFolder / "folder.pcd");
  EXPECT_EQ(listClouds(dataset), (std::vector<fs::path>{dataset / kCloudsFolder / "000000.pcd",
                                                        dataset / kCloudsFolder / "000001.pcd"}));
  EXPECT_EQ(cloudFolderOf(dataset), dataset / kCloudsFolder);

  const fs::path flat = test::uniqueTempFolder("listing-flat");
  std::ofstream(flat / "xyzl.pcd") << "x";
  EXPECT_EQ(listClouds(flat), (std::vector<fs::path>{flat / "xyzl.pcd"}));
  EXPECT_EQ(cloudFolderOf(flat), flat);

  const auto expectError = [](const fs::path& dir, const std::string& needle) {
    try {
      listClouds(dir);
      ADD_FAILURE() << "expected an error for " << dir;
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    }
  };
  expectError(flat / "missing", (flat / "missing").string() + ": no such folder");
  const fs::path empty = test::uniqueTempFolder("listing-empty");
  fs::create_directories(empty / kCloudsFolder);
  expectError(empty, (empty / kCloudsFolder).string() + ": no .pcd clouds in this folder");
}
