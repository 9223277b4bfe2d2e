#include "trellis/cli/GenerateRun.hpp"

#include <unistd.h>

#include <algorithm>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <sstream>
#include <thread>

#include <tbb/global_control.h>

#include "trellis/core/Error.hpp"
#include "trellis/dataset/CloudFactory.hpp"
#include "trellis/dataset/DatasetRun.hpp"
#include "trellis/dataset/Sha256.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/Manifest.hpp"
#include "trellis/scene/SceneFile.hpp"
#include "trellis/sensor/SensorFile.hpp"

namespace trellis::cli {

namespace {

namespace fs = std::filesystem;

// Everything a cloud depends on, and nothing a run or shard differs in (no threads, no paths of
// the output), so that shards merge into exactly a one-process run.
DatasetInfo datasetInfo(const GenerateArgs& args, const SensorSpec& sensor, const SceneTemplate& scene) {
  DatasetInfo info;
  info.tool = std::string("trellis ") + TRELLIS_VERSION;
  info.scenePath = args.scene;
  info.sceneName = scene.name;
  info.sensorPath = args.sensor;
  info.sensorName = sensor.name;
  info.seed = args.seed;
  info.count = static_cast<std::uint64_t>(args.count);
  info.frame = args.frame;
  info.layout = args.layout;
  info.columnOrder = args.order;
  info.encoding = args.encoding;
  info.kitti = args.kitti;
  info.previews = args.previews;
  info.sceneFile = readWholeFile(args.scene);
  const fs::path sceneFolder = fs::path(args.scene).parent_path().lexically_normal();
  for (const std::string& input : scene.inputFiles) {
    const fs::path normal = fs::path(input).lexically_normal();
    const fs::path relative = normal.lexically_relative(sceneFolder);
    info.sceneInputs.push_back({(relative.empty() ? normal : relative).generic_string(), sha256OfFile(input)});
  }
  // In the order of the stored paths, each once: the same files give the same list from any
  // working folder (two spellings of one file are one input).
  const auto byPath = [](const DatasetInfo::Input& a, const DatasetInfo::Input& b) { return a.path < b.path; };
  std::sort(info.sceneInputs.begin(), info.sceneInputs.end(), byPath);
  info.sceneInputs.erase(std::unique(info.sceneInputs.begin(), info.sceneInputs.end()), info.sceneInputs.end());
  info.sensorFile = readWholeFile(args.sensor);
  const std::string metadata = sensorMetadataPath(args.sensor);
  if (!metadata.empty()) info.sensorMetadataFile = readWholeFile(metadata);
  return info;
}

// A live line on a terminal; on a pipe or file, a plain line every 10 % so logs stay short.
class ProgressPrinter {
 public:
  explicit ProgressPrinter(bool perCloud) : terminal_(isatty(STDERR_FILENO) == 1), perCloud_(perCloud) {}
  void operator()(const RunProgress& p) {
    if (perCloud_) return;
    const double made = static_cast<double>(p.done - p.skipped);
    const double rate = p.seconds > 0 ? made / p.seconds : 0;
    const double eta = rate > 0 ? static_cast<double>(p.total - p.done) / rate : 0;
    std::ostringstream line;
    line << p.done << "/" << p.total << " clouds  " << std::fixed << std::setprecision(1) << rate
         << " clouds/s  ETA " << std::setprecision(0) << eta << " s";
    if (terminal_) {
      std::cerr << "\r" << line.str() << "   " << std::flush;
    } else if (p.done * 10 / p.total != lastTenth_ || p.done == p.total) {
      lastTenth_ = p.done * 10 / p.total;
      std::cerr << line.str() << "\n";
    }
  }
  void finish() const {
    if (terminal_ && !perCloud_) std::cerr << "\n";
  }

