#pragma once
// What a spinning LiDAR is: its beam table, timing, range limits and measurement model.
// Plain data with a default on every field; files are read in SensorFile.cpp.
#include <string>
#include <vector>

#include "trellis/core/Types.hpp"

namespace trellis {

struct DropoutSpec {
  double randomProbability = 0.0;  // each return dropped with this probability; 0 = off
  // Incidence angle (deg, 0 = head-on) above which the drop probability ramps linearly from 0 to
  // 1 at 90 deg; 0 = off.
  double grazingStartDeg = 0.0;
  double minSignal = 0.0;  // weak returns: signal (photons) below this is not reported; 0 = off
};

struct IntensitySpec {
  // Signal of a Lambertian target of reflectivity 1 seen head-on at 1 m; signal falls as
  // reflectivity * cos(incidence) / range^2 (clamped at signalMax).
  double signalAt1m = 2.0e5;
  double signalMax = 65535.0;
  double ambientLevel = 300.0;  // ambient counts of a reflectivity-1 surface in daylight
  double skyAmbient = 50.0;     // ambient counts of a pixel with no return
};

// Effects of a real time-of-flight measurement that the ideal model leaves out; each is off by
// default, so every sensor file that does not name them draws the same bytes (sensors/README.md,
// "Realistic effects", gives the physics and the source of each).
struct RealismSpec {
  // Signal-limited ranging: a pulse's timing precision is its width over its SNR, so the range
  // noise of a return grows as (reference / signal)^exponent: exponent 0.5 when the return's own
  // shot noise dominates, 1 when background light does (daylight). signalNoiseAt10m is the extra
  // sigma (m) of a reflectivity-0.5 target seen head-on at 10 m (the reference signal); it adds
  // in quadrature to noise_sigma_m. 0 = off.
  double signalNoiseAt10m = 0.0;
  double signalNoiseExponent = 0.5;
  // Beam footprint: the divergence sub-rays are one pulse, not rival pulses. Their echoes closer
  // together than mergeDistanceM form one peak, reported at its energy-weighted range (a mixed
  // pixel between a thin member and what is behind it); the strongest peak wins and carries only
  // its share of the pulse energy (so a split footprint may fall below dropout.min_signal).
  bool footprint = false;
  double mergeDistanceM = 0.3;
};

struct MotionSpec {
  // Sensor-frame velocities held constant over one sweep; each column is cast from the pose at
  // its firing time, and points are reported in the moving sensor frame (as real scans are).
  Vec3 linearVelocity = Vec3::Zero();   // m/s
  Vec3 angularVelocity = Vec3::Zero();  // rad/s
  bool active() const { return !linearVelocity.isZero() || !angularVelocity.isZero(); }
};

// How the firmware derives pixel_shift_by_row from the beam azimuths (metadata README): up to FW 2.3
// round(az * W / 360) minus the smallest of them (all >= 0); from FW 2.4 round(az * W / 360) itself.
// kFileOnly: the file's shifts follow neither rule (FW 1.x), so none can be derived for another W.
enum class PixelShiftRule { kSubtractMinimum, kSigned, kFileOnly };

// Ouster lidar data profiles (the fields a packet carries). The default carries 19-bit range in
// mm, 8-bit reflectivity, 16-bit signal and near-IR; the low-bandwidth profile 15-bit range in
// 8 mm steps (at most 262.136 m), 8-bit reflectivity, 8-bit near-IR (the SDK scales it by 16) and
// no signal (ouster-ros then writes intensity 0). The _DUAL profiles carry a second return per
// pixel with the same fields (one near-IR for both); ouster-ros publishes it as a second cloud.
enum class DataProfile { kRng19Rfl8Sig16Nir16, kRng15Rfl8Nir8, kRng19Rfl8Sig16Nir16Dual, kRng15Rfl8Nir8Dual };
inline bool isLowBandwidth(DataProfile p) {
  return p == DataProfile::kRng15Rfl8Nir8 || p == DataProfile::kRng15Rfl8Nir8Dual;
}
inline bool isDualReturn(DataProfile p) {
  return p == DataProfile::kRng19Rfl8Sig16Nir16Dual || p == DataProfile::kRng15Rfl8Nir8Dual;
}

// Ouster's return_order (FW 3.1+, "Return Order" in the firmware manual): the sensor keeps the two
// strongest returns of a pulse and reports them strongest first (the default), nearest first or
// farthest first; a single-return profile reports the first of them.
enum class ReturnOrder { kStrongestToWeakest, kNearestToFarthest, kFarthestToNearest };

struct SensorSpec {
  std::string name = "OS1-128 (nominal)";
  std::vector<double> altitudeDeg;  // per beam, row 0 = top beam
  std::vector<double> azimuthDeg;   // per beam, vendor sign convention (direction = enc - az)
  std::vector<int> pixelShiftByRow; // destagger shift per row; derived from azimuths if empty
  PixelShiftRule pixelShiftRule = PixelShiftRule::kSubtractMinimum;
  std::string firmware;             // the metadata's build_rev ("v2.3.0"), "" when not known
  double beamOriginM = 0.015806;    // lidar_origin_to_beam_origin: radius of the beam-origin ring
  // z of the beam origins above the lidar origin (beam_to_lidar_transform's z term; 0 on every
  // real unit seen). The vendor's range then counts hypot(beamOriginM, beamOriginZM).
  double beamOriginZM = 0.0;
  int columns = 512;
  double frameRateHz = 10.0;
  double minRange = 0.8;
  double maxRange = 30.0;
  double rangeNoiseSigma = 0.008;
  double rangeResolution = 0.001;  // reported range is quantized to this (m)
  double divergenceFwhmDeg = 0.18;
  int divergenceSamples = 0;  // sub-rays per pixel within the beam cone; 0 = one ideal ray
  DropoutSpec dropout;
  IntensitySpec intensity;
  MotionSpec motion;
  RealismSpec realism;
  DataProfile profile = DataProfile::kRng19Rfl8Sig16Nir16;
  ReturnOrder returnOrder = ReturnOrder::kStrongestToWeakest;
  Pose lidarToSensor = Pose::Identity();

