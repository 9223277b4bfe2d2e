// Fuzz target: the segmenter config reader (segmenter/configs/).
#include "FuzzInput.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string path = trellis::fuzz::writeInput(data, size, "config.yaml");
  try {
    trellis::segmenter::loadSegmenterConfig(path);
  } catch (const trellis::Error&) {
  }
  return 0;
}
