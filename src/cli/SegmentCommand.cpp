// trellis segment: the options; the run itself is segmentDataset (segmenter/run/SegmentRun.hpp).
#include <filesystem>
#include <iostream>
#include <malloc.h>
#include <memory>
#include <sstream>
#include <string>

#include "trellis/cli/Commands.hpp"
#include "trellis/cli/Paths.hpp"
#include "trellis/segmenter/Segmenter.hpp"
#include "trellis/segmenter/run/SegmentRun.hpp"

namespace trellis::cli {

namespace {

namespace fs = std::filesystem;
namespace seg = trellis::segmenter;

struct SegmentOptions {
  std::string config, in, out, implementation;
  int threads = 0;
};

// A path, or the name of a shipped config ("hybrid" -> segmenter/configs/hybrid.yaml).
std::string resolveConfig(const std::string& config) {
  std::error_code ec;
  if (config.find('/') != std::string::npos || fs::exists(config, ec)) return bundledFile(config);
  const std::string shipped = "segmenter/configs/" + config +
                              (fs::path(config).extension() == ".yaml" ? "" : ".yaml");
  const std::string found = bundledFile(shipped);
  return fs::exists(found, ec) ? found : config;
}

void runSegment(const SegmentOptions& options) {
  seg::SegmenterConfig config = seg::loadSegmenterConfig(resolveConfig(options.config));
  if (!options.implementation.empty())
    config.implementation = seg::parseImplementation(options.implementation);
  // Keep freed per-cloud buffers in the heap instead of returning them to the OS: each cloud's
  // few MB would otherwise be page-faulted in afresh, which costs more than the fast path itself
  // on a VM. Process-wide, so it is set here at the edge and not in the library.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  const std::unique_ptr<seg::Segmenter> segmenter = seg::makeSegmenter(config);
  seg::SegmentRunOptions run;
  run.inputDir = options.in;
  run.outputDir = options.out;
  run.threads = options.threads;
  const seg::SegmentRunResult result = seg::segmentDataset(*segmenter, run);
  std::ostringstream median;
  median.precision(4);
  median << std::fixed << result.medianTotalMs;
  std::cout << "segmented " << result.clouds.size() << " clouds"
            << (result.cloudsManifest.empty() ? "" : " (those " + result.cloudsManifest + " lists)") << " with '" << config.name << "' ("
            << seg::implementationName(config.implementation) << "), median " << median.str()
            << " ms per cloud -> " << options.out << "\n";
}

}  // namespace

void addSegmentCommand(CLI::App& app) {
  auto options = std::make_shared<SegmentOptions>();
  CLI::App* cmd = app.add_subcommand(
      "segment",
      "Segment clouds into structure (label 1) vs not (label 0) with the ICINCO 2023 pipeline.\n"
      "Predictions are binary: 1 is structure here, while truth clouds use the class ids (structure\n"
      "= 2); 'trellis evaluate' compares 1 with the truth's positive_classes.\n"
      "Reads the clouds IN/manifest.jsonl lists, else IN/clouds/*.pcd (or IN/*.pcd): Trellis clouds,\n"
      "the authors' PointXYZL / PointXYZLNormal / PointXYZI clouds, or unlabelled x y z clouds.\n"
      "Writes OUT/clouds/<name>.pcd\n"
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
