// evaluateDataset and the output files, on crafted folders: figures agree with a direct count,
// every reading error names its file, and undefined figures never come out as NaN.
#include <cctype>
#include <fstream>

#include <gtest/gtest.h>

#include "EvaluationTestData.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/segmenter/evaluation/Evaluation.hpp"
#include "trellis/segmenter/evaluation/EvaluationOutputs.hpp"

using namespace trellis;
using namespace trellis::eval;
namespace td = trellis::testdata;
namespace fs = std::filesystem;

namespace {

EvaluationConfig configFor(const td::CraftedDataset& d) {
  EvaluationConfig config;
  config.truthDir = d.truth.string();
  config.predictionDir = d.pred.string();
  return config;
}

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

// True if "nan" or "inf" (any case) occurs as a word, skipping embedded base64 pictures, where any
// letters may occur. (std::regex would overflow the stack on a report-sized string.)
bool hasNaNOrInfWord(const std::string& text) {
  std::string word;
  bool inBase64 = false;
  for (std::size_t i = 0; i <= text.size(); ++i) {
    const char c = i < text.size() ? text[i] : ' ';
    if (std::isalnum(static_cast<unsigned char>(c))) {
      word += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
      continue;
    }
    if (inBase64 && (c == '+' || c == '/' || c == '=')) continue;
    if (!inBase64 && (word == "nan" || word == "inf")) return true;
    inBase64 = word == "base64" && c == ',';
    word.clear();
  }
  return false;
}

// Runs the evaluation expecting an error whose message contains `needle`.
void expectErrorNaming(const EvaluationConfig& config, const std::string& needle) {
  try {
    evaluateDataset(config);
    FAIL() << "expected an error naming " << needle;
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << "one line: " << e.what();
  }
}

}  // namespace

TEST(EvaluationRun, ScoresCraftedDatasetLikeADirectCount) {
  const td::CraftedDataset d = td::writeDataset("run", 5);
  const EvaluationResult r = evaluateDataset(configFor(d));
  ASSERT_EQ(r.clouds.size(), 5u);
  Confusion expected;
  for (int i = 0; i < 5; ++i) {
    const td::SyntheticScan scan = td::makeScan(32, 256, i);
    for (std::size_t p = 0; p < scan.points.size(); ++p) {
      if (!scan.points[p].allFinite()) continue;
      const bool truth = scan.classes[p] == 2, said = scan.predicted[p] != 0;
      (truth ? (said ? expected.tp : expected.fn) : (said ? expected.fp : expected.tn))++;
    }
  }
  EXPECT_EQ(r.totals.confusion.tp, expected.tp);
  EXPECT_EQ(r.totals.confusion.fp, expected.fp);
  EXPECT_EQ(r.totals.confusion.tn, expected.tn);
  EXPECT_EQ(r.totals.confusion.fn, expected.fn);
  EXPECT_GT(expected.fp, 0u);
  EXPECT_GT(expected.fn, 0u);
  EXPECT_EQ(r.clouds[0].name, "000000");
  EXPECT_EQ(r.segmenter.configName, "hybrid");
  ASSERT_FALSE(r.timing.empty());
  EXPECT_EQ(r.timing[0].stage, "total");
  EXPECT_DOUBLE_EQ(*r.timing[0].stats.mean, 50.0);  // 40, 45, ..., 60
  EXPECT_DOUBLE_EQ(*r.timing[0].stats.p50, 50.0);
  EXPECT_EQ(r.cloudsWithoutTiming, 0u);
  ASSERT_EQ(r.samples.size(), 3u);
  EXPECT_EQ(r.samples[0].why, "worst F1");
  EXPECT_TRUE(r.samples[0].organized());
  EXPECT_EQ(r.samples[0].outcomes.size(), 32u * 256u);
}

