#pragma once
// What every fuzz target shares. The readers under test take file paths, so each input is written
// to a file in one folder per process (under the temp directory, removed at exit). A reader may
// reject an input only with trellis::Error, the one-line error the CLI prints; any other
// exception escapes LLVMFuzzerTestOneInput and libFuzzer reports it as a crash.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <fstream>
#include <string>
#include <system_error>

#include <unistd.h>

namespace trellis::fuzz {

// The per-process folder "trellis-fuzz-PID"; `layout` links the repository's meshes/ and sensors/
// beside a scenes/ subfolder so that scene inputs can name the shipped meshes as scenes/ do.
inline const std::filesystem::path& inputFolder() {
  namespace fs = std::filesystem;
  struct Folder {
    fs::path path = fs::temp_directory_path() / ("trellis-fuzz-" + std::to_string(::getpid()));
    Folder() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
      fs::create_directories(path / "scenes");
      for (const char* shared : {"meshes", "sensors"})
        fs::create_directory_symlink(fs::path(TRELLIS_SOURCE_DIR) / shared, path / shared, ignored);
    }
    ~Folder() {
      std::error_code ignored;
      fs::remove_all(path, ignored);
    }
  };
  static const Folder folder;
  return folder.path;
}

// Writes the input to inputFolder()/relative and returns that path.
inline std::string writeInput(const std::uint8_t* data, std::size_t size, const std::string& relative) {
  const std::filesystem::path path = inputFolder() / relative;
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  return path.string();
}

}  // namespace trellis::fuzz
