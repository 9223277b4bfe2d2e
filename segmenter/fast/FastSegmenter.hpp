#pragma once
// The same stages as the reference, over flat per-pixel arrays, with one neighbour structure per
// cloud: the k-nearest list computed for normals is reused (its first entries) by region growing,
// and the density filter counts in the same range-image window.
#include "segmenter/Segmenter.hpp"

namespace trellis::segmenter {

class FastSegmenter : public Segmenter {
 public:
  using Segmenter::Segmenter;
  SegmentResult segment(const LabelledCloud& cloud) const override;
};

}  // namespace trellis::segmenter