TEST(EvaluationRun, WritesEveryOutputWithoutNaNOrTemporaries) {
  const td::CraftedDataset d = td::writeDataset("outputs", 4);
  // An all-negative cloud: precision, recall, F1 and IoU undefined.
  td::SyntheticScan negative = td::makeScan(8, 32, 0);
  for (auto& c : negative.classes) c = c == 2 ? 1 : c;
  for (auto& p : negative.predicted) p = 0;
  td::writeTruth(d.truth / "clouds" / "000099.pcd", negative);
  td::writePrediction(d.pred / "clouds" / "000099.pcd", negative);

  const EvaluationResult r = evaluateDataset(configFor(d));
  EXPECT_EQ(r.macro.precision.undefined, 1u);
  EXPECT_EQ(r.cloudsWithoutTiming, 1u);
  const fs::path out = d.root / "report";
  writeEvaluationOutputs(r, out.string());

  for (const char* name : {"per_cloud.csv", "summary.json", "report.html"}) {
    ASSERT_TRUE(fs::is_regular_file(out / name)) << name;
    EXPECT_FALSE(hasNaNOrInfWord(slurp(out / name))) << name;
  }
  std::size_t pngs = 0;
  for (const auto& entry : fs::recursive_directory_iterator(out)) {
    EXPECT_EQ(entry.path().string().find(".partial-"), std::string::npos) << entry.path();
    if (entry.path().extension() == ".png") ++pngs;
  }
  EXPECT_EQ(pngs, 9u);  // 3 sample clouds x (bird's-eye, truth beside prediction, range image)

  const std::string csv = slurp(out / "per_cloud.csv");
  EXPECT_EQ(csv.substr(0, csv.find('\n')),
            "cloud,points,points_with_return,tp,fp,tn,fn,precision,recall,f1,iou,accuracy,total_ms,voxel_ms,"
            "normals_ms");
  // The all-negative cloud: empty cells for P R F1 IoU, accuracy 1, no timing.
  EXPECT_NE(csv.find("000099,256,"), std::string::npos) << csv;
  EXPECT_NE(csv.find(",0,,,,,1.000000,,,\n"), std::string::npos) << csv;

  const std::string json = slurp(out / "summary.json");
  EXPECT_NE(json.find("\"clouds_undefined\": 1"), std::string::npos);
  EXPECT_NE(json.find("\"segmenter_config_name\": \"hybrid\""), std::string::npos);
  // The variant is the config's name (segment.yaml has no `variant` key), never empty.
  EXPECT_NE(json.find("\"segmenter_variant\": \"hybrid\""), std::string::npos) << json;
  EXPECT_NE(json.find("\"segmenter_implementation\": \"fast\""), std::string::npos);
  EXPECT_NE(json.find("\"false_positives_by_class\""), std::string::npos);
  EXPECT_NE(json.find("\"p99_ms\""), std::string::npos);
}

TEST(EvaluationRun, AuthorsLayoutInAFlatFolder) {
  const fs::path root = td::freshDir("authors");
  const td::SyntheticScan scan = td::makeScan(8, 64, 1);
  pcl::PointCloud<pcl::PointXYZL> truth;
  for (std::size_t i = 0; i < scan.points.size(); ++i) {
    if (!scan.points[i].allFinite()) continue;  // the authors' clouds hold returns only
    pcl::PointXYZL p;
    p.x = scan.points[i].x(), p.y = scan.points[i].y(), p.z = scan.points[i].z();
    p.label = scan.classes[i] == 2 ? 17u : 0u;  // a face id: > 0 = structure
    truth.push_back(p);
  }
  fs::create_directories(root / "truth");
  pcl::io::savePCDFileBinary((root / "truth" / "scan_a.pcd").string(), truth);
  pcl::PointCloud<pcl::PointXYZL> pred = truth;
  for (auto& p : pred.points) p.label = p.label > 0 ? 1u : 0u;
  fs::create_directories(root / "pred" / "clouds");
  pcl::io::savePCDFileBinary((root / "pred" / "clouds" / "scan_a.pcd").string(), pred);

  EvaluationConfig config;
  config.truthDir = (root / "truth").string();
  config.predictionDir = (root / "pred").string();
  const EvaluationResult r = evaluateDataset(config);
  ASSERT_EQ(r.clouds.size(), 1u);
  EXPECT_DOUBLE_EQ(*r.clouds[0].metrics().f1, 1.0);
  EXPECT_FALSE(r.samples.empty());
  EXPECT_FALSE(r.samples[0].organized());
  EXPECT_TRUE(r.timing.empty());
}

