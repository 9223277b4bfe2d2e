#pragma once
// Where the bundled data (sensors/, scenes/, segmenter/configs/) is found.
#include <filesystem>
#include <string>

namespace trellis::cli {

// A bundled file named relative to the repository, e.g. "sensors/os1-128.yaml": taken from the
// current folder when it is there, else from the source tree this binary was built from.
inline std::string bundledFile(const std::string& relative) {
  if (std::filesystem::exists(relative)) return relative;
  const std::filesystem::path source = std::filesystem::path(TRELLIS_SOURCE_DIR) / relative;
  return std::filesystem::exists(source) ? source.string() : relative;
}

}  // namespace trellis::cli