 private:
  bool terminal_;
  bool perCloud_;
  std::uint64_t lastTenth_ = 0;
};

}  // namespace

void runGenerate(const GenerateArgs& args) {
  if (args.count < 1) throw Error("--count must be at least 1 (got " + std::to_string(args.count) + ")");
  if (static_cast<std::uint64_t>(args.count) > kMaxClouds)
    throw Error("--count " + std::to_string(args.count) + " is more than a dataset holds (at most " +
                std::to_string(kMaxClouds) + " clouds, named 000000-999999); make several datasets with other seeds");
  if (args.threads < 0) throw Error("--threads must be >= 0 (0 = all cores)");
  if (args.force && args.resume) throw Error("--force and --resume exclude each other: --force remakes the folder, --resume keeps it");
  const ScanOptions scan = scanOptionsNamed(args.frame, args.layout, args.order, "--");
  DatasetOptions options;
  options.encoding = pcdEncodingNamed(args.encoding, "--encoding");
  if (!args.shard.empty()) options.shard = parseShard(args.shard, args.contiguous);

  // Read and check every input before touching the output folder.
  const SensorSpec sensor = loadSensorFile(args.sensor);
  const SceneTemplate scene = loadSceneTemplate(args.scene);

  // More workers than hardware threads only cost memory and time (each holds a cloud and a ray
  // caster), never change a byte: such a count is clamped, and said so.
  const std::size_t cores = std::max(1u, std::thread::hardware_concurrency());
  std::size_t threads = args.threads > 0 ? static_cast<std::size_t>(args.threads) : cores;
  if (threads > cores) {
    std::cerr << "note: --threads " << threads << " is more than the " << cores
              << " hardware threads here; using " << cores << " (the clouds are the same)\n";
    threads = cores;
  }
  tbb::global_control limit(tbb::global_control::max_allowed_parallelism, threads);
  options.out = args.out;
  options.count = static_cast<std::uint64_t>(args.count);
  options.resume = args.resume;
  options.force = args.force;
  options.onNote = [](const std::string& note) { std::cerr << "note: " << note << "\n"; };
  options.kitti = args.kitti;
  options.previews = args.previews;
  options.workers = threads;
  options.dataset = datasetInfo(args, sensor, scene);

  const Scanner scanner(sensor);
  CloudFactory factory(scene, scanner, scan, args.seed, options.workers);
  // Small runs list every cloud (the demo); large ones show progress instead.
  const bool perCloud = args.count <= 50;
  ProgressPrinter progress(perCloud);
  // Listed once its files are whole, so a failed write never lists the cloud it failed on.
  if (perCloud)
    options.onCloud = [&](const CloudRecord& made) {
      std::ostringstream line;
      line << cloudStem(made.index) << ".pcd  " << made.returns << " points";
      for (int c = 1; c < kClassCount; ++c)
        if (made.pointsPerClass[static_cast<std::size_t>(c)] > 0)
          line << "  " << className(static_cast<SemanticClass>(c)) << " "
               << made.pointsPerClass[static_cast<std::size_t>(c)];
      const char* separator = "  -> ";  // the cloud, and a dual-return profile's second returns
      for (const auto& file : made.files)
        if (fs::path(file.first).extension() == ".pcd") {
          line << separator << (fs::path(args.out) / file.first).string();
          separator = ", ";
        }
      line << "\n";
      std::cout << line.str() << std::flush;
    };
  const RunSummary summary = runDataset(
      options, [&](std::uint64_t index, std::size_t worker) { return factory.make(index, worker); },
      [&](const RunProgress& p) { progress(p); });
  progress.finish();

  const RunProgress& p = summary.progress;
  std::uint64_t points = 0;
  for (auto n : summary.pointsPerClass) points += n;
  std::cout << std::fixed << std::setprecision(2) << "made " << (p.done - p.skipped) << " clouds";
  if (p.skipped) std::cout << " (" << p.skipped << " already complete)";
  std::cout << " in " << p.seconds << " s, "
            << (p.seconds > 0 ? static_cast<double>(p.done - p.skipped) / p.seconds : 0.0)
            << " clouds/s; class balance of the returns:";
  for (int c = 1; c < kClassCount; ++c) {
    const auto n = summary.pointsPerClass[static_cast<std::size_t>(c)];
    if (n > 0) std::cout << " " << className(static_cast<SemanticClass>(c)) << " " << std::setprecision(1)
                         << 100.0 * static_cast<double>(n) / static_cast<double>(points) << "%";
  }
  std::cout << "\n";
}

}  // namespace trellis::cli
