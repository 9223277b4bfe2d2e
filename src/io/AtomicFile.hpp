#pragma once
// Whole files. Writes never leave a partial file: a temporary file in the same folder is written,
// flushed to the disk (fsync), renamed into place, and the folder flushed too, so a file is either
// its old bytes or its new ones even after a machine crash. Failures throw trellis::Error naming
// the file and the reason (for a full disk, the space the file needs and the space left).
#include <cstddef>
#include <fstream>
#include <sstream>
#include <string>

namespace trellis {

void writeFileAtomically(const std::string& path, const void* data, std::size_t size);
inline void writeFileAtomically(const std::string& path, const std::string& text) {
  writeFileAtomically(path, text.data(), text.size());
}

// The temporary a write to `path` goes through (".NAME.tmpPID" beside it), and whether a file
// name is exactly such a name (a dot, a name, ".tmp", digits): a killed run can leave them
// behind, and they are never part of a dataset. Other hidden files (".config.tmpl") are not.
std::string temporaryPathFor(const std::string& path);
bool isTemporaryName(const std::string& fileName);

// The first half of writeFileAtomically, for a set of files that replace their old versions only
// once all are written: temporaryPathFor(path) written and flushed; returns its path.
std::string writeTemporaryFile(const std::string& path, const void* data, std::size_t size);
// For writers that fill the temporary themselves (PCL's PCD writer): flushes it to the disk,
// renames it to `path` and flushes the folder; removes it and throws on failure.
void moveIntoPlace(const std::string& temporary, const std::string& path);
// The one-line error for a write of `bytes` bytes to `path` that failed with `errorNumber`: the
// reason, and for a full disk (or a file-size limit) the space the file needs and the space free.
// With errorNumber 0 (a writer that kept none) the reason is found from the limit and free space.
std::string writeFailure(const std::string& path, std::size_t bytes, int errorNumber);

// The whole file as bytes; empty when it cannot be read (callers check existence first).
inline std::string readWholeFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace trellis
