#pragma once
// A dataset run: makes clouds 0..count-1 (or one shard of them) in parallel, writes each cloud's
// files atomically, records it in the manifest, and can resume an interrupted run. Cloud i must be
// a pure function of its index, so any subset, worker count or shard gives the same bytes.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "trellis/core/Point.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/Manifest.hpp"
#include "trellis/io/PcdFile.hpp"

namespace trellis {

// Which indices of 0..total-1 a process makes: interleaved (i % count == index) or contiguous.
struct ShardSpec {
  std::uint64_t index = 0;
  std::uint64_t count = 1;
  bool contiguous = false;
  bool owns(std::uint64_t i, std::uint64_t total) const;
};
// Parses "K/N" (0 <= K < N); throws trellis::Error otherwise.
ShardSpec parseShard(const std::string& text, bool contiguous);

struct CloudProduct {
  Cloud cloud;
  Pose sensorPose = Pose::Identity();  // world from the cloud's frame (sensor or lidar) at sweep start
  std::vector<DrawRecord> draws;  // what the scene drew for this cloud, in draw order
};
// Called from several worker threads at once; `worker` is 0..workers-1 for per-worker state.
using CloudMaker = std::function<CloudProduct(std::uint64_t index, std::size_t worker)>;

struct DatasetOptions {
  std::filesystem::path out;
  std::uint64_t count = 1;
  ShardSpec shard;
  bool resume = false;  // keep clouds whose files match their manifest record
  PcdEncoding encoding = PcdEncoding::kBinary;
  bool kitti = false;     // also write the SemanticKITTI sequence (dataset/KittiFiles.hpp)
  bool previews = false;  // also write previews/*-range.png and *-bev.png, coloured by class
  std::size_t workers = 1;
  DatasetInfo dataset;  // written to OUT/dataset.yaml
};

struct RunProgress {
  std::uint64_t done = 0;     // made or verified so far
  std::uint64_t skipped = 0;  // of which verified from an earlier run
  std::uint64_t total = 0;    // this shard's clouds
  double seconds = 0;
};

struct RunSummary {
  RunProgress progress;
  std::array<std::uint64_t, kClassCount> pointsPerClass{};
};

// Throws trellis::Error on any write failure; files already complete stay valid for --resume.
RunSummary runDataset(const DatasetOptions& options, const CloudMaker& maker,
                      const std::function<void(const RunProgress&)>& onProgress);

// Problems found in a dataset folder (missing or corrupt files, bad manifest lines); empty = fine.
std::vector<std::string> verifyDataset(const std::filesystem::path& folder);

// Joins shard folders into `out`, whose files then equal a one-process run's byte for byte; the
// shards' dataset.yaml must describe the same run.
void mergeDatasets(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out);

std::string cloudStem(std::uint64_t index);  // "000042"

}  // namespace trellis
