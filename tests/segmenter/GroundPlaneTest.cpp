// RANSAC ground plane: finds a known plane among outliers; the improved area-weighted, one-sided
// score prefers the ground over a denser layer of beams above it (the failure mode in ARCHITECTURE.md, "Segmenter").
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "trellis/segmenter/GroundPlane.hpp"
#include "trellis/segmenter/reference/ReferenceBackend.hpp"

using namespace trellis::segmenter;

namespace {
std::vector<Eigen::Vector3f> tiltedPlaneWithOutliers(const Eigen::Vector3f& normal, float d) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> u(-10, 10), box(-5, 5);
  std::normal_distribution<float> noise(0, 0.02f);
  const Eigen::Vector3f n = normal.normalized();
  const Eigen::Vector3f a = n.unitOrthogonal(), b = n.cross(a);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 3000; ++i) points.push_back(a * u(rng) + b * u(rng) - n * (d + noise(rng)));
  for (int i = 0; i < 1500; ++i) points.emplace_back(box(rng), box(rng), box(rng) + 8);
  return points;
}
}  // namespace

TEST(GroundPlane, FindsKnownPlaneAmongOutliers) {
  const Eigen::Vector3f normal = Eigen::Vector3f(0.2f, -0.3f, 1.0f).normalized();
  const auto points = tiltedPlaneWithOutliers(normal, 1.5f);
  CoarseConfig config;
  config.distance = 0.1;
  const PlaneFit fit = fitGroundPlane(points, config);
  ASSERT_TRUE(fit.found);
  const float sign = fit.plane.head<3>().dot(normal) > 0 ? 1.0f : -1.0f;
  EXPECT_GT(std::fabs(fit.plane.head<3>().dot(normal)), std::cos(0.5 * M_PI / 180));
  EXPECT_NEAR(sign * fit.plane[3], 1.5f, 0.02f);
  EXPECT_NEAR(fit.inliers, 3000, 60);
  // Oriented with the outliers (above the ground) on the positive side.
  EXPECT_GT(fit.plane.head<3>().dot(Eigen::Vector3f(0, 0, 8)) + fit.plane[3], 0);

  reference::XyzCloud cloud;
  for (const auto& p : points) cloud.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  const PlaneFit pcl = reference::groundPlane(cloud, config, 0.0);
  ASSERT_TRUE(pcl.found);
  EXPECT_GT(std::fabs(pcl.plane.head<3>().dot(normal)), std::cos(0.5 * M_PI / 180));
}

TEST(GroundPlane, AreaScorePrefersGroundOverDenserBeamLayer) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> wide(-15, 15), narrow(-2, 2), thin(-0.1f, 0.1f);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 2000; ++i) points.emplace_back(wide(rng), wide(rng), thin(rng));        // ground
  for (int i = 0; i < 2600; ++i) points.emplace_back(narrow(rng), narrow(rng), 2 + thin(rng));  // beams
  CoarseConfig paper;
  const PlaneFit beams = fitGroundPlane(points, paper);
  ASSERT_TRUE(beams.found);
  EXPECT_NEAR(std::fabs(beams.plane[3]), 2.0f, 0.2f);  // the paper's score picks the denser layer
  CoarseConfig improved;
  improved.areaWeighted = true;
  improved.oneSidedScore = true;
  improved.scoreDistance = 0.2;
  const PlaneFit ground = fitGroundPlane(points, improved, (2 * M_PI / 512) * (45.0 / 127 * M_PI / 180));
  ASSERT_TRUE(ground.found);
  EXPECT_NEAR(std::fabs(ground.plane[3]), 0.0f, 0.1f);
  EXPECT_GT(std::fabs(ground.plane.z()), 0.99f);
}

TEST(GroundPlane, AdaptiveBandFollowsGroundRoughness) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> wide(-15, 15);
  for (float sigma : {0.01f, 0.1f}) {
    std::normal_distribution<float> rough(0, sigma);
    std::vector<Eigen::Vector3f> points;
    for (int i = 0; i < 5000; ++i) points.emplace_back(wide(rng), wide(rng), rough(rng));
    CoarseConfig config;
    config.adaptiveBand = true;
    const float band = nearGroundBand(points, {0, 0, 1, 0}, config);
    EXPECT_NEAR(band, std::clamp(4 * sigma, 0.05f, 0.5f), 0.2f * 4 * sigma) << sigma;
  }
  CoarseConfig paper;
  EXPECT_FLOAT_EQ(nearGroundBand({}, {0, 0, 1, 0}, paper), 0.5f);
}
