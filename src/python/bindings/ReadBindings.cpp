// Reading what `trellis generate` writes: clouds (io/RawPcd, io/CloudReader), dataset.yaml and the
// folder listing (io/DatasetFolder), manifest records (io/Manifest), and the clouds' scan
// geometry as `trellis segment` derives it (segmenter/run).
#include <filesystem>

#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include "trellis/core/Error.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/Manifest.hpp"
#include "trellis/io/RawPcd.hpp"
#include "trellis/python/Bindings.hpp"
#include "trellis/python/CloudArrays.hpp"
#include "trellis/segmenter/run/SegmentRun.hpp"

namespace trellis::python {

namespace {

namespace fs = std::filesystem;

py::dict readCloud(const std::string& path) {
  CloudParts parts;
  {
    py::gil_scoped_release released;
    if (!fs::is_regular_file(path)) throw Error(path + ": no such cloud file");
    parts = cloudParts(readRawPcd(path), path);
  }
  return cloudDict(parts);
}

py::object datasetInfo(const fs::path& dir) {
  const std::optional<DatasetInfo> info = readDatasetInfo(dir);
  if (!info) return py::none();
  py::list positive;
  for (SemanticClass c : info->positiveClasses) positive.append(className(c));
  py::dict d;
  d["tool"] = info->tool;
  d["scene_path"] = info->scenePath;
  d["scene_name"] = info->sceneName;
  d["sensor_path"] = info->sensorPath;
  d["sensor_name"] = info->sensorName;
  d["seed"] = info->seed;
  d["count"] = info->count;
  d["frame"] = info->frame;
  d["layout"] = info->layout;
  d["column_order"] = info->columnOrder;
  d["encoding"] = info->encoding;
  d["kitti"] = info->kitti;
  d["previews"] = info->previews;
  d["positive_classes"] = positive;
  d["scene_file"] = info->sceneFile;
  py::list inputs;
  for (const auto& input : info->sceneInputs) {
    py::dict i;
    i["path"] = input.path;
    i["sha256"] = input.sha256;
    inputs.append(i);
  }
  d["scene_inputs"] = inputs;
  d["sensor_file"] = info->sensorFile;
  d["sensor_metadata_file"] = info->sensorMetadataFile;
  return d;
}

py::dict recordDict(const CloudRecord& record) {
  py::dict files;
  for (const auto& [relative, sha] : record.files) files[py::str(relative)] = sha;
  py::dict perClass;
  for (int c = 1; c < kClassCount; ++c)
    perClass[py::str(className(static_cast<SemanticClass>(c)))] = record.pointsPerClass[static_cast<std::size_t>(c)];
  py::dict d;
  d["index"] = record.index;
  d["files"] = files;
  d["pose"] = poseArray(record.sensorPose);
  d["draws"] = drawsDict(record.draws);
  d["ambiguous_instances"] = record.ambiguousInstances;
  d["returns"] = record.returns;
  d["points_per_class"] = perClass;
  return d;
}

// DIR/manifest.jsonl's records in file order; empty when DIR has none (a plain folder of clouds).
py::list manifestRecords(const fs::path& dir) {
  py::list records;
  const fs::path path = dir / kManifestFile;
  if (!fs::is_regular_file(path)) return records;
  for (const CloudRecord& record : readManifest(path.string())) records.append(recordDict(record));
  return records;
}

}  // namespace

void bindReading(py::module_& m) {
  m.def("read_cloud", &readCloud, py::arg("path"),
        "A PCD file in any layout io/CloudReader takes, as trellis.Cloud's keyword arguments");
  m.def("dataset_info", &datasetInfo, py::arg("folder"), "DIR/dataset.yaml as a dict, or None");
  m.def("manifest_records", &manifestRecords, py::arg("folder"), "DIR/manifest.jsonl's records");
  m.def("list_clouds", [](const fs::path& dir) {
    std::vector<std::string> paths;
    for (const fs::path& p : listClouds(dir)) paths.push_back(p.string());
    return paths;
  }, py::arg("folder"), "The folder's clouds in name order (DIR/clouds/*.pcd, else DIR/*.pcd)");
  m.def("dataset_scan_geometry", [](const std::string& dir) -> py::object {
    const std::optional<ScanGeometry> scan = segmenter::datasetScanGeometry(dir);
    return scan ? py::cast(*scan) : py::object(py::none());
  }, py::arg("folder"), "The clouds' scan geometry from DIR/dataset.yaml, as `trellis segment` uses it");
}

}  // namespace trellis::python
