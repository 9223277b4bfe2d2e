// The timing summary and the segmenter's timings.csv as the evaluator reads it (the percentile
// itself: tests/core/PercentileTest.cpp; the file's round trip: tests/io/PredictionFolderTest.cpp).
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "TempFolder.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/segmenter/evaluation/Timing.hpp"

using namespace trellis;
using namespace trellis::eval;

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
  static const std::filesystem::path folder = trellis::test::uniqueTempFolder("timing");
  const auto path = folder / name;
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
