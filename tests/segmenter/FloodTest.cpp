// The improved ground flood: terrain that rises out of the near-ground band is taken back as
// ground, a bar standing on the same ground is not (its foot is a 90 deg crease).
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "Backends.hpp"

using namespace trellis::segmenter;

namespace {
// Flat ground for x < 5, then a hill z = 0.02 (x - 5)^2 (1.0 m up at x = 12, 16 deg slope); a
// 0.2 m square bar, 3 m tall, standing at x = 2. Returns the number of ground points first.
std::vector<Eigen::Vector3f> hillAndBar(std::size_t& groundCount) {
  std::vector<Eigen::Vector3f> points;
  for (int a = 0; a < 240; ++a)
    for (int b = 0; b < 60; ++b) {
      const float x = 0.05f * static_cast<float>(a), y = 0.05f * static_cast<float>(b);
      if (std::fabs(x - 2) <= 0.1f && std::fabs(y - 1.5f) <= 0.1f) continue;  // under the bar
      points.emplace_back(x, y, x > 5 ? 0.02f * (x - 5) * (x - 5) : 0.0f);
    }
  groundCount = points.size();
  for (int f = 0; f < 4; ++f)
    for (int a = 0; a <= 10; ++a)
      for (int h = 1; h <= 150; ++h) {
        const float across = 0.02f * static_cast<float>(a) - 0.1f, side = f % 2 ? 0.1f : -0.1f;
        const float z = 0.02f * static_cast<float>(h);
        points.push_back(f < 2 ? Eigen::Vector3f(2 + side, 1.5f + across, z)
                               : Eigen::Vector3f(2 + across, 1.5f + side, z));
      }
  return points;
}
}  // namespace

class Flood : public ::testing::TestWithParam<Implementation> {};

TEST_P(Flood, TakesBackRisingTerrainKeepsBar) {
  std::size_t groundCount = 0;
  const auto points = hillAndBar(groundCount);
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  const Eigen::Vector4f plane(0, 0, 1, 0);  // z = 0, band 0.5 m
  SegmenterConfig config;
  config.flood.enabled = true;

  PointSets sets;
  sets.reset(cloud);
  std::vector<int> candidates;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const bool near = points[i].z() <= 0.5f;
    if (near) sets.nearIds.push_back(static_cast<int>(i));
    else candidates.push_back(static_cast<int>(i));
    sets.nearGround[i] = near;
    sets.structure[i] = !near;
  }
  const auto hillCandidates = std::count_if(candidates.begin(), candidates.end(),
                                            [&](int i) { return static_cast<std::size_t>(i) < groundCount; });
  ASSERT_GT(hillCandidates, 1000);  // the hill really leaves the band
  trellis::test::withBackend(GetParam(), cloud, config, sets, [&](auto& backend) {
    pipeline::floodStage(cloud, config.flood, plane, 0.5f, backend, sets);
  });
  std::size_t hillKept = 0, barKept = 0, barCandidates = 0;
  for (int i : candidates) {
    const bool bar = static_cast<std::size_t>(i) >= groundCount;
    barCandidates += bar;
    (bar ? barKept : hillKept) += sets.structure[static_cast<std::size_t>(i)];
  }
  EXPECT_LT(hillKept, 0.02 * static_cast<double>(hillCandidates));
  EXPECT_GT(barKept, 0.98 * static_cast<double>(barCandidates));
}

INSTANTIATE_TEST_SUITE_P(Backends, Flood, trellis::test::kImplementations, trellis::test::implementationLabel);

namespace {
// Flat ground z = 0 (5 mm noise, 0.05 m grid) with a 0.04 m tube lying on it along y at x = 3
// (centre 0.022 m up), seen as a scan sees it: a pixel or two across, here two points at 60 and
// 120 deg on its upper side every 0.05 m. Returns the number of ground points first.
std::vector<Eigen::Vector3f> tubeOnGround(std::size_t& groundCount) {
  std::mt19937 rng(4);
  std::normal_distribution<float> noise(0, 0.005f);
  std::vector<Eigen::Vector3f> points;
  for (int a = 0; a < 120; ++a)
    for (int b = 0; b < 60; ++b) {
      const float x = 0.05f * static_cast<float>(a), y = 0.05f * static_cast<float>(b);
      if (std::fabs(x - 3) <= 0.02f) continue;  // under the tube
      points.emplace_back(x, y, noise(rng));
    }
  groundCount = points.size();
  for (int b = 0; b < 60; ++b)
    for (int s = 1; s <= 2; ++s) {
      const float angle = static_cast<float>(M_PI) * static_cast<float>(s) / 3.0f;
      points.emplace_back(3 + 0.02f * std::cos(angle), 0.05f * static_cast<float>(b), 0.022f + 0.02f * std::sin(angle));
    }
  return points;
}
}  // namespace

