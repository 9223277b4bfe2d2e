#pragma once
// Unique temporary folders for the tests. `ctest -j` runs many test processes at once (every
// test case is its own process), so a fixed folder name would let two of them write into one
// folder. Each folder made here is removed when the test process exits; set
// TRELLIS_KEEP_TEST_FILES=1 to keep them for a look after a failure.
#include <atomic>
#include <cstdlib>
#include <filesystem>
#include <mutex>
#include <string>
#include <vector>

#include <unistd.h>

namespace trellis::test {

namespace detail {
struct TempFolders {
  std::mutex mutex;
  std::vector<std::filesystem::path> made;
  ~TempFolders() {
    if (std::getenv("TRELLIS_KEEP_TEST_FILES")) return;
    std::error_code ignored;
    for (const auto& folder : made) std::filesystem::remove_all(folder, ignored);
  }
};
inline TempFolders& tempFolders() {
  static TempFolders folders;
  return folders;
}
}  // namespace detail

// A fresh, empty folder "trellis-NAME-PID-N" under the temp directory.
inline std::filesystem::path uniqueTempFolder(const std::string& name) {
  static std::atomic<int> counter{0};
  const std::filesystem::path folder =
      std::filesystem::temp_directory_path() /
      ("trellis-" + name + "-" + std::to_string(::getpid()) + "-" + std::to_string(counter++));
  std::filesystem::remove_all(folder);
  std::filesystem::create_directories(folder);
  detail::TempFolders& folders = detail::tempFolders();
  const std::lock_guard<std::mutex> lock(folders.mutex);
  folders.made.push_back(folder);
  return folder;
}

}  // namespace trellis::test
