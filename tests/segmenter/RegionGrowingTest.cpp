// Region growing (PCL semantics) separates two planes meeting at 90 degrees, in our own
// implementation and in pcl::RegionGrowing alike.
#include <map>

#include <gtest/gtest.h>
#include <pcl/features/normal_3d.h>
#include <pcl/search/kdtree.h>
#include <pcl/segmentation/region_growing.h>

#include "SyntheticClouds.hpp"
#include "segmenter/fast/FastStages.hpp"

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

TEST(RegionGrowing, SeparatesPlanesAtRightAngle) {
  std::size_t floorCount = 0;
  const auto points = floorAndWall(floorCount);
  const trellis::LabelledCloud cloud = trellis::test::denseCloud(points);
  const FineConfig config;
  fast::Workspace w;
  fast::initWorkspace(cloud, w);
  w.nearGround = w.valid;
  w.nearIds = w.validIds;
  auto search = makeKdTreeNeighbours(cloud);
  fast::normalsStage(cloud, config, false, *search, w);
  std::vector<int> labels, sizes;
  fast::regionGrowingStage(config, w, labels, sizes);
  expectSeparated(labels, floorCount);

  // pcl::RegionGrowing on the same points, as the reference runs it.
  auto xyz = std::make_shared<pcl::PointCloud<pcl::PointXYZ>>();
  for (const auto& p : points) xyz->push_back(pcl::PointXYZ(p.x(), p.y(), p.z()));
  auto normals = std::make_shared<pcl::PointCloud<pcl::Normal>>();
  pcl::NormalEstimation<pcl::PointXYZ, pcl::Normal> ne;
  ne.setSearchMethod(std::make_shared<pcl::search::KdTree<pcl::PointXYZ>>());
  ne.setKSearch(config.normalsK);
  ne.setInputCloud(xyz);
  ne.compute(*normals);
  pcl::RegionGrowing<pcl::PointXYZ, pcl::Normal> rg;
  rg.setNumberOfNeighbours(static_cast<unsigned int>(config.neighbours));
  rg.setSmoothnessThreshold(static_cast<float>(config.smoothnessDeg * M_PI / 180));
  rg.setCurvatureThreshold(static_cast<float>(config.curvatureThreshold));
  rg.setMinClusterSize(1);
  rg.setInputCloud(xyz);
  rg.setInputNormals(normals);
  std::vector<pcl::PointIndices> clusters;
  rg.extract(clusters);
  std::vector<int> pclLabels(points.size(), -1);
  for (std::size_t c = 0; c < clusters.size(); ++c)
    for (int i : clusters[c].indices) pclLabels[static_cast<std::size_t>(i)] = static_cast<int>(c);
  expectSeparated(pclLabels, floorCount);
}
