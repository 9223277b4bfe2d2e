#pragma once
// Whole-file writes that never leave a partial file: temporary file in the same folder, then
// rename. Throws trellis::Error naming the file (disk full, permissions, missing folder).
#include <cstddef>
#include <string>

namespace trellis {

void writeFileAtomically(const std::string& path, const void* data, std::size_t size);
inline void writeFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text.data(), text.size());
}

}  // namespace trellis
