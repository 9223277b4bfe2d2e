// Realism statistics on small synthetic scans whose statistics are known by construction.
#include <cmath>
#include <filesystem>
#include <fstream>
#include <random>

#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/realism/RealismPlots.hpp"
#include "trellis/realism/RealismStats.hpp"
#include "TempFolder.hpp"

namespace trellis {
namespace {

// A scan of `rows` x `columns` pixels over a narrow field of view looking along +x (0.35 deg
// steps, like an OS1 at 1024 columns); `rangeOf(row, column)` gives each pixel's range (0 = none).
template <typename RangeFn>
ScanImage syntheticScan(int rows, int columns, RangeFn rangeOf) {
  ScanImage scan;
  scan.rows = rows;
  scan.columns = columns;
  const double step = 0.35 * M_PI / 180;
  for (int row = 0; row < rows; ++row)
    for (int column = 0; column < columns; ++column) {
      const double altitude = (rows / 2 - row) * step, azimuth = (column - columns / 2) * step;
      const Eigen::Vector3d direction(std::cos(altitude) * std::cos(azimuth), std::cos(altitude) * std::sin(azimuth),
                                      std::sin(altitude));
      const double range = rangeOf(row, column, direction);
      scan.rangeM.push_back(static_cast<float>(range));
      scan.xyz.push_back(range > 0 ? Eigen::Vector3f((range * direction).cast<float>()) : Eigen::Vector3f::Constant(NAN));
    }
  return scan;
}

TEST(RealismStats, PlaneNoiseRecoversTheRangeSigma) {
  std::mt19937 random(7);
  std::normal_distribution<double> noise(0.0, 0.010);
  // A wall 12 m ahead, head-on, 10 mm range noise.
  const ScanImage wall = syntheticScan(60, 120, [&](int, int, const Eigen::Vector3d& d) { return 12.0 / d.x() + noise(random); });
  const RealismStats s = realismStats({wall});
  const std::size_t band = 3;  // 10-20 m
  ASSERT_GT(s.planePatchesByRangeBand[band], 500u);
  // The median of a chi distribution with 6 degrees of freedom sits ~6 % below the rms.
  EXPECT_NEAR(s.planeNoiseMmByRangeBand[band], 10.0 * 0.94, 0.6);
  EXPECT_DOUBLE_EQ(s.returnShareByRangeBand[band], 1.0);
  EXPECT_TRUE(std::isnan(s.planeNoiseMmByRangeBand[0]));
  EXPECT_EQ(s.edges, 0u);
}

TEST(RealismStats, ReturnFractionPerRowBandAndNearField) {
  // Top quarter of the rows sees sky; one pixel at 1.5 m.
  const ScanImage scan = syntheticScan(16, 64, [](int row, int column, const Eigen::Vector3d&) {
    return row < 4 ? 0.0 : row == 8 && column == 3 ? 1.5 : 6.0;
  });
  RealismOptions options;
  options.rowBands = 4;
  const RealismStats s = realismStats({scan}, options);
  EXPECT_EQ(s.pixels, 16u * 64u);
  EXPECT_DOUBLE_EQ(s.returnFraction(), 0.75);
  EXPECT_DOUBLE_EQ(s.returnFractionByRowBand[0], 0.0);
  EXPECT_DOUBLE_EQ(s.returnFractionByRowBand[1], 1.0);
  EXPECT_NEAR(s.minRangeM, 1.5, 1e-6);
  EXPECT_DOUBLE_EQ(s.nearFraction, 1.0 / (12 * 64));
}

TEST(RealismStats, MixedPixelsAtDepthEdges) {
  // A near wall (5 m) on the left, a far one (20 m) on the right, edge between columns 49 and 50;
  // every other row has a veil pixel at 11 m on the edge, every fourth row a missing one.
  const ScanImage scan = syntheticScan(32, 100, [](int row, int column, const Eigen::Vector3d&) {
    if (column == 50 && row % 2 == 0) return 11.0;
    if (column == 50 && row % 4 == 1) return 0.0;
    return column < 50 ? 5.0 : 20.0;
  });
  const RealismStats s = realismStats({scan});
  EXPECT_EQ(s.edges, 32u);
  EXPECT_EQ(s.mixedEdges, 16u);
  EXPECT_EQ(s.droppedEdges, 8u);
  EXPECT_DOUBLE_EQ(s.mixedPixelRate(), 0.5);
}

TEST(RealismStats, RangeQuantisationAndHistograms) {
  std::mt19937 random(3);
  std::uniform_real_distribution<double> range(3.0, 30.0);
  ScanImage scan = syntheticScan(8, 64, [&](int, int, const Eigen::Vector3d&) {
    return std::round(range(random) / 0.008) * 0.008;  // the low-bandwidth profile's 8 mm steps
  });
  scan.reflectivity.assign(scan.rangeM.size(), 40.0f);
  for (std::size_t i = 0; i < scan.rangeM.size(); i += 2) scan.reflectivity[i] = 120.0f;
  const RealismStats s = realismStats({scan});
  EXPECT_EQ(s.rangeStepMm % 8, 0);
  EXPECT_DOUBLE_EQ(s.fractionMultipleOf8Mm, 1.0);
  EXPECT_TRUE(s.hasReflectivity);
  EXPECT_FALSE(s.hasNearIr);
  const Quantiles& q = s.reflectivityByRangeBand[3];
  EXPECT_DOUBLE_EQ(q.p10, 40.0);
  EXPECT_DOUBLE_EQ(q.p90, 120.0);
  double sum = 0;
  for (double h : s.reflectivityHistogram[3]) sum += h;
  EXPECT_NEAR(sum, 1.0, 1e-9);
  // Millimetre ranges: step 1.
  const RealismStats mm = realismStats({syntheticScan(4, 16, [](int r, int c, const Eigen::Vector3d&) {
    return 5.0 + 0.001 * (r * 16 + c);
  })});
  EXPECT_EQ(mm.rangeStepMm, 1);
}

TEST(RealismStats, TableAndPlotsCoverEverySet) {
  const ScanImage a = syntheticScan(8, 32, [](int, int, const Eigen::Vector3d&) { return 7.0; });
  const ScanImage b = syntheticScan(8, 32, [](int row, int, const Eigen::Vector3d&) { return row < 2 ? 0.0 : 7.0; });
  const std::vector<RealismStats> stats = {realismStats({a}), realismStats({b, b})};
  const std::string table = formatRealismTable({"real", "sim"}, stats);
  EXPECT_NE(table.find("| statistic | real | sim |"), std::string::npos);
  EXPECT_NE(table.find("| return fraction | 1.000 | 0.750 |"), std::string::npos) << table;
  const auto plots = realismPlots({"real", "sim"}, stats);
  ASSERT_EQ(plots.size(), 1u);  // no reflectivity or near-IR in these scans
  ASSERT_GT(plots[0].png.size(), 8u);
  EXPECT_EQ(plots[0].png[1], 'P');
  EXPECT_THROW(realismStats({}), Error);
}

TEST(ScanImage, ReadsAnOrganizedPcdAndRejectsADenseOne) {
  const auto dir = test::uniqueTempFolder("test-realism");
  const auto organized = (dir / "organized.pcd").string();
  std::ofstream(organized) << "VERSION 0.7\nFIELDS x y z range reflectivity near_ir\nSIZE 4 4 4 4 2 2\n"
                              "TYPE F F F U U U\nCOUNT 1 1 1 1 1 1\nWIDTH 2\nHEIGHT 2\nVIEWPOINT 0 0 0 1 0 0 0\n"
                              "POINTS 4\nDATA ascii\n1 0 0 1008 10 160\nnan nan nan 0 0 320\n"
                              "0 2 0 2000 20 480\n0 0 3 3000 30 640\n";
  const ScanImage scan = readScanImage(organized);
  EXPECT_EQ(scan.rows, 2);
  EXPECT_EQ(scan.columns, 2);
  EXPECT_FLOAT_EQ(scan.rangeM[0], 1.008f);
  EXPECT_FALSE(scan.hasReturn(1));
  EXPECT_FLOAT_EQ(scan.reflectivity[2], 20.0f);
  EXPECT_FLOAT_EQ(scan.nearIr[3], 640.0f);
  const auto dense = (dir / "dense.pcd").string();
  std::ofstream(dense) << "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
                          "VIEWPOINT 0 0 0 1 0 0 0\nPOINTS 2\nDATA ascii\n1 0 0\n0 1 0\n";
  try {
    readScanImage(dense);
    FAIL() << "a dense cloud must be rejected";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(dense + ": not an organized scan"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace trellis
