// Sensor definitions: bundled files, vendor metadata import, and beam geometry against the
// vendor's range-to-xyz formula.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <utility>
#include <vector>

#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/sensor/BeamTable.hpp"
#include "trellis/sensor/SensorFile.hpp"
#include "TempFolder.hpp"

namespace trellis {
namespace {

const std::string kSource = TRELLIS_SOURCE_DIR;

std::string writeTemp(const std::string& name, const std::string& text) {
  // One unique folder per test process (ctest -j runs many at once).
  static const std::filesystem::path dir = test::uniqueTempFolder("test-sensor");
  const auto path = dir / name;
  std::ofstream(path) << text;
  return path.string();
}

// The vendor's formula, written out independently of BeamTable.
Eigen::Vector3d vendorDirection(const SensorSpec& s, int row, int column) {
  const double encoder = 2 * M_PI * (1 - static_cast<double>(column) / s.columns);
  const double azimuth = -s.azimuthDeg[static_cast<std::size_t>(row)] * M_PI / 180;
  const double altitude = s.altitudeDeg[static_cast<std::size_t>(row)] * M_PI / 180;
  return {std::cos(encoder + azimuth) * std::cos(altitude),
          std::sin(encoder + azimuth) * std::cos(altitude), std::sin(altitude)};
}

void expectDirectionsMatchVendor(const SensorSpec& spec) {
  const BeamTable table(spec);
  double worstDeg = 0;
  for (int row = 0; row < spec.beams(); ++row)
    for (int col = 0; col < spec.columns; ++col) {
      const Eigen::Vector3d ours = table.direction(row, col).cast<double>();
      const double cosine = std::clamp(ours.dot(vendorDirection(spec, row, col)) / ours.norm(), -1.0, 1.0);
      worstDeg = std::max(worstDeg, std::acos(cosine) * 180 / M_PI);
    }
  EXPECT_LT(worstDeg, 0.01);
}

TEST(SensorFile, CalibratedUnitMatchesVendorFormula) {
  const SensorSpec spec = loadSensorFile(kSource + "/sensors/os1-128-calibrated.json");
  ASSERT_EQ(spec.beams(), 128);
  EXPECT_EQ(spec.columns, 2048);
  EXPECT_DOUBLE_EQ(spec.frameRateHz, 10.0);
  EXPECT_NEAR(spec.beamOriginM, 0.015806, 1e-9);
  EXPECT_NEAR(spec.altitudeDeg.front() - spec.altitudeDeg.back(), 42.4, 0.6);
  EXPECT_EQ(spec.pixelShiftByRow[0], 48);
  EXPECT_EQ(spec.pixelShiftByRow[3], 0);
  EXPECT_NEAR(spec.lidarToSensor.translation().z(), 0.03618, 1e-9);
  EXPECT_NEAR(spec.lidarToSensor.linear()(0, 0), -1.0, 1e-12);
  expectDirectionsMatchVendor(spec);
  // The vendor's own shifts are what its azimuths imply.
  EXPECT_EQ(pixelShiftsFromAzimuths(spec.azimuthDeg, spec.columns), spec.pixelShiftByRow);
}

TEST(SensorFile, CalibratedYamlRunsTheUnitAt512Columns) {
  const SensorSpec spec = loadSensorFile(kSource + "/sensors/os1-128-calibrated.yaml");
  EXPECT_EQ(spec.columns, 512);
  EXPECT_EQ(spec.pixelShiftByRow[0], 12);
  expectDirectionsMatchVendor(spec);
}

TEST(SensorFile, BundledSensorsLoad) {
  for (const char* name : {"os1-128", "os1-64", "os0-128", "vlp-16"}) {
    SCOPED_TRACE(name);
    const SensorSpec spec = loadSensorFile(kSource + "/sensors/" + name + ".yaml");
    expectDirectionsMatchVendor(spec);
  }
  const SensorSpec nominal = loadSensorFile(kSource + "/sensors/os1-128.yaml");
  EXPECT_EQ(nominal.beams(), 128);
  EXPECT_EQ(nominal.columns, 512);
  EXPECT_DOUBLE_EQ(nominal.altitudeDeg.front(), 22.5);
  EXPECT_DOUBLE_EQ(nominal.altitudeDeg.back(), -22.5);
  EXPECT_DOUBLE_EQ(nominal.rangeNoiseSigma, 0.008);
  EXPECT_DOUBLE_EQ(nominal.maxRange, 30.0);
  EXPECT_DOUBLE_EQ(nominal.azimuthDeg[5], 1.42);
}

// A second unit in the nested FW 2.4+ layout, another mode, built from known angles.
std::string nestedMetadata(int beams, const std::string& extra = "") {
  std::string altitudes, azimuths, shifts;
  for (int i = 0; i < beams; ++i) {
    altitudes += (i ? ", " : "") + std::to_string(15.0 - 30.0 * i / (beams - 1));
    azimuths += (i ? ", " : "") + std::to_string(i % 2 ? -2.0 : 2.0);
    shifts += (i ? ", " : "") + std::string(i % 2 ? "0" : "6");
  }
  return R"({"beam_intrinsics": {"beam_altitude_angles": [)" + altitudes +
         R"(], "beam_azimuth_angles": [)" + azimuths +
         R"(], "lidar_origin_to_beam_origin_mm": 27.67},
  "lidar_intrinsics": {"lidar_to_sensor_transform": [-1,0,0,0, 0,-1,0,0, 0,0,1,36.18, 0,0,0,1]},
  "lidar_data_format": {"columns_per_frame": 1024, "pixels_per_column": )" +
         std::to_string(beams) + R"(, "pixel_shift_by_row": [)" + shifts + R"(]},
  "config_params": {"lidar_mode": "1024x20"},
  "sensor_info": {"prod_line": "OS-0-32"})" + extra + "}";
}

