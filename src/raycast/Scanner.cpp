#include "trellis/raycast/Scanner.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

#include "trellis/core/Rng.hpp"

namespace trellis {

namespace {

constexpr float kNaN = std::numeric_limits<float>::quiet_NaN();

struct Hit {
  bool valid = false;
  float distance = 0;  // along the ray from the beam origin
  float cosIncidence = 1;
  unsigned geometry = 0;
  unsigned instance = RTC_INVALID_GEOMETRY_ID;  // rayhit.hit.instID[0]: which placement of a shared mesh
};

Hit castRay(const EmbreeScene& embree, const Eigen::Vector3f& origin, const Eigen::Vector3f& direction,
            float maxDistance) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  RTCRayHit rh;
  rh.ray.org_x = origin.x();
  rh.ray.org_y = origin.y();
  rh.ray.org_z = origin.z();
  rh.ray.dir_x = direction.x();
  rh.ray.dir_y = direction.y();
  rh.ray.dir_z = direction.z();
  rh.ray.tnear = 0.0f;
  rh.ray.tfar = maxDistance;
  rh.ray.time = 0.0f;
  rh.ray.mask = 0xFFFFFFFFu;
  rh.ray.id = 0;
  rh.ray.flags = 0;
  rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
  rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
  rtcIntersect1(embree.handle(), &context, &rh);
  Hit hit;
  if (rh.hit.geomID == RTC_INVALID_GEOMETRY_ID) return hit;
  const Eigen::Vector3f normal =
      embree.worldNormal(rh.hit.instID[0], Eigen::Vector3f(rh.hit.Ng_x, rh.hit.Ng_y, rh.hit.Ng_z));
  const float normalLength = normal.norm();
  hit.valid = true;
  hit.distance = rh.ray.tfar;
  hit.cosIncidence = normalLength > 0 ? std::abs(normal.dot(direction)) / normalLength : 1.0f;
  hit.geometry = rh.hit.geomID;
  hit.instance = rh.hit.instID[0];
  return hit;
}

// Traces `count` rays sharing one origin as 16-wide packets: a column's beams are coherent, and
// on AVX-512 hardware this measured ~2x faster than one rtcIntersect1 per ray.
void castPackets(const EmbreeScene& embree, const Eigen::Vector3f& origin, const Eigen::Vector3f* directions,
                 int count, float maxDistance, Hit* hits) {
  RTCIntersectContext context;
  rtcInitIntersectContext(&context);
  context.flags = RTC_INTERSECT_CONTEXT_FLAG_COHERENT;
  for (int base = 0; base < count; base += 16) {
    alignas(64) RTCRayHit16 packet;
    alignas(64) int valid[16];
    for (int k = 0; k < 16; ++k) {
      const int i = base + k;
      valid[k] = i < count ? -1 : 0;
      const Eigen::Vector3f& d = directions[std::min(i, count - 1)];
      packet.ray.org_x[k] = origin.x();
      packet.ray.org_y[k] = origin.y();
      packet.ray.org_z[k] = origin.z();
      packet.ray.dir_x[k] = d.x();
      packet.ray.dir_y[k] = d.y();
      packet.ray.dir_z[k] = d.z();
      packet.ray.tnear[k] = 0.0f;
      packet.ray.tfar[k] = maxDistance;
      packet.ray.time[k] = 0.0f;
      packet.ray.mask[k] = 0xFFFFFFFFu;
      packet.ray.id[k] = static_cast<unsigned>(k);
      packet.ray.flags[k] = 0;
      packet.hit.geomID[k] = RTC_INVALID_GEOMETRY_ID;
      packet.hit.instID[0][k] = RTC_INVALID_GEOMETRY_ID;
    }
    rtcIntersect16(valid, embree.handle(), &context, &packet);
    for (int k = 0; k < 16 && base + k < count; ++k) {
      Hit& hit = hits[base + k];
      hit = Hit{};
      if (packet.hit.geomID[k] == RTC_INVALID_GEOMETRY_ID) continue;
      const Eigen::Vector3f normal = embree.worldNormal(
          packet.hit.instID[0][k], Eigen::Vector3f(packet.hit.Ng_x[k], packet.hit.Ng_y[k], packet.hit.Ng_z[k]));
      const float normalLength = normal.norm();
      hit.valid = true;
      hit.distance = packet.ray.tfar[k];
      hit.cosIncidence =
          normalLength > 0 ? std::abs(normal.dot(directions[base + k])) / normalLength : 1.0f;
      hit.geometry = packet.hit.geomID[k];
      hit.instance = packet.hit.instID[0][k];
    }
  }
}

// Perpendicular unit vectors of d, to spread divergence sub-rays around it.
void perpendiculars(const Eigen::Vector3f& d, Eigen::Vector3f& a, Eigen::Vector3f& b) {
  a = (std::abs(d.z()) < 0.9f ? Eigen::Vector3f::UnitZ() : Eigen::Vector3f::UnitX()).cross(d).normalized();
  b = d.cross(a);
}

struct Echo {
  Hit hit;
  double signal = 0;
};

// A peak of one pulse's echoes: the surface of its strongest echo at the peak's signal-weighted
// range, and its energy (the sum of its echoes' signals).
struct Peak {
  Hit hit;
  double energy = 0;
};

// One pulse's footprint (the sub-rays that hit): echoes closer together along the beam than
// `mergeDistance` (the pulse length) form one peak, so two peaks lie at least `mergeDistance`
// apart. `peaks` gets them in range order.
void peaksOf(std::vector<Echo>& echoes, double mergeDistance, std::vector<Peak>& peaks) {
  std::sort(echoes.begin(), echoes.end(), [](const Echo& a, const Echo& b) { return a.hit.distance < b.hit.distance; });
  peaks.clear();
  for (std::size_t first = 0; first < echoes.size();) {
    std::size_t last = first;
    while (last + 1 < echoes.size() && echoes[last + 1].hit.distance - echoes[last].hit.distance < mergeDistance) ++last;
    double energy = 0, weightedDistance = 0;
    const Echo* strongest = &echoes[first];
    for (std::size_t i = first; i <= last; ++i) {
      energy += echoes[i].signal;
      weightedDistance += echoes[i].signal * echoes[i].hit.distance;
      if (echoes[i].signal > strongest->signal) strongest = &echoes[i];
    }
    Peak peak{strongest->hit, energy};
    peak.hit.distance = energy > 0 ? static_cast<float>(weightedDistance / energy) : strongest->hit.distance;
    peaks.push_back(peak);
    first = last + 1;
  }
}

bool sameSurface(const Hit& a, const Hit& b) { return a.geometry == b.geometry && a.instance == b.instance; }

// The returns a pulse reports (Ouster firmware manual, "Return Order": the sensor keeps the two
// strongest returns and orders them by return_order): the strongest peak (of equal ones the
// nearer) and the strongest peak of another surface, strongest, nearest or farthest first.
// Another surface, because the sub-rays sample a continuous footprint: on an oblique face their
// ranges can leave gaps longer than the pulse where a real echo is one broadened peak. Every
// lattice member, box, tree, mesh and the ground is a surface of its own. Returns how many:
// 1, or 2. `peaks` is not empty.
int reportedPeaks(const std::vector<Peak>& peaks, ReturnOrder order, std::array<Peak, 2>& reported) {
  std::size_t strongest = 0;
  for (std::size_t i = 1; i < peaks.size(); ++i)
    if (peaks[i].energy > peaks[strongest].energy) strongest = i;
  reported[0] = peaks[strongest];
  std::size_t next = peaks.size();
  for (std::size_t i = 0; i < peaks.size(); ++i)
    if (!sameSurface(peaks[i].hit, peaks[strongest].hit) &&
        (next == peaks.size() || peaks[i].energy > peaks[next].energy))
      next = i;
  if (next == peaks.size()) return 1;
  reported[1] = peaks[next];
  const bool nearerFirst = next > strongest;  // peaks are in range order
  if ((order == ReturnOrder::kNearestToFarthest && !nearerFirst) ||
      (order == ReturnOrder::kFarthestToNearest && nearerFirst))
    std::swap(reported[0], reported[1]);
  return 2;
}

// Pose of the sensor at `seconds` into the sweep, for constant body-frame velocities.
Pose poseAt(const Pose& start, const MotionSpec& motion, double seconds) {
  Pose pose = start;
  pose.translation() += start.linear() * (motion.linearVelocity * seconds);
  const double angle = motion.angularVelocity.norm() * seconds;
  if (angle > 0)
    pose.linear() = start.linear() *
                    Eigen::AngleAxisd(angle, motion.angularVelocity.normalized()).matrix();
  return pose;
}

std::uint16_t toCounts(double value) {
  return static_cast<std::uint16_t>(std::clamp(std::lround(value), 0L, 65535L));
}

}  // namespace

