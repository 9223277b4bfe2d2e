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
  const SensorSpec dual = loadSensorFile(kSource + "/sensors/os1-128-dual.yaml");
  EXPECT_EQ(dual.profile, DataProfile::kRng19Rfl8Sig16Nir16Dual);
  EXPECT_EQ(dual.returnOrder, ReturnOrder::kStrongestToWeakest);
  EXPECT_TRUE(dual.realism.footprint);
}

TEST(SensorFile, LowBandwidthDualProfileAndReturnOrder) {
  const SensorSpec spec = loadSensorFile(writeTemp(
      "lb-dual.yaml", "beams: {count: 4}\nprofile: RNG15_RFL8_NIR8_DUAL\nreturn_order: FARTHEST_TO_NEAREST\n"
                      "divergence: {samples: 4, footprint: true}\n"));
  EXPECT_TRUE(isLowBandwidth(spec.profile));
  EXPECT_TRUE(isDualReturn(spec.profile));
  EXPECT_EQ(spec.returnOrder, ReturnOrder::kFarthestToNearest);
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
  "config_params": {"lidar_mode": "1024x20"}, "calibration_status": {},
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
  expectLoadError(writeTemp("dual.yaml", "beams: {count: 4}\nprofile: RNG19_RFL8_SIG16_NIR16_DUAL\n"),
                  "a dual-return profile needs divergence footprint: true");
  expectLoadError(writeTemp("profile.yaml", "beams: {count: 4}\nprofile: RNG19_DUAL\n"),
                  ":2: profile 'RNG19_DUAL' is not one of RNG19_RFL8_SIG16_NIR16, RNG15_RFL8_NIR8, "
                  "RNG19_RFL8_SIG16_NIR16_DUAL, RNG15_RFL8_NIR8_DUAL");
  expectLoadError(writeTemp("order.yaml", "beams: {count: 4}\nreturn_order: FIRST\n"),
                  ":2: return_order 'FIRST' is not one of STRONGEST_TO_WEAKEST, NEAREST_TO_FARTHEST, FARTHEST_TO_NEAREST");
  expectLoadError(writeTemp("order-single-ray.yaml", "beams: {count: 4}\nreturn_order: NEAREST_TO_FARTHEST\n"),
                  "return_order other than STRONGEST_TO_WEAKEST needs divergence footprint: true");
  expectLoadError(writeTemp("lb-range.yaml", "beams: {count: 4}\nprofile: RNG15_RFL8_NIR8\nrange: {max_m: 300}\n"),
                  "encodes ranges up to 262.136 m");
  expectLoadError((std::filesystem::temp_directory_path() / "absent-sensor.yaml").string(), "cannot open");
}

// Real units' metadata from the Ouster SDK's test data (tests/data/ouster-metadata/README.md).
const std::string kMetadata = kSource + "/tests/data/ouster-metadata/";

struct RealUnit {
  const char* file;
  PixelShiftRule rule;
  int columns;
  double beamOriginMm;
};

TEST(SensorFile, EveryRealUnitLoadsWithItsOwnShiftsAndFirmwareRule) {
  const RealUnit units[] = {
      // FW 1.14 (an OS-0-128): shifts 48, 32, 16, 0 at 1024 follow from neither rule; no beam
      // origin in the file, so the SDK's OS0 design value.
      {"1_14_6cccd_os-882002000138-128_legacy.json", PixelShiftRule::kFileOnly, 1024, 27.67},
      {"2_0_0_os1-992008000494-128_col_win_legacy.json", PixelShiftRule::kSubtractMinimum, 2048, 15.806},
      {"2_1_2_os1-991913000010-64.json", PixelShiftRule::kSubtractMinimum, 1024, 12.163},
      {"2_1_2_os1-991913000010-64_legacy.json", PixelShiftRule::kSubtractMinimum, 1024, 12.163},
      {"2_2_os-992119000444-128.json", PixelShiftRule::kSubtractMinimum, 1024, 15.806},
      {"2_2_os-992119000444-128_legacy.json", PixelShiftRule::kSubtractMinimum, 1024, 15.806},
      {"3_0_1_os-122246000293-128.json", PixelShiftRule::kSigned, 1024, 16.721},
      {"3_0_1_os-122246000293-128_legacy.json", PixelShiftRule::kSigned, 1024, 16.721},
  };
  for (const RealUnit& unit : units) {
    SCOPED_TRACE(unit.file);
    const SensorSpec spec = loadSensorFile(kMetadata + unit.file);
    EXPECT_EQ(spec.columns, unit.columns);
    EXPECT_EQ(spec.pixelShiftRule, unit.rule);
    EXPECT_NEAR(spec.beamOriginM * 1e3, unit.beamOriginMm, 1e-9);
    EXPECT_DOUBLE_EQ(spec.beamOriginZM, 0.0);
    if (unit.rule != PixelShiftRule::kFileOnly) {
      EXPECT_EQ(pixelShiftsFromAzimuths(spec.azimuthDeg, spec.columns, unit.rule), spec.pixelShiftByRow);
    }
    expectDirectionsMatchVendor(spec);
  }
}

