// ExactKnn answers what a kd-tree over the subset answers (pcl::KdTreeFLANN, exact search):
// the same k nearest, nearest first, on an organized scan, the same scan as a dense cloud
// projected onto its grid, and points that are no scan at all.
#include <algorithm>
#include <random>

#include <gtest/gtest.h>
#include <pcl/kdtree/kdtree_flann.h>

#include "SyntheticClouds.hpp"
#include "trellis/segmenter/fast/ExactKnn.hpp"

using namespace trellis::segmenter;

namespace {

// Every subset point's k nearest from ExactKnn against FLANN's: position by position the same
// distance (ids may differ only between points at one distance). Returns the share of lists
// with identical ids.
double compareWithKdTree(const trellis::LabelledCloud& cloud, const std::vector<int>& subset, int k,
                         bool isScan = true) {
  const ScanGrid grid = scanGridOf(cloud, ObjectConfig{});
  ExactKnn knn;
  knn.index(cloud.points, grid, subset);
  EXPECT_EQ(knn.order().size(), subset.size());
  // In a lidar scan every point's azimuth is close to its column's: none needs the slow path.
  if (isScan) {
    EXPECT_EQ(knn.strays(), 0u);
  }

  auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i : subset) {
    const Eigen::Vector3f& p = cloud.points[static_cast<std::size_t>(i)];
    xyz->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(xyz);
  std::vector<int> local(cloud.points.size(), -1);
  for (std::size_t m = 0; m < subset.size(); ++m) local[static_cast<std::size_t>(subset[m])] = static_cast<int>(m);

  std::vector<int> ours(static_cast<std::size_t>(k));
  std::vector<int> theirs;
  std::vector<float> d2;
  std::size_t identical = 0, wrong = 0;
  const auto dist2 = [&](int a, int b) {
    return (cloud.points[static_cast<std::size_t>(a)] - cloud.points[static_cast<std::size_t>(b)]).squaredNorm();
  };
  for (int i : knn.order()) {
    const int n = knn.nearest(i, k, ours.data());
    const int expected = tree.nearestKSearch(local[static_cast<std::size_t>(i)], k, theirs, d2);
    EXPECT_EQ(n, expected);
    if (n != expected) return 0;
    bool same = true, close = true;
    for (int m = 0; m < n; ++m) {
      const int j = subset[static_cast<std::size_t>(theirs[static_cast<std::size_t>(m)])];
      same = same && ours[static_cast<std::size_t>(m)] == j;
      close = close && std::fabs(dist2(i, ours[static_cast<std::size_t>(m)]) - dist2(i, j)) <= 1e-6f * (1 + dist2(i, j));
    }
    EXPECT_EQ(ours[0], i);
    identical += same;
    if (!close && ++wrong <= 5) ADD_FAILURE() << "point " << i << ": not the " << k << " nearest";
  }
  EXPECT_EQ(wrong, 0u);
  return static_cast<double>(identical) / static_cast<double>(subset.size());
}

std::vector<int> returnsOf(const trellis::LabelledCloud& cloud) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < cloud.points.size(); ++i)
    if (cloud.hasReturn(i)) ids.push_back(static_cast<int>(i));
  return ids;
}

// The fine stage's subset: the returns within 0.5 m of the ground (z = -1.8).
std::vector<int> nearGround(const trellis::LabelledCloud& cloud) {
  std::vector<int> ids;
  for (int i : returnsOf(cloud))
    if (std::fabs(cloud.points[static_cast<std::size_t>(i)].z() + 1.8f) <= 0.5f) ids.push_back(i);
  return ids;
}

// A sparse subset (every third return at random): neighbours lie many pixels away.
std::vector<int> sparse(const std::vector<int>& ids, unsigned seed) {
  std::mt19937 rng(seed);
  std::vector<int> out;
  for (int i : ids)
    if (rng() % 3 == 0) out.push_back(i);
  return out;
}

// The scan's returns as a dense cloud in shuffled order.
trellis::LabelledCloud shuffledDense(const trellis::LabelledCloud& scan, unsigned seed) {
  std::vector<Eigen::Vector3f> points;
  for (int i : returnsOf(scan)) points.push_back(scan.points[static_cast<std::size_t>(i)]);
  std::mt19937 rng(seed);
  std::shuffle(points.begin(), points.end(), rng);
  return trellis::test::denseCloud(points);
}

}  // namespace

