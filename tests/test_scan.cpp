// The scanner against analytic geometry, and the measurement model's statistics.
#include <cmath>
#include <cstring>

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include "TestScenes.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/raycast/Scanner.hpp"

namespace trellis {
namespace {

using test::groundOnly;
using test::idealSensor;
using test::poseAt;

constexpr double kDeg = M_PI / 180.0;

TEST(Scan, GroundReturnsAtAnalyticRange) {
  const double h = 1.5;
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  const SensorSpec spec = idealSensor();
  const Scanner scanner(spec);
  const Cloud cloud = scanner.scan(embree, poseAt({0, 0, h}), 1, 0);
  int checked = 0;
  for (int row = 0; row < 128; ++row) {
    const double altitude = spec.altitudeDeg[static_cast<std::size_t>(row)] * kDeg;
    const double expected = altitude < 0 ? h / std::sin(-altitude) : INFINITY;
    for (int col = 0; col < 512; ++col) {
      const OusterPoint& p = cloud.at(col, row);
      if (expected > spec.maxRange) {
        EXPECT_FALSE(std::isfinite(p.x)) << "row " << row;
        continue;
      }
      ASSERT_TRUE(std::isfinite(p.x)) << "row " << row << " col " << col;
      EXPECT_NEAR(Eigen::Vector3f(p.x, p.y, p.z).norm(), expected, 1e-3);
      EXPECT_NEAR(p.range * 1e-3, expected, 1e-3);
      EXPECT_NEAR(p.z, -h, 1e-3);
      EXPECT_EQ(p.label, static_cast<std::uint32_t>(SemanticClass::kGround));
      ++checked;
    }
  }
  EXPECT_GT(checked, 60 * 512);
}

TEST(Scan, SlantedPlaneAtAnalyticRange) {
  // A big box whose top face is tilted 20 deg about y: ray-plane distances are closed form.
  Scene scene;
  const Mat3 tilt = Eigen::AngleAxisd(20 * kDeg, Vec3::UnitY()).matrix();
  // Centre chosen so that the top face passes through (0, 0, -1), 3 m below the sensor.
  const Pose boxPose = poseAt(Vec3(0, 0, -1) - tilt * Vec3(0, 0, 50), tilt);
  addBox(scene, boxPose, {400, 400, 100}, SemanticClass::kOther, 0.5f);
  const EmbreeScene embree(scene);
  const Scanner scanner(idealSensor(32, 128, 100.0));
  const Cloud cloud = scanner.scan(embree, poseAt({0, 0, 2.0}), 1, 0);
  const Vec3 normal = tilt * Vec3::UnitZ();
  const Vec3 onPlane = boxPose * Vec3(0, 0, 50);
  int checked = 0;
  for (const auto& p : cloud.points) {
    if (!std::isfinite(p.x)) continue;
    const Vec3 d = Vec3(p.x, p.y, p.z).normalized();
    const Vec3 origin(0, 0, 2.0);
    const double expected = (onPlane - origin).dot(normal) / d.dot(normal);
    EXPECT_NEAR(p.range * 1e-3, expected, 1e-3);
    ++checked;
  }
  EXPECT_GT(checked, 500);
}

TEST(Scan, BoxFaceHitCarriesItsLabels) {
  Scene scene;
  const std::uint32_t id = addBox(scene, poseAt({5.1, 0, 0}), {0.2, 2, 2}, SemanticClass::kStructure, 0.5f);
  const EmbreeScene embree(scene);
  // One horizontal beam looking along +x from the origin: encoder column 0 points at +x.
  SensorSpec spec = idealSensor(1, 4, 100.0);
  spec.altitudeDeg = {0.0};
  const Scanner scanner(spec);
  const Cloud cloud = scanner.scan(embree, poseAt({0, 0, 0}), 1, 0);
  const OusterPoint& p = cloud.points[0];
  ASSERT_TRUE(std::isfinite(p.x));
  EXPECT_NEAR(p.x, 5.0, 1e-3);
  EXPECT_NEAR(p.range * 1e-3, 5.0, 1e-3);
  EXPECT_EQ(p.label, static_cast<std::uint32_t>(SemanticClass::kStructure));
  EXPECT_EQ(p.instance, id);
  EXPECT_FALSE(std::isfinite(cloud.points[2].x)) << "the beam looking along -x sees nothing";
}

TEST(Scan, RangeNoiseHasConfiguredSigma) {
  const double h = 1.5, sigma = 0.01;
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(128, 2048);
  spec.rangeNoiseSigma = sigma;
  const Scanner scanner(spec);
  const Cloud cloud = scanner.scan(embree, poseAt({0, 0, h}), 7, 3);
  double sum = 0, sumSquares = 0;
  std::size_t n = 0;
  for (int row = 64; row < 128; ++row) {
    const double expected = h / std::sin(-spec.altitudeDeg[static_cast<std::size_t>(row)] * kDeg);
    for (int col = 0; col < 2048; ++col) {
      const OusterPoint& p = cloud.at(col, row);
      if (!std::isfinite(p.x)) continue;
      const double error = Eigen::Vector3f(p.x, p.y, p.z).norm() - expected;
      sum += error;
      sumSquares += error * error;
      ++n;
    }
  }
  ASSERT_GE(n, 100000u);
  const double mean = sum / static_cast<double>(n);
  const double measured = std::sqrt(sumSquares / static_cast<double>(n) - mean * mean);
  EXPECT_NEAR(measured, sigma, 0.05 * sigma);
  EXPECT_NEAR(mean, 0.0, 5 * sigma / std::sqrt(static_cast<double>(n)));
}

// A wall facing the sensor at x = 20 m (reflectivity 0.5) and, with `pole`, a 5 cm square pole
// at x = 10 m in front of it.
Scene wallScene(bool pole) {
  Scene scene;
  addBox(scene, poseAt({25, 0, 0}), {10, 400, 400}, SemanticClass::kOther, 0.5f);
  if (pole) addBox(scene, poseAt({10, 0, 0}), {0.05, 0.05, 100}, SemanticClass::kStructure, 0.5f);
  return scene;
}

TEST(Realism, SignalNoiseFollowsTheSignalPowerLaw) {
  const EmbreeScene embree(wallScene(false));
  for (double exponent : {0.5, 1.0}) {
    SCOPED_TRACE(exponent);
    SensorSpec spec = idealSensor(64, 1024);
    spec.realism.signalNoiseAt10m = 0.01;
    spec.realism.signalNoiseExponent = exponent;
    const Cloud cloud = Scanner(spec).scan(embree, poseAt({0, 0, 0}), 5, 0);
    // Each return's error over the sigma the model gives it: unit variance if the law holds.
    double sumSquares = 0;
    std::size_t n = 0;
    for (const OusterPoint& p : cloud.points) {
      if (!std::isfinite(p.x)) continue;  // every return is the wall
      const Eigen::Vector3d point(p.x, p.y, p.z);
      const double expected = 20.0 * point.norm() / p.x;  // range to the plane x = 20 along the ray
      const double cosIncidence = p.x / point.norm();
      const double sigma = 0.01 * std::pow(expected * expected / (100.0 * cosIncidence), exponent);
      const double z = (point.norm() - expected) / sigma;
      sumSquares += z * z;
      ++n;
    }
    ASSERT_GT(n, 10000u);
    EXPECT_NEAR(sumSquares / static_cast<double>(n), 1.0, 0.05);
  }
}

TEST(Realism, FootprintMixesAThinMemberWithWhatIsBehindIt) {
  const EmbreeScene embree(wallScene(true));
  SensorSpec spec = idealSensor(32, 2048);
  spec.divergenceFwhmDeg = 1.0;
  spec.divergenceSamples = 32;
  auto between = [](const Cloud& cloud) {
    std::size_t n = 0;
    // Near the pole the wall is seen head-on, so its footprint spans millimetres of range.
    for (const OusterPoint& p : cloud.points)
      n += p.x > 10.2f && p.x < 19.8f && std::abs(p.y) < 1.0f && std::abs(p.z) < 2.0f ? 1 : 0;
    return n;
  };
  auto onPole = [](const Cloud& cloud) {
    std::size_t n = 0;
    for (const OusterPoint& p : cloud.points) n += p.label == static_cast<std::uint32_t>(SemanticClass::kStructure) ? 1 : 0;
    return n;
  };
  // Strongest sub-ray (the default): every return lies on the pole (x ~ 10 m) or on the wall.
  const Cloud strongest = Scanner(spec).scan(embree, poseAt({0, 0, 0}), 2, 0);
  EXPECT_EQ(between(strongest), 0u);
  // Footprint, echoes 10 m apart kept apart: still no veil, but the pole's pixels carry only their
  // share of the pulse, so fewer of them win over the wall.
  spec.realism.footprint = true;
  spec.realism.mergeDistanceM = 0.3;
  const Cloud split = Scanner(spec).scan(embree, poseAt({0, 0, 0}), 2, 0);
  EXPECT_EQ(between(split), 0u);
  EXPECT_LT(onPole(split), onPole(strongest));
  EXPECT_GT(onPole(split), 0u);
  // A pulse long enough to merge the two: the veil between pole and wall.
  spec.realism.mergeDistanceM = 15.0;
  const Cloud merged = Scanner(spec).scan(embree, poseAt({0, 0, 0}), 2, 0);
  EXPECT_GT(between(merged), 32u);
  spec.divergenceSamples = 0;
  EXPECT_THROW(validateSensor(spec, "footprint"), Error);
}

// The pole-and-wall scene seen through a wide footprint, with the second return on.
SensorSpec dualSensor() {
  SensorSpec spec = idealSensor(32, 2048);
  spec.divergenceFwhmDeg = 1.0;
  spec.divergenceSamples = 32;
  spec.realism.footprint = true;
  spec.realism.mergeDistanceM = 0.3;
  spec.profile = DataProfile::kRng19Rfl8Sig16Nir16Dual;
  return spec;
}

std::size_t finitePoints(const Cloud& cloud) {
  std::size_t n = 0;
  for (const OusterPoint& p : cloud.points) n += std::isfinite(p.x) ? 1 : 0;
  return n;
}

TEST(Realism, SecondReturnIsTheWallBehindABarsEdge) {
  const EmbreeScene embree(wallScene(true));
  const SensorSpec spec = dualSensor();
  const ScanReturns returns = Scanner(spec).scanReturns(embree, poseAt({0, 0, 0}), 2, 0);
  ASSERT_TRUE(returns.second);
  const Cloud& first = returns.first;
  const Cloud& second = *returns.second;
  ASSERT_EQ(second.width, first.width);
  ASSERT_EQ(second.height, first.height);
  const auto structure = static_cast<std::uint32_t>(SemanticClass::kStructure);
  const auto wall = static_cast<std::uint32_t>(SemanticClass::kOther);
  std::size_t wallBehindBar = 0, seconds = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    const OusterPoint& p = first[i];
    const OusterPoint& q = second[i];
    // One near-IR measurement, one firing time and one beam per pixel.
    EXPECT_EQ(q.ambient, p.ambient);
    EXPECT_EQ(q.t, p.t);
    EXPECT_EQ(q.ring, p.ring);
    if (!std::isfinite(q.x)) {
      EXPECT_EQ(q.range, 0u);
      EXPECT_EQ(q.label, 0u);
      continue;
    }
    ++seconds;
    ASSERT_TRUE(std::isfinite(p.x)) << "a second return without a first at pixel " << i;
    // Two surfaces: the pole (x = 10 m) and the wall (x = 20 m) behind it, at least a pulse
    // length apart, only where the footprint reaches the pole.
    EXPECT_NE(q.label, p.label);
    EXPECT_TRUE((p.label == structure && q.label == wall) || (p.label == wall && q.label == structure));
    EXPECT_GE(std::abs(static_cast<double>(q.range) - p.range), 300.0);
    EXPECT_LT(std::abs(q.y), 1.0f);
    wallBehindBar += p.label == structure && q.label == wall ? 1 : 0;
  }
  EXPECT_GT(seconds, 32u);
  EXPECT_GT(wallBehindBar, 16u);
  // The first return is the single-return profile's, bit for bit.
  SensorSpec single = spec;
  single.profile = DataProfile::kRng19Rfl8Sig16Nir16;
  const ScanReturns one = Scanner(single).scanReturns(embree, poseAt({0, 0, 0}), 2, 0);
  EXPECT_FALSE(one.second);
  ASSERT_EQ(one.first.size(), first.size());
  EXPECT_EQ(std::memcmp(one.first.points.data(), first.points.data(), first.size() * sizeof(OusterPoint)), 0);
  // Dense clouds keep the returns only, each cloud its own.
  const ScanReturns dense =
      Scanner(spec).scanReturns(embree, poseAt({0, 0, 0}), 2, 0, {PointFrame::kSensor, CloudLayoutKind::kDense});
  EXPECT_EQ(dense.first.size(), finitePoints(first));
  EXPECT_EQ(dense.second->size(), seconds);
}

TEST(Realism, AFlatWallAloneGivesNoSecondReturn) {
  const EmbreeScene embree(wallScene(false));
  const ScanReturns returns = Scanner(dualSensor()).scanReturns(embree, poseAt({0, 0, 0}), 2, 0);
  ASSERT_TRUE(returns.second);
  EXPECT_GT(finitePoints(returns.first), 10000u);
  EXPECT_EQ(finitePoints(*returns.second), 0u);
}

TEST(Realism, ReturnOrderChoosesWhichPeakComesFirst) {
  const EmbreeScene embree(wallScene(true));
  SensorSpec spec = dualSensor();
  const ScanReturns strongest = Scanner(spec).scanReturns(embree, poseAt({0, 0, 0}), 2, 0);
  spec.returnOrder = ReturnOrder::kNearestToFarthest;
  const ScanReturns nearest = Scanner(spec).scanReturns(embree, poseAt({0, 0, 0}), 2, 0);
  spec.returnOrder = ReturnOrder::kFarthestToNearest;
  const ScanReturns farthest = Scanner(spec).scanReturns(embree, poseAt({0, 0, 0}), 2, 0);
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < strongest.first.size(); ++i) {
    const OusterPoint& q = (*strongest.second)[i];
    const OusterPoint& nearFirst = nearest.first[i];
    const OusterPoint& nearSecond = (*nearest.second)[i];
    const OusterPoint& farFirst = farthest.first[i];
    const OusterPoint& farSecond = (*farthest.second)[i];
    // The same two peaks, in another order (this sensor has no range noise).
    ASSERT_EQ(std::isfinite(q.x), std::isfinite(nearSecond.x));
    ASSERT_EQ(std::isfinite(q.x), std::isfinite(farSecond.x));
    if (!std::isfinite(q.x)) continue;
    ++pairs;
    EXPECT_LT(nearFirst.range, nearSecond.range);
    EXPECT_GT(farFirst.range, farSecond.range);
    EXPECT_EQ(nearFirst.range, farSecond.range);
    EXPECT_EQ(nearFirst.label, static_cast<std::uint32_t>(SemanticClass::kStructure));
    EXPECT_EQ(farFirst.label, static_cast<std::uint32_t>(SemanticClass::kOther));
    const std::uint32_t a = strongest.first[i].range, b = q.range;
    EXPECT_EQ(std::min(a, b), nearFirst.range);
    EXPECT_EQ(std::max(a, b), farFirst.range);
  }
  EXPECT_GT(pairs, 32u);
  // Strongest versus first return in a single-return profile: first return shows more of the pole.
  auto onPole = [](const Cloud& cloud) {
    std::size_t n = 0;
    for (const OusterPoint& p : cloud.points) n += p.label == static_cast<std::uint32_t>(SemanticClass::kStructure) ? 1 : 0;
    return n;
  };
  spec.profile = DataProfile::kRng19Rfl8Sig16Nir16;
  spec.returnOrder = ReturnOrder::kNearestToFarthest;
  const Cloud first = Scanner(spec).scan(embree, poseAt({0, 0, 0}), 2, 0);
  EXPECT_GT(onPole(first), onPole(strongest.first));
}

