#include "trellis/sensor/SensorFile.hpp"

#include <algorithm>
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

// The value of a word-valued key (`profile: RNG15_RFL8_NIR8`), or a one-line error listing the words.
template <typename T, std::size_t N>
T namedChoice(YamlMap& map, const char* key, const std::pair<const char*, T> (&choices)[N]) {
  const std::string word = map.text(key, "");
  std::string list;
  for (const auto& [name, value] : choices) {
    if (word == name) return value;
    list += (list.empty() ? "" : ", ") + std::string(name);
  }
  map.fail(map.child(key), std::string(key) + " '" + word + "' is not one of " + list);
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
  s.beamOriginZM = top.number("beam_origin_z_mm", s.beamOriginZM * 1e3) * 1e-3;
  const long long columns = top.integer("columns_per_frame", s.columns);
  if (columns < 1 || columns > 16384)
    top.fail(top.child("columns_per_frame"), "'columns_per_frame' must be 1..16384");
  if (columns != s.columns && top.has("metadata") && !top.has("beams")) s.pixelShiftByRow.clear();
  s.columns = static_cast<int>(columns);
  s.frameRateHz = top.number("frame_rate_hz", s.frameRateHz);
  if (const YAML::Node n = top.child("lidar_to_sensor_transform"))
    s.lidarToSensor = poseFromVendorMatrix(top, n, "lidar_to_sensor_transform");

  if (top.has("profile")) {
    static const std::pair<const char*, DataProfile> kProfiles[] = {
        {"RNG19_RFL8_SIG16_NIR16", DataProfile::kRng19Rfl8Sig16Nir16},
        {"RNG15_RFL8_NIR8", DataProfile::kRng15Rfl8Nir8},
        {"RNG19_RFL8_SIG16_NIR16_DUAL", DataProfile::kRng19Rfl8Sig16Nir16Dual},
        {"RNG15_RFL8_NIR8_DUAL", DataProfile::kRng15Rfl8Nir8Dual}};
    s.profile = namedChoice(top, "profile", kProfiles);
  }
  if (top.has("return_order")) {
    static const std::pair<const char*, ReturnOrder> kOrders[] = {
        {"STRONGEST_TO_WEAKEST", ReturnOrder::kStrongestToWeakest},
        {"NEAREST_TO_FARTHEST", ReturnOrder::kNearestToFarthest},
        {"FARTHEST_TO_NEAREST", ReturnOrder::kFarthestToNearest}};
    s.returnOrder = namedChoice(top, "return_order", kOrders);
  }
  if (const YAML::Node n = top.child("range")) {
    YamlMap range(n, file, "'range'");
    s.minRange = range.number("min_m", s.minRange);
    s.maxRange = range.number("max_m", s.maxRange);
    s.rangeNoiseSigma = range.number("noise_sigma_m", s.rangeNoiseSigma);
    s.rangeResolution = range.number("resolution_m", s.rangeResolution);
    s.realism.signalNoiseAt10m = range.number("signal_noise_at_10m_m", s.realism.signalNoiseAt10m);
    s.realism.signalNoiseExponent = range.number("signal_noise_exponent", s.realism.signalNoiseExponent);
    range.finish();
  }
  if (const YAML::Node n = top.child("divergence")) {
    YamlMap divergence(n, file, "'divergence'");
    s.divergenceFwhmDeg = divergence.number("fwhm_deg", s.divergenceFwhmDeg);
    const long long samples = divergence.integer("samples", s.divergenceSamples);
    if (samples < 0 || samples > 64) divergence.fail(divergence.child("samples"), "'samples' must be 0..64");
    s.divergenceSamples = static_cast<int>(samples);
    s.realism.footprint = divergence.boolean("footprint", s.realism.footprint);
    s.realism.mergeDistanceM = divergence.number("merge_distance_m", s.realism.mergeDistanceM);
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

// The beam-origin ring: beam_to_lidar_transform (x = radius, z = height; FW 2.4+) when given, as
// the SDK does, else lidar_origin_to_beam_origin_mm. Firmware before 2.0 wrote neither; the SDK
// then takes its product line's design value (default_lidar_origin_to_beam_origin), and so do we.
void readBeamOrigin(const YamlMap& top, const YAML::Node& root, SensorSpec& s) {
  s.beamOriginZM = 0.0;
  if (YAML::Node transform = ousterKey(root, "beam_intrinsics", "beam_to_lidar_transform")) {
    const Pose beamToLidar = poseFromVendorMatrix(top, transform, "beam_to_lidar_transform");
    if (std::abs(beamToLidar.translation().y()) > 1e-9 || !beamToLidar.linear().isIdentity(1e-9))
      top.fail(transform, "beam_to_lidar_transform with a y offset or a rotation is not supported "
                          "(every Ouster unit has identity rotation and offsets in x and z only)");
    s.beamOriginM = beamToLidar.translation().x();
    s.beamOriginZM = beamToLidar.translation().z();
    return;
  }
  if (YAML::Node origin = ousterKey(root, "beam_intrinsics", "lidar_origin_to_beam_origin_mm")) {
    s.beamOriginM = top.asNumber(origin, "lidar_origin_to_beam_origin_mm") * 1e-3;
    return;
  }
  const YAML::Node product = ousterKey(root, "sensor_info", "prod_line");
  auto startsWith = [](const std::string& text, const char* prefix) { return text.rfind(prefix, 0) == 0; };
  if (!startsWith(s.firmware, "v1.") || !product || !product.IsScalar())
    top.fail("Ouster metadata lacks 'lidar_origin_to_beam_origin_mm' (and 'beam_to_lidar_transform')");
  const std::string line = product.Scalar();
  // In millimetres, converted as a file's value is (so a written and re-read file matches).
  const double designMm = startsWith(line, "OS-0-")   ? 27.67
                          : startsWith(line, "OS-1-") ? 15.806
                          : startsWith(line, "OS-2-") ? 13.762
                                                      : 12.163;
  s.beamOriginM = designMm * 1e-3;
}

// The firmware's rule, checked against the file's own shifts (they are the truth at its column
// count): a file whose shifts follow the other rule keeps that one; shifts following neither (FW
// 1.x) can only be used as they are.
PixelShiftRule pixelShiftRuleOf(const YamlMap& top, const YAML::Node& root, const SensorSpec& s) {
  PixelShiftRule byFirmware = PixelShiftRule::kSubtractMinimum;
  if (!s.firmware.empty()) {
    try {
      byFirmware = pixelShiftRuleOfFirmware(s.firmware);
    } catch (const Error& e) {
      top.fail(ousterKey(root, "sensor_info", "build_rev"), std::string("build_rev: ") + e.what());
    }
  }
  if (s.pixelShiftByRow.empty()) return byFirmware;
  const PixelShiftRule other = byFirmware == PixelShiftRule::kSigned ? PixelShiftRule::kSubtractMinimum
                                                                    : PixelShiftRule::kSigned;
  for (PixelShiftRule rule : {byFirmware, other})
    if (pixelShiftsFromAzimuths(s.azimuthDeg, s.columns, rule) == s.pixelShiftByRow) return rule;
  return PixelShiftRule::kFileOnly;
}

}  // namespace

SensorSpec sensorFromOusterMetadata(const YAML::Node& root, const std::string& file,
                                    SensorSpec s) {
  YamlMap top(root, file, "the Ouster metadata");
  const YAML::Node buildRev = ousterKey(root, "sensor_info", "build_rev");
  s.firmware = buildRev && buildRev.IsScalar() ? buildRev.Scalar() : "";
  auto require = [&](const char* section, const char* key) {
    YAML::Node n = ousterKey(root, section, key);
    if (!n) top.fail("Ouster metadata lacks '" + std::string(key) + "'");
    return n;
  };
  // The nested layout (FW 2.4+, the SDK's) comes whole from the sensor or ouster-cli; a file that
  // mixes in flat keys, or lacks a section, has been edited or cut short (the SDK rejects both).
  if (childOf(root, "beam_intrinsics")) {
    for (const char* flatKey : {"beam_altitude_angles", "data_format", "lidar_mode"})
      if (childOf(root, flatKey))
        top.fail("Ouster metadata mixes the nested layout ('beam_intrinsics') with the flat one ('" +
                 std::string(flatKey) + "'): the file is garbled; write it again from the sensor or ouster-cli");
    for (const char* section : {"sensor_info", "calibration_status", "config_params", "lidar_data_format", "lidar_intrinsics"})
      if (!childOf(root, section))
        top.fail("Ouster metadata lacks the '" + std::string(section) +
                 "' section (every nested-layout file the sensor writes has it; the file is incomplete)");
  }
  s.altitudeDeg = top.asNumbers(require("beam_intrinsics", "beam_altitude_angles"),
                                "beam_altitude_angles");
  s.azimuthDeg = top.asNumbers(require("beam_intrinsics", "beam_azimuth_angles"),
                               "beam_azimuth_angles");
  if (s.altitudeDeg.size() != s.azimuthDeg.size())
    top.fail("Ouster metadata has " + std::to_string(s.altitudeDeg.size()) +
             " beam_altitude_angles but " + std::to_string(s.azimuthDeg.size()) +
             " beam_azimuth_angles");
  if (s.altitudeDeg.size() > 1 &&
      std::all_of(s.altitudeDeg.begin(), s.altitudeDeg.end(), [&](double a) { return a == s.altitudeDeg.front(); }))
    top.fail("Ouster metadata's " + std::to_string(s.altitudeDeg.size()) + " beam_altitude_angles are all " +
             std::to_string(s.altitudeDeg.front()) + ": the unit's calibration is missing (zeroed)");
  readBeamOrigin(top, root, s);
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
  s.pixelShiftRule = pixelShiftRuleOf(top, root, s);
  YAML::Node transform = ousterKey(root, "lidar_intrinsics", "lidar_to_sensor_transform");
  if (transform) s.lidarToSensor = poseFromVendorMatrix(top, transform, "lidar_to_sensor_transform");
  // lidar_mode "2048x10": the frame rate is the number after the x.
  const YAML::Node mode = require("config_params", "lidar_mode");
  const std::string modeText = mode.IsScalar() ? mode.Scalar() : "";
  const auto x = modeText.find('x');
  if (x != std::string::npos) s.frameRateHz = std::atof(modeText.c_str() + x + 1);
  if (x == std::string::npos || !(s.frameRateHz > 0))
    top.fail(mode, "lidar_mode '" + modeText + "' is not COLUMNSxHZ (e.g. 1024x10)");
  YAML::Node product = ousterKey(root, "sensor_info", "prod_line");
  s.name = product && product.IsScalar() ? product.Scalar() + " (" + file + ")" : file;
  return s;
}

namespace {

SensorSpec readSensor(const YAML::Node& root, const std::string& source, const MetadataLoader& loadMetadata) {
  SensorSpec spec = looksLikeOusterMetadata(root) ? sensorFromOusterMetadata(root, source)
                                                  : readTrellisSensor(root, source, loadMetadata);
  if (spec.pixelShiftByRow.empty()) {
    if (spec.pixelShiftRule == PixelShiftRule::kFileOnly)
      throw Error(source + ": 'columns_per_frame' " + std::to_string(spec.columns) +
                  " differs from the metadata's, whose pixel_shift_by_row (firmware " +
                  (spec.firmware.empty() ? std::string("unknown") : spec.firmware) +
                  ") does not follow from its beam azimuths; run it at the metadata's columns_per_frame");
    spec.pixelShiftByRow = pixelShiftsFromAzimuths(spec.azimuthDeg, spec.columns, spec.pixelShiftRule);
  }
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
