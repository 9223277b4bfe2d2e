// trellis dataset ...: operations on a generated dataset folder.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>

#include <unistd.h>

#include <pcl/conversions.h>

#include "trellis/cli/Commands.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/dataset/DatasetRun.hpp"
#include "trellis/dataset/PaperCut.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/PcdFile.hpp"
#include "trellis/io/RawPcd.hpp"

namespace trellis::cli {

namespace {

namespace fs = std::filesystem;

struct CutArgs {
  std::string in;
  std::string out;
  std::size_t points = 25000;
  std::uint64_t seed = 0;
};

// What marks a folder as a cut's own: only such a folder (or a new or empty one) is written, so a
// cut never mixes its clouds into a generated dataset or overwrites its own input.
constexpr const char* kCutRecord = "cut.yaml";

bool holdsAnything(const fs::path& folder) {
  std::error_code error;
  return fs::is_directory(folder, error) && fs::directory_iterator(folder, error) != fs::directory_iterator();
}

// A cut's folder: it holds cut.yaml, or (written before cuts recorded themselves) nothing but
// clouds/*.pcd.
bool isCutFolder(const fs::path& folder) {
  if (fs::is_regular_file(folder / kCutRecord)) return true;
  if (!fs::is_directory(folder / kCloudsFolder)) return false;
  for (const auto& entry : fs::directory_iterator(folder))
    if (entry.path().filename() != kCloudsFolder) return false;
  for (const auto& entry : fs::directory_iterator(folder / kCloudsFolder))
    if (!entry.is_regular_file() || entry.path().extension() != ".pcd") return false;
  return true;
}

void runCut(const CutArgs& args) {
  if (args.points < 1) throw Error("--points must be at least 1");
  const fs::path out(args.out);
  std::error_code error;
  const fs::path inPath = fs::weakly_canonical(args.in, error), outPath = fs::weakly_canonical(out, error);
  if (!inPath.empty() && inPath == outPath) throw Error("--out " + args.out + " is the input folder; cut into a new folder");
  if (fs::exists(out, error) && !fs::is_directory(out, error)) throw Error(args.out + ": is a file, not a folder");
  if (holdsAnything(out) && !isCutFolder(out))
    throw Error(args.out + ": not empty and not made by `dataset cut`; cut into a new or empty --out folder");
  const auto files = listClouds(args.in);
  const bool madeFolder = !fs::exists(out, error);
  fs::create_directories(out, error);
  if (error) throw Error(args.out + ": cannot create the output folder: " + error.message());
  // The clouds are written into a staging folder and replace an earlier cut's clouds/ only when all
  // were written: a cloud that fails to read leaves the folder as it was.
  const fs::path staging = out / (".cut.tmp" + std::to_string(::getpid()));
  const fs::path outClouds = out / kCloudsFolder;
  std::size_t short_ = 0, before = 0, after = 0;
  try {
    fs::create_directory(staging);
    for (std::size_t i = 0; i < files.size(); ++i) {
      // Through io's guarded reader: PCL's own can crash on arbitrary bytes.
      const pcl::PCLPointCloud2 raw = readRawPcd(files[i].string());
      if (!findField(raw, "label") || !findField(raw, "instance"))
        throw Error(files[i].string() + ": not a Trellis PCD (needs the label and instance fields)");
      Cloud cloud;
      pcl::fromPCLPointCloud2(raw, cloud);
      // The cloud's own number keys its draws, so cutting a subset reproduces the same files.
      std::uint64_t index = i;
      try {
        index = std::stoull(files[i].stem().string());
      } catch (const std::exception&) {
      }
      const PaperCutResult cut = cutGroundToSize(cloud, args.points, args.seed, index);
      before += cut.cloud.size() + cut.droppedGround;
      after += cut.cloud.size();
      short_ += cut.reachedTarget ? 0 : 1;
      writeCloud((staging / files[i].filename()).string(), cut.cloud, PcdEncoding::kBinary);
    }
    fs::remove_all(outClouds);
    fs::rename(staging, outClouds);
    writeFileAtomically((out / kCutRecord).string(), "# trellis dataset cut: this folder's clouds/ are a cut of\nin: " +
                                                        inPath.string() + "\npoints: " + std::to_string(args.points) +
                                                        "\nseed: " + std::to_string(args.seed) + "\n");
  } catch (...) {
    fs::remove_all(staging, error);
    if (madeFolder) fs::remove_all(out, error);
    throw;
  }
  std::cout << "cut " << files.size() << " clouds to " << args.points << " points by dropping ground only: "
            << before / files.size() << " -> " << after / files.size() << " returns per cloud on average";
  if (short_ > 0) std::cout << "; " << short_ << " clouds kept more (non-ground alone exceeded the target)";
  std::cout << "\n";
}

}  // namespace

void addDatasetCommand(CLI::App& app) {
  CLI::App* dataset = app.add_subcommand("dataset", "Operations on dataset folders.");
  dataset->require_subcommand(1);
  auto cut = std::make_shared<CutArgs>();
  CLI::App* cmd = dataset->add_subcommand(
      "cut",
      "The ICINCO 2023 authors' protocol: cut every cloud to --points returns by dropping random "
      "ground points only (output is dense). It skews metrics; use it only to compare with the "
      "paper. --out is a new or empty folder, or an earlier cut's (its clouds are replaced).\n\nExample:\n  trellis dataset cut --in out/eval --out out/eval25k --points 25000");
  cmd->add_option("--in", cut->in, "Dataset folder (its clouds/ subfolder is used if present)")->required();
  cmd->add_option("--out", cut->out, "Output folder; clouds go to OUT/clouds/")->required();
  cmd->add_option("--points", cut->points, "Points per cloud after the cut")->capture_default_str();
  cmd->add_option("--seed", cut->seed, "Seed of the random choice of ground points")->capture_default_str();
  cmd->callback([cut] { runCut(*cut); });

  auto verifyFolder = std::make_shared<std::string>();
  CLI::App* verify = dataset->add_subcommand(
      "verify",
      "Check a dataset folder against its manifest and dataset.yaml: every cloud dataset.yaml counts "
      "listed, every listed file present with the recorded sha256 and inside the folder, no file the "
      "manifest does not list (another run's, a killed run's). Exits non-zero when anything is wrong; "
      "each problem says how to fix it.\n\nExample:\n"
      "  trellis dataset verify out/train");
  verify->add_option("folder", *verifyFolder, "Dataset folder")->required();
  verify->callback([verifyFolder] {
    const auto problems = verifyDataset(*verifyFolder);
    for (const auto& problem : problems) std::cout << problem << "\n";
    if (!problems.empty())
      throw Error(*verifyFolder + ": " + std::to_string(problems.size()) + " problem(s), each above with its fix");
    std::cout << *verifyFolder << ": ok\n";
  });

  auto merge = std::make_shared<std::pair<std::vector<std::string>, std::string>>();
  CLI::App* mergeCmd = dataset->add_subcommand(
      "merge",
      "Join the shard folders of one run (generate --shard K/N) into one dataset whose manifest "
      "equals a one-process run's. Every shard of the run must be named; --out must be new or "
      "empty.\n\nExample:\n  trellis dataset merge --out out/train out/shard-0 "
      "out/shard-1 out/shard-2 out/shard-3");
  mergeCmd->add_option("shards", merge->first, "Shard folders")->required();
  mergeCmd->add_option("--out", merge->second, "Merged dataset folder")->required();
  mergeCmd->callback([merge] {
    std::vector<fs::path> shards(merge->first.begin(), merge->first.end());
    mergeDatasets(shards, merge->second);
    std::cout << "merged " << shards.size() << " shards -> " << merge->second << "\n";
  });
}

}  // namespace trellis::cli
