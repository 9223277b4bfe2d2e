#pragma once
// FOLDER/.trellis-lock: the one run writing a dataset folder holds it (flock), so a second run
// into the same folder stops at once instead of mixing its files with the first's. The file says
// who holds it ("pid 123 on host node7"); the kernel drops the lock when its process dies, so a
// lock file left by a killed run is taken over by the next run, which is told whose it was. On a
// file system without flock, the pid in the file decides (alive on this host, or another host:
// held).
#include <filesystem>
#include <string>

namespace trellis {

inline constexpr const char* kLockFile = ".trellis-lock";

class FolderLock {
 public:
  // Takes the lock of an existing folder; throws trellis::Error "FOLDER: another trellis run is
  // writing this folder (pid P on host H) ..." while a live run holds it.
  explicit FolderLock(const std::filesystem::path& folder);
  ~FolderLock();  // removes the lock file
  FolderLock(const FolderLock&) = delete;
  FolderLock& operator=(const FolderLock&) = delete;

  // "pid P on host H" of the killed run whose lock file this took over; empty when there was none.
  const std::string& takenOver() const { return takenOver_; }

 private:
  std::filesystem::path path_;
  int fd_ = -1;
  std::string takenOver_;
};

}  // namespace trellis
