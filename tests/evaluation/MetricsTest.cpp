// Metric arithmetic on crafted labels: every figure by hand, the undefined cases, micro vs macro.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>

#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/segmenter/evaluation/Metrics.hpp"

using namespace trellis;
using namespace trellis::eval;

namespace {

constexpr std::uint32_t kGround = 1, kStructure = 2, kBox = 3, kTree = 4;
const float kNaN = std::numeric_limits<float>::quiet_NaN();

// A cloud of points along +x at the given ranges, one entry per (range, truth, predicted).
struct Crafted {
  std::vector<Eigen::Vector3f> points;
  std::vector<std::uint32_t> truth;
  std::vector<std::uint32_t> predicted;
  void add(float range, std::uint32_t cls, std::uint32_t pred) {
    points.emplace_back(range, 0.f, 0.f);
    truth.push_back(cls);
    predicted.push_back(pred);
  }
  void addNoReturn() {
    points.emplace_back(kNaN, kNaN, kNaN);
    truth.push_back(0);
    predicted.push_back(1);  // must be ignored: no return, no score
  }
  CloudScore score(const std::string& name, PositiveClasses positive = {}, double band = 5.0) const {
    return scoreCloud(name, points, truth, classifyPoints(points, truth, predicted, positive), band);
  }
};

}  // namespace

TEST(Metrics, FiguresFromConfusionByHand) {
  const BinaryMetrics m = metricsFrom(Confusion{6, 2, 10, 3});
  EXPECT_DOUBLE_EQ(*m.precision, 6.0 / 8.0);
  EXPECT_DOUBLE_EQ(*m.recall, 6.0 / 9.0);
  const double p = 0.75, r = 6.0 / 9.0;
  EXPECT_NEAR(*m.f1, 2 * p * r / (p + r), 1e-12);
  EXPECT_DOUBLE_EQ(*m.iou, 6.0 / 11.0);
  EXPECT_DOUBLE_EQ(*m.accuracy, 16.0 / 21.0);
}

TEST(Metrics, CrafedCloudCountsOnlyPointsWithAReturn) {
  Crafted c;
  c.add(1, kStructure, 1);  // TP
  c.add(2, kStructure, 0);  // FN
  c.add(3, kGround, 1);     // FP
  c.add(4, kGround, 0);     // TN
  c.add(6, kTree, 0);       // TN
  c.addNoReturn();
  c.addNoReturn();
  const CloudScore s = c.score("a");
  EXPECT_EQ(s.pixels, 7u);
  EXPECT_EQ(s.withReturn, 5u);
  EXPECT_EQ(s.confusion.tp, 1u);
  EXPECT_EQ(s.confusion.fn, 1u);
  EXPECT_EQ(s.confusion.fp, 1u);
  EXPECT_EQ(s.confusion.tn, 2u);
  EXPECT_EQ(s.byClass[kGround].predictedStructure, 1u);
  EXPECT_EQ(s.byClass[kGround].predictedNot, 1u);
  EXPECT_EQ(s.byClass[kTree].predictedNot, 1u);
  EXPECT_EQ(s.byClass[0].total(), 0u);  // the no-return pixels are in no row
}

TEST(Metrics, EmptyCloudHasEveryFigureUndefined) {
  Crafted c;
  c.addNoReturn();
  const CloudScore s = c.score("empty");
  EXPECT_EQ(s.withReturn, 0u);
  const BinaryMetrics m = s.metrics();
  EXPECT_FALSE(m.precision || m.recall || m.f1 || m.iou || m.accuracy);
  const CloudScore none = Crafted{}.score("nothing");
  EXPECT_EQ(none.pixels, 0u);
  EXPECT_FALSE(none.metrics().accuracy.has_value());
}

