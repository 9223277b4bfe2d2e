#include "trellis/segmenter/evaluation/EvaluationInputs.hpp"

#include <filesystem>

#include "trellis/core/Error.hpp"
#include "trellis/io/DatasetFolder.hpp"

namespace fs = std::filesystem;

namespace trellis::eval {

std::vector<CloudPair> matchClouds(const std::string& truthDir, const std::string& predictionDir,
                                   std::string& truthManifest) {
  const CloudListing listing = listDatasetClouds(truthDir);
  const std::vector<fs::path>& truthFiles = listing.clouds;
  truthManifest = listing.manifest;
  std::error_code ec;
  if (!fs::is_directory(predictionDir, ec)) throw Error(predictionDir + ": no such folder");
  const fs::path predFolder = cloudFolderOf(predictionDir);
  std::vector<CloudPair> pairs;
  pairs.reserve(truthFiles.size());
  for (const fs::path& truth : truthFiles) {
    CloudPair pair;
    pair.name = truth.stem().string();
    pair.truthPath = truth.string();
    pair.predictionPath = (predFolder / (pair.name + ".pcd")).string();
    if (!fs::is_regular_file(pair.predictionPath, ec))
      throw Error(pair.predictionPath + ": missing prediction for truth cloud " + pair.truthPath);
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

std::optional<PositiveClasses> readDatasetPositiveClasses(const std::string& truthDir, std::string& source) {
  const std::optional<DatasetInfo> dataset = readDatasetInfo(truthDir);
  if (!dataset) return std::nullopt;
  source = (fs::path(truthDir) / kDatasetYamlFile).string();
  return PositiveClasses::of(dataset->positiveClasses);
}

SegmenterRun readSegmenterRun(const std::string& predictionDir) {
  SegmenterRun run;
  std::error_code ec;
  const fs::path timings = fs::path(predictionDir) / kTimingsFile;
  if (fs::is_regular_file(timings, ec)) {
    run.timingsPath = timings.string();
    run.timings = readTimingsCsv(run.timingsPath);
  }
  const fs::path config = fs::path(predictionDir) / kSegmentYamlFile;
  if (fs::is_regular_file(config, ec)) {
    const SegmentYaml segment = readSegmentYaml(config.string());
    run.configPath = config.string();
    run.configName = segment.name;
    run.configImplementation = segment.implementation;
    run.configText = segment.text;
  }
  return run;
}

}  // namespace trellis::eval
