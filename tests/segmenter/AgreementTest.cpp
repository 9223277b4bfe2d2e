// reference (PCL classes) and fast (shared range-image neighbourhood) label the same points: every
// shipped config (found by listing segmenter/configs/) on organized scans and on a dense cloud
// (projected onto its grid by the fast path), point by point.
#include <algorithm>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "SyntheticClouds.hpp"
#include "trellis/segmenter/Segmenter.hpp"

using namespace trellis::segmenter;

namespace {
std::vector<std::string> shippedConfigs() {
  std::vector<std::string> names;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs"))
    if (entry.path().extension() == ".yaml") names.push_back(entry.path().stem().string());
  std::sort(names.begin(), names.end());
  return names;
}

// The scan's returns as a dense (height 1) cloud in shuffled order, as the authors' files are.
trellis::LabelledCloud shuffledDense(const trellis::LabelledCloud& scan) {
  std::vector<std::size_t> returns;
  for (std::size_t i = 0; i < scan.points.size(); ++i)
    if (scan.hasReturn(i)) returns.push_back(i);
  std::shuffle(returns.begin(), returns.end(), std::mt19937(3));
  trellis::LabelledCloud dense = scan;
  dense.points.clear();
  dense.classes.clear();
  dense.instances.clear();
  for (std::size_t i : returns) {
    dense.points.push_back(scan.points[i]);
    dense.classes.push_back(scan.classes[i]);
    if (!scan.instances.empty()) dense.instances.push_back(scan.instances[i]);
  }
  dense.width = static_cast<std::uint32_t>(returns.size());
  dense.height = 1;
  return dense;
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
  const trellis::LabelledCloud crowns = trellis::test::scanBarsAndCrowns();
  for (const trellis::LabelledCloud& cloud : {trellis::test::scanBarsOnGround(), crowns, shuffledDense(crowns)}) {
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
