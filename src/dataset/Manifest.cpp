#include "dataset/Manifest.hpp"

#include <cmath>
#include <cstdio>

#include <yaml-cpp/yaml.h>

#include "core/Error.hpp"

namespace trellis {

namespace {
std::string number(double v) {
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", v == 0 ? 0.0 : v);  // no "-0"
  return text;
}
}  // namespace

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
    json += (i ? ", \"" : "\"") + r.files[i].first + "\": \"" + r.files[i].second + "\"";
  json += "}, \"sensor_pose\": [";
  const Eigen::Matrix4d m = r.sensorPose.matrix();
  for (int row = 0; row < 4; ++row)
    for (int col = 0; col < 4; ++col) json += (row || col ? ", " : "") + number(m(row, col));
  json += "], \"draws\": " + r.drawsJson + ", \"points\": {\"returns\": " + std::to_string(r.returns);
  for (int c = 1; c < kClassCount; ++c)
    json += ", \"" + std::string(className(static_cast<SemanticClass>(c))) +
            "\": " + std::to_string(r.pointsPerClass[static_cast<std::size_t>(c)]);
  return json + "}}\n";
}

CloudRecord parseRecordLine(const std::string& line, const std::string& where) {
  CloudRecord record;
  try {
    const YAML::Node node = YAML::Load(line);
    record.index = node["index"].as<std::uint64_t>();
    for (const auto& file : node["files"])
      record.files.emplace_back(file.first.as<std::string>(), file.second.as<std::string>());
  } catch (const YAML::Exception& e) {
    throw Error(where + ": not a manifest record: " + e.msg);
  }
  if (record.files.empty()) throw Error(where + ": manifest record lists no files");
  return record;
}

}  // namespace trellis
