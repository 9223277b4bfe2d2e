// trellis realism: measurement statistics of real and simulated organized scans side by side
// (library: src/realism/). Only this file prints.
#include <filesystem>
#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "trellis/cli/Commands.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/realism/RealismPlots.hpp"
#include "trellis/realism/RealismStats.hpp"

namespace trellis::cli {

namespace {

namespace fs = std::filesystem;

struct RealismArgs {
  std::vector<std::string> sets;  // NAME=PATH[,PATH...]
  std::string out;
  std::size_t maxScans = 20;
};

struct ScanSet {
  std::string name;
  std::vector<std::string> files;
};

ScanSet parseSet(const std::string& text, std::size_t maxScans) {
  const auto equals = text.find('=');
  if (equals == std::string::npos || equals == 0 || equals + 1 == text.size())
    throw Error("--set '" + text + "': write NAME=PATH[,PATH...] (a PCD file or a dataset folder)");
  ScanSet set{text.substr(0, equals), {}};
  std::string rest = text.substr(equals + 1);
  for (std::size_t start = 0; start <= rest.size();) {
    const std::size_t comma = std::min(rest.find(',', start), rest.size());
    const std::string path = rest.substr(start, comma - start);
    start = comma + 1;
    if (path.empty()) continue;
    if (fs::is_directory(path)) {
      std::size_t taken = 0;
      for (const fs::path& cloud : listClouds(path))
        if (taken++ < maxScans) set.files.push_back(cloud.string());
    } else if (fs::is_regular_file(path)) {
      set.files.push_back(path);
    } else {
      throw Error(path + ": no such cloud file or dataset folder (in --set " + set.name + ")");
    }
  }
  if (set.files.empty()) throw Error("--set " + set.name + ": names no clouds");
  return set;
}

void runRealism(const RealismArgs& args) {
  if (args.maxScans < 1) throw Error("--max-scans must be at least 1");
  std::vector<ScanSet> sets;
  for (const std::string& text : args.sets) sets.push_back(parseSet(text, args.maxScans));
  const RealismOptions options;
  std::vector<std::string> names;
  std::vector<RealismStats> stats;
  for (const ScanSet& set : sets) {
    std::vector<ScanImage> scans;
    for (const std::string& file : set.files) scans.push_back(readScanImage(file));
    names.push_back(set.name);
    stats.push_back(realismStats(scans, options));
  }
  const std::string table = formatRealismTable(names, stats, options);
  std::cout << table;
  if (args.out.empty()) return;
  std::error_code error;
  fs::create_directories(args.out, error);
  if (error) throw Error(args.out + ": cannot create the output folder: " + error.message());
  writeFileAtomically((fs::path(args.out) / "realism.md").string(), table);
  for (const RealismPlot& plot : realismPlots(names, stats, options)) {
    const std::string path = (fs::path(args.out) / (plot.name + ".png")).string();
    writeFileAtomically(path, plot.png.data(), plot.png.size());
  }
  std::cout << "wrote " << args.out << "/realism.md and its plots\n";
}

}  // namespace

void addRealismCommand(CLI::App& app) {
  auto args = std::make_shared<RealismArgs>();
  CLI::App* cmd = app.add_subcommand(
      "realism",
      "Measurement statistics of organized scans (real frames or Trellis datasets) side by side: "
      "returns per row and range band, range noise from plane fits, mixed pixels at depth edges, "
      "near-field returns, range quantisation, reflectivity and near-IR by range.\n\nExample:\n"
      "  trellis realism --set real=../shared/reference/real-os1 --set sim=out/street --out out/realism");
  cmd->add_option("--set", args->sets, "NAME=PATH[,PATH...]: a set of PCD files and/or dataset folders")
      ->required();
  cmd->add_option("--out", args->out, "Folder for realism.md and the PNG plots (optional)");
  cmd->add_option("--max-scans", args->maxScans, "At most this many clouds from each folder")->capture_default_str();
  cmd->callback([args] { runRealism(*args); });
}

}  // namespace trellis::cli
