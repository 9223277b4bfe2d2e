#include "trellis/segmenter/run/SegmentRun.hpp"

#include <algorithm>
#include <filesystem>
#include <mutex>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>

#include "trellis/core/Error.hpp"
#include "trellis/core/Percentile.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/CloudReader.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/PredictionFolder.hpp"
#include "trellis/sensor/SensorFile.hpp"
#include "trellis/sensor/ScanGeometryOf.hpp"

namespace fs = std::filesystem;

namespace trellis::segmenter {

namespace {

struct CloudOutcome {
  CloudSegmentation segmentation;
  bool written = false;
};

// The vendor metadata a sensor YAML names: recorded in dataset.yaml since it has held it, else
// (older datasets) read beside the sensor file named there, if that is still on disk.
std::string metadataText(const DatasetInfo& info) {
  if (!info.sensorMetadataFile.empty()) return info.sensorMetadataFile;
  const std::string named = sensorTextMetadataName(info.sensorFile);
  if (named.empty() || info.sensorPath.empty()) return "";
  const fs::path path = fs::path(info.sensorPath).parent_path() / named;
  std::error_code ec;
  return fs::is_regular_file(path, ec) ? readWholeFile(path.string()) : "";
}

}  // namespace

std::optional<ScanGeometry> datasetScanGeometry(const std::string& inputDir) {
  const std::optional<DatasetInfo> info = readDatasetInfo(inputDir);
  if (!info || info->sensorFile.empty()) return std::nullopt;
  const std::string source = (fs::path(inputDir) / kDatasetYamlFile).string() + " (sensor_file)";
  const std::string metadata = metadataText(*info);
  // A sensor naming a metadata file that is neither recorded nor on disk any more: the clouds are
  // still what they are, only their grid is unknown, as for any other folder of clouds.
  if (metadata.empty() && !sensorTextMetadataName(info->sensorFile).empty()) return std::nullopt;
  const SensorSpec sensor = sensorFromText(info->sensorFile, source, metadata);
  // The frame the points were written in (generate --frame).
  return scanGeometryOf(sensor, pointFrameNamed(info->frame, (fs::path(inputDir) / kDatasetYamlFile).string() + ": frame"));
}

SegmentRunResult segmentDataset(const Segmenter& segmenter, const SegmentRunOptions& options) {
  const CloudListing listing = listDatasetClouds(options.inputDir);
  const std::vector<fs::path>& clouds = listing.clouds;
  SegmentRunResult result;
  result.cloudsManifest = listing.manifest;
  if (const std::optional<ScanGeometry> scan = datasetScanGeometry(options.inputDir)) {
    result.scan = *scan;
    result.scanSource = (fs::path(options.inputDir) / kDatasetYamlFile).string();
  }
  const fs::path outDir = options.outputDir;
  const fs::path outClouds = outDir / kCloudsFolder;
  std::error_code ec;
  const bool outExisted = fs::exists(outDir, ec), cloudsExisted = fs::exists(outClouds, ec);
  fs::create_directories(outClouds, ec);
  if (ec) throw Error(outClouds.string() + ": cannot create folder (" + ec.message() + ")");
  // All or nothing: a failed run leaves no partial set of clouds behind (each file is whole
  // anyway, written to a temporary name and renamed), nor the folders it made for them.
  std::vector<fs::path> written;
  const auto undo = [&] {
    std::error_code ignored;
    for (const fs::path& path : written) fs::remove(path, ignored);
    if (!cloudsExisted) fs::remove(outClouds, ignored);  // only when empty
    if (!outExisted) fs::remove(outDir, ignored);
  };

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
          thread_local bool warmed = false;
          for (std::size_t i = range.begin(); i != range.end(); ++i) {
            try {
              LabelledCloud cloud = readLabelledCloud(clouds[i].string());
              cloud.scan = result.scan;
              if (!warmed) {
                segmenter.segment(cloud);
                warmed = true;
              }
              const SegmentResult segmented = segmenter.segment(cloud);
              writePredictionCloud((outClouds / clouds[i].filename()).string(), cloud, segmented.structure);
              CloudOutcome& o = outcomes[i];
              o.written = true;
              CloudSegmentation& s = o.segmentation;
              s.name = clouds[i].stem().string();
              s.points = cloud.points.size();
              s.structure = static_cast<std::size_t>(
                  std::count(segmented.structure.begin(), segmented.structure.end(), std::uint8_t{1}));
              // Kept as timings.csv holds them, so every figure taken from the result equals the
              // one the evaluator takes from the file.
              for (const StageTime& stage : segmented.stages)
                s.stages.push_back({stage.stage, asWrittenInTimings(stage.ms)});
              s.totalMs = asWrittenInTimings(segmented.totalMs);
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
  for (std::size_t i = 0; i < clouds.size(); ++i)
    if (outcomes[i].written) written.push_back(outClouds / clouds[i].filename());
  if (firstFailure < clouds.size()) {
    undo();
    throw Error(failure);
  }

  std::vector<CloudTimes> timings;
  std::vector<double> totals;
  for (CloudOutcome& outcome : outcomes) {
    const CloudSegmentation& s = outcome.segmentation;
    CloudTimes times{s.name, {}, s.totalMs};
    for (const StageTime& stage : s.stages) times.stages.emplace_back(stage.stage, stage.ms);
    timings.push_back(std::move(times));
    totals.push_back(s.totalMs);
    result.clouds.push_back(std::move(outcome.segmentation));
  }
  try {
    writeTimingsCsv(outDir, timings);
    written.push_back(outDir / kTimingsFile);
    writeSegmentYaml(outDir, toYaml(segmenter.config()));
  } catch (...) {
    undo();
    throw;
  }
  result.medianTotalMs = median(totals);
  return result;
}

}  // namespace trellis::segmenter
