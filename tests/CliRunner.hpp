#pragma once
// Runs the built `trellis` binary from the source tree and captures its exit code and output,
// for the CLI tests.
#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include "TempFolder.hpp"

namespace trellis::test {

namespace fs = std::filesystem;
inline const std::string kSource = TRELLIS_SOURCE_DIR;
inline const std::string kTrellis = TRELLIS_BINARY;

struct CliRun {
  int exitCode;
  std::string out;
  std::string err;
};

inline std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream buffer;
  buffer << in.rdbuf();
  return buffer.str();
}

// Every file's relative path and bytes, in order: equal strings mean byte-identical trees.
inline std::string treeDigest(const fs::path& root) {
  std::vector<fs::path> files;
  for (const auto& entry : fs::recursive_directory_iterator(root))
    if (entry.is_regular_file()) files.push_back(fs::relative(entry.path(), root));
  std::sort(files.begin(), files.end());
  std::string digest;
  for (const auto& f : files) digest += f.string() + "\n" + slurp(root / f);
  return digest;
}

// A fresh, empty folder of its own under the temp directory (TempFolder.hpp).
inline fs::path scratch(const std::string& name) { return uniqueTempFolder("cli-" + name); }

// `trellis ARGS` run from the source tree; stdout and stderr land in `dir`.
inline CliRun runTrellis(const std::string& args, const fs::path& dir) {
  const std::string command = "cd '" + kSource + "' && '" + kTrellis + "' " + args + " > '" +
                              (dir / "stdout").string() + "' 2> '" + (dir / "stderr").string() + "'";
  const int status = std::system(command.c_str());
  return {WEXITSTATUS(status), slurp(dir / "stdout"), slurp(dir / "stderr")};
}

}  // namespace trellis::test