TEST(Realism, LowBandwidthDualProfileQuantizesBothReturns) {
  const EmbreeScene embree(wallScene(true));
  SensorSpec spec = dualSensor();
  spec.profile = DataProfile::kRng15Rfl8Nir8Dual;
  spec.maxRange = 200;
  const ScanReturns returns = Scanner(spec).scanReturns(embree, poseAt({0, 0, 0}), 2, 0);
  ASSERT_TRUE(returns.second);
  std::size_t seconds = 0;
  for (const OusterPoint& q : returns.second->points) {
    EXPECT_EQ(q.ambient % 16, 0);
    if (!std::isfinite(q.x)) continue;
    ++seconds;
    EXPECT_EQ(q.range % 8, 0u);
    EXPECT_EQ(q.intensity, 0.0f);
  }
  EXPECT_GT(seconds, 32u);
}

TEST(Realism, DualReturnAndReturnOrderNeedTheFootprint) {
  SensorSpec spec = dualSensor();
  EXPECT_NO_THROW(validateSensor(spec, "dual"));
  spec.realism.footprint = false;
  EXPECT_THROW(validateSensor(spec, "dual"), Error);
  spec.profile = DataProfile::kRng19Rfl8Sig16Nir16;
  spec.returnOrder = ReturnOrder::kNearestToFarthest;
  EXPECT_THROW(validateSensor(spec, "order"), Error);
  spec.returnOrder = ReturnOrder::kStrongestToWeakest;
  EXPECT_NO_THROW(validateSensor(spec, "single"));
}

