#pragma once
// SemanticKITTI's sequences layout (README, "SemanticKITTI layout"), one sequence per dataset:
//   OUT/sequences/00/velodyne/NNNNNN.bin   float32 x y z remission per return
//   OUT/sequences/00/labels/NNNNNN.label   uint32: class in the low 16 bits, instance in the high 16
//   OUT/sequences/00/rowcol/NNNNNN.bin     uint16 row, uint16 column per return: its pixel in the
//                                          organized cloud (row 0 = top beam, columns as the PCD's)
//   OUT/sequences/00/poses.txt, times.txt, calib.txt
//   OUT/semantic-kitti.yaml, OUT/semantic-kitti-all.yaml   configs for the semantic-kitti-api
// Cloud files are made per cloud and listed in the manifest; the sequence files are remade from
// the manifest records at the end of every run and merge, so shards merge to one run's bytes.
#include <filesystem>
#include <string>
#include <vector>

#include "trellis/core/Point.hpp"
#include "trellis/dataset/ScanPixels.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/Manifest.hpp"

namespace trellis {

inline constexpr const char* kKittiSequenceFolder = "sequences/00";
// The per-cloud folders under kKittiSequenceFolder, and the files of the whole sequence (paths
// relative to the dataset folder): made from the records, so the manifest does not list them.
inline constexpr const char* kKittiCloudFolders[] = {"velodyne", "labels", "rowcol"};
inline constexpr const char* kKittiDatasetFiles[] = {"sequences/00/poses.txt", "sequences/00/times.txt",
                                                     "sequences/00/calib.txt", "semantic-kitti.yaml",
                                                     "semantic-kitti-all.yaml"};

class KittiSequenceWriter {
 public:
  // The sensor is rebuilt from the dataset's recorded sensor file (rows, columns, frame rate and
  // pixel shifts place the returns of dense clouds); throws trellis::Error when none is recorded.
  explicit KittiSequenceWriter(const DatasetInfo& dataset);

  // Creates the sequence folders and writes calib.txt and the two API configs.
  void prepare(const std::filesystem::path& out) const;
  // Writes one cloud's velodyne, labels and rowcol files atomically (returns only; no-return
  // pixels are skipped) and returns their paths relative to `out`, for the manifest.
  std::vector<std::string> writeCloud(const std::filesystem::path& out, const std::string& stem,
                                      const Cloud& cloud) const;
  // poses.txt and times.txt, one line per record in index order.
  void finish(const std::filesystem::path& out, const std::vector<CloudRecord>& records) const;

 private:
  KittiSequenceWriter(const DatasetInfo& dataset, const SensorSpec& sensor);
  DatasetInfo dataset_;
  double frameRateHz_;
  ScanPixels pixels_;
};

}  // namespace trellis
