#pragma once
// One manifest record per cloud: a single JSON line with the cloud's index, files and their
// SHA-256, the sensor pose, what the scene drew, and points per class. Nothing run-dependent
// (no times, no absolute paths), so records are byte-identical across runs.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/Point.hpp"
#include "core/Types.hpp"

namespace trellis {

struct CloudRecord {
  std::uint64_t index = 0;
  std::vector<std::pair<std::string, std::string>> files;  // relative path, sha256
  Pose sensorPose = Pose::Identity();
  std::string drawsJson = "{}";
  std::uint64_t returns = 0;
  std::array<std::uint64_t, kClassCount> pointsPerClass{};
};

std::string toJsonLine(const CloudRecord& record);  // ends with '\n'
// Parses what toJsonLine wrote (index and files are all resume and merge need).
CloudRecord parseRecordLine(const std::string& line, const std::string& where);
void countPoints(const Cloud& cloud, CloudRecord& record);

}  // namespace trellis
