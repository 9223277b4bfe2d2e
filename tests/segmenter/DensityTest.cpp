// Density filter (radius outlier removal): isolated points go, dense ones stay — fixed radius in
// both implementations, and the range-adaptive radius keeping a sparse far patch.
#include <random>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "segmenter/fast/FastStages.hpp"
#include "segmenter/reference/ReferenceStages.hpp"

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

TEST(Density, DropsIsolatedKeepsDense) {
  const auto points = patchAndStrays();
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  DensityConfig config;

  fast::Workspace w;
  fast::initWorkspace(cloud, w);
  w.structure = w.valid;
  auto search = makeKdTreeNeighbours(cloud);
  fast::densityStage(cloud, config, *search, w);
  for (std::size_t i = 0; i < points.size(); ++i) EXPECT_EQ(w.structure[i], i < 400 ? 1 : 0) << i;

  reference::XyzCloud xyz;
  std::vector<int> all;
  for (const auto& p : points) {
    all.push_back(static_cast<int>(xyz.size()));
    xyz.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  const std::vector<int> kept = reference::densityStage(xyz, all, config, 512);
  EXPECT_EQ(kept.size(), 400u);
  for (int i : kept) EXPECT_LT(i, 400);
}

TEST(Density, RangeAdaptiveRadiusKeepsSparseFarSurface) {
  // A wall at 20 m sampled at the OS1's 512-column spacing (0.25 m): isolated at r = 0.1 m.
  std::vector<Eigen::Vector3f> points;
  for (int a = 0; a < 10; ++a)
    for (int b = 0; b < 10; ++b) points.emplace_back(20.0f, 0.25f * static_cast<float>(a), 0.12f * static_cast<float>(b));
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  auto search = makeKdTreeNeighbours(cloud);
  for (bool adaptive : {false, true}) {
    DensityConfig config;
    config.rangeAdaptive = adaptive;
    config.columns = 512;
    fast::Workspace w;
    fast::initWorkspace(cloud, w);
    w.structure = w.valid;
    fast::densityStage(cloud, config, *search, w);
    int kept = 0;
    for (auto s : w.structure) kept += s;
    if (adaptive) {
      EXPECT_GT(kept, 90);
    } else {
      EXPECT_EQ(kept, 0);
    }
  }
}

