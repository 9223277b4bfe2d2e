// The paper's PCA cluster test on a bar-shaped vs a plane-shaped cluster.
#include <numeric>
#include <random>

#include <gtest/gtest.h>

#include "trellis/segmenter/ClusterShape.hpp"

using namespace trellis::segmenter;

namespace {
std::vector<Eigen::Vector3f> uniformBox(const Eigen::Vector3f& size, int count) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(0, 1);
  std::vector<Eigen::Vector3f> points;
  for (int i = 0; i < count; ++i)
    points.push_back(Eigen::Vector3f(u(rng), u(rng), u(rng)).cwiseProduct(size));
  return points;
}
std::vector<int> all(std::size_t n) {
  std::vector<int> ids(n);
  std::iota(ids.begin(), ids.end(), 0);
  return ids;
}
}  // namespace

TEST(ClusterTest, BarIsElongatedPlaneIsNot) {
  const auto bar = uniformBox({0.2f, 0.2f, 0.45f}, 800);  // a bar piece inside the ground band
  const auto plane = uniformBox({1.2f, 1.0f, 0.01f}, 800);
  const ClusterShape barShape = clusterShape(bar, all(bar.size()).data(), bar.size());
  const ClusterShape planeShape = clusterShape(plane, all(plane.size()).data(), plane.size());
  EXPECT_LT(barShape.ratio(), 0.4);
  EXPECT_GT(planeShape.ratio(), 0.4);
  EXPECT_NEAR(barShape.module(), 0.45, 0.05);
  EXPECT_GT(planeShape.module(), 1.1);
  EXPECT_LE(barShape.lambda[0], barShape.lambda[1]);
  EXPECT_LE(barShape.lambda[1], barShape.lambda[2]);

  FineConfig config;
  for (ClusterTest test : {ClusterTest::kRatio, ClusterTest::kModule, ClusterTest::kHybrid}) {
    config.test = test;
    EXPECT_TRUE(passesClusterTest(barShape, config)) << clusterTestName(test);
    EXPECT_FALSE(passesClusterTest(planeShape, config)) << clusterTestName(test);
  }
  // Module alone rejects a long bar; ratio alone keeps it.
  const auto longBar = uniformBox({0.2f, 0.2f, 3.0f}, 800);
  const ClusterShape longShape = clusterShape(longBar, all(longBar.size()).data(), longBar.size());
  config.test = ClusterTest::kRatio;
  EXPECT_TRUE(passesClusterTest(longShape, config));
  config.test = ClusterTest::kModule;
  EXPECT_FALSE(passesClusterTest(longShape, config));
}
