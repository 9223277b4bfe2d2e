#include "segmenter/Segmenter.hpp"

#include "segmenter/fast/FastSegmenter.hpp"
#include "segmenter/reference/ReferenceSegmenter.hpp"

namespace trellis::segmenter {

std::unique_ptr<Segmenter> makeSegmenter(const SegmenterConfig& config) {
  if (config.implementation == Implementation::kReference)
    return std::make_unique<ReferenceSegmenter>(config);
  return std::make_unique<FastSegmenter>(config);
}

}  // namespace trellis::segmenter