TEST(SensorFile, ColumnOverrideFollowsTheFirmwareShiftRule) {
  auto at512 = [](const std::string& file) {
    return loadSensorFile(writeTemp("at512-" + file + ".yaml", "metadata: " + kMetadata + file + "\ncolumns_per_frame: 512\n"));
  };
  // FW 2.2 (azimuths 4.26, 1.44, -1.39, -4.22): round(az * 512 / 360) minus the minimum.
  const SensorSpec old = at512("2_2_os-992119000444-128.json");
  EXPECT_EQ(old.columns, 512);
  EXPECT_EQ(std::vector<int>(old.pixelShiftByRow.begin(), old.pixelShiftByRow.begin() + 4), (std::vector<int>{12, 8, 4, 0}));
  // FW 3.0.1 (4.2, 1.42, -1.37, -4.14): signed, as the firmware itself reports at 512.
  for (const char* file : {"3_0_1_os-122246000293-128.json", "3_0_1_os-122246000293-128_legacy.json"}) {
    const SensorSpec signedShifts = at512(file);
    EXPECT_EQ(std::vector<int>(signedShifts.pixelShiftByRow.begin(), signedShifts.pixelShiftByRow.begin() + 4),
              (std::vector<int>{6, 2, -2, -6}));
  }
  // FW 1.14's shifts cannot be derived for another column count.
  try {
    at512("1_14_6cccd_os-882002000138-128_legacy.json");
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("v1.14.0"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("run it at the metadata's columns_per_frame"), std::string::npos) << e.what();
  }
  EXPECT_EQ(pixelShiftRuleOfFirmware("v2.3.0"), PixelShiftRule::kSubtractMinimum);
  EXPECT_EQ(pixelShiftRuleOfFirmware("v2.4.0-259-g648711140"), PixelShiftRule::kSigned);
  EXPECT_EQ(pixelShiftRuleOfFirmware("v3.0.1-rc.1"), PixelShiftRule::kSigned);
  EXPECT_EQ(pixelShiftRuleOfFirmware("v1.14.0-beta.1-928-g6cccd78"), PixelShiftRule::kSubtractMinimum);
  EXPECT_THROW(pixelShiftRuleOfFirmware("unknown"), Error);
}

TEST(SensorFile, BeamToLidarTransformZTermFollowsTheVendorModel) {
  std::string json = nestedMetadata(8);
  const std::string origin = R"("lidar_origin_to_beam_origin_mm": 27.67)";
  json.replace(json.find(origin), origin.size(),
               origin + R"(, "beam_to_lidar_transform": [1,0,0,27.67, 0,1,0,0, 0,0,1,12.5, 0,0,0,1])");
  const SensorSpec spec = loadSensorFile(writeTemp("z-term.json", json));
  EXPECT_NEAR(spec.beamOriginM, 0.02767, 1e-12);
  EXPECT_NEAR(spec.beamOriginZM, 0.0125, 1e-12);
  const BeamTable table(spec);
  const double n = 27.67, z = 12.5;
  EXPECT_NEAR(table.beamOriginOffset(), std::hypot(n, z) * 1e-3, 1e-7);
  // The SDK's xyz: offset = (n cos e, n sin e, z) - d * hypot(n, z), point = offset + range * d.
  const double range = 7.0;
  for (int column : {0, 100, 700}) {
    const double encoder = 2 * M_PI * (1 - static_cast<double>(column) / spec.columns);
    const Eigen::Vector3d d = vendorDirection(spec, 3, column);
    const Eigen::Vector3d vendor =
        1e-3 * (Eigen::Vector3d(n * std::cos(encoder), n * std::sin(encoder), z) - d * std::hypot(n, z)) + range * d;
    const Eigen::Vector3d ours = table.origin(column).cast<double>() +
                                 (range - table.beamOriginOffset()) * table.direction(3, column).cast<double>();
    EXPECT_LT((ours - vendor).norm(), 2e-6);
  }
  std::string rotated = json;
  rotated.replace(rotated.find("[1,0,0,27.67"), 13, "[0,1,0,27.67");
  rotated.replace(rotated.find("0,1,0,0, 0,0,1,12.5"), 19, "1,0,0,0, 0,0,1,12.5");
  expectLoadError(writeTemp("z-rotated.json", rotated), "beam_to_lidar_transform");
}

TEST(SensorFile, EveryMalformedMetadataFileIsOneClearLine) {
  const std::pair<const char*, const char*> cases[] = {
      {"complete_but_all_zeros_legacy.json", "beam_altitude_angles are all 0.000000: the unit's calibration is missing"},
      {"garbled_legacy_and_nonlegacy.json", "mixes the nested layout ('beam_intrinsics') with the flat one ('data_format')"},
      {"incomplete_no_calref_nonlegacy.json", "lacks the 'calibration_status' section"},
      {"incomplete_no_sensor_info_nonlegacy.json", "lacks the 'sensor_info' section"},
      {"incorrect_nbeam_angles_legacy_113.json", "63 beam_altitude_angles but 64 beam_azimuth_angles"},
  };
  for (const auto& [file, fragment] : cases) {
    SCOPED_TRACE(file);
    expectLoadError(kMetadata + "malformed/" + file, fragment);
    try {
      loadSensorFile(kMetadata + "malformed/" + file);
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
    }
  }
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
