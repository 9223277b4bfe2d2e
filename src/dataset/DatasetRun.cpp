#include "trellis/dataset/DatasetRun.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <sstream>
#include <thread>

#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/dataset/KittiFiles.hpp"
#include "trellis/dataset/Previews.hpp"
#include "trellis/dataset/DatasetSensor.hpp"
#include "trellis/dataset/Sha256.hpp"

namespace trellis {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRecords = "records";  // one finished record per cloud while a run is going

bool filesMatch(const fs::path& folder, const CloudRecord& record) {
  for (const auto& [relative, sha] : record.files) {
    const fs::path path = folder / relative;
    if (!fs::is_regular_file(path) || sha256OfFile(path.string()) != sha) return false;
  }
  return true;
}

// Records of an earlier run: the finished manifest plus any per-cloud records of an unfinished one.
std::map<std::uint64_t, std::string> existingRecords(const fs::path& out) {
  std::map<std::uint64_t, std::string> lines;
  std::ifstream manifest(out / kManifestFile);
  std::string line;
  for (int n = 1; std::getline(manifest, line); ++n)
    if (!line.empty())
      lines[parseRecordLine(line, (out / kManifestFile).string() + ":" + std::to_string(n)).index] = line + "\n";
  if (fs::is_directory(out / kRecords))
    for (const auto& entry : fs::directory_iterator(out / kRecords)) {
      if (entry.path().extension() != ".json") continue;
      const std::string text = readWholeFile(entry.path().string());
      lines[parseRecordLine(text, entry.path().string()).index] = text;
    }
  return lines;
}

std::vector<CloudRecord> parsedRecords(const std::map<std::uint64_t, std::string>& lines) {
  std::vector<CloudRecord> records;
  for (const auto& [index, line] : lines) records.push_back(parseRecordLine(line, "record"));
  return records;
}

void writeManifest(const fs::path& out, const std::map<std::uint64_t, std::string>& lines) {
  std::string manifest;
  for (const auto& [index, line] : lines) manifest += line;
  writeFileAtomically((out / kManifestFile).string(), manifest);
}

// A killed run can leave hidden temporary files behind; they are never part of a dataset.
void removeTemporaries(const fs::path& out) {
  std::vector<fs::path> stale;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    if (isTemporaryName(entry.path().filename().string())) stale.push_back(entry.path());
  }
  for (const auto& path : stale) fs::remove(path);
}

void createFolder(const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw Error(folder.string() + ": cannot create folder: " + error.message());
}

}  // namespace

std::string cloudStem(std::uint64_t index) {
  std::string stem = std::to_string(index);
  return std::string(stem.size() < 6 ? 6 - stem.size() : 0, '0') + stem;
}

bool ShardSpec::owns(std::uint64_t i, std::uint64_t total) const {
  if (!contiguous) return i % count == index;
  const std::uint64_t per = (total + count - 1) / count;
  return i / per == index;
}

ShardSpec parseShard(const std::string& text, bool contiguous) {
  ShardSpec shard;
  shard.contiguous = contiguous;
  const auto slash = text.find('/');
  try {
    if (slash == std::string::npos) throw std::invalid_argument("no slash");
    shard.index = std::stoull(text.substr(0, slash));
    shard.count = std::stoull(text.substr(slash + 1));
  } catch (const std::exception&) {
    throw Error("--shard '" + text + "' must be K/N, e.g. 0/4");
  }
  if (shard.count < 1 || shard.index >= shard.count)
    throw Error("--shard '" + text + "' needs 0 <= K < N");
  return shard;
}

