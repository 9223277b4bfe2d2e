#include "trellis/io/Manifest.hpp"

#include <cmath>
#include <filesystem>
#include <fstream>

#include <yaml-cpp/yaml.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/Json.hpp"

namespace trellis {

bool staysInsideFolder(const std::string& relative) {
  const std::filesystem::path path(relative);
  if (relative.empty() || path.has_root_path() || !path.has_filename()) return false;
  for (const auto& part : path)
    if (part == "..") return false;
  return true;
}

void countPoints(const Cloud& cloud, CloudRecord& record) {
  record.pointsPerClass.fill(0);
  record.returns = 0;
  for (const auto& p : cloud.points) {
    if (!std::isfinite(p.x)) continue;
    ++record.returns;
    if (p.label < kClassCount) ++record.pointsPerClass[p.label];
  }
}

std::string toJsonLine(const CloudRecord& r) {
  std::string json = "{\"index\": " + std::to_string(r.index) + ", \"files\": {";
  for (std::size_t i = 0; i < r.files.size(); ++i)
    json += (i ? ", " : "") + jsonString(r.files[i].first) + ": " + jsonString(r.files[i].second);
  json += "}, \"sensor_pose\": [";
  const Eigen::Matrix4d m = r.sensorPose.matrix();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) json += (row || col ? ", " : "") + jsonNumber(m(row, col));
  json += "], \"draws\": {";
  for (std::size_t i = 0; i < r.draws.size(); ++i)
    json += (i ? ", " : "") + jsonString(r.draws[i].name) + ": " +
            (r.draws[i].text.empty() ? jsonNumber(r.draws[i].number) : jsonString(r.draws[i].text));
  json += "}";
  if (!r.ambiguousInstances.empty()) {
    json += ", \"ambiguous_instances\": [";
    for (std::size_t i = 0; i < r.ambiguousInstances.size(); ++i)
      json += (i ? ", " : "") + std::to_string(r.ambiguousInstances[i]);
    json += "]";
  }
  json += ", \"points\": {\"returns\": " + std::to_string(r.returns);
  for (int c = 1; c < kClassCount; ++c)
    json += ", " + jsonString(className(static_cast<SemanticClass>(c))) + ": " +
            std::to_string(r.pointsPerClass[static_cast<std::size_t>(c)]);
  return json + "}}\n";
}

CloudRecord parseRecordLine(const std::string& line, const std::string& where) {
  CloudRecord record;
  try {
    const YAML::Node node = YAML::Load(line);
    if (!node.IsMap()) throw Error(where + ": not a manifest record (not a JSON object)");
    record.index = node["index"].as<std::uint64_t>();
    for (const auto& file : node["files"])
      record.files.emplace_back(file.first.as<std::string>(), file.second.as<std::string>());
    const YAML::Node pose = node["sensor_pose"];
    if (!pose.IsSequence() || pose.size() != 16) throw Error(where + ": sensor_pose must hold 16 numbers");
    Eigen::Matrix4d m;
    for (int i = 0; i < 16; ++i) m(i / 4, i % 4) = pose[static_cast<std::size_t>(i)].as<double>();
    record.sensorPose.matrix() = m;
    for (const auto& draw : node["draws"]) {
      DrawRecord d;
      d.name = draw.first.as<std::string>();
      // A quoted scalar (tag "!") is a choice, a plain one a number.
      if (draw.second.Tag() == "!") d.text = draw.second.as<std::string>();
      else d.number = draw.second.as<double>();
      record.draws.push_back(std::move(d));
    }
    if (const YAML::Node ambiguous = node["ambiguous_instances"]) {
      if (!ambiguous.IsSequence()) throw Error(where + ": ambiguous_instances must be a list of instance ids");
      for (const auto& id : ambiguous) record.ambiguousInstances.push_back(id.as<std::uint32_t>());
    }
    const YAML::Node points = node["points"];
    record.returns = points["returns"].as<std::uint64_t>();
    for (int c = 1; c < kClassCount; ++c)
      record.pointsPerClass[static_cast<std::size_t>(c)] =
          points[className(static_cast<SemanticClass>(c))].as<std::uint64_t>();
  } catch (const YAML::Exception& e) {
    throw Error(where + ": not a manifest record: " + e.msg);
  }
  if (record.files.empty()) throw Error(where + ": manifest record lists no files");
  for (const auto& file : record.files)
    if (!staysInsideFolder(file.first))
      throw Error(where + ": file '" + file.first +
                  "' is outside the dataset folder (manifest paths are relative, without '..')");
  return record;
}

std::vector<CloudRecord> readManifest(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw Error(path + ": cannot read");
  std::vector<CloudRecord> records;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n)
    if (!line.empty()) records.push_back(parseRecordLine(line, path + ":" + std::to_string(n)));
  return records;
}

}  // namespace trellis
