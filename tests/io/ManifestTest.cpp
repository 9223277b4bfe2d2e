// manifest.jsonl records (io/Manifest.hpp): the line the writer makes reads back as the same
// record, field by field, and is JSON any reader takes (escapes, numbers, order kept).
#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/Manifest.hpp"

using namespace trellis;

namespace {

CloudRecord expectedRecord() {
  CloudRecord r;
  r.index = 42;
  r.files = {{"clouds/000042.pcd", "9f86d081884c7d659a2feaa0c55ad015a3bf4f1b2b0b822cd15d6c15b0f00a08"},
             {"labels/000042.label", "e3b0c44298fc1c149afbf4c8996fb92427ae41e4649b934ca495991b7852b855"}};
  Eigen::Matrix4d m;
  m << 0, -1, 0, 1.5, 1, 0, 0, -2.25, 0, 0, 1, 0.125, 0, 0, 0, 1;
  r.sensorPose.matrix() = m;
  r.draws = {{"objects[0].count", 20, ""}, {"trees.species", 0, "pine \"tall\"\t"}, {"sensor.z", -0.375, ""}};
  r.returns = 1000;
  r.pointsPerClass = {0, 400, 300, 0, 250, 0, 50};
  return r;
}

}  // namespace

TEST(Manifest, RecordRoundTripsEveryField) {
  const CloudRecord expected = expectedRecord();
  const std::string line = toJsonLine(expected);
  ASSERT_EQ(line.back(), '\n');
  EXPECT_EQ(std::count(line.begin(), line.end(), '\n'), 1);
  const CloudRecord read = parseRecordLine(line, "test");
  EXPECT_EQ(read.index, expected.index);
  EXPECT_EQ(read.files, expected.files);
  EXPECT_TRUE(read.sensorPose.matrix().isApprox(expected.sensorPose.matrix(), 0)) << read.sensorPose.matrix();
  EXPECT_EQ(read.draws, expected.draws);
  EXPECT_EQ(read.returns, expected.returns);
  EXPECT_EQ(read.pointsPerClass, expected.pointsPerClass);
}

TEST(Manifest, LineIsTheDocumentedJson) {
  CloudRecord r;
  r.index = 3;
  r.files = {{"clouds/000003.pcd", "ab"}};
  r.draws = {{"n", 2, ""}, {"kind", 0, "oak"}};
  r.returns = 7;
  r.pointsPerClass = {0, 1, 2, 3, 0, 0, 1};
  EXPECT_EQ(toJsonLine(r),
            "{\"index\": 3, \"files\": {\"clouds/000003.pcd\": \"ab\"}, \"sensor_pose\": [1, 0, 0, 0, 0, 1, 0, 0, "
            "0, 0, 1, 0, 0, 0, 0, 1], \"draws\": {\"n\": 2, \"kind\": \"oak\"}, \"points\": {\"returns\": 7, "
            "\"ground\": 1, \"structure\": 2, \"parallelepiped\": 3, \"tree\": 0, \"robot\": 0, \"other\": 1}}\n");
}

TEST(Manifest, BadLinesNameWhere) {
  for (const char* bad : {"not json at all {", "{\"index\": 1}", "[1, 2]", "{\"index\": 1, \"files\": {}}"}) {
    try {
      parseRecordLine(bad, "m.jsonl:7");
      ADD_FAILURE() << "expected an error for " << bad;
    } catch (const Error& e) {
      EXPECT_EQ(std::string(e.what()).rfind("m.jsonl:7: ", 0), 0u) << e.what();
    }
  }
}

TEST(Manifest, CountsPointsPerClassOfTheReturns) {
  Cloud cloud;
  for (std::uint32_t label : {1u, 2u, 2u, 0u, 6u}) {
    OusterPoint p{};
    p.x = label == 0 ? std::numeric_limits<float>::quiet_NaN() : 1.f;
    p.label = label;
    cloud.push_back(p);
  }
  CloudRecord r;
  countPoints(cloud, r);
  EXPECT_EQ(r.returns, 4u);
  EXPECT_EQ(r.pointsPerClass, (std::array<std::uint64_t, kClassCount>{0, 1, 2, 0, 0, 0, 1}));
}

TEST(Manifest, AmbiguousInstancesAreWrittenOnlyWhenThereAreSome) {
  CloudRecord r = expectedRecord();
  const std::string without = toJsonLine(r);
  EXPECT_EQ(without.find("ambiguous"), std::string::npos) << without;
  EXPECT_TRUE(parseRecordLine(without, "test").ambiguousInstances.empty());
  r.ambiguousInstances = {7, 12, 13};
  const std::string with = toJsonLine(r);
  EXPECT_NE(with.find("\"sensor.z\": -0.375}, \"ambiguous_instances\": [7, 12, 13], \"points\": {"), std::string::npos)
      << with;
  EXPECT_EQ(parseRecordLine(with, "test").ambiguousInstances, r.ambiguousInstances);
}
