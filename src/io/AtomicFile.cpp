#include "trellis/io/AtomicFile.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <unistd.h>

#include "trellis/core/Error.hpp"

namespace trellis {

std::string temporaryPathFor(const std::string& path) {
  const std::filesystem::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(getpid()))).string();
}

bool isTemporaryName(const std::string& fileName) {
  return fileName.size() > 1 && fileName[0] == '.' && fileName.find(".tmp") != std::string::npos;
}

void writeFileAtomically(const std::string& path, const void* data, std::size_t size) {
  namespace fs = std::filesystem;
  const fs::path target(path);
  const fs::path temporary = temporaryPathFor(path);
  std::FILE* file = std::fopen(temporary.c_str(), "wb");
  if (!file) throw Error(path + ": cannot write: " + std::strerror(errno));
  const bool written = std::fwrite(data, 1, size, file) == size;
  const int writeErrno = errno;
  // fclose flushes: a full disk may only show here.
  const bool closed = std::fclose(file) == 0;
  if (!written || !closed) {
    std::remove(temporary.c_str());
    throw Error(path + ": cannot write: " + std::strerror(written ? errno : writeErrno));
  }
  std::error_code error;
  fs::rename(temporary, target, error);
  if (error) {
    fs::remove(temporary, error);
    throw Error(path + ": cannot move into place: " + error.message());
  }
}

}  // namespace trellis
