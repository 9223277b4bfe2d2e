// The range image's radius count (the density filter's) sees every point within the radius, on an
// organized scan and on the same scan as a dense cloud, where points share projected pixels.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>

#include "SyntheticClouds.hpp"
#include "trellis/segmenter/fast/NeighbourSearch.hpp"

using namespace trellis::segmenter;

namespace {

// Points of `cloud` whose count of other points within `radius`, capped at `enough`, differs
// from a kd-tree's; only where the ball fits the count's window (fast.radius_window_deg), with a
// decimetre to spare for the beams' origin.
int wrongCounts(const trellis::LabelledCloud& cloud, float radius, int enough) {
  const ScanGrid grid = scanGridOf(cloud, ObjectConfig{});
  const FastConfig window;
  auto search = makeRangeImageNeighbours(cloud, grid, window);
  const auto nearest = static_cast<float>((radius + 0.1) / std::sin(window.radiusHalfDeg * M_PI / 180.0));
  std::vector<std::uint8_t> mask(cloud.points.size(), 0);
  auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  std::vector<int> ids;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.hasReturn(i)) continue;
    mask[i] = 1;
    ids.push_back(static_cast<int>(i));
    xyz->push_back(pcl::PointXYZ(cloud.points[i].x(), cloud.points[i].y(), cloud.points[i].z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(xyz);
  std::vector<int> found;
  std::vector<float> d2;
  int wrong = 0;
  for (std::size_t m = 0; m < ids.size(); ++m) {
    const int i = ids[m];
    if (cloud.points[static_cast<std::size_t>(i)].norm() < nearest) continue;
    const int expected = std::min(enough, tree.radiusSearch(static_cast<int>(m), radius, found, d2) - 1);
    wrong += std::min(enough, search->countWithin(i, mask.data(), radius, enough)) != expected;
  }
  return wrong;
}

}  // namespace

TEST(RangeImageNeighbours, CountsEveryPointWithinTheRadius) {
  const trellis::LabelledCloud scan = trellis::test::scanBarsAndCrowns();
  EXPECT_EQ(wrongCounts(scan, 0.1f, 5), 0);
  EXPECT_EQ(wrongCounts(scan, 0.3f, 1000), 0);

  std::vector<Eigen::Vector3f> points;
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (scan.hasReturn(i)) points.push_back(scan.points[i]);
  std::shuffle(points.begin(), points.end(), std::mt19937(2));
  const trellis::LabelledCloud dense = trellis::test::denseCloud(points);
  EXPECT_EQ(wrongCounts(dense, 0.1f, 5), 0);
  EXPECT_EQ(wrongCounts(dense, 0.3f, 1000), 0);
}
