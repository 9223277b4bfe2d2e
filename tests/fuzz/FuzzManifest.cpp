// Fuzz target: the manifest reader, one manifest.jsonl line (io/Manifest).
#include <string>

#include "trellis/core/Error.hpp"
#include "trellis/io/Manifest.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    trellis::parseRecordLine(std::string(reinterpret_cast<const char*>(data), size), "manifest.jsonl:1");
  } catch (const trellis::Error&) {
  }
  return 0;
}
