// reference (PCL classes) and fast (shared range-image neighbourhood) agree on an organized scan.
#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "segmenter/Segmenter.hpp"

using namespace trellis::segmenter;

namespace {
double f1With(Implementation implementation, const std::string& variant, const trellis::LabelledCloud& cloud) {
  SegmenterConfig config =
      loadSegmenterConfig(std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs/" + variant + ".yaml");
  config.implementation = implementation;
  const SegmentResult result = makeSegmenter(config)->segment(cloud);
  EXPECT_EQ(result.structure.size(), cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.hasReturn(i)) {
      EXPECT_EQ(result.structure[i], 0);
    }
  }
  EXPECT_GT(result.totalMs, 0);
  return trellis::test::structureF1(cloud, result.structure);
}
}  // namespace

class Agreement : public ::testing::TestWithParam<std::string> {};

TEST_P(Agreement, FastMatchesReferenceWithinHalfAPercentF1) {
  const trellis::LabelledCloud cloud = trellis::test::scanBarsOnGround();
  const double reference = f1With(Implementation::kReference, GetParam(), cloud);
  const double fast = f1With(Implementation::kFast, GetParam(), cloud);
  EXPECT_NEAR(fast, reference, 0.005) << GetParam();
  EXPECT_GT(reference, 0.5) << GetParam();
}

INSTANTIATE_TEST_SUITE_P(Variants, Agreement,
                         ::testing::Values("hybrid", "without_fine", "improved"));