TEST(ExactKnn, OrganizedScanMatchesKdTree) {
  const trellis::LabelledCloud scan = trellis::test::scanBarsAndCrowns();
  // Equal distances are rare in a noisy scan, so nearly every list is the same id for id.
  EXPECT_GT(compareWithKdTree(scan, nearGround(scan), 30), 0.999);
  EXPECT_GT(compareWithKdTree(scan, returnsOf(scan), 30), 0.999);
  EXPECT_GT(compareWithKdTree(scan, sparse(returnsOf(scan), 3), 10), 0.999);
}

TEST(ExactKnn, ProjectedDenseCloudMatchesKdTree) {
  const trellis::LabelledCloud dense = shuffledDense(trellis::test::scanBarsAndCrowns(), 5);
  std::vector<int> all(dense.points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  EXPECT_GT(compareWithKdTree(dense, all, 30), 0.999);
  EXPECT_GT(compareWithKdTree(dense, sparse(all, 4), 30), 0.999);
}

// Points that are no lidar scan (a cube around the grid's origin, some on its axis): the grid
// only makes the search fast, it stays exact.
TEST(ExactKnn, ExactOnPointsThatAreNoScan) {
  std::mt19937 rng(9);
  std::uniform_real_distribution<float> u(-2.0f, 2.0f);
  std::vector<Eigen::Vector3f> points;
  for (int m = 0; m < 3000; ++m) points.emplace_back(u(rng), u(rng), u(rng));
  for (int m = 0; m < 20; ++m) points.emplace_back(0.0f, 0.0f, u(rng));  // on the axis: no azimuth
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  std::vector<int> all(points.size());
  for (std::size_t i = 0; i < all.size(); ++i) all[i] = static_cast<int>(i);
  compareWithKdTree(cloud, all, 30, false);
  compareWithKdTree(cloud, sparse(all, 2), 5, false);
}

// Queries with different k, in an order that skips around, on one index: every answer comes from
// a cache or a search that must hold that query's own k nearest.
TEST(ExactKnn, MixedKOnOneIndex) {
  const trellis::LabelledCloud scan = trellis::test::scanBarsOnGround();
  const std::vector<int> subset = returnsOf(scan);
  const ScanGrid grid = scanGridOf(scan, ObjectConfig{});
  ExactKnn knn;
  knn.index(scan.points, grid, subset);
  auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (int i : subset) {
    const Eigen::Vector3f& p = scan.points[static_cast<std::size_t>(i)];
    xyz->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  }
  pcl::KdTreeFLANN<pcl::PointXYZ> tree;
  tree.setInputCloud(xyz);
  std::vector<int> ours(40), theirs;
  std::vector<float> d2;
  int wrong = 0;
  for (std::size_t m = 0; m < knn.order().size(); m += 7) {
    const int i = knn.order()[m];
    const int k = m % 2 ? 40 : 3;
    const int n = knn.nearest(i, k, ours.data());
    const auto local = static_cast<int>(std::lower_bound(subset.begin(), subset.end(), i) - subset.begin());
    tree.nearestKSearch(local, k, theirs, d2);
    const Eigen::Vector3f& p = scan.points[static_cast<std::size_t>(i)];
    wrong += n != k || std::fabs((scan.points[static_cast<std::size_t>(ours[static_cast<std::size_t>(k - 1)])] - p).squaredNorm() -
                                 d2[static_cast<std::size_t>(k - 1)]) > 1e-6f * (1 + d2[static_cast<std::size_t>(k - 1)]);
  }
  EXPECT_EQ(wrong, 0);
}

TEST(ExactKnn, SubsetSmallerThanK) {
  const trellis::LabelledCloud cloud =
      trellis::test::denseCloud({{1, 0, 0}, {1.1f, 0, 0}, {1.3f, 0.1f, 0}, {5, 5, 1}});
  const ScanGrid grid = scanGridOf(cloud, ObjectConfig{});
  ExactKnn knn;
  knn.index(cloud.points, grid, {0, 1, 3});
  int out[10];
  ASSERT_EQ(knn.nearest(1, 10, out), 3);
  EXPECT_EQ(out[0], 1);
  EXPECT_EQ(out[1], 0);
  EXPECT_EQ(out[2], 3);
}