TEST(Metrics, AllNegativeCloudLeavesPrecisionRecallUndefinedButAccuracyDefined) {
  Crafted c;
  for (int i = 0; i < 10; ++i) c.add(static_cast<float>(i), kGround, 0);
  const BinaryMetrics m = c.score("neg").metrics();
  EXPECT_FALSE(m.precision.has_value());
  EXPECT_FALSE(m.recall.has_value());
  EXPECT_FALSE(m.f1.has_value());
  EXPECT_FALSE(m.iou.has_value());
  EXPECT_DOUBLE_EQ(*m.accuracy, 1.0);
}

TEST(Metrics, MissedStructureGivesF1ZeroNotUndefined) {
  Crafted c;
  c.add(1, kStructure, 0);
  c.add(2, kGround, 0);
  const BinaryMetrics m = c.score("miss").metrics();
  EXPECT_FALSE(m.precision.has_value());  // nothing predicted
  EXPECT_DOUBLE_EQ(*m.recall, 0.0);
  EXPECT_DOUBLE_EQ(*m.f1, 0.0);
  EXPECT_DOUBLE_EQ(*m.iou, 0.0);
}

TEST(Metrics, PerfectCloudScoresOne) {
  Crafted c;
  for (int i = 0; i < 5; ++i) c.add(static_cast<float>(i), kStructure, 1);
  for (int i = 0; i < 5; ++i) c.add(static_cast<float>(i), kTree, 0);
  const BinaryMetrics m = c.score("perfect").metrics();
  EXPECT_DOUBLE_EQ(*m.precision, 1.0);
  EXPECT_DOUBLE_EQ(*m.recall, 1.0);
  EXPECT_DOUBLE_EQ(*m.f1, 1.0);
  EXPECT_DOUBLE_EQ(*m.iou, 1.0);
  EXPECT_DOUBLE_EQ(*m.accuracy, 1.0);
}

TEST(Metrics, MicroWeightsPointsMacroWeightsClouds) {
  // Cloud A: big and perfect (90 TP). Cloud B: small, 1 TP 9 FP. Cloud C: all negative.
  Crafted a, b, c;
  for (int i = 0; i < 90; ++i) a.add(1, kStructure, 1);
  b.add(1, kStructure, 1);
  for (int i = 0; i < 9; ++i) b.add(1, kGround, 1);
  for (int i = 0; i < 4; ++i) c.add(1, kGround, 0);
  const std::vector<CloudScore> clouds{a.score("a"), b.score("b"), c.score("c")};

  const DatasetTotals totals = sumOver(clouds);
  const BinaryMetrics micro = metricsFrom(totals.confusion);
  EXPECT_DOUBLE_EQ(*micro.precision, 91.0 / 100.0);
  EXPECT_EQ(totals.withReturn, 104u);

  const MacroMetrics macro = macroAverage(clouds);
  EXPECT_DOUBLE_EQ(*macro.precision.mean, (1.0 + 0.1) / 2.0);
  EXPECT_EQ(macro.precision.defined, 2u);
  EXPECT_EQ(macro.precision.undefined, 1u);  // cloud c: 0/0
  EXPECT_EQ(macro.accuracy.undefined, 0u);
  EXPECT_DOUBLE_EQ(*macro.accuracy.mean, (1.0 + 0.1 + 1.0) / 3.0);
  EXPECT_NE(*micro.precision, *macro.precision.mean);
}

TEST(Metrics, MacroOfNothingIsUndefinedNotNaN) {
  const MacroMetrics macro = macroAverage({});
  EXPECT_FALSE(macro.f1.mean.has_value());
  EXPECT_EQ(macro.f1.undefined, 0u);
}

