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

struct MotionSpec {
  // Sensor-frame velocities held constant over one sweep; each column is cast from the pose at
  // its firing time, and points are reported in the moving sensor frame (as real scans are).
  Vec3 linearVelocity = Vec3::Zero();   // m/s
  Vec3 angularVelocity = Vec3::Zero();  // rad/s
  bool active() const { return !linearVelocity.isZero() || !angularVelocity.isZero(); }
};

struct SensorSpec {
  std::string name = "OS1-128 (nominal)";
  std::vector<double> altitudeDeg;  // per beam, row 0 = top beam
  std::vector<double> azimuthDeg;   // per beam, vendor sign convention (direction = enc - az)
  std::vector<int> pixelShiftByRow; // destagger shift per row; derived from azimuths if empty
  double beamOriginM = 0.015806;    // lidar_origin_to_beam_origin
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
// The shifts the vendor's firmware reports: round(az * W / 360) minus the smallest of them.
std::vector<int> pixelShiftsFromAzimuths(const std::vector<double>& azimuthDeg, int columns);
// Throws trellis::Error (prefixed with `source`) when the spec is inconsistent.
void validateSensor(const SensorSpec& spec, const std::string& source);

}  // namespace trellis
