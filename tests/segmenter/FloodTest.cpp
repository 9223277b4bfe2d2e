// The improved ground flood: terrain that rises out of the near-ground band is taken back as
// ground, a bar standing on the same ground is not (its foot is a 90 deg crease).
#include <algorithm>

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
