// Region growing (PCL semantics) separates two planes meeting at 90 degrees, in the fast
// backend's own implementation and in pcl::RegionGrowing (the reference backend) alike.
#include <map>

#include <gtest/gtest.h>

#include "Backends.hpp"
#include "SyntheticClouds.hpp"

using namespace trellis::segmenter;

namespace {
// Floor z = 0 and wall x = 0, each 1 x 1 m on a 2 cm grid; the first `floorCount` are the floor.
std::vector<Eigen::Vector3f> floorAndWall(std::size_t& floorCount) {
  std::vector<Eigen::Vector3f> points;
  for (int a = 0; a < 50; ++a)
    for (int b = 0; b < 50; ++b) points.emplace_back(0.02f * static_cast<float>(a + 1), 0.02f * static_cast<float>(b), 0.0f);
  floorCount = points.size();
  for (int a = 0; a < 50; ++a)
    for (int b = 0; b < 50; ++b) points.emplace_back(0.0f, 0.02f * static_cast<float>(b), 0.02f * static_cast<float>(a + 1));
  return points;
}

// Fraction of each plane inside its dominant cluster, and whether those clusters differ.
void expectSeparated(const std::vector<int>& labels, std::size_t floorCount) {
  std::map<int, int> floorVotes, wallVotes;
  for (std::size_t i = 0; i < labels.size(); ++i) ++(i < floorCount ? floorVotes : wallVotes)[labels[i]];
  const auto top = [](const std::map<int, int>& votes) {
    return *std::max_element(votes.begin(), votes.end(),
                             [](const auto& a, const auto& b) { return a.second < b.second; });
  };
  const auto floorTop = top(floorVotes), wallTop = top(wallVotes);
  EXPECT_NE(floorTop.first, -1);
  EXPECT_NE(floorTop.first, wallTop.first);
  EXPECT_GT(floorTop.second, 0.85 * static_cast<double>(floorCount));
  EXPECT_GT(wallTop.second, 0.85 * static_cast<double>(labels.size() - floorCount));
}
}  // namespace

class RegionGrowing : public ::testing::TestWithParam<Implementation> {};

// Each backend's normals + region growing, as the pipeline runs them on the near-ground points.
TEST_P(RegionGrowing, SeparatesPlanesAtRightAngle) {
  std::size_t floorCount = 0;
  const auto points = floorAndWall(floorCount);
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  SegmenterConfig config;
  PointSets sets;
  sets.reset(cloud);
  sets.nearGround = sets.valid;
  sets.nearIds = sets.validIds;
  config.fine.minClusterSize = 1;
  Clusters clusters;
  trellis::test::withBackend(GetParam(), cloud, config, sets, [&](auto& backend) {
    backend.normals(sets, config.fine);
    clusters = backend.regionGrowing(sets, config.fine);
  });
  std::vector<int> labels(points.size(), -1);
  for (std::size_t c = 0; c < clusters.count(); ++c)
    for (int m = clusters.start[c]; m < clusters.start[c + 1]; ++m)
      labels[static_cast<std::size_t>(clusters.members[static_cast<std::size_t>(m)])] = static_cast<int>(c);
  expectSeparated(labels, floorCount);
}

INSTANTIATE_TEST_SUITE_P(Backends, RegionGrowing, trellis::test::kImplementations, trellis::test::implementationLabel);
