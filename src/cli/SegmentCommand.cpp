// trellis segment: runs the segmenter over a folder of PCD clouds, writes x y z label clouds, the
// per-stage timings and the resolved config. Clouds run in parallel (TBB), each single-threaded.
#include <algorithm>
#include <atomic>
#include <filesystem>
#include <iostream>
#include <malloc.h>
#include <memory>
#include <mutex>
#include <sstream>
#include <string>
#include <vector>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "cli/Commands.hpp"
#include "cli/Paths.hpp"
#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "io/CloudReader.hpp"
#include "segmenter/LabelledPcdWriter.hpp"
#include "segmenter/Segmenter.hpp"

namespace trellis::cli {

namespace {

namespace fs = std::filesystem;
namespace seg = trellis::segmenter;

struct SegmentOptions {
  std::string config, in, out, implementation;
  int threads = 0;
};

// DIR/clouds/*.pcd when DIR has a clouds/ folder (a Trellis dataset), else DIR/*.pcd.
std::vector<fs::path> listClouds(const std::string& in) {
  std::error_code ec;
  if (!fs::is_directory(in, ec)) throw Error(in + ": input folder does not exist");
  const fs::path folder = fs::is_directory(fs::path(in) / "clouds", ec) ? fs::path(in) / "clouds" : fs::path(in);
  std::vector<fs::path> clouds;
  for (const auto& entry : fs::directory_iterator(folder, ec))
    if (entry.is_regular_file() && entry.path().extension() == ".pcd") clouds.push_back(entry.path());
  if (ec) throw Error(folder.string() + ": cannot list folder (" + ec.message() + ")");
  if (clouds.empty()) throw Error(folder.string() + ": no .pcd clouds found");
  std::sort(clouds.begin(), clouds.end());
  return clouds;
}

// A path, or the name of a shipped config ("hybrid" -> segmenter/configs/hybrid.yaml).
std::string resolveConfig(const std::string& config) {
  std::error_code ec;
  if (config.find('/') != std::string::npos || fs::exists(config, ec)) return bundledFile(config);
  const std::string shipped = "segmenter/configs/" + config +
                              (fs::path(config).extension() == ".yaml" ? "" : ".yaml");
  const std::string found = bundledFile(shipped);
  return fs::exists(found, ec) ? found : config;
}

struct CloudOutcome {
  std::vector<seg::StageTime> stages;
  double totalMs = 0;
  std::size_t points = 0, structure = 0;
  bool written = false;
};

std::string formatMs(double ms) {
  std::ostringstream s;
  s.precision(4);
  s << std::fixed << ms;
  return s.str();
}

void runSegment(const SegmentOptions& options) {
  seg::SegmenterConfig config = seg::loadSegmenterConfig(resolveConfig(options.config));
  if (!options.implementation.empty())
    config.implementation = seg::parseImplementation(options.implementation);
  const std::vector<fs::path> clouds = listClouds(options.in);
  const fs::path outClouds = fs::path(options.out) / "clouds";
  std::error_code ec;
  fs::create_directories(outClouds, ec);
  if (ec) throw Error(outClouds.string() + ": cannot create folder (" + ec.message() + ")");

  // Keep freed per-cloud buffers in the heap instead of returning them to the OS: each cloud's
  // few MB would otherwise be page-faulted in afresh, which costs more than the fast path itself
  // on a VM. Process-wide, so it is set here at the edge and not in the library.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  const std::unique_ptr<seg::Segmenter> segmenter = seg::makeSegmenter(config);
  std::vector<CloudOutcome> outcomes(clouds.size());
  std::mutex errorMutex;
  std::size_t firstFailure = clouds.size();
  std::string failure;
  tbb::task_group_context context;
  const int threads = options.threads > 0 ? options.threads : tbb::this_task_arena::max_concurrency();
  tbb::task_arena arena(threads);
  arena.execute([&] {
    tbb::parallel_for(
        tbb::blocked_range<std::size_t>(0, clouds.size(), 1),
        [&](const tbb::blocked_range<std::size_t>& range) {
          // Warm-up: each worker's first cloud runs twice and the second run is recorded, so
          // first-touch page faults and lazy initialisation stay out of the timings.
          thread_local bool warmed = false;
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            try {
              const LabelledCloud cloud = readLabelledCloud(clouds[i].string());
              if (!warmed) {
                segmenter->segment(cloud);
                warmed = true;
              }
              const seg::SegmentResult result = segmenter->segment(cloud);
              seg::writeLabelledPcd((outClouds / clouds[i].filename()).string(), cloud, result.structure);
              CloudOutcome& o = outcomes[i];
              o.written = true;
              o.stages = result.stages;
              o.totalMs = result.totalMs;
              o.points = cloud.points.size();
              o.structure = static_cast<std::size_t>(std::count(result.structure.begin(), result.structure.end(), 1));
            } catch (const std::exception& e) {
              const std::lock_guard<std::mutex> lock(errorMutex);
              if (i < firstFailure) {
                firstFailure = i;
                failure = e.what();
              }
              context.cancel_group_execution();
            }
          }
        },
        context);
  });
  if (firstFailure < clouds.size()) {
    // All or nothing: a failed run leaves no partial set of clouds behind (each file is whole
    // anyway, written to a temp name and renamed).
    for (std::size_t i = 0; i < clouds.size(); ++i)
      if (outcomes[i].written) fs::remove(outClouds / clouds[i].filename(), ec);
    throw Error(failure);
  }