// The ground's normal is all around a tube lying on it, so a flood by normals takes it as ground;
// on_surface asks whether it lies on its neighbour's surface, and it stands off it.
TEST_P(Flood, OnSurfaceKeepsTubeLyingOnGround) {
  std::size_t groundCount = 0;
  const auto points = tubeOnGround(groundCount);
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  const Eigen::Vector4f plane(0, 0, 1, 0);
  const float band = 0.015f;
  for (bool onSurface : {false, true}) {
    SegmenterConfig config;
    config.flood.enabled = true;
    config.flood.onSurface = onSurface;
    PointSets sets;
    sets.reset(cloud);
    std::size_t tubeCandidates = 0;
    for (std::size_t i = 0; i < points.size(); ++i) {
      const bool near = std::fabs(points[i].z()) <= band;
      if (near) sets.nearIds.push_back(static_cast<int>(i));
      sets.nearGround[i] = near;
      sets.structure[i] = !near;
      tubeCandidates += !near && i >= groundCount;
    }
    ASSERT_GT(tubeCandidates, 100u);  // the tube leaves the band
    trellis::test::withBackend(GetParam(), cloud, config, sets, [&](auto& backend) {
      pipeline::floodStage(cloud, config.flood, plane, band, backend, sets);
    });
    std::size_t tubeKept = 0;
    for (std::size_t i = groundCount; i < points.size(); ++i) tubeKept += sets.structure[i];
    if (onSurface) EXPECT_GT(tubeKept, 0.95 * static_cast<double>(tubeCandidates));
    else EXPECT_LT(tubeKept, 0.5 * static_cast<double>(tubeCandidates));  // the cause
  }
}

// Terrain seen through a lattice: strips of a sloped ground the flood did not reach (candidates)
// between strips it did. On the ground's surface, they are ground; a 0.16 m bar lying across them
// stands off it and is not.
TEST(GroundSurface, TakesUnreachedTerrainNotBarOnIt) {
  std::mt19937 rng(6);
  std::normal_distribution<float> noise(0, 0.003f);
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint8_t> structure, isBar;
  for (int a = 0; a < 200; ++a)
    for (int b = 0; b < 80; ++b) {
      const float x = 0.05f * static_cast<float>(a), y = 0.05f * static_cast<float>(b);
      const bool bar = std::fabs(y - 2) <= 0.08f && x > 3 && x < 7;
      points.emplace_back(x, y, 0.05f * x + (bar ? 0.16f : 0.0f) + noise(rng));
      // unreached: 0.5 m strips in x every metre, and the bar
      structure.push_back(bar || static_cast<int>(std::floor(x / 0.5f)) % 2 == 1);
      isBar.push_back(bar);
    }
  std::vector<int> valid(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) valid[i] = static_cast<int>(i);
  struct Up {
    Eigen::Vector3f up = Eigen::Vector3f(-0.05f, 0, 1).normalized();
    const Eigen::Vector3f& operator()(int) const { return up; }
  } normals;
  const std::vector<int> taken =
      groundSurface(points, valid, Eigen::Vector4f(0, 0, 1, 0), 0.015f, 1.0, 4.0, 45.0, structure, normals);
  std::size_t terrain = 0, terrainTaken = 0, barTaken = 0;
  for (std::size_t i = 0; i < points.size(); ++i) terrain += structure[i] && !isBar[i];
  for (int i : taken) (isBar[static_cast<std::size_t>(i)] ? barTaken : terrainTaken) += 1;
  EXPECT_GT(terrainTaken, 0.97 * static_cast<double>(terrain));
  EXPECT_EQ(barTaken, 0u);
}
