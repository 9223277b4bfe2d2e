#include "trellis/dataset/KittiFiles.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <vector>

#include "trellis/core/Error.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/picture/ClassColours.hpp"
#include "trellis/dataset/DatasetSensor.hpp"

namespace trellis {

namespace fs = std::filesystem;

namespace {

void createFolder(const fs::path& folder) {
  std::error_code error;
  fs::create_directories(folder, error);
  if (error) throw Error(folder.string() + ": cannot create folder: " + error.message());
}

// KITTI's text form: 3 x 4 row-major, "%e"-style numbers (more digits than KITTI's 6, so a pose
// survives the round trip at float precision).
std::string kittiMatrixLine(const Eigen::Matrix4d& m) {
  std::string line;
  char number[32];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 4; ++c) {
      std::snprintf(number, sizeof number, "%.9e", m(r, c) == 0 ? 0.0 : m(r, c));
      line += (line.empty() ? "" : " ") + std::string(number);
    }
  return line + "\n";
}

bool isPositive(const DatasetInfo& dataset, int c) {
  return std::find(dataset.positiveClasses.begin(), dataset.positiveClasses.end(), static_cast<SemanticClass>(c)) !=
         dataset.positiveClasses.end();
}

// The parts both configs share: raw labels (Trellis's class ids), their colours (the API wants
// BGR) and the split (the one sequence in every split, so every evaluation script finds it).
std::string configHead(const std::string& purpose) {
  std::string y = "# semantic-kitti-api config for a Trellis dataset (" + purpose +
                  ").\n# Use: evaluate_semantics.py --dataset OUT --predictions PRED --datacfg THIS_FILE\n";
  y += "name: trellis\nlabels:\n";
  for (int c = 0; c < kClassCount; ++c)
    y += "  " + std::to_string(c) + ": \"" + className(static_cast<SemanticClass>(c)) + "\"\n";
  y += "color_map:  # bgr\n";
  for (int c = 0; c < kClassCount; ++c) {
    const Rgb rgb = classColour(static_cast<std::uint32_t>(c));
    y += "  " + std::to_string(c) + ": [" + std::to_string(rgb.b) + ", " + std::to_string(rgb.g) + ", " +
         std::to_string(rgb.r) + "]\n";
  }
  return y;
}

std::string configTail(const std::vector<int>& learningOf, const std::vector<int>& rawOf,
                       const std::vector<std::string>& names) {
  std::string y = "learning_map:\n";
  for (int c = 0; c < kClassCount; ++c)
    y += "  " + std::to_string(c) + ": " + std::to_string(learningOf[static_cast<std::size_t>(c)]) + "\n";
  y += "learning_map_inv:\n";
  for (std::size_t k = 0; k < rawOf.size(); ++k)
    y += "  " + std::to_string(k) + ": " + std::to_string(rawOf[k]) + "  # " + names[k] + "\n";
  y += "learning_ignore:\n";
  for (std::size_t k = 0; k < rawOf.size(); ++k) y += "  " + std::to_string(k) + ": " + (k == 0 ? "True" : "False") + "\n";
  y += "split:\n  train: [0]\n  valid: [0]\n  test: [0]\n";
  return y;
}

}  // namespace

KittiSequenceWriter::KittiSequenceWriter(const DatasetInfo& dataset)
    : KittiSequenceWriter(dataset, recordedSensor(dataset)) {}

KittiSequenceWriter::KittiSequenceWriter(const DatasetInfo& dataset, const SensorSpec& sensor)
    : dataset_(dataset), frameRateHz_(sensor.frameRateHz), pixels_(sensor, dataset.columnOrder == "destaggered") {}