TEST(Scan, LowBandwidthProfileCarriesItsFields) {
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(32, 256);
  spec.rangeNoiseSigma = 0.008;
  spec.intensity.ambientLevel = 20000;  // beyond the 8-bit near-IR's 4080
  spec.profile = DataProfile::kRng15Rfl8Nir8;
  const Cloud cloud = Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0);
  std::size_t returns = 0;
  for (const OusterPoint& p : cloud.points) {
    EXPECT_EQ(p.ambient % 16, 0) << p.ambient;
    EXPECT_LE(p.ambient, 4080);
    if (!std::isfinite(p.x)) continue;
    ++returns;
    EXPECT_EQ(p.range % 8, 0u) << p.range;
    EXPECT_EQ(p.intensity, 0.0f);
  }
  EXPECT_GT(returns, 1000u);
  spec.maxRange = 300;
  EXPECT_THROW(validateSensor(spec, "lb"), Error);
}

TEST(Scan, RangeIsQuantizedToResolution) {
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(16, 64);
  spec.rangeNoiseSigma = 0.008;
  spec.rangeResolution = 0.001;
  const Cloud cloud = Scanner(spec).scan(embree, poseAt({0, 0, 1.3}), 1, 0);
  for (const auto& p : cloud.points) {
    if (std::isfinite(p.x)) {
      EXPECT_NEAR(Eigen::Vector3f(p.x, p.y, p.z).norm(), p.range * 1e-3, 1e-5);
    }
  }
}

