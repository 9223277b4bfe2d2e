#include "trellis/dataset/DatasetRun.hpp"

#include <algorithm>
#include <atomic>
#include <chrono>
#include <fstream>
#include <map>
#include <mutex>
#include <optional>
#include <set>
#include <sstream>
#include <thread>

#include "trellis/core/Error.hpp"
#include "trellis/core/Yaml.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/dataset/FolderLock.hpp"
#include "trellis/dataset/KittiFiles.hpp"
#include "trellis/dataset/Previews.hpp"
#include "trellis/dataset/DatasetSensor.hpp"
#include "trellis/dataset/Sha256.hpp"

namespace trellis {

namespace fs = std::filesystem;

namespace {

constexpr const char* kRecords = "records";  // one finished record per cloud while a run is going
// The folders a run writes into, and so the only ones where it removes its own temporaries.
constexpr const char* kRunFolders[] = {"",         kCloudsFolder,           kSecondReturnFolder,
                                       kRecords,   "previews",              "sequences/00",
                                       "sequences/00/velodyne", "sequences/00/labels", "sequences/00/rowcol"};

bool filesMatch(const fs::path& folder, const CloudRecord& record) {
  for (const auto& [relative, sha] : record.files) {
    const fs::path path = folder / relative;
    if (!fs::is_regular_file(path) || sha256OfFile(path.string()) != sha) return false;
  }
  return true;
}

// Records of an earlier run: the finished manifest plus any per-cloud records of an unfinished
// one. Strict (a bad line throws) for merge; a resume instead skips what it cannot read, since it
// remakes those clouds anyway.
std::map<std::uint64_t, std::string> existingRecords(const fs::path& out, bool strict) {
  std::map<std::uint64_t, std::string> lines;
  const auto add = [&](const std::string& text, const std::string& where) {
    try {
      const std::string line = text.empty() || text.back() != '\n' ? text + "\n" : text;
      lines[parseRecordLine(text, where).index] = line;
    } catch (const Error&) {
      if (strict) throw;
    }
  };
  std::ifstream manifest(out / kManifestFile);
  std::string line;
  for (int n = 1; std::getline(manifest, line); ++n)
    if (!line.empty()) add(line, (out / kManifestFile).string() + ":" + std::to_string(n));
  std::error_code ec;
  if (fs::is_directory(out / kRecords, ec))
    for (const auto& entry : fs::directory_iterator(out / kRecords))
      if (entry.path().extension() == ".json") add(readWholeFile(entry.path().string()), entry.path().string());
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

// A killed run can leave its temporary files behind (io/AtomicFile's exact names), in the folders
// a run writes; nothing else is ever removed.
void removeTemporaries(const fs::path& out) {
  for (const char* folder : kRunFolders) {
    std::error_code ec;
    std::vector<fs::path> stale;
    for (fs::directory_iterator it(out / folder, ec), end; !ec && it != end; it.increment(ec))
      if (isTemporaryName(it->path().filename().string()) && it->is_regular_file(ec)) stale.push_back(it->path());
    for (const auto& path : stale) fs::remove(path, ec);
  }
}

void createFolder(const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw Error(folder.string() + ": cannot create folder: " + error.message());
}

// Whether a folder holds any file at all (empty folders, as a rejected run may leave, do not count).
bool holdsFiles(const fs::path& folder, const fs::path& except = {}) {
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
    if (!it->is_directory(ec) && it->path() != except) return true;
  return false;
}

std::string shardText(const ShardSpec& shard) {
  return std::to_string(shard.index) + "/" + std::to_string(shard.count) + (shard.contiguous ? " contiguous" : "");
}

// "1, 3, 5 and 12 more": the first few of a list of cloud indices.
std::string indexList(const std::vector<std::uint64_t>& indices) {
  std::string text;
  for (std::size_t i = 0; i < indices.size() && i < 5; ++i) text += (i ? ", " : "") + std::to_string(indices[i]);
  if (indices.size() > 5) text += " and " + std::to_string(indices.size() - 5) + " more";
  return text;
}

std::string joined(const std::vector<std::string>& parts, const std::string& separator) {
  std::string text;
  for (const std::string& part : parts) text += (text.empty() ? "" : separator) + part;
  return text;
}

// The folder's shard.yaml (ShardSpec{} for a whole dataset, which has none).
ShardSpec readShardFile(const fs::path& folder) {
  const fs::path path = folder / kShardFile;
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return ShardSpec{};
  YamlMap top(loadYamlFile(path.string()), path.string(), "shard.yaml");
  const YAML::Node shardNode = top.child("shard");
  const std::string text = top.text("shard", "");
  const bool contiguous = top.boolean("contiguous", false);
  top.finish();
  try {
    return parseShard(text, contiguous);
  } catch (const Error& e) {
    top.fail(shardNode, std::string("'shard' must be K/N with 0 <= K < N (") + e.what() + ")");
  }
}

std::string formatShardFile(const ShardSpec& shard) {
  return "# Written by trellis generate --shard: this folder holds one shard of the dataset in dataset.yaml;\n"
         "# trellis dataset merge joins the shards into it.\nshard: " +
         std::to_string(shard.index) + "/" + std::to_string(shard.count) +
         "\ncontiguous: " + (shard.contiguous ? "true" : "false") + "\n";
}

// Checks that `out` may take this run, before anything in it is written or removed: an empty or
// new folder, or one holding this very dataset (and shard); --force first empties a folder that
// generate made. Throws trellis::Error naming what differs.
void claimFolder(const DatasetOptions& options, const DatasetInfo& asked) {
  const fs::path& out = options.out;
  const fs::path lock = out / kLockFile;
  std::optional<DatasetInfo> held;
  std::string unreadable;
  try {
    held = readDatasetInfo(out);
  } catch (const Error& e) {
    unreadable = e.what();
  }
  const bool made = held || !unreadable.empty();
  if (options.force) {
    if (!made && holdsFiles(out, lock))
      throw Error(out.string() + ": not a Trellis dataset (no dataset.yaml), so --force does not empty it; "
                                 "use an empty or new --out folder");
    std::error_code ec;
    for (fs::directory_iterator it(out, ec), end; !ec && it != end; it.increment(ec))
      if (it->path() != lock) fs::remove_all(it->path(), ec);
    if (ec) throw Error(out.string() + ": cannot empty (" + ec.message() + ")");
    return;
  }
  if (!unreadable.empty()) throw Error(unreadable + " (--force empties the folder and makes it anew)");
  if (!held) {
    if (holdsFiles(out, lock))
      throw Error(out.string() + ": not empty and not a Trellis dataset (no dataset.yaml); use an empty or new --out folder");
    return;
  }
  std::vector<std::string> differences = datasetDifferences(*held, asked);
  const ShardSpec heldShard = readShardFile(out);
  if (heldShard.count != options.shard.count || heldShard.index != options.shard.index ||
      (heldShard.count > 1 && heldShard.contiguous != options.shard.contiguous))
    differences.push_back("shard " + (heldShard.count > 1 ? shardText(heldShard) : "none") + " here, " +
                          (options.shard.count > 1 ? shardText(options.shard) : "none") + " asked");
  if (!differences.empty())
    throw Error(out.string() + ": holds another dataset (" + joined(differences, "; ") + "); " +
                (options.resume ? "resume it with the options it was made with, " : "use another --out, ") +
                "or --force to empty the folder first");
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
  const auto digits = [](const std::string& part) {
    return !part.empty() && part.size() <= 9 && part.find_first_not_of("0123456789") == std::string::npos;
  };
  try {
    if (slash == std::string::npos || !digits(text.substr(0, slash)) || !digits(text.substr(slash + 1)))
      throw std::invalid_argument("not K/N");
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
  if (options.count < 1 || options.count > kMaxClouds)
    throw Error("a dataset holds 1 to " + std::to_string(kMaxClouds) + " clouds (asked " + std::to_string(options.count) + ")");
  // dataset.yaml's count is the run's, whatever the caller filled in.
  DatasetInfo dataset = options.dataset;
  dataset.count = options.count;
  std::error_code ec;
  const bool existed = fs::exists(out, ec);
  createFolder(out);
  std::optional<FolderLock> folderLock;
  try {
    folderLock.emplace(out);
    claimFolder(options, dataset);
  } catch (...) {
    folderLock.reset();
    if (!existed) fs::remove(out, ec);  // a refused run leaves no folder behind
    throw;
  }
  if (!folderLock->takenOver().empty() && options.onNote)
    options.onNote((out / kLockFile).string() + ": took over the lock of " + folderLock->takenOver() +
                   ", a run that is no longer running");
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
  writeDatasetYaml(out, dataset);
  writeSensorMetadataFile(out, dataset);
  if (options.shard.count > 1) writeFileAtomically((out / kShardFile).string(), formatShardFile(options.shard));

  std::map<std::uint64_t, std::string> records;
  if (options.resume)
    for (const auto& [index, line] : existingRecords(out, false))
      if (index < options.count && options.shard.owns(index, options.count)) records[index] = line;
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
        record.ambiguousInstances = product.ambiguousInstances;
        countPoints(product.cloud, record);
        const std::string cloudFile = std::string(kCloudsFolder) + "/" + stem + ".pcd";
        writeCloud((out / cloudFile).string(), product.cloud, options.encoding);
        record.files.emplace_back(cloudFile, sha256OfFile((out / cloudFile).string()));
        if (product.secondCloud) {
          const std::string secondFile = std::string(kSecondReturnFolder) + "/" + stem + ".pcd";
          createFolder(out / kSecondReturnFolder);
          writeCloud((out / secondFile).string(), *product.secondCloud, options.encoding);
          record.files.emplace_back(secondFile, sha256OfFile((out / secondFile).string()));
        }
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
        if (options.onCloud) options.onCloud(record);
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

std::vector<std::string> verifyDataset(const fs::path& folder, bool wholeSet) {
  std::vector<std::string> problems;
  const std::string resume = "; trellis generate --resume with the options it was made with remakes it";
  std::optional<DatasetInfo> info;
  ShardSpec shard;
  try {
    info = readDatasetInfo(folder);
    if (!info) problems.push_back((folder / kDatasetYamlFile).string() + ": missing (not a dataset folder?)");
    shard = readShardFile(folder);
  } catch (const Error& e) {
    problems.push_back(e.what());
  }
  const fs::path manifestPath = folder / kManifestFile;
  std::ifstream manifest(manifestPath);
  if (!manifest) {
    problems.push_back(manifestPath.string() + ": missing (an unfinished run?)" + resume);
    return problems;
  }
  // Besides the manifest's files: the dataset's own files, and those made from all records.
  std::set<fs::path> listed{kDatasetYamlFile, kManifestFile, kShardFile, kSensorMetadataFile};
  if (info && info->kitti)
    for (const char* file : kKittiDatasetFiles) listed.insert(file);
  std::set<std::uint64_t> indices;
  std::string line;
  for (int n = 1; std::getline(manifest, line); ++n) {
    const std::string where = manifestPath.string() + ":" + std::to_string(n);
    try {
      const CloudRecord record = parseRecordLine(line, where);
      if (!indices.insert(record.index).second)
        problems.push_back(where + ": cloud " + std::to_string(record.index) + " is listed twice" + resume);
      if (info && (record.index >= info->count || !shard.owns(record.index, info->count)))
        problems.push_back(where + ": cloud " + std::to_string(record.index) + " is not part of this dataset (count " +
                           std::to_string(info->count) + (shard.count > 1 ? ", shard " + shardText(shard) : "") + ")");
      for (const auto& [relative, sha] : record.files) {
        listed.insert(fs::path(relative).lexically_normal());
        const fs::path path = folder / relative;
        if (!fs::is_regular_file(path)) problems.push_back(path.string() + ": missing" + resume);
        else if (sha256OfFile(path.string()) != sha)
          problems.push_back(path.string() + ": corrupt (sha256 differs from the manifest)" + resume);
      }
    } catch (const Error& e) {
      problems.push_back(e.what() + resume);
    }
  }
  if (info && wholeSet) {
    std::vector<std::uint64_t> absent;
    std::uint64_t expected = 0;
    for (std::uint64_t i = 0; i < info->count; ++i) {
      if (!shard.owns(i, info->count)) continue;
      ++expected;
      if (!indices.count(i)) absent.push_back(i);
    }
    if (!absent.empty())
      problems.push_back(manifestPath.string() + ": lists " + std::to_string(expected - absent.size()) + " of the " +
                         std::to_string(expected) + " clouds dataset.yaml counts (missing " + indexList(absent) +
                         ")" + resume);
  }
  std::error_code ec;
  for (fs::recursive_directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
    if (it->is_directory(ec)) continue;
    const fs::path relative = it->path().lexically_relative(folder);
    const std::string name = it->path().filename().string();
    if (listed.count(relative)) continue;
    if (isTemporaryName(name)) {
      problems.push_back(it->path().string() + ": leftover temporary file of a killed run (generate --resume removes it)");
    } else if (name == kLockFile) {
      std::string holder = readWholeFile(it->path().string()).substr(0, 80);
      holder.erase(std::remove(holder.begin(), holder.end(), '\n'), holder.end());
      problems.push_back(it->path().string() + ": a run is writing this folder, or was killed (" + holder + ")");
    } else if (*relative.begin() == kRecords) {
      problems.push_back(it->path().string() + ": record of an unfinished run (generate --resume finishes it)");
    } else {
      problems.push_back(it->path().string() +
                         ": not listed in the manifest, so not part of this dataset (another run's file? remove it)");
    }
  }
  if (ec) problems.push_back(folder.string() + ": cannot list (" + ec.message() + ")");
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
    const auto problems = verifyDataset(shard, false);
    if (!problems.empty()) throw Error(problems.front());
    for (const auto& [index, line] : existingRecords(shard, true)) {
      if (records.count(index)) throw Error(shard.string() + ": cloud " + std::to_string(index) + " is in two shards");
      records[index] = line;
    }
  }
  std::vector<std::uint64_t> absent;
  for (std::uint64_t i = 0; i < dataset->count; ++i)
    if (!records.count(i)) absent.push_back(i);
  if (!absent.empty())
    throw Error("dataset merge: the shards hold " + std::to_string(records.size()) + " of the " +
                std::to_string(dataset->count) + " clouds " + first.string() + " counts (missing " + indexList(absent) +
                "); name every shard folder of the run");
  std::error_code ec;
  if (fs::exists(out, ec) && holdsFiles(out))
    throw Error(out.string() + ": not empty; merge into a new or empty --out folder");
  createFolder(out);
  const FolderLock lock(out);
  for (const auto& shard : shards)
    for (const auto& [index, line] : existingRecords(shard, true))
      for (const auto& [relative, sha] : parseRecordLine(line, "record").files) {
        createFolder((out / relative).parent_path());
        writeFileAtomically((out / relative).string(), readWholeFile((shard / relative).string()));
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