TEST(EvaluationRun, TruthWithoutLabelFieldNamesTheFile) {
  const td::CraftedDataset d = td::writeDataset("nolabel", 2, 8, 32);
  pcl::PointCloud<pcl::PointXYZ> unlabelled;
  unlabelled.width = 32;
  unlabelled.height = 8;
  unlabelled.points.assign(256, pcl::PointXYZ(1.f, 2.f, 0.f));
  const fs::path bad = d.truth / "clouds" / "000001.pcd";
  pcl::io::savePCDFileBinary(bad.string(), unlabelled);
  expectErrorNaming(configFor(d), bad.string());
}

// A labelled cloud with no points is said to be empty, not to lack its label field (issue 12).
TEST(EvaluationRun, TruthWithNoPointsSaysSo) {
  const td::CraftedDataset d = td::writeDataset("nopoints", 2, 8, 32);
  const fs::path bad = d.truth / "clouds" / "000001.pcd";
  std::ofstream(bad) << "VERSION 0.7\nFIELDS x y z label instance\nSIZE 4 4 4 4 4\nTYPE F F F U U\n"
                        "COUNT 1 1 1 1 1\nWIDTH 0\nHEIGHT 1\nVIEWPOINT 0 0 0 1 0 0 0\nPOINTS 0\nDATA ascii\n";
  expectErrorNaming(configFor(d), bad.string() + ": truth cloud has no points, nothing to score");
}

TEST(EvaluationRun, PointCountMismatchNamesThePrediction) {
  const td::CraftedDataset d = td::writeDataset("count", 2, 8, 32);
  const fs::path bad = d.pred / "clouds" / "000000.pcd";
  td::writePrediction(bad, td::makeScan(8, 16, 0));
  expectErrorNaming(configFor(d), bad.string());
  expectErrorNaming(configFor(d), "128 points");
}

TEST(EvaluationRun, PredictionWithoutLabelFieldNamesTheFile) {
  const td::CraftedDataset d = td::writeDataset("predlabel", 1, 8, 32);
  pcl::PointCloud<pcl::PointXYZ> noLabel;
  noLabel.width = 32;
  noLabel.height = 8;
  noLabel.points.assign(256, pcl::PointXYZ(1.f, 2.f, 0.f));
  const fs::path bad = d.pred / "clouds" / "000000.pcd";
  pcl::io::savePCDFileBinary(bad.string(), noLabel);
  expectErrorNaming(configFor(d), bad.string() + ": prediction has no `label` field");
}

TEST(EvaluationRun, MissingPredictionNamesTheExpectedFile) {
  const td::CraftedDataset d = td::writeDataset("missing", 3, 8, 32);
  fs::remove(d.pred / "clouds" / "000002.pcd");
  expectErrorNaming(configFor(d), (d.pred / "clouds" / "000002.pcd").string());
}

TEST(EvaluationRun, EmptyTruthFolderIsAnError) {
  const fs::path root = td::freshDir("empty");
  fs::create_directories(root / "truth" / "clouds");
  fs::create_directories(root / "pred");
  EvaluationConfig config;
  config.truthDir = (root / "truth").string();
  config.predictionDir = (root / "pred").string();
  expectErrorNaming(config, (root / "truth" / "clouds").string() + ": no .pcd clouds in this folder");
  config.truthDir = (root / "nowhere").string();
  expectErrorNaming(config, "nowhere: no such folder");
}

