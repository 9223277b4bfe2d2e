// reference (PCL classes) and fast (shared range-image neighbourhood) label the same points: every
// shipped config (found by listing segmenter/configs/) on an organized scan, point by point.
#include <filesystem>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "segmenter/Segmenter.hpp"

using namespace trellis::segmenter;

namespace {
std::vector<std::string> shippedConfigs() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs"))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

SegmentResult segmentWith(Implementation implementation, const std::string& name, const trellis::LabelledCloud& cloud) {
  SegmenterConfig config =
      loadSegmenterConfig(std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs/" + name + ".yaml");
  config.implementation = implementation;
  SegmentResult result = makeSegmenter(config)->segment(cloud);
  EXPECT_EQ(result.structure.size(), cloud.points.size());
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.hasReturn(i)) {
      EXPECT_EQ(result.structure[i], 0) << name << " labels a no-return pixel";
    }
  }
  EXPECT_GT(result.totalMs, 0);
  return result;
}
}  // namespace

class Agreement : public ::testing::TestWithParam<std::string> {};

TEST_P(Agreement, FastAndReferenceLabelTheSamePoints) {
  for (const trellis::LabelledCloud& cloud : {trellis::test::scanBarsOnGround(), trellis::test::scanBarsAndCrowns()}) {
    const SegmentResult reference = segmentWith(Implementation::kReference, GetParam(), cloud);
    const SegmentResult fast = segmentWith(Implementation::kFast, GetParam(), cloud);
    std::size_t returns = 0, same = 0;
    for (std::size_t i = 0; i < cloud.points.size(); ++i) {
      if (!cloud.hasReturn(i)) continue;
      ++returns;
      same += fast.structure[i] == reference.structure[i];
    }
    ASSERT_GT(returns, 1000u);
    EXPECT_GE(static_cast<double>(same), 0.995 * static_cast<double>(returns))
        << GetParam() << ": " << returns - same << " of " << returns << " points differ";
    // Agreeing on a useless answer would pass too: the answer must also find the bars (without_coarse
    // finds few by design: the paper reports R 0.44).
    EXPECT_GT(trellis::test::structureF1(cloud, reference.structure), 0.3) << GetParam();
  }
}

INSTANTIATE_TEST_SUITE_P(ShippedConfigs, Agreement, ::testing::ValuesIn(shippedConfigs()),
                         [](const ::testing::TestParamInfo<std::string>& param) { return param.param; });