std::size_t countReturns(const Cloud& cloud) {
  std::size_t n = 0;
  for (const auto& p : cloud.points) n += std::isfinite(p.x) ? 1 : 0;
  return n;
}

TEST(Dropout, RandomRateWithinBinomialTolerance) {
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(128, 1024);
  const std::size_t all = countReturns(Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0));
  spec.dropout.randomProbability = 0.2;
  const std::size_t kept = countReturns(Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0));
  const double rate = 1.0 - static_cast<double>(kept) / static_cast<double>(all);
  const double tolerance = 4 * std::sqrt(0.2 * 0.8 / static_cast<double>(all));
  EXPECT_NEAR(rate, 0.2, tolerance);
}

TEST(Dropout, GrazingRateFollowsTheRamp) {
  // On flat ground a beam of altitude a meets the plane at incidence 90 - |a| deg.
  const double start = 60.0;
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(128, 1024);
  spec.dropout.grazingStartDeg = start;
  const Cloud cloud = Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0);
  double expectedKept = 0, variance = 0;
  for (int row = 0; row < 128; ++row) {
    const double altitude = spec.altitudeDeg[static_cast<std::size_t>(row)];
    if (altitude >= 0 || 1.5 / std::sin(-altitude * kDeg) > spec.maxRange) continue;
    const double incidence = 90.0 + altitude;
    const double drop = std::clamp((incidence - start) / (90.0 - start), 0.0, 1.0);
    expectedKept += 1024 * (1 - drop);
    variance += 1024 * drop * (1 - drop);
  }
  EXPECT_NEAR(static_cast<double>(countReturns(cloud)), expectedKept, 4 * std::sqrt(variance) + 1);
}

