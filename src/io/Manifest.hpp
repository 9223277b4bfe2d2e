#pragma once
// OUT/manifest.jsonl of a dataset folder: one JSON line per cloud with its index, files and
// their SHA-256, the sensor pose, what the scene drew, and points per class. Nothing
// run-dependent (no times, no absolute paths), so records are byte-identical across runs,
// threads and shards. The writer and the reader of the format, side by side.
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "trellis/core/Point.hpp"
#include "trellis/core/Types.hpp"

namespace trellis {

inline constexpr const char* kManifestFile = "manifest.jsonl";

// One random value the scene drew for a cloud: a number, or a choice (text non-empty).
struct DrawRecord {
  std::string name;  // e.g. "objects[0].count"
  double number = 0;
  std::string text;
  bool operator==(const DrawRecord& o) const { return name == o.name && number == o.number && text == o.text; }
};

struct CloudRecord {
  std::uint64_t index = 0;
  std::vector<std::pair<std::string, std::string>> files;  // path relative to the folder, sha256
  // "sensor_pose": world from the frame the cloud's points are in (the Ouster sensor frame, or
  // the lidar frame with --frame lidar), at the start of the sweep (README, "Pose").
  Pose sensorPose = Pose::Identity();
  std::vector<DrawRecord> draws;                          // in draw order
  // "ambiguous_instances" (only when non-empty, so scenes without the key keep their bytes): the
  // instance ids of the objects marked `ambiguous: true`, ascending (scenes/README.md, "Labels").
  std::vector<std::uint32_t> ambiguousInstances;
  std::uint64_t returns = 0;
  std::array<std::uint64_t, kClassCount> pointsPerClass{};  // of the returns; [0] is not written
};

// One line, ending with '\n'. Numbers are written with 9 significant digits.
std::string toJsonLine(const CloudRecord& record);
// Reads what toJsonLine wrote; throws trellis::Error "WHERE: ..." for anything else, including a
// file path that leaves the dataset folder (staysInsideFolder below).
CloudRecord parseRecordLine(const std::string& line, const std::string& where);
// Every record of a manifest file in file order; throws "PATH:LINE: ..." at the first bad line.
std::vector<CloudRecord> readManifest(const std::string& path);
// Whether a manifest path names a file inside the folder: relative, no '..' part, not a folder.
bool staysInsideFolder(const std::string& relative);
// Fills `returns` and `pointsPerClass` from the cloud's finite points.
void countPoints(const Cloud& cloud, CloudRecord& record);

}  // namespace trellis
