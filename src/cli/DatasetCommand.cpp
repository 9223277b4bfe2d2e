// trellis dataset ...: operations on a generated dataset folder.
#include <filesystem>
#include <iostream>
#include <memory>

#include <pcl/conversions.h>

#include "trellis/cli/Commands.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/dataset/DatasetRun.hpp"
#include "trellis/dataset/PaperCut.hpp"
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

void runCut(const CutArgs& args) {
  if (args.points < 1) throw Error("--points must be at least 1");
  const auto files = listClouds(args.in);
  const fs::path outClouds = fs::path(args.out) / kCloudsFolder;
  std::error_code error;
  fs::create_directories(outClouds, error);
  if (error) throw Error(outClouds.string() + ": cannot create the output folder: " + error.message());

  std::size_t short_ = 0, before = 0, after = 0;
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
    writeCloud((outClouds / files[i].filename()).string(), cut.cloud, PcdEncoding::kBinary);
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
      "paper.\n\nExample:\n  trellis dataset cut --in out/eval --out out/eval25k --points 25000");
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