  std::ostringstream csv;
  csv << "cloud,stage,ms\n";
  std::vector<double> totals;
  for (std::size_t i = 0; i < clouds.size(); ++i) {
    const std::string name = clouds[i].stem().string();
    for (const auto& s : outcomes[i].stages) csv << name << "," << s.stage << "," << formatMs(s.ms) << "\n";
    csv << name << ",total," << formatMs(outcomes[i].totalMs) << "\n";
    totals.push_back(outcomes[i].totalMs);
  }
  trellis::writeFileAtomically((fs::path(options.out) / "timings.csv").string(), csv.str());
  trellis::writeFileAtomically((fs::path(options.out) / "segment.yaml").string(),
                           "# Resolved segmenter config of this run (trellis segment).\n" + seg::toYaml(config));
  std::sort(totals.begin(), totals.end());
  std::cout << "segmented " << clouds.size() << " clouds with '" << config.name << "' ("
            << seg::implementationName(config.implementation) << "), median "
            << formatMs(totals[totals.size() / 2]) << " ms per cloud -> " << options.out << "\n";
}

}  // namespace

void addSegmentCommand(CLI::App& app) {
  auto options = std::make_shared<SegmentOptions>();
  CLI::App* cmd = app.add_subcommand(
      "segment",
      "Segment clouds into structure (label 1) vs not (label 0) with the ICINCO 2023 pipeline.\n"
      "Reads IN/clouds/*.pcd (or IN/*.pcd): Trellis clouds, the authors' PointXYZL /\n"
      "PointXYZLNormal / PointXYZI clouds, or unlabelled x y z clouds. Writes OUT/clouds/<name>.pcd\n"
      "(binary, fields x y z label, same width/height/order as the input; no-return points keep\n"
      "NaN and label 0), OUT/timings.csv (cloud,stage,ms; segmenter only, no I/O; each worker's\n"
      "first cloud is run twice and the second run recorded) and OUT/segment.yaml (resolved config).\n\n"
      "Example:\n"
      "  trellis segment --config segmenter/configs/hybrid.yaml --in out/eval --out out/pred "
      "--threads 2");
  cmd->add_option("--config", options->config,
                  "segmenter YAML, e.g. segmenter/configs/hybrid.yaml, or the name of a shipped\n"
                  "config: ratio, module, hybrid, without_coarse, without_fine, improved")
      ->required();
  cmd->add_option("--in", options->in, "folder of input clouds, e.g. out/eval (uses out/eval/clouds/ if present)")
      ->required();
  cmd->add_option("--out", options->out, "output folder, e.g. out/pred (created if missing)")->required();
  cmd->add_option("--threads", options->threads,
                  "clouds segmented in parallel, e.g. --threads 2 (default 0 = all cores; each cloud\n"
                  "is single-threaded, so --threads 1 gives clean per-cloud timings)")
      ->check(CLI::NonNegativeNumber);
  cmd->add_option("--implementation", options->implementation,
                  "override the config's implementation: reference (PCL classes, as the authors)\n"
                  "or fast (shared range-image neighbourhood), e.g. --implementation reference")
      ->check(CLI::IsMember({"reference", "fast"}));
  cmd->callback([options] { runSegment(*options); });
}

}  // namespace trellis::cli
