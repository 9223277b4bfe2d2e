#include "trellis/io/PredictionFolder.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/RawPcd.hpp"

namespace fs = std::filesystem;

namespace trellis {

namespace {

std::string formatMs(double ms) {
  char text[64];
  std::snprintf(text, sizeof text, "%.4f", ms);
  return text;
}

std::string stripped(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  const auto first = s.find_first_not_of(" \t");
  return first == std::string::npos ? std::string() : s.substr(first);
}

std::string withoutPcdSuffix(std::string name) {
  const std::string suffix = ".pcd";
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0)
    name.resize(name.size() - suffix.size());
  return name;
}

std::string scalarOrEmpty(const YAML::Node& node) {
  return node && node.IsScalar() ? node.Scalar() : std::string();
}

}  // namespace

void writePredictionCloud(const std::string& path, const LabelledCloud& cloud, const std::vector<std::uint8_t>& labels) {
  const std::size_t n = cloud.points.size();
  if (labels.size() != n) throw Error(path + ": label count does not match the cloud");
  const std::uint32_t width = cloud.width > 0 ? cloud.width : static_cast<std::uint32_t>(n);
  const std::uint32_t height = cloud.height > 0 ? cloud.height : 1;
  std::string bytes = "# .PCD v0.7 - Point Cloud Data file format\nVERSION 0.7\nFIELDS x y z label\nSIZE 4 4 4 4\n"
                      "TYPE F F F U\nCOUNT 1 1 1 1\nWIDTH " + std::to_string(width) + "\nHEIGHT " +
                      std::to_string(height) + "\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS " + std::to_string(n) +
                      "\nDATA binary\n";
  const std::size_t offset = bytes.size();
  bytes.resize(offset + n * 16);
  char* out = bytes.data() + offset;
  for (std::size_t i = 0; i < n; ++i, out += 16) {
    const std::uint32_t label = cloud.hasReturn(i) ? labels[i] : 0u;
    std::memcpy(out, cloud.points[i].data(), 12);
    std::memcpy(out + 12, &label, 4);
  }
  writeFileAtomically(path, bytes.data(), bytes.size());
}

PredictedLabels readPredictionCloud(const std::string& path) {
  const pcl::PCLPointCloud2 cloud = readRawPcd(path);
  const pcl::PCLPointField* field = findField(cloud, "label");
  if (!field) throw Error(path + ": prediction has no `label` field (expected x y z label)");
  PredictedLabels labels;
  labels.width = cloud.width;
  labels.height = cloud.height;
  const std::size_t count = static_cast<std::size_t>(cloud.width) * cloud.height;
  labels.structure.resize(count);
  const std::uint8_t* data = cloud.data.data() + field->offset;
  for (std::size_t i = 0; i < count; ++i) {
    const double label = fieldValue(data + i * cloud.point_step, field->datatype);
    // Strict 0/1: a class id here (e.g. 2) almost always means --pred points at a truth folder,
    // which would otherwise score every ground point as predicted structure without a word.
    if (label != 0.0 && label != 1.0) {
      char value[64];
      std::snprintf(value, sizeof value, std::floor(label) == label ? "%.0f" : "%.3f", label);
      throw Error(path + ": point " + std::to_string(i) + " has label " + value +
                  "; a prediction's label must be 0 (not structure) or 1 (structure) - is this a truth cloud?");
    }
    labels.structure[i] = label == 1.0 ? 1u : 0u;
  }
  return labels;
}

double asWrittenInTimings(double ms) { return std::strtod(formatMs(ms).c_str(), nullptr); }

std::string formatTimingsCsv(const std::vector<CloudTimes>& clouds) {
  std::string csv = "cloud,stage,ms\n";
  for (const CloudTimes& cloud : clouds) {
    for (const auto& [stage, ms] : cloud.stages) csv += cloud.cloud + "," + stage + "," + formatMs(ms) + "\n";
    csv += cloud.cloud + ",total," + formatMs(cloud.totalMs) + "\n";
  }
  return csv;
}

void writeTimingsCsv(const fs::path& dir, const std::vector<CloudTimes>& clouds) {
  writeFileAtomically((dir / kTimingsFile).string(), formatTimingsCsv(clouds));
}

Timings readTimingsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  Timings timings;
  std::string line;
  std::size_t lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    line = stripped(line);
    if (line.empty()) continue;
    const auto c1 = line.find(',');
    const auto c2 = c1 == std::string::npos ? c1 : line.find(',', c1 + 1);
    const std::string where = path + ":" + std::to_string(lineNumber) + ": ";
    if (c2 == std::string::npos || line.find(',', c2 + 1) != std::string::npos)
      throw Error(where + "expected 3 columns cloud,stage,ms, got '" + line + "'");
    const std::string cloud = withoutPcdSuffix(stripped(line.substr(0, c1)));
    const std::string stage = stripped(line.substr(c1 + 1, c2 - c1 - 1));
    const std::string msText = stripped(line.substr(c2 + 1));
    if (lineNumber == 1 && cloud == "cloud" && stage == "stage") continue;  // header
    char* end = nullptr;
    const double ms = std::strtod(msText.c_str(), &end);
    if (msText.empty() || *end != '\0' || !std::isfinite(ms) || ms < 0)
      throw Error(where + "'" + msText + "' is not a time in ms");
    if (cloud.empty() || stage.empty()) throw Error(where + "empty cloud or stage name");
    if (stage != "total" && std::find(timings.stages.begin(), timings.stages.end(), stage) == timings.stages.end())
      timings.stages.push_back(stage);  // a handful of stages: linear search is fine here
    timings.byCloud[cloud][stage] += ms;
  }
  return timings;
}

void writeSegmentYaml(const fs::path& dir, const std::string& configYaml) {
  writeFileAtomically((dir / kSegmentYamlFile).string(),
                      "# Resolved segmenter config of this run (trellis segment).\n" + configYaml);
}

SegmentYaml readSegmentYaml(const std::string& path) {
  SegmentYaml segment;
  segment.text = readWholeFile(path);
  try {
    const YAML::Node root = YAML::Load(segment.text);
    if (root.IsMap()) {
      segment.name = scalarOrEmpty(root["name"]);
      segment.implementation = scalarOrEmpty(root["implementation"]);
    }
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": " + e.msg);
  }
  return segment;
}

}  // namespace trellis