TEST(SensorFile, NestedMetadataOfAnotherUnitAndMode) {
  const SensorSpec spec = loadSensorFile(writeTemp("os0-32.json", nestedMetadata(32)));
  EXPECT_EQ(spec.beams(), 32);
  EXPECT_EQ(spec.columns, 1024);
  EXPECT_DOUBLE_EQ(spec.frameRateHz, 20.0);
  EXPECT_NEAR(spec.beamOriginM, 0.02767, 1e-9);
  EXPECT_EQ(spec.pixelShiftByRow[0], 6);
  expectDirectionsMatchVendor(spec);
  const BeamTable table(spec);
  // Column 256 of 1024 fires at encoder angle 270 deg: the beam origin sits at (0, -n, 0).
  EXPECT_NEAR(table.origin(256).y(), -0.02767, 1e-6);
}

void expectLoadError(const std::string& path, const std::string& fragment) {
  try {
    loadSensorFile(path);
    FAIL() << "expected an error for " << path;
  } catch (const Error& e) {
    const std::string message = e.what();
    EXPECT_NE(message.find(path), std::string::npos) << message;
    EXPECT_NE(message.find(fragment), std::string::npos) << message;
  }
}

TEST(SensorFile, MalformedMetadataIsAClearError) {
  std::string json = nestedMetadata(8);
  // 8 altitudes but pixels_per_column 9.
  std::string wrongCount = json;
  wrongCount.replace(wrongCount.find("\"pixels_per_column\": 8"), 22, "\"pixels_per_column\": 9");
  expectLoadError(writeTemp("wrong-count.json", wrongCount), "pixels_per_column");
  // An azimuth missing.
  std::string shortAzimuths = json;
  shortAzimuths.replace(shortAzimuths.find("\"beam_azimuth_angles\": [") + 24, 10, "");
  expectLoadError(writeTemp("short-azimuths.json", shortAzimuths), "beam_azimuth_angles");
  // No beam origin.
  std::string noOrigin = json;
  const std::string originKey = ", \"lidar_origin_to_beam_origin_mm\": 27.67";
  noOrigin.replace(noOrigin.find(originKey), originKey.size(), "");
  expectLoadError(writeTemp("no-origin.json", noOrigin), "lidar_origin_to_beam_origin_mm");
}

TEST(SensorFile, YamlErrorsNameFileLineAndFix) {
  expectLoadError(writeTemp("typo.yaml", "name: x\nbeams:\n  count: 4\n  azimuth_degs: [0]\n"),
                  ":4: unknown key 'azimuth_degs' in 'beams' (did you mean 'azimuth_deg'?)");
  expectLoadError(writeTemp("no-beams.yaml", "name: x\n"), "needs 'beams'");
  expectLoadError(writeTemp("bad-range.yaml", "beams: {count: 4}\nrange: {min_m: 5, max_m: 1}\n"),
                  "min range < max range");
  expectLoadError(writeTemp("bad-type.yaml", "beams: {count: four}\n"), ":1: 'count' must be a whole number");
  expectLoadError((std::filesystem::temp_directory_path() / "absent-sensor.yaml").string(), "cannot open");
}

// Extreme values that overflowed (undefined behaviour under UBSan), wrapped or were accepted
// (issue 12): each is one error naming the file, the line where it has one, and the bound.
TEST(SensorFile, ExtremeValuesAreRejectedWithTheBound) {
  const std::string beams = "beams: {count: 4}\n";
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"beams: {count: 4, pixel_shift_by_row: [2147483647, 0, 0, 0]}\n",
       ":1: 'pixel_shift_by_row' entries must lie within -16384..16384"},
      {"beams: {count: 4, azimuth_deg: [1e300]}\n", "beam azimuths must lie within -360..360 deg"},
      {beams + "divergence: {samples: 4294967297}\n", ":2: 'samples' must be 0..64"},
      {beams + "frame_rate_hz: 1e308\n", "frame rate must be at most 1000 Hz"},
      {beams + "range: {resolution_m: 1e300}\n", "resolution must not exceed max range"},
      {beams + "divergence: {fwhm_deg: 1e300}\n", "fwhm_deg must be at most 90"},
      {beams + "beam_origin_mm: 1e300\n", "beam origin offset must be at most 1000 mm"},
      {beams + "intensity: {signal_max: 1e300}\n", "signal_max must be at most 1e12"},
      {beams + "motion: {linear_velocity: [1e300, 0, 0]}\n", "motion velocities must be at most"},
      {"beams: {count: 65535}\ncolumns_per_frame: 16384\n",
       "beams x columns per frame must be at most 4194304 pixels (65535 x 16384 given)"},
  };
  int i = 0;
  for (const auto& [text, expected] : cases) expectLoadError(writeTemp("extreme" + std::to_string(i++) + ".yaml", text), expected);
  // Vendor metadata's own integers are range-checked before they are narrowed.
  std::string wrapped = nestedMetadata(32);
  const std::string columns = "\"columns_per_frame\": 1024";  // 2^32 + 1024 wrapped to 1024
  wrapped.replace(wrapped.find(columns), columns.size(), "\"columns_per_frame\": 4294968320");
  expectLoadError(writeTemp("wrapped-columns.json", wrapped), "columns_per_frame must be 1..16384");
}

TEST(SensorFile, FolderPassedAsTheFileIsNamedSo) {
  const std::string folder = writeTemp("a-folder", "");
  std::filesystem::remove(folder);
  std::filesystem::create_directory(folder);
  expectLoadError(folder, "is a folder, not a file");
}

}  // namespace
}  // namespace trellis
