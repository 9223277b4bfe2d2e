#include "segmenter/evaluation/EvaluationInputs.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <pcl/PCLPointCloud2.h>
#include <pcl/common/io.h>
#include <pcl/io/pcd_io.h>
#include <yaml-cpp/yaml.h>

#include "core/Error.hpp"
#include "io/AtomicFile.hpp"
#include "core/Yaml.hpp"
#include "segmenter/evaluation/Format.hpp"

namespace fs = std::filesystem;

namespace trellis::eval {

namespace {

fs::path cloudFolder(const std::string& dir) {
  const fs::path clouds = fs::path(dir) / "clouds";
  std::error_code ec;
  return fs::is_directory(clouds, ec) ? clouds : fs::path(dir);
}

template <typename T>
T readScalar(const std::uint8_t* at) {
  T value;
  std::memcpy(&value, at, sizeof(T));
  return value;
}

// Any numeric PCD type, so a prediction written with float or uint8 labels reads too.
double labelAt(const std::uint8_t* at, std::uint8_t datatype) {
  switch (datatype) {
    case pcl::PCLPointField::INT8: return readScalar<std::int8_t>(at);
    case pcl::PCLPointField::UINT8: return readScalar<std::uint8_t>(at);
    case pcl::PCLPointField::INT16: return readScalar<std::int16_t>(at);
    case pcl::PCLPointField::UINT16: return readScalar<std::uint16_t>(at);
    case pcl::PCLPointField::INT32: return readScalar<std::int32_t>(at);
    case pcl::PCLPointField::UINT32: return readScalar<std::uint32_t>(at);
    case pcl::PCLPointField::FLOAT32: return static_cast<double>(readScalar<float>(at));
    case pcl::PCLPointField::FLOAT64: return readScalar<double>(at);
    default: return -1.0;
  }
}

std::string scalarOrEmpty(const YAML::Node& node) {
  return node && node.IsScalar() ? node.as<std::string>() : std::string();
}

}  // namespace

std::vector<std::string> listPcdFiles(const std::string& dir) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw Error(dir + ": not a folder");
  const fs::path folder = cloudFolder(dir);
  std::vector<std::string> files;
  for (const auto& entry : fs::directory_iterator(folder, ec)) {
    if (entry.is_regular_file() && entry.path().extension() == ".pcd") {
      files.push_back(entry.path().string());
    }
  }
  if (ec) throw Error(folder.string() + ": cannot list: " + ec.message());
  std::sort(files.begin(), files.end());
  return files;
}

std::vector<CloudPair> matchClouds(const std::string& truthDir, const std::string& predictionDir) {
  const std::vector<std::string> truthFiles = listPcdFiles(truthDir);
  if (truthFiles.empty()) {
    throw Error(cloudFolder(truthDir).string() + ": no truth clouds (*.pcd) to evaluate");
  }
  std::error_code ec;
  if (!fs::is_directory(predictionDir, ec)) throw Error(predictionDir + ": not a folder");
  const fs::path predFolder = cloudFolder(predictionDir);
  std::vector<CloudPair> pairs;
  pairs.reserve(truthFiles.size());
  for (const std::string& truth : truthFiles) {
    CloudPair pair;
    pair.name = fs::path(truth).stem().string();
    pair.truthPath = truth;
    pair.predictionPath = (predFolder / (pair.name + ".pcd")).string();
    if (!fs::is_regular_file(pair.predictionPath, ec)) {
      throw Error(pair.predictionPath + ": missing prediction for truth cloud " + truth);
    }
    pairs.push_back(std::move(pair));
  }
  return pairs;
}

PredictedLabels readPredictedLabels(const std::string& path) {
  pcl::PCLPointCloud2 cloud;
  if (pcl::io::loadPCDFile(path, cloud) < 0) throw Error(path + ": cannot read as PCD");
  const auto field = std::find_if(cloud.fields.begin(), cloud.fields.end(),
                                  [](const pcl::PCLPointField& f) { return f.name == "label"; });
  if (field == cloud.fields.end()) {
    throw Error(path + ": prediction has no `label` field (expected x y z label)");
  }
  const int fieldSize = pcl::getFieldSize(field->datatype);
  if (fieldSize == 0) throw Error(path + ": `label` field has an unknown PCD type");
  PredictedLabels labels;
  labels.width = cloud.width;
  labels.height = cloud.height;
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  if (cloud.data.size() < count * cloud.point_step ||
      field->offset + static_cast<std::uint32_t>(fieldSize) > cloud.point_step) {
    throw Error(path + ": truncated PCD data");
  }
  labels.structure.resize(count);
  const std::uint8_t* data = cloud.data.data() + field->offset;
  for (std::size_t i = 0; i < count; ++i) {
    const double label = labelAt(data + i * cloud.point_step, field->datatype);
    // Strict 0/1: a class id here (e.g. 2) almost always means --pred points at a truth folder,
    // which would otherwise score every ground point as predicted structure without a word.
    if (label != 0.0 && label != 1.0) {
      throw Error(path + ": point " + std::to_string(i) + " has label " + formatFixed(label, std::floor(label) == label ? 0 : 3) +
                  "; a prediction's label must be 0 (not structure) or 1 (structure) - is this a truth cloud?");
    }
    labels.structure[i] = label == 1.0 ? 1u : 0u;
  }
  return labels;
}

std::optional<PositiveClasses> readDatasetPositiveClasses(const std::string& truthDir, std::string& source) {
  const fs::path manifest = fs::path(truthDir) / "dataset.yaml";
  std::error_code ec;
  if (!fs::is_regular_file(manifest, ec)) return std::nullopt;
  const YAML::Node root = loadYamlFile(manifest.string());
  if (!root.IsMap() || !root["positive_classes"]) return std::nullopt;
  const YAML::Node list = root["positive_classes"];
  if (!list.IsSequence()) {
    throw Error(where(manifest.string(), list) + ": positive_classes must be a list of class names or ids");
  }
  std::string joined;
  for (const YAML::Node& item : list) joined += (joined.empty() ? "" : ",") + item.as<std::string>();
  source = manifest.string();
  try {
    return PositiveClasses::parse(joined);
  } catch (const Error& e) {
    throw Error(where(manifest.string(), list) + ": " + e.what());
  }
}

SegmenterRun readSegmenterRun(const std::string& predictionDir) {
  SegmenterRun run;
  std::error_code ec;
  const fs::path timings = fs::path(predictionDir) / "timings.csv";
  if (fs::is_regular_file(timings, ec)) {
    run.timingsPath = timings.string();
    run.timings = readTimingsCsv(run.timingsPath);
  }
  const fs::path config = fs::path(predictionDir) / "segment.yaml";
  if (fs::is_regular_file(config, ec)) {
    run.configPath = config.string();
    run.configText = readWholeFile(config.string());
    try {
      const YAML::Node root = YAML::Load(run.configText);
      if (root.IsMap()) {
        run.configName = scalarOrEmpty(root["name"]);
        run.configVariant = scalarOrEmpty(root["variant"]);
        run.configImplementation = scalarOrEmpty(root["implementation"]);
        // The segmenter may nest its variant under a stage (e.g. cluster_test: variant: hybrid).
        for (auto it = root.begin(); run.configVariant.empty() && it != root.end(); ++it) {
          if (it->second.IsMap()) run.configVariant = scalarOrEmpty(it->second["variant"]);
        }
      }
    } catch (const YAML::Exception& e) {
      throw Error(run.configPath + ": " + e.what());
    }
  }
  return run;
}

}  // namespace trellis::eval
