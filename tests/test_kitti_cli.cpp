// `trellis generate --kitti`: the SemanticKITTI sequences layout as the semantic-kitti-api reads
// it. The API's evaluate_semantics.py logic is written out in the test (split -> sequences ->
// labels and predictions, learning_map lookup, confusion matrix with ignored columns, IoU) and
// run with Debian's numpy and PyYAML on what Trellis wrote.
#include <cmath>
#include <cstring>
#include <fstream>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include "CliRunner.hpp"
#include "trellis/core/Point.hpp"
#include "trellis/io/Manifest.hpp"

namespace {

using namespace trellis::test;

constexpr const char* kEvaluator = R"(import glob, os, sys
import numpy as np, yaml
dataset, predictions, config = sys.argv[1:4]
DATA = yaml.safe_load(open(config))
remap, inverse, ignored = DATA['learning_map'], DATA['learning_map_inv'], DATA['learning_ignore']
classes = len(inverse)
lut = np.zeros(max(remap.keys()) + 100, dtype=np.int32)
lut[list(remap.keys())] = list(remap.values())
ignore = [int(c) for c, yes in ignored.items() if yes]
include = [c for c in range(classes) if c not in ignore]
labels, preds = [], []
for sequence in DATA['split']['valid']:
    sequence = '{0:02d}'.format(int(sequence))
    labels += sorted(glob.glob(os.path.join(dataset, 'sequences', sequence, 'labels', '*.label')))
    preds += sorted(glob.glob(os.path.join(predictions, 'sequences', sequence, 'predictions', '*.label')))
assert len(labels) == len(preds) > 0, (len(labels), len(preds))
conf = np.zeros((classes, classes), dtype=np.int64)
for l, p in zip(labels, preds):
    y = lut[np.fromfile(l, dtype=np.int32) & 0xFFFF]
    x = lut[np.fromfile(p, dtype=np.int32) & 0xFFFF]
    np.add.at(conf, (x, y), 1)
conf[:, ignore] = 0
tp = np.diag(conf)
iou = tp / (tp + (conf.sum(axis=1) - tp) + (conf.sum(axis=0) - tp) + 1e-15)
print('mean %.6f' % iou[include].mean())
for c in include:
    print('%s %.6f %d' % (DATA['labels'][inverse[c]], iou[c], conf[:, c].sum()))
)";

bool havePython() { return std::system("/usr/bin/python3 -c 'import numpy, yaml' > /dev/null 2>&1") == 0; }

// Runs the evaluator on DATASET with PRED's predictions; returns its stdout.
std::string evaluate(const fs::path& dir, const fs::path& dataset, const fs::path& pred, const std::string& config) {
  std::ofstream(dir / "evaluate.py") << kEvaluator;
  const std::string command = "/usr/bin/python3 '" + (dir / "evaluate.py").string() + "' '" + dataset.string() +
                              "' '" + pred.string() + "' '" + (dataset / config).string() + "' > '" +
                              (dir / "eval.txt").string() + "' 2>&1";
  const int status = std::system(command.c_str());
  EXPECT_EQ(status, 0) << slurp(dir / "eval.txt");
  return slurp(dir / "eval.txt");
}

// Copies every label file of the dataset's sequence to PRED/sequences/00/predictions, through
// `change` (the truth itself when it changes nothing).
void writePredictions(const fs::path& dataset, const fs::path& pred, std::uint32_t (*change)(std::uint32_t)) {
  fs::create_directories(pred / "sequences/00/predictions");
  for (const auto& entry : fs::directory_iterator(dataset / "sequences/00/labels")) {
    std::string bytes = slurp(entry.path());
    for (std::size_t k = 0; k + 4 <= bytes.size(); k += 4) {
      std::uint32_t label;
      std::memcpy(&label, bytes.data() + k, 4);
      label = change(label);
      std::memcpy(bytes.data() + k, &label, 4);
    }
    std::ofstream(pred / "sequences/00/predictions" / entry.path().filename(), std::ios::binary) << bytes;
  }
}

const std::string kEval = "generate --scene scenes/eval_reticular.yaml --count 3 --seed 5 --kitti ";

TEST(KittiCli, TheApiEvaluatorScoresTheTruthAsIouOne) {
  if (!havePython()) GTEST_SKIP() << "python3-numpy and python3-yaml are needed (tools/install-deps.sh)";
  const fs::path dir = scratch("kitti-eval");
  ASSERT_EQ(runTrellis(kEval + "--out " + (dir / "out").string(), dir).exitCode, 0);
  writePredictions(dir / "out", dir / "truth", [](std::uint32_t l) { return l; });
  const std::string binary = evaluate(dir, dir / "out", dir / "truth", "semantic-kitti.yaml");
  EXPECT_NE(binary.find("mean 1.000000"), std::string::npos) << binary;
  EXPECT_NE(binary.find("not positive 1.000000"), std::string::npos) << binary;
  EXPECT_NE(binary.find("\npositive 1.000000"), std::string::npos) << binary;
  const std::string all = evaluate(dir, dir / "out", dir / "truth", "semantic-kitti-all.yaml");
  for (const char* present : {"ground 1.000000", "structure 1.000000", "tree 1.000000"})
    EXPECT_NE(all.find(present), std::string::npos) << all;
  // A prediction that calls everything ground must not score 1.
  writePredictions(dir / "out", dir / "ground", [](std::uint32_t) { return 1u; });
  const std::string wrong = evaluate(dir, dir / "out", dir / "ground", "semantic-kitti.yaml");
  EXPECT_EQ(wrong.find("mean 1.0"), std::string::npos) << wrong;
  EXPECT_NE(wrong.find("\npositive 0.000000"), std::string::npos) << wrong;
  // Predictions written through learning_map_inv (labels 100 and 101) score as the classes they name.
  writePredictions(dir / "out", dir / "inverse", [](std::uint32_t l) { return (l & 0xFFFF) == 2 ? 101u : 100u; });
  const std::string inverse = evaluate(dir, dir / "out", dir / "inverse", "semantic-kitti.yaml");
  EXPECT_NE(inverse.find("mean 1.000000"), std::string::npos) << inverse;
}

