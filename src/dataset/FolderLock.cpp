#include "trellis/dataset/FolderLock.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>

#include <fcntl.h>
#include <signal.h>
#include <sys/file.h>
#include <sys/stat.h>
#include <unistd.h>

#include "trellis/core/Error.hpp"

namespace trellis {

namespace {

std::string contentsOf(int fd) {
  std::string text(256, '\0');
  const ssize_t n = ::pread(fd, text.data(), text.size(), 0);
  text.resize(n > 0 ? static_cast<std::size_t>(n) : 0);
  while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
  return text;
}

std::string thisHost() {
  char name[256] = {};
  return ::gethostname(name, sizeof name - 1) == 0 ? name : "unknown";
}

// For file systems without flock: whether "pid P on host H" names a live process (any host but
// this one counts as live, since it cannot be checked from here).
bool heldByLiveProcess(const std::string& holder) {
  unsigned long pid = 0;
  char host[256] = {};
  if (std::sscanf(holder.c_str(), "pid %lu on host %255s", &pid, host) != 2) return false;
  if (thisHost() != host) return true;
  return ::kill(static_cast<pid_t>(pid), 0) == 0 || errno == EPERM;
}

}  // namespace

FolderLock::FolderLock(const std::filesystem::path& folder) : path_(folder / kLockFile) {
  // The last holder removes the file on its way out: a lock taken on a file that is no longer
  // the one at path_ protects nothing, so take the current one (a few tries suffice in practice).
  for (int attempt = 0; attempt < 100; ++attempt) {
    fd_ = ::open(path_.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (fd_ < 0) throw Error(folder.string() + ": cannot write into this folder: " + std::strerror(errno));
    if (::flock(fd_, LOCK_EX | LOCK_NB) != 0) {
      const int error = errno;
      const std::string holder = contentsOf(fd_);
      // A file system without locks (some NFS mounts): the file's pid, if alive here, decides.
      const bool noLocks = error == ENOLCK || error == EOPNOTSUPP || error == ENOSYS;
      if (noLocks && !heldByLiveProcess(holder)) break;
      ::close(fd_);
      fd_ = -1;
      if (error != EWOULDBLOCK && !noLocks) throw Error(path_.string() + ": cannot lock: " + std::strerror(error));
      throw Error(folder.string() + ": another trellis run is writing this folder (" +
                  (holder.empty() ? std::string("starting") : holder) + ", " + path_.string() +
                  "); wait for it to finish, or use another --out");
    }
    struct stat locked {}, current {};
    if (::fstat(fd_, &locked) == 0 && ::stat(path_.c_str(), &current) == 0 && locked.st_ino == current.st_ino &&
        locked.st_dev == current.st_dev)
      break;
    ::close(fd_);
    fd_ = -1;
  }
  if (fd_ < 0) throw Error(path_.string() + ": cannot lock: the file keeps being replaced");
  takenOver_ = contentsOf(fd_);
  const std::string me = "pid " + std::to_string(::getpid()) + " on host " + thisHost() + "\n";
  if (::ftruncate(fd_, 0) != 0 || ::pwrite(fd_, me.data(), me.size(), 0) != static_cast<ssize_t>(me.size())) {
    const int error = errno;
    ::unlink(path_.c_str());
    ::close(fd_);
    throw Error(path_.string() + ": cannot write: " + std::strerror(error));
  }
}

FolderLock::~FolderLock() {
  ::unlink(path_.c_str());
  ::close(fd_);
}

}  // namespace trellis
