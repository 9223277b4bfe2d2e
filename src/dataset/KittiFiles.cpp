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

// A raw label of the config: its name, colour and learning class.
struct ApiLabel {
  int raw;
  std::string name;
  Rgb colour;
  int learning;
};

// A semantic-kitti-api config: raw labels with their colours (BGR, as the API wants) and learning
// classes, the inverse map (learning class k -> rawOf[k]), learning class 0 ignored, and the one
// sequence in every split, so that every evaluation script finds it.
std::string apiConfig(const std::string& purpose, const std::vector<ApiLabel>& labels, const std::vector<int>& rawOf) {
  std::string y = "# semantic-kitti-api config for a Trellis dataset (" + purpose +
                  ").\n# Use: evaluate_semantics.py --dataset OUT --predictions PRED --datacfg THIS_FILE\n";
  y += "name: trellis\nlabels:\n";
  for (const ApiLabel& l : labels) y += "  " + std::to_string(l.raw) + ": \"" + l.name + "\"\n";
  y += "color_map:  # bgr\n";
  for (const ApiLabel& l : labels)
    y += "  " + std::to_string(l.raw) + ": [" + std::to_string(l.colour.b) + ", " + std::to_string(l.colour.g) +
         ", " + std::to_string(l.colour.r) + "]\n";
  y += "learning_map:\n";
  for (const ApiLabel& l : labels) y += "  " + std::to_string(l.raw) + ": " + std::to_string(l.learning) + "\n";
  y += "learning_map_inv:\n";
  for (std::size_t k = 0; k < rawOf.size(); ++k) y += "  " + std::to_string(k) + ": " + std::to_string(rawOf[k]) + "\n";
  y += "learning_ignore:\n";
  for (std::size_t k = 0; k < rawOf.size(); ++k) y += "  " + std::to_string(k) + ": " + (k == 0 ? "True" : "False") + "\n";
  y += "split:\n  train: [0]\n  valid: [0]\n  test: [0]\n";
  return y;
}

// The binary task's two learning classes get raw labels of their own, which truth never holds,
// so that the API names them in its results and predictions written through learning_map_inv
// read back to the same class.
constexpr int kNotPositiveLabel = 100;
constexpr int kPositiveLabel = 101;

}  // namespace

KittiSequenceWriter::KittiSequenceWriter(const DatasetInfo& dataset)
    : KittiSequenceWriter(dataset, recordedSensor(dataset)) {}

KittiSequenceWriter::KittiSequenceWriter(const DatasetInfo& dataset, const SensorSpec& sensor)
    : dataset_(dataset), frameRateHz_(sensor.frameRateHz), pixels_(sensor, dataset.columnOrder == "destaggered") {}

void KittiSequenceWriter::prepare(const fs::path& out) const {
  const fs::path sequence = out / kKittiSequenceFolder;
  for (const char* folder : kKittiCloudFolders) {
    std::error_code error;
    fs::create_directories(sequence / folder, error);
    if (error) throw Error((sequence / folder).string() + ": cannot create folder: " + error.message());
  }
  // No cameras: Tr (velodyne to "camera") is the identity, so poses.txt holds the clouds' own
  // poses; P0..P3 are placeholders that let KITTI readers parse the file.
  const std::string identity = kittiMatrixLine(Eigen::Matrix4d::Identity());
  writeFileAtomically((sequence / "calib.txt").string(),
                      "P0: " + identity + "P1: " + identity + "P2: " + identity + "P3: " + identity + "Tr: " + identity);

  // semantic-kitti.yaml: the dataset's own task, positive_classes against the rest.
  std::vector<ApiLabel> binary, all;
  for (int c = 0; c < kClassCount; ++c) {
    const std::string name = className(static_cast<SemanticClass>(c));
    const Rgb colour = classColour(static_cast<std::uint32_t>(c));
    binary.push_back({c, name, colour, c == 0 ? 0 : isPositive(dataset_, c) ? 2 : 1});
    all.push_back({c, name, colour, c});
  }
  binary.push_back({kNotPositiveLabel, "not positive", classColour(SemanticClass::kNone), 1});
  binary.push_back({kPositiveLabel, "positive", classColour(SemanticClass::kStructure), 2});
  writeFileAtomically((out / "semantic-kitti.yaml").string(),
                      apiConfig("the binary task: positive_classes against the rest", binary,
                                {0, kNotPositiveLabel, kPositiveLabel}));
  // semantic-kitti-all.yaml: one learning class per Trellis class (the API's -all style). A class
  // absent from every scan scores IoU 0 in the API's mean, as in its own configs.
  std::vector<int> same;
  for (int c = 0; c < kClassCount; ++c) same.push_back(c);
  writeFileAtomically((out / "semantic-kitti-all.yaml").string(), apiConfig("every Trellis class", all, same));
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