std::vector<std::uint16_t> rowColumns(const fs::path& file) {
  const std::string bytes = slurp(file);
  std::vector<std::uint16_t> pixels(bytes.size() / 2);
  std::memcpy(pixels.data(), bytes.data(), bytes.size());
  return pixels;
}

TEST(KittiCli, SequenceFilesMatchTheCloudsAndTheManifest) {
  const fs::path dir = scratch("kitti-layout");
  ASSERT_EQ(runTrellis(kEval + "--out " + (dir / "out").string(), dir).exitCode, 0);
  const fs::path sequence = dir / "out" / "sequences" / "00";
  std::ifstream manifest(dir / "out" / "manifest.jsonl"), poses(sequence / "poses.txt"), times(sequence / "times.txt");
  std::string line, pose, time;
  int n = 0;
  for (; std::getline(manifest, line); ++n) {
    const trellis::CloudRecord record = trellis::parseRecordLine(line, "manifest");
    ASSERT_TRUE(std::getline(poses, pose) && std::getline(times, time)) << "poses.txt and times.txt: one line per scan";
    std::istringstream numbers(pose);
    for (int k = 0; k < 12; ++k) {
      double value = NAN;
      numbers >> value;
      EXPECT_NEAR(value, record.sensorPose.matrix()(k / 4, k % 4), 1e-8) << pose;
    }
    EXPECT_NEAR(std::stod(time), 0.1 * n, 1e-9);
    // Point k of the .bin is the organized cloud's pixel named by rowcol's entry k.
    char stem[16];
    std::snprintf(stem, sizeof stem, "%06d", n);
    trellis::Cloud cloud;
    ASSERT_EQ(pcl::io::loadPCDFile((dir / "out" / "clouds" / (std::string(stem) + ".pcd")).string(), cloud), 0);
    const std::string bin = slurp(sequence / "velodyne" / (std::string(stem) + ".bin"));
    const std::vector<std::uint16_t> pixels = rowColumns(sequence / "rowcol" / (std::string(stem) + ".bin"));
    ASSERT_EQ(pixels.size() / 2, bin.size() / 16);
    ASSERT_EQ(fs::file_size(sequence / "labels" / (std::string(stem) + ".label")), bin.size() / 4);
    for (std::size_t k = 0; k < pixels.size() / 2; ++k) {
      float xyz[3];
      std::memcpy(xyz, bin.data() + 16 * k, 12);
      const auto& p = cloud.at(pixels[2 * k + 1], pixels[2 * k]);
      ASSERT_EQ(p.x, xyz[0]);
      ASSERT_EQ(p.z, xyz[2]);
      ASSERT_EQ(p.ring, pixels[2 * k]);
    }
  }
  EXPECT_EQ(n, 3);
  EXPECT_NE(slurp(sequence / "calib.txt").find("Tr: 1.000000000e+00 0.000000000e+00"), std::string::npos);
  // A dense cloud has no pixel grid of its own: its rowcol comes from ring and firing time and
  // must name the same pixels as the organized run of the same seed.
  ASSERT_EQ(runTrellis(kEval + "--layout dense --previews --out " + (dir / "dense").string(), dir).exitCode, 0);
  // A dense cloud's range image is drawn on the sensor's grid, not skipped.
  const std::string range = slurp(dir / "dense/previews/000000-range.png");
  ASSERT_GT(range.size(), 24u) << "no range preview for a dense cloud";
  EXPECT_EQ(static_cast<unsigned char>(range[18]) * 256 + static_cast<unsigned char>(range[19]), 512) << "PNG width";
  for (const char* stem : {"000000", "000001", "000002"}) {
    const std::string file = std::string("sequences/00/rowcol/") + stem + ".bin";
    EXPECT_EQ(rowColumns(dir / "dense" / file), rowColumns(dir / "out" / file)) << file;
  }
  ASSERT_EQ(runTrellis(kEval + "--layout dense --order staggered --out " + (dir / "staggered").string(), dir).exitCode, 0);
  ASSERT_EQ(runTrellis(kEval + "--order staggered --out " + (dir / "staggered-organized").string(), dir).exitCode, 0);
  EXPECT_EQ(rowColumns(dir / "staggered/sequences/00/rowcol/000001.bin"),
            rowColumns(dir / "staggered-organized/sequences/00/rowcol/000001.bin"));
}

}  // namespace
