#pragma once
// A dataset run: makes clouds 0..count-1 (or one shard of them) in parallel, writes each cloud's
// files atomically, records it in the manifest, and can resume an interrupted run. Cloud i must be
// a pure function of its index, so any subset, worker count or shard gives the same bytes.
#include <array>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <optional>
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
  // A dual-return profile's second returns (Scanner's ScanReturns), written to
  // clouds2/NNNNNN.pcd beside the cloud; absent otherwise.
  std::optional<Cloud> secondCloud;
  Pose sensorPose = Pose::Identity();  // world from the cloud's frame (sensor or lidar) at sweep start
  std::vector<DrawRecord> draws;  // what the scene drew for this cloud, in draw order
  std::vector<std::uint32_t> ambiguousInstances;  // DrawnScene's: objects marked `ambiguous: true`
};
// Called from several worker threads at once; `worker` is 0..workers-1 for per-worker state.
using CloudMaker = std::function<CloudProduct(std::uint64_t index, std::size_t worker)>;

// OUT/shard.yaml: which shard of the dataset a `--shard` run's folder holds (absent for a whole
// dataset, and never merged), so verify and --resume know which clouds belong there.
inline constexpr const char* kShardFile = "shard.yaml";
// Cloud names have six digits (000000.pcd ... 999999.pcd) and sort by name as by index.
inline constexpr std::uint64_t kMaxClouds = 1000000;

struct DatasetOptions {
  std::filesystem::path out;
  std::uint64_t count = 1;
  ShardSpec shard;
  bool resume = false;  // keep clouds whose files match their manifest record
  bool force = false;   // empty a folder that holds another dataset first (only one generate made)
  PcdEncoding encoding = PcdEncoding::kBinary;
  bool kitti = false;     // also write the SemanticKITTI sequence (dataset/KittiFiles.hpp)
  bool previews = false;  // also write previews/*-range.png and *-bev.png, coloured by class
  std::size_t workers = 1;
  DatasetInfo dataset;  // written to OUT/dataset.yaml
  // Told of each cloud made once all its files and its record are whole (one call at a time).
  std::function<void(const CloudRecord&)> onCloud;
  // Told what the run did besides making clouds (e.g. took over a killed run's lock).
  std::function<void(const std::string&)> onNote;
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

// Holds OUT/.trellis-lock (dataset/FolderLock.hpp) while it runs. Refuses (trellis::Error, nothing
// written) a folder that is not empty and holds no dataset or another one (other scene, sensor,
// seed, count, options or shard; datasetDifferences), unless `force`. Throws trellis::Error on any
// write failure; files already complete stay valid for --resume.
RunSummary runDataset(const DatasetOptions& options, const CloudMaker& maker,
                      const std::function<void(const RunProgress&)>& onProgress);

// Problems found in a dataset folder, one line each saying what to do: missing or corrupt files,
// bad manifest lines or paths leaving the folder, clouds dataset.yaml counts (or the folder's
// shard.yaml) that the manifest does not list when `wholeSet`, and every file the manifest does
// not list (another run's, a killed run's temporaries or lock). Empty = fine.
std::vector<std::string> verifyDataset(const std::filesystem::path& folder, bool wholeSet = true);

// Joins shard folders into `out` (new or empty), whose files then equal a one-process run's byte
// for byte; the shards' dataset.yaml must describe the same run, and together they must hold
// every cloud it counts. Writes only inside `out`.
void mergeDatasets(const std::vector<std::filesystem::path>& shards, const std::filesystem::path& out);

std::string cloudStem(std::uint64_t index);  // "000042"

}  // namespace trellis
