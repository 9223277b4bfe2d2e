// The prediction folder (io/PredictionFolder.hpp): prediction PCDs, timings.csv and segment.yaml,
// each written and read back as the expected struct; files no reader may crash on.
#include <cmath>
#include <fstream>
#include <limits>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "TempFolder.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/PredictionFolder.hpp"

using namespace trellis;
namespace fs = std::filesystem;

namespace {

void expectErrorNaming(const std::function<void()>& read, const std::string& needle) {
  try {
    read();
    ADD_FAILURE() << "expected an error naming " << needle;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

}  // namespace

TEST(PredictionFolder, PredictionCloudRoundTrips) {
  const fs::path dir = test::uniqueTempFolder("prediction-cloud");
  LabelledCloud cloud;
  cloud.width = 3;
  cloud.height = 2;
  const float nan = std::numeric_limits<float>::quiet_NaN();
  cloud.points = {{1, 2, 3}, {nan, nan, nan}, {4, 5, 6}, {7, 8, 9}, {-1, -2, -3}, {0, 0, 1}};
  const std::vector<std::uint8_t> labels = {1, 1, 0, 1, 0, 1};  // the no-return point is written 0
  const std::string path = (dir / "000000.pcd").string();
  writePredictionCloud(path, cloud, labels);

  const PredictedLabels read = readPredictionCloud(path);
  EXPECT_EQ(read.width, 3u);
  EXPECT_EQ(read.height, 2u);
  EXPECT_EQ(read.structure, (std::vector<std::uint32_t>{1, 0, 0, 1, 0, 1}));
  // And any PCD tool sees x y z label in the input's order and shape.
  pcl::PointCloud<pcl::PointXYZL> pcl;
  ASSERT_EQ(pcl::io::loadPCDFile(path, pcl), 0);
  EXPECT_EQ(pcl.width, 3u);
  EXPECT_EQ(pcl.height, 2u);
  EXPECT_EQ(pcl[4].z, -3.f);
  EXPECT_TRUE(std::isnan(pcl[1].x));
  EXPECT_THROW(writePredictionCloud(path, cloud, {1, 0}), Error);
}

TEST(PredictionFolder, ReaderRejectsWhatIsNoPredictionWithoutCrashing) {
  const fs::path dir = test::uniqueTempFolder("prediction-bad");
  std::ofstream(dir / "garbage.pcd") << "not a point cloud\n\x01\x02\x03";
  expectErrorNaming([&] { readPredictionCloud((dir / "garbage.pcd").string()); }, "garbage.pcd: not a readable PCD");
  // A header promising more points than the file holds: PCL's own reader would read past the end.
  std::ofstream(dir / "short.pcd") << "VERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\nTYPE F F F U\nCOUNT 1 1 1 1\n"
                                      "WIDTH 1000\nHEIGHT 1\nPOINTS 1000\nDATA binary\n0123456789abcdef";
  expectErrorNaming([&] { readPredictionCloud((dir / "short.pcd").string()); }, "short.pcd: not a readable PCD");
  expectErrorNaming([&] { readPredictionCloud((dir / "absent.pcd").string()); }, "absent.pcd");

  pcl::PointCloud<pcl::PointXYZ> unlabelled;
  unlabelled.push_back({1, 2, 3});
  pcl::io::savePCDFileBinary((dir / "xyz.pcd").string(), unlabelled);
  expectErrorNaming([&] { readPredictionCloud((dir / "xyz.pcd").string()); }, "no `label` field");
  pcl::PointCloud<pcl::PointXYZL> truth;
  truth.push_back({1, 2, 3, 2});
  pcl::io::savePCDFileBinary((dir / "truth.pcd").string(), truth);
  expectErrorNaming([&] { readPredictionCloud((dir / "truth.pcd").string()); }, "has label 2; ");
}

TEST(PredictionFolder, TimingsRoundTrip) {
  const fs::path dir = test::uniqueTempFolder("prediction-timings");
  const std::vector<CloudTimes> written = {{"000000", {{"voxel", 1.5}, {"normals", 20.25}}, 30.125},
                                           {"000001", {{"voxel", 2.0}, {"density", 0.0625}}, 12.0}};
  writeTimingsCsv(dir, written);
  EXPECT_EQ(readWholeFile((dir / kTimingsFile).string()),
            "cloud,stage,ms\n000000,voxel,1.5000\n000000,normals,20.2500\n000000,total,30.1250\n"
            "000001,voxel,2.0000\n000001,density,0.0625\n000001,total,12.0000\n");
  Timings expected;
  expected.byCloud["000000"] = {{"voxel", 1.5}, {"normals", 20.25}, {"total", 30.125}};
  expected.byCloud["000001"] = {{"voxel", 2.0}, {"density", 0.0625}, {"total", 12.0}};
  expected.stages = {"voxel", "normals", "density"};
  const Timings read = readTimingsCsv((dir / kTimingsFile).string());
  EXPECT_EQ(read.byCloud, expected.byCloud);
  EXPECT_EQ(read.stages, expected.stages);
  // What a run computes before writing equals what is computed from the file.
  EXPECT_EQ(asWrittenInTimings(1.23456789), 1.2346);
  EXPECT_EQ(asWrittenInTimings(asWrittenInTimings(7.00005)), asWrittenInTimings(7.00005));
}

TEST(PredictionFolder, SegmentYamlRoundTrips) {
  const fs::path dir = test::uniqueTempFolder("prediction-segment-yaml");
  const std::string config = "name: improved\nimplementation: reference\ncoarse:\n  enabled: true\n";
  writeSegmentYaml(dir, config);
  const SegmentYaml read = readSegmentYaml((dir / kSegmentYamlFile).string());
  EXPECT_EQ(read.name, "improved");
  EXPECT_EQ(read.implementation, "reference");
  EXPECT_EQ(read.text, "# Resolved segmenter config of this run (trellis segment).\n" + config);
  std::ofstream(dir / "bad.yaml") << "name: [unclosed\n";
  expectErrorNaming([&] { readSegmentYaml((dir / "bad.yaml").string()); }, "bad.yaml:");
}