TEST(Dropout, WeakReturnsAreNotReported) {
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(128, 512);
  const std::size_t all = countReturns(Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0));
  spec.dropout.minSignal = 500;
  const Cloud cloud = Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0);
  const std::size_t kept = countReturns(cloud);
  EXPECT_LT(kept, all);
  EXPECT_GT(kept, 0u);
  for (const auto& p : cloud.points) {
    if (std::isfinite(p.x)) {
      EXPECT_GE(p.intensity, 500.0f);
    }
  }
  spec.dropout.minSignal = 1e9;
  EXPECT_EQ(countReturns(Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0)), 0u);
}

TEST(Scan, IntensityFallsWithRangeAndIncidence) {
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(128, 512);
  const Cloud cloud = Scanner(spec).scan(embree, poseAt({0, 0, 1.5}), 1, 0);
  // The steepest beam (bottom row) sees the ground nearest and most head-on.
  EXPECT_GT(cloud.at(0, 127).intensity, 5 * cloud.at(0, 70).intensity);
  EXPECT_GT(cloud.at(0, 127).reflectivity, cloud.at(0, 70).reflectivity);
}

TEST(Scan, ThreadCountDoesNotChangeOutput) {
  Scene scene = groundOnly();
  addBox(scene, poseAt({2, 1, 1}), {0.3, 0.3, 2}, SemanticClass::kStructure, 0.5f);
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor();
  spec.rangeNoiseSigma = 0.008;
  spec.rangeResolution = 0.001;
  spec.dropout.randomProbability = 0.1;
  spec.divergenceSamples = 3;
  const Scanner scanner(spec);
  Cloud one, two;
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 1);
    one = scanner.scan(embree, poseAt({0, 0, 1.5}), 9, 4);
  }
  {
    tbb::global_control limit(tbb::global_control::max_allowed_parallelism, 2);
    two = scanner.scan(embree, poseAt({0, 0, 1.5}), 9, 4);
  }
  ASSERT_EQ(one.size(), two.size());
  EXPECT_EQ(std::memcmp(one.points.data(), two.points.data(), one.size() * sizeof(OusterPoint)), 0);
}

