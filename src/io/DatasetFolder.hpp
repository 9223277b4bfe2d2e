#pragma once
// A dataset folder, as `trellis generate` writes it and every other command reads it:
//   DIR/dataset.yaml    what every cloud depends on (DatasetInfo below), nothing run-dependent
//   DIR/manifest.jsonl  one record per cloud (io/Manifest.hpp)
//   DIR/clouds/*.pcd    the clouds (io/PcdFile.hpp, io/CloudReader.hpp)
// and the rule by which any folder of clouds is listed (a Trellis dataset, a prediction folder,
// or a plain folder of the authors' files). The writer and the reader of dataset.yaml side by side.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "trellis/core/Types.hpp"

namespace trellis {

inline constexpr const char* kDatasetYamlFile = "dataset.yaml";
inline constexpr const char* kCloudsFolder = "clouds";
// A dual-return dataset's second returns, one cloud per first-return cloud, named alike (as
// ouster-ros's second topic: points, points2). Never listed as clouds of the dataset.
inline constexpr const char* kSecondReturnFolder = "clouds2";

// Everything a cloud depends on, and nothing a run or shard differs in (no threads, no output
// paths), so that shards merge into exactly a one-process run. Defaults are generate's.
struct DatasetInfo {
  std::string tool;        // "trellis 0.1.0"
  std::string scenePath;   // as given to generate
  std::string sceneName;
  std::string sensorPath;  // as given to generate
  std::string sensorName;
  std::uint64_t seed = 0;
  std::uint64_t count = 0;
  std::string frame = "sensor";             // sensor (Ouster sensor frame) or lidar
  std::string layout = "organized";         // organized or dense
  std::string columnOrder = "destaggered";  // destaggered or staggered
  std::string encoding = "binary";          // binary, binary_compressed or ascii
  bool kitti = false;
  bool previews = false;
  // True classes that count as structure in this dataset's binary task.
  std::vector<SemanticClass> positiveClasses{SemanticClass::kStructure};
  // The input files as they were read (YAML reads any line break back as "\n").
  std::string sceneFile;
  std::string sensorFile;
  // The vendor metadata file a Trellis sensor YAML names (`metadata:`), so that the sensor can
  // be rebuilt from dataset.yaml alone; empty when the sensor file names none.
  std::string sensorMetadataFile;
  // The other files the scene reads (meshes, a URDF and its meshes), by content: a path relative
  // to the scene file's folder and the file's SHA-256. `sceneInputsKnown` is false when
  // dataset.yaml lists none (a scene without meshes, or a folder made before Trellis recorded
  // them): then they are not compared. Files assimp reads beside a mesh on its own (an OBJ's
  // .mtl, a glTF's .bin) are not listed: only the files the scene and its URDF name.
  struct Input {
    std::string path;
    std::string sha256;
    bool operator==(const Input& o) const { return path == o.path && sha256 == o.sha256; }
  };
  std::vector<Input> sceneInputs;
  bool sceneInputsKnown = true;

  bool operator==(const DatasetInfo& other) const;
  bool operator!=(const DatasetInfo& other) const { return !(*this == other); }
};

// What makes `held` (a folder's dataset.yaml) another dataset than `asked`, one phrase per field,
// e.g. "seed 3 here, 4 asked"; empty when every cloud would be the same. The scene and sensor
// count by their contents, so a file given by another path is the same scene.
std::vector<std::string> datasetDifferences(const DatasetInfo& held, const DatasetInfo& asked);

// dataset.yaml's bytes for `info` (a pure function: equal infos give equal bytes).
std::string formatDatasetYaml(const DatasetInfo& info);
// Written atomically to DIR/dataset.yaml; throws trellis::Error naming the file.
void writeDatasetYaml(const std::filesystem::path& dir, const DatasetInfo& info);
// Reads a dataset.yaml; every key is optional (the default applies), unknown keys and bad values
// throw trellis::Error "FILE:LINE: ...".
DatasetInfo readDatasetYaml(const std::string& path);
// DIR/dataset.yaml when DIR has one (a Trellis dataset), else nullopt.
std::optional<DatasetInfo> readDatasetInfo(const std::filesystem::path& dir);

// Where a folder keeps its clouds: DIR/clouds when that is a folder (a Trellis dataset or a
// prediction folder), else DIR itself (e.g. the authors' files).
std::filesystem::path cloudFolderOf(const std::filesystem::path& dir);
// The clouds of a folder, sorted by name: the *.pcd files DIR/manifest.jsonl lists when DIR has
// one (a finished Trellis dataset: any other file in clouds/ is not part of it; the second
// returns in kSecondReturnFolder are not clouds of their own), else the *.pcd
// files of cloudFolderOf(dir). Throws trellis::Error "DIR: no such folder", "FOLDER: cannot list
// (...)", "FOLDER: no .pcd clouds in this folder", "MANIFEST:LINE: ..." for a bad record, or
// "FILE: listed in MANIFEST but missing".
struct CloudListing {
  std::vector<std::filesystem::path> clouds;
  std::string manifest;  // DIR/manifest.jsonl when the clouds are the ones it lists, else empty
};
CloudListing listDatasetClouds(const std::filesystem::path& dir);
std::vector<std::filesystem::path> listClouds(const std::filesystem::path& dir);

}  // namespace trellis
