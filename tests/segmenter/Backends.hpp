#pragma once
// Runs one pipeline stage on a chosen backend, so a stage test is written once and TEST_P'd over
// the implementations (small_gicp's style): a new backend is one more value.
#include <string>

#include <gtest/gtest.h>

#include "trellis/segmenter/Pipeline.hpp"
#include "trellis/segmenter/fast/FastBackend.hpp"
#include "trellis/segmenter/reference/ReferenceBackend.hpp"

namespace trellis::test {

// fn(backend) with the backend of `implementation` prepared over cloud and sets.
// Synthetic point sets that are not one lidar scan are searched with a kd-tree (fast.project_dense
// off), as a user would for such data.
template <typename Fn>
void withBackend(segmenter::Implementation implementation, const LabelledCloud& cloud,
                 segmenter::SegmenterConfig config, segmenter::PointSets& sets, Fn fn) {
  config.fast.projectDense = false;
  const segmenter::ScanGrid grid = segmenter::scanGridOf(cloud, config.objects);
  if (implementation == segmenter::Implementation::kFast) {
    segmenter::fast::FastBackend backend(cloud, config, grid, sets);
    fn(backend);
  } else {
    segmenter::reference::ReferenceBackend backend(cloud, config, grid, sets);
    fn(backend);
  }
}

inline const auto kImplementations =
    ::testing::Values(segmenter::Implementation::kFast, segmenter::Implementation::kReference);

inline std::string implementationLabel(const ::testing::TestParamInfo<segmenter::Implementation>& info) {
  return segmenter::implementationName(info.param);
}

}  // namespace trellis::test
