#include "trellis/sensor/OusterMetadataWriter.hpp"

#include <charconv>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "trellis/io/Json.hpp"

namespace trellis {

namespace {

// Shortest text that reads back as exactly `value` (jsonNumber keeps only float precision).
std::string exactNumber(double value) {
  if (value == 0) return "0";  // never "-0"
  char text[32];
  const auto result = std::to_chars(text, text + sizeof text, value);
  return std::string(text, result.ptr);
}

// Millimetres as Ouster writes them, in the fewest digits that the reader's `mm * 1e-3` turns
// back into exactly `metres` (15.806, not 15.806000000000001).
std::string millimetres(double metres) {
  char text[32];
  for (int digits = 1; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, metres * 1e3);
    if (std::strtod(text, nullptr) * 1e-3 == metres) break;
  }
  return metres == 0 ? "0" : text;
}

template <typename T>
std::string numberList(const std::vector<T>& values) {
  std::string json = "[";
  for (std::size_t i = 0; i < values.size(); ++i)
    json += (i ? ", " : "") + exactNumber(static_cast<double>(values[i]));
  return json + "]";
}

// Ouster writes 4x4 transforms row-major with translations in millimetres.
std::string vendorMatrix(const Pose& pose) {
  const Eigen::Matrix4d matrix = pose.matrix();
  std::string json = "[";
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c)
      json += (r + c ? ", " : "") + (c == 3 && r < 3 ? millimetres(matrix(r, c)) : exactNumber(matrix(r, c)));
  return json + "]";
}

}  // namespace

std::string ousterMetadataJson(const SensorSpec& sensor, const std::string& generator) {
  Pose beamToLidar = Pose::Identity();
  beamToLidar.translation().x() = sensor.beamOriginM;
  JsonWriter json;
  json.beginObject();
  json.beginObject("beam_intrinsics")
      .raw("beam_altitude_angles", numberList(sensor.altitudeDeg))
      .raw("beam_azimuth_angles", numberList(sensor.azimuthDeg))
      .raw("beam_to_lidar_transform", vendorMatrix(beamToLidar))
      .raw("lidar_origin_to_beam_origin_mm", millimetres(sensor.beamOriginM))
      .end();
  // Every nested-layout file a sensor writes has this section (the reader requires it); a
  // simulated sensor has no reflectivity calibration.
  json.beginObject("calibration_status").beginObject("reflectivity").text("timestamp", "").boolean("valid", false).end().end();
  json.beginObject("config_params")
      .raw("azimuth_window", "[0, 360000]")
      .text("lidar_mode", std::to_string(sensor.columns) + "x" + exactNumber(sensor.frameRateHz))
      .end();
  json.beginObject("lidar_data_format")
      .raw("column_window", "[0, " + std::to_string(sensor.columns - 1) + "]")
      .count("columns_per_frame", static_cast<std::uint64_t>(sensor.columns))
      .raw("pixel_shift_by_row", numberList(sensor.pixelShiftByRow))
      .count("pixels_per_column", static_cast<std::uint64_t>(sensor.beams()))
      .end();
  json.beginObject("lidar_intrinsics").raw("lidar_to_sensor_transform", vendorMatrix(sensor.lidarToSensor)).end();
  // build_rev is the firmware, and readers take the pixel-shift convention from it: the nested
  // layout written here is firmware 2.4's, so it says v2.4.0 (shifts kept signed). The generator
  // goes to image_rev, the firmware image's name in real files.
  json.beginObject("sensor_info")
      .text("build_rev", "v2.4.0")
      .text("image_rev", generator)
      .text("prod_line", sensor.name)
      .end();
  json.end();
  return json.str();
}

}  // namespace trellis