RunSummary runDataset(const DatasetOptions& options, const CloudMaker& maker,
                      const std::function<void(const RunProgress&)>& onProgress) {
  const fs::path& out = options.out;
  for (const char* folder : {kCloudsFolder, kRecords}) createFolder(out / folder);
  std::optional<KittiSequenceWriter> kitti;
  if (options.kitti) {
    kitti.emplace(options.dataset);
    kitti->prepare(out);
  }
  std::optional<PreviewMaker> previews;
  if (options.previews) {
    previews.emplace(options.dataset);
    createFolder(out / "previews");
  }
  removeTemporaries(out);
  writeDatasetYaml(out, options.dataset);
  writeSensorMetadataFile(out, options.dataset);

  std::map<std::uint64_t, std::string> records = options.resume ? existingRecords(out)
                                                                : std::map<std::uint64_t, std::string>{};
  std::vector<std::uint64_t> todo;
  RunSummary summary;
  for (std::uint64_t i = 0; i < options.count; ++i) {
    if (!options.shard.owns(i, options.count)) continue;
    ++summary.progress.total;
    const auto found = records.find(i);
    if (found != records.end() && filesMatch(out, parseRecordLine(found->second, "record"))) {
      ++summary.progress.skipped;
      continue;
    }
    records.erase(i);
    todo.push_back(i);
  }
  summary.progress.done = summary.progress.skipped;

  const auto start = std::chrono::steady_clock::now();
  std::mutex mutex;
  std::atomic<std::size_t> next{0};
  std::exception_ptr failure;
  auto work = [&](std::size_t worker) {
    for (std::size_t k = next++; k < todo.size(); k = next++) {
      try {
        const std::uint64_t index = todo[k];
        const CloudProduct product = maker(index, worker);
        const std::string stem = cloudStem(index);
        CloudRecord record;
        record.index = index;
        record.sensorPose = product.sensorPose;
        record.draws = product.draws;
        countPoints(product.cloud, record);
        const std::string cloudFile = std::string(kCloudsFolder) + "/" + stem + ".pcd";
        writeCloud((out / cloudFile).string(), product.cloud, options.encoding);
        record.files.emplace_back(cloudFile, sha256OfFile((out / cloudFile).string()));
        if (kitti)
          for (const std::string& file : kitti->writeCloud(out, stem, product.cloud))
            record.files.emplace_back(file, sha256OfFile((out / file).string()));
        if (previews) {
          for (const auto& [file, image] : previews->pictures(stem, product.cloud, product.sensorPose)) {
            const std::vector<std::uint8_t> png = encodePng(image);
            writeFileAtomically((out / file).string(), png.data(), png.size());
            record.files.emplace_back(file, sha256OfFile((out / file).string()));
          }
        }
        // The record is written last: a cloud counts as made only once all its files are whole.
        const std::string line = toJsonLine(record);
        writeFileAtomically((out / kRecords / (stem + ".json")).string(), line);
        std::lock_guard<std::mutex> lock(mutex);
        records[index] = line;
        for (int c = 0; c < kClassCount; ++c)
          summary.pointsPerClass[static_cast<std::size_t>(c)] += record.pointsPerClass[static_cast<std::size_t>(c)];
        ++summary.progress.done;
        summary.progress.seconds =
            std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        if (onProgress) onProgress(summary.progress);
      } catch (...) {
        std::lock_guard<std::mutex> lock(mutex);
        if (!failure) failure = std::current_exception();
        next = todo.size();  // stop the other workers after their current cloud
      }
    }
  };
  std::vector<std::thread> threads;
  const std::size_t workers = std::max<std::size_t>(1, std::min(options.workers, todo.size()));
  for (std::size_t w = 1; w < workers; ++w) threads.emplace_back(work, w);
  work(0);
  for (auto& t : threads) t.join();
  if (failure) std::rethrow_exception(failure);

  writeManifest(out, records);
  if (kitti) kitti->finish(out, parsedRecords(records));
  fs::remove_all(out / kRecords);
  summary.progress.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return summary;
}

std::vector<std::string> verifyDataset(const fs::path& folder) {
  std::vector<std::string> problems;
  try {
    if (!readDatasetInfo(folder)) problems.push_back((folder / kDatasetYamlFile).string() + ": missing");
  } catch (const Error& e) {
    problems.push_back(e.what());
  }
  std::ifstream manifest(folder / kManifestFile);
  if (!manifest) {
    problems.push_back((folder / kManifestFile).string() + ": missing (an unfinished run? use --resume)");
    return problems;
  }
  std::string line;
  for (int n = 1; std::getline(manifest, line); ++n) {
    const std::string where = (folder / kManifestFile).string() + ":" + std::to_string(n);
    try {
      const CloudRecord record = parseRecordLine(line, where);
      for (const auto& [relative, sha] : record.files) {
        const fs::path path = folder / relative;
        if (!fs::is_regular_file(path)) problems.push_back(path.string() + ": missing");
        else if (sha256OfFile(path.string()) != sha) problems.push_back(path.string() + ": corrupt (sha256 differs from the manifest)");
      }
    } catch (const Error& e) {
      problems.push_back(e.what());
    }
  }
  for (const auto& entry : fs::recursive_directory_iterator(folder))
    if (isTemporaryName(entry.path().filename().string()))
      problems.push_back(entry.path().string() + ": leftover temporary file");
  return problems;
}

void mergeDatasets(const std::vector<fs::path>& shards, const fs::path& out) {
  if (shards.empty()) throw Error("dataset merge: name at least one shard folder");
  const fs::path first = shards.front() / kDatasetYamlFile;
  const std::optional<DatasetInfo> dataset = readDatasetInfo(shards.front());
  if (!dataset) throw Error(first.string() + ": missing (not a dataset folder?)");
  std::map<std::uint64_t, std::string> records;
  for (const auto& shard : shards) {
    if (readDatasetInfo(shard) != dataset)
      throw Error((shard / kDatasetYamlFile).string() + ": differs from " + first.string() +
                  " (shards of different runs?)");
    const auto problems = verifyDataset(shard);
    if (!problems.empty()) throw Error(problems.front());
    for (const auto& [index, line] : existingRecords(shard)) {
      if (records.count(index)) throw Error(shard.string() + ": cloud " + std::to_string(index) + " is in two shards");
      records[index] = line;
    }
  }
  createFolder(out);
  for (const auto& shard : shards)
    for (const auto& [index, line] : existingRecords(shard))
      for (const auto& [relative, sha] : parseRecordLine(line, "record").files) {
        createFolder((out / relative).parent_path());
        std::error_code error;
        fs::copy_file(shard / relative, out / relative, fs::copy_options::overwrite_existing, error);
        if (error) throw Error((out / relative).string() + ": cannot copy: " + error.message());
      }
  // Copied as it is, like the clouds: equal shards' bytes are what a one-process run wrote, even
  // when an older Trellis wrote them.
  writeFileAtomically((out / kDatasetYamlFile).string(), readWholeFile(first.string()));
  if (fs::is_regular_file(shards.front() / kSensorMetadataFile))
    writeFileAtomically((out / kSensorMetadataFile).string(), readWholeFile((shards.front() / kSensorMetadataFile).string()));
  writeManifest(out, records);
  if (dataset->kitti) {
    const KittiSequenceWriter kitti(*dataset);
    kitti.prepare(out);
    kitti.finish(out, parsedRecords(records));
  }
}

}  // namespace trellis
