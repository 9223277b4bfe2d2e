#pragma once
// Writes labelled clouds as PCD through PCL's own writer, atomically: a temporary file in the same
// folder is renamed into place, so an interrupted or failed write never leaves a partial cloud.
#include <string>

#include "trellis/core/Point.hpp"

namespace trellis {

enum class PcdEncoding { kBinary, kBinaryCompressed, kAscii };

// "binary", "binary_compressed" or "ascii"; throws trellis::Error naming `option` otherwise.
PcdEncoding pcdEncodingNamed(const std::string& name, const std::string& option);

// Throws trellis::Error naming `path` when the file cannot be written.
void writeCloud(const std::string& path, const Cloud& cloud, PcdEncoding encoding);

}  // namespace trellis
