#include "trellis/sensor/SensorSpec.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "trellis/core/Error.hpp"

namespace trellis {

std::vector<double> uniformAltitudes(int beams, double topDeg, double bottomDeg) {
  std::vector<double> altitudes(static_cast<std::size_t>(beams));
  for (int i = 0; i < beams; ++i)
    altitudes[static_cast<std::size_t>(i)] =
        beams == 1 ? topDeg : topDeg + (bottomDeg - topDeg) * i / (beams - 1);
  return altitudes;
}

std::vector<int> pixelShiftsFromAzimuths(const std::vector<double>& azimuthDeg, int columns,
                                         PixelShiftRule rule) {
  if (rule == PixelShiftRule::kFileOnly)
    throw Error("pixel shifts of this firmware do not follow from its beam azimuths");
  std::vector<int> shifts;
  shifts.reserve(azimuthDeg.size());
  // Clamped so that any azimuth is defined behaviour; validateSensor rejects |az| > 360 anyway.
  for (double az : azimuthDeg)
    shifts.push_back(static_cast<int>(std::lround(std::clamp(az, -360.0, 360.0) * columns / 360.0)));
  if (rule == PixelShiftRule::kSigned) return shifts;
  const int smallest = shifts.empty() ? 0 : *std::min_element(shifts.begin(), shifts.end());
  for (int& s : shifts) s -= smallest;
  return shifts;
}

PixelShiftRule pixelShiftRuleOfFirmware(const std::string& buildRev) {
  int major = 0, minor = 0;
  const std::size_t digit = buildRev.find_first_of("0123456789");
  if (digit == std::string::npos ||
      std::sscanf(buildRev.c_str() + digit, "%d.%d", &major, &minor) != 2)
    throw Error("firmware version '" + buildRev + "' is not vMAJOR.MINOR...");
  return major > 2 || (major == 2 && minor >= 4) ? PixelShiftRule::kSigned
                                                 : PixelShiftRule::kSubtractMinimum;
}

void validateSensor(const SensorSpec& s, const std::string& source) {
  auto fail = [&](const std::string& what) { throw Error(source + ": " + what); };
  if (s.altitudeDeg.empty()) fail("the sensor has no beams");
  if (s.altitudeDeg.size() > 65535) fail("at most 65535 beams are supported");
  if (s.azimuthDeg.size() != s.altitudeDeg.size())
    fail("beam azimuths (" + std::to_string(s.azimuthDeg.size()) + ") and altitudes (" +
         std::to_string(s.altitudeDeg.size()) + ") differ in count");
  if (s.pixelShiftByRow.size() != s.altitudeDeg.size())
    fail("pixel_shift_by_row has " + std::to_string(s.pixelShiftByRow.size()) +
         " entries for " + std::to_string(s.altitudeDeg.size()) + " beams");
  for (double a : s.altitudeDeg)
    if (!(a > -90.0 && a < 90.0)) fail("beam altitudes must lie strictly within -90..90 deg");
  if (s.columns < 1 || s.columns > 16384) fail("columns per frame must be 1..16384");
  // Bounds on what a spinning lidar can be, so that no value overflows the arithmetic downstream
  // and a frame fits in memory (an OS1-128 at 2048 columns is 262144 pixels).
  for (double az : s.azimuthDeg)
    if (!(std::abs(az) <= 360.0)) fail("beam azimuths must lie within -360..360 deg");
  for (int shift : s.pixelShiftByRow)
    if (std::abs(shift) > 16384) fail("pixel_shift_by_row entries must lie within -16384..16384");
  if (static_cast<long long>(s.altitudeDeg.size()) * s.columns > kMaxPixelsPerFrame)
    fail("beams x columns per frame must be at most " + std::to_string(kMaxPixelsPerFrame) +
         " pixels (" + std::to_string(s.altitudeDeg.size()) + " x " + std::to_string(s.columns) + " given)");
  if (!(s.frameRateHz <= 1000.0)) fail("frame rate must be at most 1000 Hz");
  if (!(s.rangeNoiseSigma <= s.maxRange) || !(s.rangeResolution <= s.maxRange))
    fail("range noise sigma and resolution must not exceed max range");
  if (!(s.beamOriginM <= 1.0)) fail("beam origin offset must be at most 1000 mm");
  if (!(s.divergenceFwhmDeg <= 90.0)) fail("divergence fwhm_deg must be at most 90");
  if (!(s.intensity.signalAt1m <= 1e12) || !(s.intensity.signalMax <= 1e12))
    fail("intensity signal_at_1m and signal_max must be at most 1e12");
  if (!(s.motion.linearVelocity.norm() <= 1000.0) || !(s.motion.angularVelocity.norm() <= 1000.0))
    fail("motion velocities must be at most 1000 m/s and 1000 rad/s");
  if (!(s.frameRateHz > 0)) fail("frame rate must be positive");
  if (!(s.minRange >= 0) || !(s.maxRange > s.minRange)) fail("need 0 <= min range < max range");
  if (s.maxRange > 4.0e6) fail("max range must be below 4000 km (range is stored in mm as uint32)");
  if (!(s.rangeNoiseSigma >= 0)) fail("range noise sigma must be >= 0");
  if (!(s.rangeResolution >= 0)) fail("range resolution must be >= 0");
  if (!(s.beamOriginM >= 0)) fail("beam origin offset must be >= 0");
  if (!std::isfinite(s.beamOriginZM)) fail("beam origin z offset must be a number");
  if (!(s.divergenceFwhmDeg >= 0) || s.divergenceSamples < 0 || s.divergenceSamples > 64)
    fail("divergence needs fwhm_deg >= 0 and 0..64 samples");
  const auto& d = s.dropout;
  if (!(d.randomProbability >= 0 && d.randomProbability <= 1))
    fail("dropout random probability must be within 0..1");
  if (!(d.grazingStartDeg >= 0 && d.grazingStartDeg < 90))
    fail("dropout grazing_start_deg must be within 0..90 (0 = off)");
  if (!(d.minSignal >= 0)) fail("dropout min_signal must be >= 0");
  if (!(s.realism.signalNoiseAt10m >= 0)) fail("range signal_noise_at_10m_m must be >= 0 (0 = off)");
  if (!(s.realism.signalNoiseExponent >= 0.5 && s.realism.signalNoiseExponent <= 1.0))
    fail("range signal_noise_exponent must be within 0.5 (shot-noise limited) .. 1 (background limited)");
  if (!(s.realism.mergeDistanceM > 0)) fail("divergence merge_distance_m must be > 0 (echoes of one surface merge)");
  if (s.realism.footprint && s.divergenceSamples < 1)
    fail("divergence footprint needs samples >= 1 (the sub-rays are the footprint)");
  if (isLowBandwidth(s.profile) && s.maxRange > 262.136)
    fail("profile RNG15_RFL8_NIR8 encodes ranges up to 262.136 m (15 bits of 8 mm): set range max_m to at most that");
  // One ray meets one surface: only a footprint's echoes can make two returns to choose from.
  if (isDualReturn(s.profile) && !s.realism.footprint)
    fail("a dual-return profile needs divergence footprint: true (with samples >= 1): a single ray has no second return");
  if (s.returnOrder != ReturnOrder::kStrongestToWeakest && !s.realism.footprint)
    fail("return_order other than STRONGEST_TO_WEAKEST needs divergence footprint: true (with samples >= 1): "
         "a single ray has one return to order");
  if (!(s.intensity.signalAt1m > 0) || !(s.intensity.signalMax > 0))
    fail("intensity signal_at_1m and signal_max must be positive");
  const double frameNs = 1.0e9 / s.frameRateHz;
  if (frameNs > 4.0e9) fail("frame rate too low: t (ns) must fit uint32");
}

}  // namespace trellis