  int beams() const { return static_cast<int>(altitudeDeg.size()); }
  // Nanoseconds from the start of the scan to the firing of measurement column `column`.
  double columnTimeNs(int column) const { return 1.0e9 * column / (frameRateHz * columns); }
  // Destaggered column of the pixel fired by `row` at measurement column `column`.
  int destaggeredColumn(int row, int column) const {
    const int c = (column + pixelShiftByRow[static_cast<std::size_t>(row)]) % columns;
    return c < 0 ? c + columns : c;
  }
};

// The most pixels (beams x columns) a frame may have: 16 OS1-128 frames at 2048 columns.
inline constexpr long long kMaxPixelsPerFrame = 1LL << 22;

// Beam altitudes spread evenly from top to bottom (deg), row 0 = top.
std::vector<double> uniformAltitudes(int beams, double topDeg, double bottomDeg);
// The shifts the vendor's firmware reports at `columns` under `rule` (kSubtractMinimum or kSigned;
// kFileOnly throws trellis::Error).
std::vector<int> pixelShiftsFromAzimuths(const std::vector<double>& azimuthDeg, int columns,
                                         PixelShiftRule rule = PixelShiftRule::kSubtractMinimum);
// The rule of a firmware version as metadata writes it ("v2.3.0", "v3.0.1-rc.1", "v1.14.0-beta.1-928-g6cc"):
// 2.4 and later keep signed shifts. Throws trellis::Error for text without a MAJOR.MINOR version.
PixelShiftRule pixelShiftRuleOfFirmware(const std::string& buildRev);
// Throws trellis::Error (prefixed with `source`) when the spec is inconsistent.
void validateSensor(const SensorSpec& spec, const std::string& source);

}  // namespace trellis
