// The improved shape test: a ball of scattered points (a crown) goes, a lattice of flat-faced
// bars (edges and corners included) stays, in both implementations' stage functions.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "segmenter/fast/FastStages.hpp"
#include "segmenter/reference/ReferenceStages.hpp"

using namespace trellis::segmenter;

TEST(Shape, DropsScatteredCrownKeepsBars) {
  std::mt19937 rng(13);
  std::uniform_real_distribution<float> u(-1, 1), face(0, 1);
  std::vector<Eigen::Vector3f> points;
  // Two 0.2 m box bars, surface samples on all four faces: 4 x 600 points each.
  for (int bar = 0; bar < 2; ++bar)
    for (int f = 0; f < 4; ++f)
      for (int i = 0; i < 600; ++i) {
        const float along = 3 * face(rng), across = 0.2f * face(rng) - 0.1f;
        const float side = (f % 2 ? 0.1f : -0.1f);
        Eigen::Vector3f p = f < 2 ? Eigen::Vector3f(side, across, along) : Eigen::Vector3f(across, side, along);
        if (bar == 1) p = Eigen::Vector3f(p.z() - 1.5f, p.y() + 2.0f, p.x() + 3.0f);  // a beam along x
        points.push_back(p);
      }
  const std::size_t barPoints = points.size();
  while (points.size() < barPoints + 1500) {  // a 1.5 m crown, 8 m away
    const Eigen::Vector3f p(u(rng), u(rng), u(rng));
    if (p.norm() <= 1) points.push_back(p * 1.5f + Eigen::Vector3f(8, 0, 4));
  }
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  ShapeConfig config;
  config.enabled = true;
  config.maxScatter = 0.3;

  fast::Workspace w;
  fast::initWorkspace(cloud, w);
  w.structure = w.valid;
  auto search = makeKdTreeNeighbours(cloud);
  fast::shapeStage(cloud, config, *search, w);
  std::size_t barsKept = 0, crownKept = 0;
  for (std::size_t i = 0; i < points.size(); ++i) (i < barPoints ? barsKept : crownKept) += w.structure[i];
  EXPECT_GT(barsKept, 0.95 * static_cast<double>(barPoints));
  EXPECT_LT(crownKept, 0.05 * 1500);

  reference::XyzCloud xyz;
  std::vector<int> all;
  for (const auto& p : points) {
    all.push_back(static_cast<int>(xyz.size()));
    xyz.push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  const std::vector<int> kept = reference::shapeStage(xyz, all, config);
  const auto bars = std::count_if(kept.begin(), kept.end(), [&](int i) { return static_cast<std::size_t>(i) < barPoints; });
  EXPECT_GT(static_cast<double>(bars), 0.95 * static_cast<double>(barPoints));
  EXPECT_LT(static_cast<double>(kept.size()) - static_cast<double>(bars), 0.05 * 1500);
}