TEST(Metrics, RangeBandsByNormOfXyz) {
  EXPECT_EQ(rangeBandOf({0.f, 0.f, 0.f}, 5.0), 0u);
  EXPECT_EQ(rangeBandOf({4.99f, 0.f, 0.f}, 5.0), 0u);
  EXPECT_EQ(rangeBandOf({5.0f, 0.f, 0.f}, 5.0), 1u);
  EXPECT_EQ(rangeBandOf({3.f, 4.f, 0.f}, 5.0), 1u);    // norm 5
  EXPECT_EQ(rangeBandOf({0.f, 0.f, -12.f}, 5.0), 2u);  // z counts too
  EXPECT_EQ(rangeBandOf({29.f, 0.f, 0.f}, 10.0), 2u);

  Crafted c;
  c.add(1, kStructure, 1);
  c.add(7, kStructure, 0);
  c.add(8, kGround, 1);
  c.add(22, kGround, 0);
  const CloudScore s = c.score("bands");
  ASSERT_EQ(s.bands.size(), 5u);
  EXPECT_EQ(s.bands[0].tp, 1u);
  EXPECT_EQ(s.bands[1].fn, 1u);
  EXPECT_EQ(s.bands[1].fp, 1u);
  EXPECT_EQ(s.bands[2].total(), 0u);
  EXPECT_EQ(s.bands[4].tn, 1u);
}

TEST(Metrics, PositiveClassesByNameOrId) {
  const PositiveClasses byDefault;
  EXPECT_TRUE(byDefault.contains(kStructure));
  EXPECT_FALSE(byDefault.contains(kBox));
  const PositiveClasses both = PositiveClasses::parse("structure, 3");
  EXPECT_TRUE(both.contains(kStructure));
  EXPECT_TRUE(both.contains(kBox));
  EXPECT_FALSE(both.contains(kGround));
  EXPECT_FALSE(both.contains(99));
  EXPECT_EQ(both.names(), (std::vector<std::string>{"structure", "parallelepiped"}));
  EXPECT_THROW(PositiveClasses::parse("struture"), Error);
  EXPECT_THROW(PositiveClasses::parse("7"), Error);
  EXPECT_THROW(PositiveClasses::parse(""), Error);
  EXPECT_THROW(PositiveClasses::parse("none"), Error);

  Crafted c;
  c.add(1, kBox, 1);
  EXPECT_EQ(c.score("box").confusion.fp, 1u);
  EXPECT_EQ(c.score("box", both).confusion.tp, 1u);
}

TEST(Metrics, RejectsUnknownTruthClassAndSizeMismatch) {
  Crafted c;
  c.add(1, 9, 0);
  EXPECT_THROW(c.score("bad"), Error);
  EXPECT_THROW(classifyPoints(c.points, c.truth, {}, PositiveClasses{}), Error);
}

TEST(Metrics, LargeCloudIsLinear) {
  // Scoring 100x the points must cost about 100x the time: a per-point search (quadratic) would
  // cost 10,000x. The bound allows 20x per point for cache effects and a noisy shared machine;
  // each size keeps its fastest of a few runs.
  const auto cloudOf = [](std::size_t n) {
    Crafted c;
    for (std::size_t i = 0; i < n; ++i)
      c.add(static_cast<float>(1 + i % 40), i % 3 ? kStructure : kGround, i % 2 ? 1 : 0);
    return c;
  };
  const auto fastestMs = [](const Crafted& c, int runs) {
    double best = 1e300;
    for (int r = 0; r < runs; ++r) {
      const auto start = std::chrono::steady_clock::now();
      const CloudScore s = c.score("timed");
      const std::chrono::duration<double, std::milli> took = std::chrono::steady_clock::now() - start;
      best = std::min(best, took.count());
      EXPECT_EQ(s.withReturn, c.points.size());
    }
    return best;
  };
  const std::size_t small = 20'000, large = 2'000'000;
  const Crafted smallCloud = cloudOf(small), largeCloud = cloudOf(large);
  const double smallMs = fastestMs(smallCloud, 20), largeMs = fastestMs(largeCloud, 3);
  const double perPointRatio = (largeMs / static_cast<double>(large)) / (smallMs / static_cast<double>(small));
  EXPECT_LT(perPointRatio, 20.0) << "small " << smallMs << " ms, large " << largeMs << " ms";
  const CloudScore s = largeCloud.score("big");
  const auto structure = std::count(largeCloud.truth.begin(), largeCloud.truth.end(), kStructure);
  EXPECT_EQ(s.confusion.tp + s.confusion.fn, static_cast<std::uint64_t>(structure));
}
