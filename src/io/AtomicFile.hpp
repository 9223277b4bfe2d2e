#pragma once
// Whole files. Writes never leave a partial file: temporary file in the same folder, then
// rename; they throw trellis::Error naming the file (disk full, permissions, missing folder).
#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>

namespace trellis {

void writeFileAtomically(const std::string& path, const void* data, std::size_t size);
inline void writeFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text.data(), text.size());
}

// The whole file as bytes; empty when it cannot be read (callers check existence first).
inline std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace trellis
