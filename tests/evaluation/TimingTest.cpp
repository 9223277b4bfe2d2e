// Percentiles and the segmenter's timings.csv.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "core/Error.hpp"
#include "segmenter/evaluation/Timing.hpp"

using namespace trellis;
using namespace trellis::eval;

TEST(Timing, PercentileInterpolatesBetweenRanks) {
  EXPECT_FALSE(percentile({}, 0.5).has_value());
  EXPECT_DOUBLE_EQ(*percentile({7.0}, 0.99), 7.0);
  EXPECT_DOUBLE_EQ(*percentile({4, 1, 3, 2}, 0.5), 2.5);  // unsorted input
  EXPECT_DOUBLE_EQ(*percentile({1, 2, 3, 4}, 0.0), 1.0);
  EXPECT_DOUBLE_EQ(*percentile({1, 2, 3, 4}, 1.0), 4.0);
  std::vector<double> hundredAndOne;
  for (int i = 0; i <= 100; ++i) hundredAndOne.push_back(i);
  EXPECT_DOUBLE_EQ(*percentile(hundredAndOne, 0.90), 90.0);
  EXPECT_DOUBLE_EQ(*percentile(hundredAndOne, 0.99), 99.0);
  EXPECT_NEAR(*percentile({10, 20}, 0.9), 19.0, 1e-12);
}

TEST(Timing, StatsOfValues) {
  const TimingStats s = timingStats({10, 20, 30, 40});
  EXPECT_EQ(s.count, 4u);
  EXPECT_DOUBLE_EQ(*s.mean, 25.0);
  EXPECT_DOUBLE_EQ(*s.p50, 25.0);
  EXPECT_DOUBLE_EQ(*s.min, 10.0);
  EXPECT_DOUBLE_EQ(*s.max, 40.0);
  EXPECT_FALSE(timingStats({}).mean.has_value());
}

namespace {
std::string writeFile(const std::string& name, const std::string& text) {
  const auto path = std::filesystem::temp_directory_path() / ("trellis_timing_" + name);
  std::ofstream(path) << text;
  return path.string();
}
}  // namespace

TEST(Timing, ReadsLongFormatCsv) {
  const std::string path = writeFile("ok.csv",
                                     "cloud,stage,ms\n000000,voxel,1.5\n000000,total,10\n"
                                     "000001.pcd,normals,4\n000001,total,12.25\r\n000001,normals,1\n\n");
  const Timings t = readTimingsCsv(path);
  ASSERT_EQ(t.byCloud.size(), 2u);
  EXPECT_DOUBLE_EQ(t.byCloud.at("000000").at("total"), 10.0);
  EXPECT_DOUBLE_EQ(t.byCloud.at("000001").at("total"), 12.25);
  EXPECT_DOUBLE_EQ(t.byCloud.at("000001").at("normals"), 5.0);  // repeated rows add up
  EXPECT_EQ(t.stages, (std::vector<std::string>{"voxel", "normals"}));
}

TEST(Timing, MalformedLinesNameFileAndLine) {
  const std::string path = writeFile("bad.csv", "cloud,stage,ms\n000000,total,abc\n");
  try {
    readTimingsCsv(path);
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(path + ":2:"), std::string::npos) << e.what();
  }
  EXPECT_THROW(readTimingsCsv(writeFile("cols.csv", "000000,total\n")), Error);
  EXPECT_THROW(readTimingsCsv(writeFile("nan.csv", "000000,total,nan\n")), Error);
  EXPECT_THROW(readTimingsCsv("/nonexistent/timings.csv"), Error);
}
