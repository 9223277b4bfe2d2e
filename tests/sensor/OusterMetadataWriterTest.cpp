// Ouster metadata written by Trellis (sensor/OusterMetadataWriter.hpp) reads back through
// `--sensor`'s reader to the same geometry, for every bundled sensor and every real unit's file;
// and a dataset's OUT/sensor-metadata.json regenerates the same clouds.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>
#include <yaml-cpp/yaml.h>

#include "CliRunner.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/sensor/BeamTable.hpp"
#include "trellis/sensor/OusterMetadataWriter.hpp"
#include "trellis/sensor/SensorFile.hpp"

namespace trellis {
namespace {

using test::kSource;
namespace fs = std::filesystem;

void expectSameGeometry(const SensorSpec& a, const SensorSpec& b, const std::string& what) {
  EXPECT_EQ(a.altitudeDeg, b.altitudeDeg) << what;
  EXPECT_EQ(a.azimuthDeg, b.azimuthDeg) << what;
  EXPECT_EQ(a.pixelShiftByRow, b.pixelShiftByRow) << what;
  EXPECT_EQ(a.beamOriginM, b.beamOriginM) << what;
  EXPECT_EQ(a.columns, b.columns) << what;
  EXPECT_EQ(a.frameRateHz, b.frameRateHz) << what;
  EXPECT_TRUE(a.lidarToSensor.matrix() == b.lidarToSensor.matrix()) << what << "\n" << b.lidarToSensor.matrix();
  const BeamTable ta(a), tb(b);
  ASSERT_EQ(ta.rows(), tb.rows()) << what;
  ASSERT_EQ(ta.columns(), tb.columns()) << what;
  for (int c = 0; c < ta.columns(); ++c) {
    ASSERT_EQ(ta.origin(c), tb.origin(c)) << what << " column " << c;
    for (int r = 0; r < ta.rows(); ++r) ASSERT_EQ(ta.direction(r, c), tb.direction(r, c)) << what;
  }
}

std::vector<fs::path> sensorFiles() {
  std::vector<fs::path> files;
  for (const char* folder : {"/sensors", "/tests/data/ouster-metadata"}) {
    const fs::path dir = fs::path(kSource + folder);
    if (!fs::is_directory(dir)) continue;
    for (const auto& entry : fs::directory_iterator(dir))
      if (entry.path().extension() == ".yaml" || entry.path().extension() == ".json") files.push_back(entry.path());
  }
  return files;
}

TEST(OusterMetadataWriter, ReadsBackToTheSameBeamTable) {
  const fs::path dir = test::uniqueTempFolder("metadata");
  const std::vector<fs::path> files = sensorFiles();
  ASSERT_GE(files.size(), 8u);
  std::size_t read = 0;
  for (const fs::path& file : files) {
    SensorSpec original;
    try {
      original = loadSensorFile(file.string());
    } catch (const Error&) {
      continue;  // a firmware 1.14 file without the beam-origin ring: `--sensor` rejects it too
    }
    ++read;
    const fs::path written = dir / (file.stem().string() + ".json");
    std::ofstream(written) << ousterMetadataJson(original, "trellis test");
    expectSameGeometry(original, loadSensorFile(written.string()), file.string());
  }
  EXPECT_GE(read, 8u);
}

TEST(OusterMetadataWriter, HoldsTheVendorSections) {
  SensorSpec os1 = loadSensorFile(kSource + "/sensors/os1-128.yaml");
  const YAML::Node root = YAML::Load(ousterMetadataJson(os1, "trellis 1.2.3"));
  EXPECT_EQ(root["beam_intrinsics"]["beam_altitude_angles"].size(), 128u);
  EXPECT_EQ(root["beam_intrinsics"]["beam_to_lidar_transform"][3].as<double>(), 15.806);
  EXPECT_EQ(root["beam_intrinsics"]["lidar_origin_to_beam_origin_mm"].as<double>(), 15.806);
  EXPECT_EQ(root["lidar_data_format"]["columns_per_frame"].as<int>(), 512);
  EXPECT_EQ(root["lidar_data_format"]["pixels_per_column"].as<int>(), 128);
  EXPECT_EQ(root["lidar_data_format"]["column_window"][1].as<int>(), 511);
  EXPECT_EQ(root["lidar_data_format"]["pixel_shift_by_row"][0].as<int>(), 12);
  EXPECT_EQ(root["lidar_intrinsics"]["lidar_to_sensor_transform"][11].as<double>(), 36.18);
  EXPECT_EQ(root["config_params"]["lidar_mode"].as<std::string>(), "512x10");
  EXPECT_EQ(root["sensor_info"]["image_rev"].as<std::string>(), "trellis 1.2.3");
  EXPECT_EQ(root["sensor_info"]["build_rev"].as<std::string>(), "v2.4.0");
}

TEST(OusterMetadataWriter, DatasetMetadataRegeneratesTheSameClouds) {
  const fs::path dir = test::scratch("metadata-cli");
  const std::string base = "generate --scene scenes/eval_reticular.yaml --count 2 --seed 6 ";
  ASSERT_EQ(test::runTrellis(base + "--out " + (dir / "a").string(), dir).exitCode, 0);
  ASSERT_TRUE(fs::is_regular_file(dir / "a" / kSensorMetadataFile));
  const test::CliRun again = test::runTrellis(
      base + "--sensor " + (dir / "a" / kSensorMetadataFile).string() + " --out " + (dir / "b").string(), dir);
  ASSERT_EQ(again.exitCode, 0) << again.err;
  for (const char* cloud : {"clouds/000000.pcd", "clouds/000001.pcd"})
    EXPECT_EQ(test::slurp(dir / "a" / cloud), test::slurp(dir / "b" / cloud)) << cloud;
  EXPECT_EQ(test::slurp(dir / "a" / kSensorMetadataFile).size() > 0, true);
}

}  // namespace
}  // namespace trellis
