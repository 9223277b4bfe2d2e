#include "trellis/sensor/SensorFile.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <functional>

#include "trellis/core/Error.hpp"
#include "trellis/core/Yaml.hpp"

namespace trellis {

namespace {

Pose poseFromVendorMatrix(const YamlMap& map, const YAML::Node& n, const std::string& key) {
  const std::vector<double> m = map.asNumbers(n, key);
  if (m.size() != 16) map.fail(n, "'" + key + "' must hold 16 numbers (4x4 row-major)");
  Eigen::Matrix4d matrix;
  for (int r = 0; r < 4; ++r)
    for (int c = 0; c < 4; ++c) matrix(r, c) = m[static_cast<std::size_t>(4 * r + c)];
  const Mat3 rotation = matrix.topLeftCorner<3, 3>();
  if (!(rotation * rotation.transpose()).isApprox(Mat3::Identity(), 1e-4) ||
      rotation.determinant() < 0)
    map.fail(n, "'" + key + "' must have a rotation part (orthonormal, det +1)");
  Pose pose = Pose::Identity();
  pose.linear() = rotation;
  pose.translation() = matrix.topRightCorner<3, 1>() * 1e-3;  // vendor stores mm
  return pose;
}

std::vector<int> asInts(const YamlMap& map, const YAML::Node& n, const std::string& key) {
  if (!n.IsSequence()) map.fail(n, "'" + key + "' must be a list of whole numbers");
  std::vector<int> values;
  for (const auto& item : n) {
    const long long value = map.asInteger(item, key);
    if (value < -16384 || value > 16384) map.fail(item, "'" + key + "' entries must lie within -16384..16384");
    values.push_back(static_cast<int>(value));
  }
  return values;
}

YAML::Node childOf(const YAML::Node& node, const char* key) {
  const YAML::Node& constNode = node;
  // A default-constructed Node is a defined null; "absent" must be an undefined node.
  return node.IsMap() ? constNode[key] : YAML::Node(YAML::NodeType::Undefined);
}

bool looksLikeOusterMetadata(const YAML::Node& root) {
  return root.IsMap() && (childOf(root, "beam_altitude_angles") || childOf(root, "beam_intrinsics"));
}

// Reads an Ouster key wherever the firmware generation put it.
YAML::Node ousterKey(const YAML::Node& root, const char* section, const char* key) {
  if (YAML::Node flat = childOf(root, key)) return flat;
  if (YAML::Node nested = childOf(root, section)) return childOf(nested, key);
  return YAML::Node(YAML::NodeType::Undefined);
}

void readBeams(YamlMap& beams, SensorSpec& s) {
  if (beams.has("altitude_deg")) {
    s.altitudeDeg = beams.numbers("altitude_deg", {});
  } else {
    const long long count = beams.integer("count", 128);
    if (count < 1 || count > 65535) beams.fail(beams.child("count"), "'count' must be 1..65535");
    s.altitudeDeg = uniformAltitudes(static_cast<int>(count), beams.number("altitude_top_deg", 22.5),
                                     beams.number("altitude_bottom_deg", -22.5));
  }
  // A short azimuth list is a pattern that repeats over the beams (OS sensors repeat every 4).
  const std::vector<double> pattern = beams.numbers("azimuth_deg", {0.0});
  if (pattern.empty()) beams.fail(beams.child("azimuth_deg"), "'azimuth_deg' must not be empty");
  s.azimuthDeg.clear();
  for (std::size_t i = 0; i < s.altitudeDeg.size(); ++i)
    s.azimuthDeg.push_back(pattern[i % pattern.size()]);
  if (const YAML::Node shifts = beams.child("pixel_shift_by_row"))
    s.pixelShiftByRow = asInts(beams, shifts, "pixel_shift_by_row");
  beams.finish();
}

// Reads the vendor metadata file a Trellis sensor YAML names (`relative` to the YAML's folder).
using MetadataLoader = std::function<YAML::Node(const std::string& relative, std::string& source)>;

SensorSpec readTrellisSensor(const YAML::Node& root, const std::string& file, const MetadataLoader& loadMetadata) {
  SensorSpec s;
  YamlMap top(root, file, "the sensor file");
  s.name = top.text("name", "unnamed sensor");
  bool haveBeams = false;
  if (const YAML::Node metadata = top.child("metadata")) {
    // Beam table from a vendor metadata file, resolved relative to this YAML.
    std::string path;
    const YAML::Node vendor = loadMetadata(top.text("metadata", ""), path);
    s = sensorFromOusterMetadata(vendor, path, s);
    s.name = top.text("name", s.name);
    haveBeams = true;
  }
  if (const YAML::Node beamsNode = top.child("beams")) {
    YamlMap beams(beamsNode, file, "'beams'");
    readBeams(beams, s);
    haveBeams = true;
  }
  if (!haveBeams) top.fail("the sensor file needs 'beams' (or 'metadata')");
  s.beamOriginM = top.number("beam_origin_mm", s.beamOriginM * 1e3) * 1e-3;
  const long long columns = top.integer("columns_per_frame", s.columns);
  if (columns < 1 || columns > 16384)
    top.fail(top.child("columns_per_frame"), "'columns_per_frame' must be 1..16384");
  if (columns != s.columns && top.has("metadata") && !top.has("beams")) s.pixelShiftByRow.clear();
  s.columns = static_cast<int>(columns);
  s.frameRateHz = top.number("frame_rate_hz", s.frameRateHz);
  if (const YAML::Node n = top.child("lidar_to_sensor_transform"))
    s.lidarToSensor = poseFromVendorMatrix(top, n, "lidar_to_sensor_transform");

  if (const YAML::Node n = top.child("range")) {
    YamlMap range(n, file, "'range'");
    s.minRange = range.number("min_m", s.minRange);
    s.maxRange = range.number("max_m", s.maxRange);
    s.rangeNoiseSigma = range.number("noise_sigma_m", s.rangeNoiseSigma);
    s.rangeResolution = range.number("resolution_m", s.rangeResolution);
    range.finish();
  }
  if (const YAML::Node n = top.child("divergence")) {
    YamlMap divergence(n, file, "'divergence'");
    s.divergenceFwhmDeg = divergence.number("fwhm_deg", s.divergenceFwhmDeg);
    const long long samples = divergence.integer("samples", s.divergenceSamples);
    if (samples < 0 || samples > 64) divergence.fail(divergence.child("samples"), "'samples' must be 0..64");
    s.divergenceSamples = static_cast<int>(samples);
    divergence.finish();
  }
  if (const YAML::Node n = top.child("intensity")) {
    YamlMap intensity(n, file, "'intensity'");
    s.intensity.signalAt1m = intensity.number("signal_at_1m", s.intensity.signalAt1m);
    s.intensity.signalMax = intensity.number("signal_max", s.intensity.signalMax);
    s.intensity.ambientLevel = intensity.number("ambient_level", s.intensity.ambientLevel);
    s.intensity.skyAmbient = intensity.number("sky_ambient", s.intensity.skyAmbient);
    intensity.finish();
  }
  if (const YAML::Node n = top.child("dropout")) {
    YamlMap dropout(n, file, "'dropout'");
    s.dropout.randomProbability = dropout.number("random_probability", 0.0);
    s.dropout.grazingStartDeg = dropout.number("grazing_start_deg", 0.0);
    s.dropout.minSignal = dropout.number("min_signal", 0.0);
    dropout.finish();
  }
  if (const YAML::Node n = top.child("motion")) {
    YamlMap motion(n, file, "'motion'");
    s.motion.linearVelocity = motion.vec3("linear_velocity", Vec3::Zero());
    s.motion.angularVelocity = motion.vec3("angular_velocity", Vec3::Zero());
    motion.finish();
  }
  top.finish();
  return s;
}

}  // namespace

SensorSpec sensorFromOusterMetadata(const YAML::Node& root, const std::string& file,
                                    SensorSpec s) {
  YamlMap top(root, file, "the Ouster metadata");
  auto require = [&](const char* section, const char* key) {
    YAML::Node n = ousterKey(root, section, key);
    if (!n) top.fail("Ouster metadata lacks '" + std::string(key) + "'");
    return n;
  };
  s.altitudeDeg = top.asNumbers(require("beam_intrinsics", "beam_altitude_angles"),
                                "beam_altitude_angles");
  s.azimuthDeg = top.asNumbers(require("beam_intrinsics", "beam_azimuth_angles"),
                               "beam_azimuth_angles");
  if (s.altitudeDeg.size() != s.azimuthDeg.size())
    top.fail("Ouster metadata has " + std::to_string(s.altitudeDeg.size()) +
             " beam_altitude_angles but " + std::to_string(s.azimuthDeg.size()) +
             " beam_azimuth_angles");
  s.beamOriginM = top.asNumber(require("beam_intrinsics", "lidar_origin_to_beam_origin_mm"),
                               "lidar_origin_to_beam_origin_mm") * 1e-3;
  // columns_per_frame lives in data_format (FW 2.0-2.3) or lidar_data_format (FW 2.4+).
  // (yaml-cpp cannot re-assign an undefined node, so pick before constructing.)
  const bool legacyFormat = static_cast<bool>(childOf(root, "data_format"));
  YAML::Node format = childOf(root, legacyFormat ? "data_format" : "lidar_data_format");
  if (!format) top.fail("Ouster metadata lacks 'data_format' (columns_per_frame)");
  YamlMap formatMap(format, file, "'data_format'");
  if (YAML::Node pixels = childOf(format, "pixels_per_column");
      pixels && top.asInteger(pixels, "pixels_per_column") !=
                    static_cast<long long>(s.altitudeDeg.size()))
    top.fail(pixels, "pixels_per_column disagrees with the " +
                         std::to_string(s.altitudeDeg.size()) + " beam angles");
  const long long columns = top.asInteger(formatMap.requireChild("columns_per_frame"), "columns_per_frame");
  if (columns < 1 || columns > 16384) top.fail(format, "columns_per_frame must be 1..16384");
  s.columns = static_cast<int>(columns);
  if (YAML::Node shifts = childOf(format, "pixel_shift_by_row")) {
    s.pixelShiftByRow = asInts(top, shifts, "pixel_shift_by_row");
    if (s.pixelShiftByRow.size() != s.altitudeDeg.size())
      top.fail(shifts, "pixel_shift_by_row has " + std::to_string(s.pixelShiftByRow.size()) +
                           " entries for " + std::to_string(s.altitudeDeg.size()) + " beams");
  } else {
    s.pixelShiftByRow.clear();
  }
  YAML::Node transform = ousterKey(root, "lidar_intrinsics", "lidar_to_sensor_transform");
  if (transform) s.lidarToSensor = poseFromVendorMatrix(top, transform, "lidar_to_sensor_transform");
  // lidar_mode "2048x10": the frame rate is the number after the x.
  YAML::Node mode = ousterKey(root, "config_params", "lidar_mode");
  if (mode && mode.IsScalar()) {
    const std::string text = mode.Scalar();
    const auto x = text.find('x');
    if (x != std::string::npos) s.frameRateHz = std::atof(text.c_str() + x + 1);
    if (!(s.frameRateHz > 0)) top.fail(mode, "lidar_mode '" + text + "' is not COLUMNSxHZ");
  }
  YAML::Node product = ousterKey(root, "sensor_info", "prod_line");
  s.name = product && product.IsScalar() ? product.Scalar() + " (" + file + ")" : file;
  return s;
}

namespace {

SensorSpec readSensor(const YAML::Node& root, const std::string& source, const MetadataLoader& loadMetadata) {
  SensorSpec spec = looksLikeOusterMetadata(root) ? sensorFromOusterMetadata(root, source)
                                                  : readTrellisSensor(root, source, loadMetadata);
  if (spec.pixelShiftByRow.empty())
    spec.pixelShiftByRow = pixelShiftsFromAzimuths(spec.azimuthDeg, spec.columns);
  validateSensor(spec, source);
  return spec;
}

std::string metadataNamedBy(const YAML::Node& root) {
  if (!root.IsMap() || looksLikeOusterMetadata(root)) return "";
  const YAML::Node metadata = childOf(root, "metadata");
  return metadata && metadata.IsScalar() ? metadata.Scalar() : "";
}

YAML::Node parseText(const std::string& text, const std::string& source) {
  try {
    return YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw Error(source + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  }
}

}  // namespace

SensorSpec loadSensorFile(const std::string& path) {
  return readSensor(loadYamlFile(path), path, [&](const std::string& relative, std::string& source) {
    source = (std::filesystem::path(path).parent_path() / relative).string();
    return loadYamlFile(source);
  });
}

std::string sensorMetadataPath(const std::string& path) {
  const std::string named = metadataNamedBy(loadYamlFile(path));
  return named.empty() ? "" : (std::filesystem::path(path).parent_path() / named).string();
}

std::string sensorTextMetadataName(const std::string& text) {
  try {
    return metadataNamedBy(YAML::Load(text));
  } catch (const YAML::Exception&) {
    return "";
  }
}

SensorSpec sensorFromText(const std::string& text, const std::string& source, const std::string& metadataText) {
  return readSensor(parseText(text, source), source, [&](const std::string& relative, std::string& metadataSource) {
    metadataSource = source + " (metadata " + relative + ")";
    if (metadataText.empty()) throw Error(source + ": names the metadata file '" + relative + "', which is not given");
    return parseText(metadataText, metadataSource);
  });
}

}  // namespace trellis
