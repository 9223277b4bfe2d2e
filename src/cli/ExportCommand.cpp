// trellis export: clouds as PLY for viewers without a PCD reader (CloudCompare as Debian ships it).
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

#include "trellis/cli/Commands.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/PlyFile.hpp"
#include "trellis/io/RawPcd.hpp"

namespace trellis::cli {

namespace {

namespace fs = std::filesystem;

struct ExportArgs {
  std::string in;
  std::string out;
};

void runExport(const ExportArgs& args) {
  if (fs::is_regular_file(args.in)) {
    if (fs::path(args.out).extension() != ".ply") throw Error("--out " + args.out + ": name a .ply file for one cloud");
    writeCloudPly(args.out, readRawPcd(args.in), args.in);
    std::cout << "wrote " << args.out << "\n";
    return;
  }
  const auto files = listClouds(args.in);
  std::error_code error;
  const bool madeFolder = !fs::exists(args.out);
  fs::create_directories(args.out, error);
  if (error) throw Error(args.out + ": cannot create the output folder: " + error.message());
  // Every PLY is written into a staging folder first and moved into place only when all were
  // written, so a cloud that fails to read leaves the output folder as it was.
  const fs::path staging = fs::path(args.out) / (".export.tmp" + std::to_string(::getpid()));
  try {
    fs::create_directory(staging);
    for (const fs::path& file : files)
      writeCloudPly((staging / (file.stem().string() + ".ply")).string(), readRawPcd(file.string()),
                    file.string());
    for (const fs::path& file : files) {
      const std::string name = file.stem().string() + ".ply";
      fs::rename(staging / name, fs::path(args.out) / name);
    }
    fs::remove(staging);
  } catch (...) {
    fs::remove_all(staging, error);
    if (madeFolder) fs::remove(args.out, error);
    throw;
  }
  std::cout << "wrote " << files.size() << " PLY clouds to " << args.out << "\n";
}

}  // namespace

void addExportCommand(CLI::App& app) {
  auto args = std::make_shared<ExportArgs>();
  CLI::App* cmd = app.add_subcommand(
      "export",
      "Write clouds as binary PLY for viewers that read no PCD (CloudCompare 2.11 as Debian ships it): one "
      "vertex per return, every PCD field beside x y z as a vertex property scalar_FIELD (CloudCompare loads "
      "each as the scalar field FIELD: intensity, t, "
      "reflectivity, ring, ambient, range, label, instance), plus row and column of organized clouds.\n\n"
      "Examples:\n"
      "  trellis export out/eval/clouds/000000.pcd --out cloud.ply\n"
      "  trellis export out/eval --out out/eval-ply     # every cloud of a dataset or prediction folder");
  cmd->add_option("IN", args->in, "A .pcd file, or a folder of clouds (DIR/clouds/*.pcd or DIR/*.pcd)")->required();
  cmd->add_option("--out", args->out, "Output .ply file (for one cloud) or folder")->required();
  cmd->callback([args] { runExport(*args); });
}

}  // namespace trellis::cli