void KittiSequenceWriter::prepare(const fs::path& out) const {
  const fs::path sequence = out / kKittiSequenceFolder;
  for (const char* folder : {"velodyne", "labels", "rowcol"}) createFolder(sequence / folder);
  // No cameras: Tr (velodyne to "camera") is the identity, so poses.txt holds the clouds' own
  // poses; P0..P3 are placeholders that let KITTI readers parse the file.
  const std::string identity = kittiMatrixLine(Eigen::Matrix4d::Identity());
  writeFileAtomically((sequence / "calib.txt").string(),
                      "P0: " + identity + "P1: " + identity + "P2: " + identity + "P3: " + identity + "Tr: " + identity);

  // semantic-kitti.yaml: the dataset's own task, structure (positive_classes) against the rest.
  std::vector<int> learning(kClassCount, 1);
  learning[0] = 0;
  int firstNegative = -1, firstPositive = -1;
  for (int c = 1; c < kClassCount; ++c) {
    if (isPositive(dataset_, c)) {
      learning[static_cast<std::size_t>(c)] = 2;
      if (firstPositive < 0) firstPositive = c;
    } else if (firstNegative < 0) {
      firstNegative = c;
    }
  }
  writeFileAtomically((out / "semantic-kitti.yaml").string(),
                      configHead("the binary task: positive_classes against the rest") +
                          configTail(learning, {0, firstNegative, firstPositive},
                                     {"none (ignored)", "not positive", "positive (positive_classes)"}));
  // semantic-kitti-all.yaml: one learning class per Trellis class (the API's -all style). A class
  // absent from every scan scores IoU 0 in the API's mean, as in its own configs.
  std::vector<int> same(kClassCount);
  std::vector<std::string> names;
  for (int c = 0; c < kClassCount; ++c) {
    same[static_cast<std::size_t>(c)] = c;
    names.emplace_back(c == 0 ? "none (ignored)" : className(static_cast<SemanticClass>(c)));
  }
  writeFileAtomically((out / "semantic-kitti-all.yaml").string(),
                      configHead("every Trellis class") + configTail(same, same, names));
}

std::vector<std::string> KittiSequenceWriter::writeCloud(const fs::path& out, const std::string& stem,
                                                         const Cloud& cloud) const {
  std::vector<float> scan;
  std::vector<std::uint32_t> labels;
  std::vector<std::uint16_t> pixels;
  scan.reserve(4 * cloud.size());
  labels.reserve(cloud.size());
  pixels.reserve(2 * cloud.size());
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const OusterPoint& p = cloud[i];
    if (!std::isfinite(p.x)) continue;
    scan.insert(scan.end(), {p.x, p.y, p.z, static_cast<float>(p.reflectivity) / 255.0f});
    labels.push_back((p.label & 0xFFFFu) | (p.instance << 16));
    const auto [row, column] = pixels_.of(cloud, i);
    pixels.insert(pixels.end(), {row, column});
  }
  const std::string folder = std::string(kKittiSequenceFolder) + "/";
  const std::vector<std::string> files = {folder + "velodyne/" + stem + ".bin", folder + "labels/" + stem + ".label",
                                          folder + "rowcol/" + stem + ".bin"};
  writeFileAtomically((out / files[0]).string(), scan.data(), scan.size() * sizeof(float));
  writeFileAtomically((out / files[1]).string(), labels.data(), labels.size() * sizeof(std::uint32_t));
  writeFileAtomically((out / files[2]).string(), pixels.data(), pixels.size() * sizeof(std::uint16_t));
  return files;
}

void KittiSequenceWriter::finish(const fs::path& out, const std::vector<CloudRecord>& records) const {
  std::string poses, times;
  char time[32];
  for (const CloudRecord& record : records) {
    poses += kittiMatrixLine(record.sensorPose.matrix());
    // The clouds are independent draws, stamped as if scanned back to back.
    std::snprintf(time, sizeof time, "%.6e\n", static_cast<double>(record.index) / frameRateHz_);
    times += time;
  }
  const fs::path sequence = out / kKittiSequenceFolder;
  writeFileAtomically((sequence / "poses.txt").string(), poses);
  writeFileAtomically((sequence / "times.txt").string(), times);
}

}  // namespace trellis
