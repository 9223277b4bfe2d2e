#include "trellis/segmenter/Segmenter.hpp"

#include "trellis/segmenter/Pipeline.hpp"
#include "trellis/segmenter/fast/FastBackend.hpp"
#include "trellis/segmenter/reference/ReferenceBackend.hpp"

namespace trellis::segmenter {

namespace {
// One pipeline, one backend: the implementations differ only in how they find neighbours.
template <typename Backend>
class PipelineSegmenter final : public Segmenter {
 public:
  using Segmenter::Segmenter;
  SegmentResult segment(const LabelledCloud& cloud) const override { return runPipeline<Backend>(config_, cloud); }
};
}  // namespace

std::unique_ptr<Segmenter> makeSegmenter(const SegmenterConfig& config) {
  if (config.implementation == Implementation::kReference)
    return std::make_unique<PipelineSegmenter<reference::ReferenceBackend>>(config);
  return std::make_unique<PipelineSegmenter<fast::FastBackend>>(config);
}

}  // namespace trellis::segmenter
