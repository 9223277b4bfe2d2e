// Density filter (radius outlier removal): isolated points go, dense ones stay — fixed radius in
// both implementations, and the range-adaptive radius keeping a sparse far patch.
#include <random>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "Backends.hpp"

using namespace trellis::segmenter;

namespace {
// A dense 0.3 m patch (400 points) and 30 points on a 1 m lattice far from it and each other.
std::vector<Eigen::Vector3f> patchAndStrays() {
  std::mt19937 rng(11);
  std::uniform_real_distribution<float> u(0, 0.3f);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < 400; ++i) points.emplace_back(2 + u(rng), u(rng), 1 + u(rng));
  for (int i = 0; i < 30; ++i) points.emplace_back(-5.0f + static_cast<float>(i % 6), static_cast<float>(i / 6) + 3, 2);
  return points;
}
}  // namespace

// The filter's verdicts on every point, as the pipeline applies them.
std::vector<std::uint8_t> filtered(Implementation implementation, const trellis::LabelledCloud& cloud,
                                   const DensityConfig& density, int columns) {
  SegmenterConfig config;
  config.density = density;
  PointSets sets;
  sets.reset(cloud);
  sets.structure = sets.valid;
  trellis::test::withBackend(implementation, cloud, config, sets, [&](auto& backend) {
    for (int i : backend.densityRejects(sets, density, columns)) sets.structure[static_cast<std::size_t>(i)] = 0;
  });
  return sets.structure;
}

class Density : public ::testing::TestWithParam<Implementation> {};

TEST_P(Density, DropsIsolatedKeepsDense) {
  const auto points = patchAndStrays();
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  const std::vector<std::uint8_t> kept = filtered(GetParam(), cloud, DensityConfig{}, 512);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(kept[i], i < 400 ? 1 : 0) << i;
}

TEST_P(Density, RangeAdaptiveRadiusKeepsSparseFarSurface) {
  // A wall at 20 m sampled at the OS1's 512-column spacing (0.25 m): isolated at r = 0.1 m.
  std::vector<Eigen::Vector3f> points;
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b) points.emplace_back(20.0f, 0.25f * static_cast<float>(a), 0.12f * static_cast<float>(b));
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  for (bool adaptive : {false, true}) {
    DensityConfig config;
    config.rangeAdaptive = adaptive;
    int kept = 0;
    for (auto s : filtered(GetParam(), cloud, config, 512)) kept += s;
    if (adaptive) {
      EXPECT_GT(kept, 90);
    } else {
      EXPECT_EQ(kept, 0);
    }
  }
}

INSTANTIATE_TEST_SUITE_P(Backends, Density, trellis::test::kImplementations, trellis::test::implementationLabel);
