#pragma once
// Whole files. Writes never leave a partial file: temporary file in the same folder, then
// rename; they throw trellis::Error naming the file (disk full, permissions, missing folder).
#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>

namespace trellis {

void writeFileAtomically(const std::string& path, const void* data, std::size_t size);

// The temporary a write to `path` goes through (".NAME.tmpPID" beside it), and whether a file
// name is one: a killed run can leave them behind, and they are never part of a dataset.
std::string temporaryPathFor(const std::string& path);
bool isTemporaryName(const std::string& fileName);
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