TEST(EvaluationRun, SamplePicksAreWorstMedianBestAndDistinct) {
  std::vector<CloudScore> clouds(5);
  const std::uint64_t tps[] = {5, 1, 9, 3, 0};
  for (std::size_t i = 0; i < 5; ++i) clouds[i].confusion = Confusion{tps[i], 10 - tps[i], 0, 0};
  clouds[4].confusion = Confusion{0, 0, 10, 0};  // F1 undefined: never picked
  const auto picks = pickSampleClouds(clouds, 3);
  ASSERT_EQ(picks.size(), 3u);
  EXPECT_EQ(picks[0].first, 1u);  // worst
  EXPECT_EQ(picks[1].first, 3u);  // median of {1, 3, 5, 9} by lower middle
  EXPECT_EQ(picks[2].first, 2u);  // best
  EXPECT_EQ(pickSampleClouds(std::vector<CloudScore>(1, clouds[0]), 3).size(), 1u);
}

TEST(EvaluationRun, PositiveClassesComeFromDatasetYamlUnlessGiven) {
  const td::CraftedDataset d = td::writeDataset("manifest", 1, 16, 64);
  td::SyntheticScan scan = td::makeScan(16, 64, 3);  // cloud index 3: many crown points said structure
  for (auto& c : scan.classes) c = c == 4 ? 3 : c;   // the crown becomes a parallelepiped
  td::writeTruth(d.truth / "clouds" / "000000.pcd", scan);
  td::writePrediction(d.pred / "clouds" / "000000.pcd", scan);
  std::ofstream(d.truth / "dataset.yaml") << "tool: trellis\npositive_classes: [structure, parallelepiped]\n";

  EvaluationConfig config = configFor(d);
  const EvaluationResult fromManifest = evaluateDataset(config);
  EXPECT_EQ(fromManifest.config.positiveSource, (d.truth / "dataset.yaml").string());
  EXPECT_TRUE(fromManifest.config.positive.contains(3));

  config.positive = PositiveClasses::parse("structure");
  config.positiveSource = "--positive";
  const EvaluationResult given = evaluateDataset(config);
  EXPECT_FALSE(given.config.positive.contains(3));
  const std::uint64_t boxSaidStructure = given.totals.byClass[3].predictedStructure;
  ASSERT_GT(boxSaidStructure, 0u);
  EXPECT_EQ(given.totals.confusion.fp, fromManifest.totals.confusion.fp + boxSaidStructure);
  EXPECT_EQ(fromManifest.totals.confusion.tp, given.totals.confusion.tp + boxSaidStructure);

  std::ofstream(d.truth / "dataset.yaml") << "positive_classes: [structure, trees]\n";
  expectErrorNaming(configFor(d), (d.truth / "dataset.yaml").string() + ":1: positive_classes: 'trees'");
}

TEST(EvaluationRun, RerunReplacesOutputsAndDropsStalePictures) {
  const td::CraftedDataset d = td::writeDataset("rerun", 2, 8, 32);
  const fs::path out = d.root / "out";
  fs::create_directories(out / "pictures");
  std::ofstream(out / "pictures" / "999999_birdseye.png") << "old";
  std::ofstream(out / "pictures" / "notes.txt") << "the user's own file";
  std::ofstream(out / "summary.json") << "old";
  writeEvaluationOutputs(evaluateDataset(configFor(d)), out.string());
  EXPECT_FALSE(fs::exists(out / "pictures" / "999999_birdseye.png"));
  EXPECT_TRUE(fs::exists(out / "pictures" / "notes.txt"));
  EXPECT_TRUE(fs::exists(out / "pictures" / "000000_birdseye.png"));
  EXPECT_NE(slurp(out / "summary.json"), "old");
}

TEST(EvaluationRun, TruthFolderPassedAsPredictionsIsCaught) {
  const td::CraftedDataset d = td::writeDataset("swapped", 1, 8, 32);
  EvaluationConfig config = configFor(d);
  config.predictionDir = d.truth.string();  // labels are class ids 0-4, not 0/1
  expectErrorNaming(config, "is this a truth cloud?");
  expectErrorNaming(config, "has label 2;");
}