TEST(Scan, OrganizedLayoutAndFiringTime) {
  const Scene scene = groundOnly();
  const EmbreeScene embree(scene);
  const Scanner scanner(idealSensor());
  ScanOptions options;
  options.order = ColumnOrder::kStaggered;
  const Cloud cloud = scanner.scan(embree, poseAt({0, 0, 1.5}), 1, 0, options);
  EXPECT_EQ(cloud.height, 128u);
  EXPECT_EQ(cloud.width, 512u);
  EXPECT_FALSE(cloud.is_dense);
  EXPECT_FALSE(std::isfinite(cloud.at(0, 0).x)) << "upward beams see the sky: NaN";
  for (int row = 0; row < 128; ++row) {
    EXPECT_EQ(cloud.at(0, row).ring, row);
    for (int col = 1; col < 512; ++col) EXPECT_GT(cloud.at(col, row).t, cloud.at(col - 1, row).t);
  }
  EXPECT_EQ(cloud.at(511, 0).t, 99804688u);  // 511/512 of a 100 ms sweep
  options.layout = CloudLayoutKind::kDense;
  const Cloud dense = scanner.scan(embree, poseAt({0, 0, 1.5}), 1, 0, options);
  EXPECT_EQ(dense.height, 1u);
  EXPECT_EQ(dense.size(), countReturns(cloud));
}

TEST(Scan, MotionDistortsAStraightWall) {
  // A wall at x = 5: at rest every hit has x = 5; moving towards it at 10 m/s, later columns
  // fire closer, so the wall appears at x < 5 in the sensor frame.
  Scene scene;
  addBox(scene, poseAt({5.5, 0, 0}), {1, 40, 40}, SemanticClass::kOther, 0.5f);
  const EmbreeScene embree(scene);
  SensorSpec spec = idealSensor(16, 512);
  spec.motion.linearVelocity = Vec3(10, 0, 0);
  const Cloud cloud = Scanner(spec).scan(embree, poseAt({0, 0, 0}), 1, 0, {});
  const OusterPoint& early = cloud.at(1, 8);    // fired 0.2 ms into the sweep
  const OusterPoint& late = cloud.at(511, 8);   // fired at ~99.8 ms
  ASSERT_TRUE(std::isfinite(early.x) && std::isfinite(late.x));
  EXPECT_NEAR(early.x, 5.0, 0.01);
  EXPECT_NEAR(late.x, 5.0 - 10 * 0.0998, 0.01);
}

}  // namespace
}  // namespace trellis