Scanner::Scanner(SensorSpec spec) : spec_(std::move(spec)), beams_(spec_) {}

ScanReturns Scanner::scanReturns(const EmbreeScene& scene, const Pose& sensorPose, std::uint64_t seed,
                                 std::uint64_t cloudIndex, const ScanOptions& options) const {
  const int rows = beams_.rows();
  const int columns = beams_.columns();
  const SensorSpec& s = spec_;
  const float beamOffset = beams_.beamOriginOffset();
  const float maxCast = static_cast<float>(s.maxRange + 6.0 * s.rangeNoiseSigma + 1.0);
  const double sigmaDivergence = s.divergenceFwhmDeg * M_PI / 180.0 / 2.354820045;
  // The low-bandwidth profiles: 8 mm range steps, 8-bit near-IR (scaled by 16), no signal field.
  const bool lowBandwidth = isLowBandwidth(s.profile);
  auto nearIr = [lowBandwidth](std::uint16_t counts) {
    return lowBandwidth ? static_cast<std::uint16_t>(std::min(255, (counts + 8) / 16) * 16) : counts;
  };
  const Eigen::Matrix4f lidarToOutput = cloudFromLidar(s, options.frame).matrix().cast<float>();

  ScanReturns returns;
  Cloud& cloud = returns.first;
  cloud.width = static_cast<std::uint32_t>(columns);
  cloud.height = static_cast<std::uint32_t>(rows);
  cloud.is_dense = false;
  cloud.points.resize(static_cast<std::size_t>(rows) * static_cast<std::size_t>(columns));
  if (isDualReturn(s.profile)) returns.second = cloud;
  Cloud* const secondCloud = returns.second ? &*returns.second : nullptr;

  tbb::parallel_for(tbb::blocked_range<int>(0, columns, 8), [&](const tbb::blocked_range<int>& block) {
    // Embree's advice: denormals off on every thread that traces.
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    std::vector<Eigen::Vector3f> worldDirections(static_cast<std::size_t>(rows));
    std::vector<Hit> hits(static_cast<std::size_t>(rows));
    std::vector<Echo> echoes;
    std::vector<Peak> peaks;
    for (int m = block.begin(); m != block.end(); ++m) {
      const double firingNs = s.columnTimeNs(m);
      const Pose worldFromLidar =
          (s.motion.active() ? poseAt(sensorPose, s.motion, firingNs * 1e-9) : sensorPose) *
          s.lidarToSensor;
      const Eigen::Matrix3f rotation = worldFromLidar.linear().cast<float>();
      const Eigen::Vector3f beamOrigin = beams_.origin(m);
      const Eigen::Vector3f worldOrigin = (worldFromLidar * beamOrigin.cast<double>()).cast<float>();
      const auto t = static_cast<std::uint32_t>(std::lround(firingNs));
      for (int row = 0; row < rows; ++row)
        worldDirections[static_cast<std::size_t>(row)] = rotation * beams_.direction(row, m);
      castPackets(scene, worldOrigin, worldDirections.data(), rows, maxCast, hits.data());

      for (int row = 0; row < rows; ++row) {
        const int column = options.order == ColumnOrder::kDestaggered ? s.destaggeredColumn(row, m) : m;
        const std::size_t pixel =
            static_cast<std::size_t>(row) * static_cast<std::size_t>(columns) + static_cast<std::size_t>(column);
        OusterPoint& p = cloud.points[pixel];
        p.x = p.y = p.z = kNaN;
        p.data[3] = 1.0f;
        p.intensity = 0;
        p.t = t;
        p.reflectivity = 0;
        p.ring = static_cast<std::uint16_t>(row);
        p.range = 0;
        p.label = 0;
        p.instance = 0;
        p.ambient = nearIr(toCounts(s.intensity.skyAmbient));
        if (secondCloud) secondCloud->points[pixel] = p;

        const Eigen::Vector3f direction = beams_.direction(row, m);
        const Eigen::Vector3f& worldDirection = worldDirections[static_cast<std::size_t>(row)];
        const auto r = static_cast<std::uint64_t>(row);
        const auto c = static_cast<std::uint64_t>(m);

        // The strongest of the sub-rays inside the beam cone is the return (datasheet: strongest).
        Hit hit = hits[static_cast<std::size_t>(row)];
        double signal = 0;
        Hit secondHit;  // with the footprint: the strongest peak of another surface, if any
        double secondSignal = 0;
        auto signalOf = [&](const Hit& h) {
          const float refl = scene.surface(h.instance, h.geometry).reflectivity;
          const double distance = std::max(0.1, static_cast<double>(h.distance + beamOffset));
          return std::min(s.intensity.signalMax,
                          s.intensity.signalAt1m * refl * h.cosIncidence / (distance * distance));
        };
        if (hit.valid) signal = signalOf(hit);
        if (s.divergenceSamples > 0 && sigmaDivergence > 0) {
          CounterRng cone(seed, cloudIndex, RngPurpose::kDivergence, r, c);
          Eigen::Vector3f a, b;
          perpendiculars(worldDirection, a, b);
          if (s.realism.footprint) echoes.assign(hit.valid ? 1 : 0, Echo{hit, signal});
          for (int k = 0; k < s.divergenceSamples; ++k) {
            const auto da = static_cast<float>(cone.normal() * sigmaDivergence);
            const auto db = static_cast<float>(cone.normal() * sigmaDivergence);
            const Hit sub = castRay(scene, worldOrigin,
                                    (worldDirection + da * a + db * b).normalized(), maxCast);
            if (!sub.valid) continue;
            const double subSignal = signalOf(sub);
            if (s.realism.footprint) echoes.push_back({sub, subSignal});
            if (!hit.valid || subSignal > signal) {
              hit = sub;
              signal = subSignal;
            }
          }
          if (s.realism.footprint && !echoes.empty()) {
            // Each peak carries its share of the pulse: its energy over the rays cast.
            const double rays = s.divergenceSamples + 1;
            peaksOf(echoes, s.realism.mergeDistanceM, peaks);
            std::array<Peak, 2> reported;
            const int count = reportedPeaks(peaks, s.returnOrder, reported);
            hit = reported[0].hit;
            signal = reported[0].energy / rays;
            if (count == 2) {
              secondHit = reported[1].hit;
              secondSignal = reported[1].energy / rays;
            }
          }
        }
        if (!hit.valid) continue;

        // One return's measurement: range noise (signal-limited when set), quantization, the range
        // gate, photon shot noise, then the three dropout mechanisms (drawn from `dropouts`' streams,
        // `noise` from the caller's, who goes on drawing from it). False when it is not reported.
        auto measure = [&](const Hit& echo, double echoSignal, CounterRng& noise,
                           std::array<RngPurpose, 2> dropouts, OusterPoint& q) {
          const Surface& surface = scene.surface(echo.instance, echo.geometry);
          double sigma = s.rangeNoiseSigma;
          if (s.realism.signalNoiseAt10m > 0) {
            // Relative to a reflectivity-0.5 target head-on at 10 m; below one photon nothing is
            // detected, so that is the floor.
            const double reference = s.intensity.signalAt1m * 0.5 / 100.0;
            sigma = std::hypot(sigma, s.realism.signalNoiseAt10m *
                                          std::pow(reference / std::max(echoSignal, 1.0), s.realism.signalNoiseExponent));
          }
          double range = echo.distance + beamOffset + sigma * noise.normal();
          if (s.rangeResolution > 0) range = std::round(range / s.rangeResolution) * s.rangeResolution;
          if (lowBandwidth) range = std::round(range / 0.008) * 0.008;
          if (range < s.minRange || range > s.maxRange) return false;

          echoSignal = std::max(0.0, echoSignal + std::sqrt(echoSignal) * noise.normal());
          if (s.dropout.randomProbability > 0 &&
              CounterRng(seed, cloudIndex, dropouts[0], r, c).uniform() < s.dropout.randomProbability)
            return false;
          if (s.dropout.grazingStartDeg > 0) {
            const double incidenceDeg = std::acos(std::min(1.0f, echo.cosIncidence)) * 180.0 / M_PI;
            const double ramp = (incidenceDeg - s.dropout.grazingStartDeg) / (90.0 - s.dropout.grazingStartDeg);
            if (ramp > 0 && CounterRng(seed, cloudIndex, dropouts[1], r, c).uniform() < ramp) return false;
          }
          if (s.dropout.minSignal > 0 && echoSignal < s.dropout.minSignal) return false;

          // Vendor convention: the point lies (range - beam offset) along the nominal beam.
          const Eigen::Vector3f lidarPoint = beamOrigin + static_cast<float>(range - beamOffset) * direction;
          const Eigen::Vector3f out = lidarToOutput.topLeftCorner<3, 3>() * lidarPoint +
                                      lidarToOutput.topRightCorner<3, 1>();
          q.x = out.x();
          q.y = out.y();
          q.z = out.z();
          q.range = static_cast<std::uint32_t>(std::lround(range * 1000.0));
          q.intensity = lowBandwidth ? 0.0f : static_cast<float>(echoSignal);
          q.reflectivity = static_cast<std::uint16_t>(
              std::clamp(std::lround(100.0 * surface.reflectivity * echo.cosIncidence), 0L, 255L));
          q.label = static_cast<std::uint32_t>(surface.semantic);
          q.instance = surface.instance;
          return true;
        };
        CounterRng noise(seed, cloudIndex, RngPurpose::kRangeNoise, r, c);
        if (!measure(hit, signal, noise, {RngPurpose::kRandomDropout, RngPurpose::kGrazingDropout}, p)) continue;
        const double ambient = s.intensity.ambientLevel * scene.surface(hit.instance, hit.geometry).reflectivity;
        p.ambient = nearIr(toCounts(ambient + std::sqrt(ambient) * noise.normal()));
        // A pixel has one near-IR measurement for both returns, and its second return is
        // reported only beside a first (a pixel's one return is its first).
        if (secondCloud) {
          OusterPoint& q = secondCloud->points[pixel];
          q.ambient = p.ambient;
          if (secondHit.valid) {
            CounterRng secondNoise(seed, cloudIndex, RngPurpose::kSecondRangeNoise, r, c);
            measure(secondHit, secondSignal, secondNoise,
                    {RngPurpose::kSecondRandomDropout, RngPurpose::kSecondGrazingDropout}, q);
          }
        }
      }
    }
  });

  // Keep returns in row-major image order, so dense clouds stay deterministic too.
  auto makeDense = [](Cloud& dense) {
    auto last = std::remove_if(dense.points.begin(), dense.points.end(),
                               [](const OusterPoint& p) { return !std::isfinite(p.x); });
    dense.points.erase(last, dense.points.end());
    dense.width = static_cast<std::uint32_t>(dense.points.size());
    dense.height = 1;
    dense.is_dense = true;
  };
  if (options.layout == CloudLayoutKind::kDense) {
    makeDense(cloud);
    if (secondCloud) makeDense(*secondCloud);
  }
  return returns;
}

}  // namespace trellis
