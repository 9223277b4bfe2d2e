#include "trellis/io/AtomicFile.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>

#include <fcntl.h>
#include <sys/resource.h>
#include <sys/statvfs.h>
#include <unistd.h>

#include "trellis/core/Error.hpp"

namespace trellis {

namespace {

namespace fs = std::filesystem;

std::string megabytes(double bytes) {
  char text[32];
  if (bytes < 1e6) std::snprintf(text, sizeof text, "%.0f KB", bytes / 1e3);
  else std::snprintf(text, sizeof text, "%.1f MB", bytes / 1e6);
  return text;
}

// The folder a file is written in ("." for a bare name).
std::string folderOf(const std::string& path) {
  const fs::path folder = fs::path(path).parent_path();
  return folder.empty() ? "." : folder.string();
}

// Bytes free to an unprivileged writer on the disk of `path`'s folder; -1 when unknown.
double freeBytes(const std::string& path) {
  struct statvfs disk {};
  if (::statvfs(folderOf(path).c_str(), &disk) != 0) return -1;
  return static_cast<double>(disk.f_bavail) * static_cast<double>(disk.f_frsize);
}

// Writes all of `data` to `fd`, retrying short writes; false with errno set on failure.
bool writeAll(int fd, const char* data, std::size_t size) {
  while (size > 0) {
    const ssize_t written = ::write(fd, data, size);
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    data += written;
    size -= static_cast<std::size_t>(written);
  }
  return true;
}

// The folder's entry for a renamed file reaches the disk only when the folder itself is synced.
int syncFolder(const std::string& folder) {
  const int fd = ::open(folder.c_str(), O_RDONLY | O_DIRECTORY | O_CLOEXEC);
  if (fd < 0) return errno;
  const int result = ::fsync(fd) == 0 ? 0 : errno;
  ::close(fd);
  // Some file systems cannot sync a folder; the rename stands, only its durability is theirs.
  return result == EINVAL || result == EROFS ? 0 : result;
}

// The rename that publishes a finished temporary, then the folder flushed so the new entry stays.
void renameIntoPlace(const std::string& temporary, const std::string& path) {
  if (::rename(temporary.c_str(), path.c_str()) != 0) {
    const int renameError = errno;
    ::unlink(temporary.c_str());
    throw Error(path + ": cannot move into place: " + std::strerror(renameError));
  }
  if (const int folderError = syncFolder(folderOf(path)))
    throw Error(folderOf(path) + ": cannot flush the folder to the disk: " + std::strerror(folderError));
}

// Why a write of `bytes` to `path` failed when the writer (PCL) kept no errno: the file-size limit
// or the free space it exceeds, else 0.
int likelyWriteError(const std::string& path, std::size_t bytes) {
  rlimit limit {};
  if (::getrlimit(RLIMIT_FSIZE, &limit) == 0 && limit.rlim_cur != RLIM_INFINITY && bytes > limit.rlim_cur) return EFBIG;
  const double free = freeBytes(path);
  return free >= 0 && free < static_cast<double>(bytes) ? ENOSPC : 0;
}

}  // namespace

std::string temporaryPathFor(const std::string& path) {
  const fs::path target(path);
  return (target.parent_path() / ("." + target.filename().string() + ".tmp" + std::to_string(getpid()))).string();
}

bool isTemporaryName(const std::string& fileName) {
  const std::size_t tmp = fileName.rfind(".tmp");
  if (fileName.size() < 2 || fileName[0] != '.' || tmp == std::string::npos || tmp < 2) return false;
  const std::string pid = fileName.substr(tmp + 4);
  return !pid.empty() && pid.find_first_not_of("0123456789") == std::string::npos;
}

std::string writeFailure(const std::string& path, std::size_t bytes, int errorNumber) {
  if (errorNumber == 0) errorNumber = likelyWriteError(path, bytes);
  if (errorNumber == 0) return path + ": cannot write (folder missing or not writable?)";
  std::string message = path + ": cannot write: " + std::strerror(errorNumber);
  if (errorNumber == ENOSPC || errorNumber == EDQUOT || errorNumber == EFBIG) {
    message += " (the file needs about " + megabytes(static_cast<double>(bytes));
    const double free = freeBytes(path);
    if (free >= 0) message += ", " + megabytes(free) + " free on its disk";
    message += errorNumber == EFBIG ? "; a file-size limit (ulimit -f) stops it" : "; free some space";
    message += ", then run again: generate with --resume keeps what is done)";
  }
  return message;
}

void moveIntoPlace(const std::string& temporary, const std::string& path) {
  const int fd = ::open(temporary.c_str(), O_RDONLY | O_CLOEXEC);
  const int syncError = fd < 0 ? errno : (::fsync(fd) == 0 ? 0 : errno);
  if (fd >= 0) ::close(fd);
  if (syncError != 0) {
    ::unlink(temporary.c_str());
    throw Error(writeFailure(path, 0, syncError));
  }
  renameIntoPlace(temporary, path);
}

std::string writeTemporaryFile(const std::string& path, const void* data, std::size_t size) {
  const std::string temporary = temporaryPathFor(path);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  if (fd < 0) throw Error(path + ": cannot write: " + std::strerror(errno));
  // A full disk may only show on fsync or close (delayed allocation, NFS): each result counts.
  int error = writeAll(fd, static_cast<const char*>(data), size) ? 0 : errno;
  if (error == 0 && ::fsync(fd) != 0) error = errno;
  if (::close(fd) != 0 && error == 0) error = errno;
  if (error != 0) {
    ::unlink(temporary.c_str());
    throw Error(writeFailure(path, size, error));
  }
  return temporary;
}

void writeFileAtomically(const std::string& path, const void* data, std::size_t size) {
  renameIntoPlace(writeTemporaryFile(path, data, size), path);
}

}  // namespace trellis
