// Dataset runs: manifest, resume, shards and merge, verification, KITTI files.
#include <cmath>
#include <cstring>
#include <filesystem>
#include <limits>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "TempFolder.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/dataset/DatasetRun.hpp"
#include "trellis/dataset/FolderLock.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/dataset/PaperCut.hpp"
#include "trellis/dataset/Previews.hpp"

namespace trellis {
namespace {

namespace fs = std::filesystem;

fs::path scratch(const std::string& name) { return test::uniqueTempFolder("dataset-" + name); }

std::string slurp(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// A small organized cloud that depends only on its index.
CloudProduct fakeCloud(std::uint64_t index, std::size_t) {
  CloudProduct product;
  product.cloud.width = 8;
  product.cloud.height = 4;
  product.cloud.resize(32);
  for (std::size_t i = 0; i < 32; ++i) {
    OusterPoint& p = product.cloud[i];
    const bool hit = (i + index) % 5 != 0;
    p.x = hit ? static_cast<float>(i) : std::numeric_limits<float>::quiet_NaN();
    p.y = static_cast<float>(index);
    p.z = 1.0f;
    p.label = hit ? 1u + static_cast<std::uint32_t>(i % 2) : 0u;
    p.instance = hit ? static_cast<std::uint32_t>(i % 3) : 0u;
    p.reflectivity = 51;
  }
  product.cloud.width = 8;
  product.cloud.height = 4;
  product.sensorPose.translation() = Vec3(static_cast<double>(index), 0, 1);
  product.draws = {{"boxes", static_cast<double>(index % 3), ""}};
  return product;
}

DatasetOptions options(const fs::path& out, std::uint64_t count) {
  DatasetOptions o;
  o.out = out;
  o.count = count;
  o.workers = 2;
  o.kitti = true;
  o.previews = true;
  o.dataset.seed = 1;
  o.dataset.kitti = o.kitti;  // merge remakes the KITTI sequence files when dataset.yaml says so
  o.dataset.previews = o.previews;
  // The KITTI layout places dense returns with the sensor's beam table; the bundled OS1 serves.
  o.dataset.sensorPath = "sensors/os1-128.yaml";
  o.dataset.sensorFile = slurp(fs::path(TRELLIS_SOURCE_DIR) / "sensors/os1-128.yaml");
  return o;
}

TEST(DatasetRun, ManifestListsEveryCloudWithItsHash) {
  const fs::path out = scratch("manifest");
  const RunSummary summary = runDataset(options(out, 5), fakeCloud, nullptr);
  EXPECT_EQ(summary.progress.done, 5u);
  EXPECT_TRUE(verifyDataset(out).empty());
  std::ifstream manifest(out / "manifest.jsonl");
  std::string line;
  int n = 0;
  while (std::getline(manifest, line)) {
    EXPECT_EQ(line.rfind("{\"index\": " + std::to_string(n) + ",", 0), 0u) << line;
    EXPECT_NE(line.find("\"clouds/00000" + std::to_string(n) + ".pcd\": \""), std::string::npos);
    EXPECT_NE(line.find("\"sensor_pose\": [1, 0, 0, " + std::to_string(n)), std::string::npos) << line;
    ++n;
  }
  EXPECT_EQ(n, 5);
  EXPECT_FALSE(fs::exists(out / "records"));
  EXPECT_EQ(slurp(out / "previews" / "000000-range.png").substr(1, 3), "PNG");
  EXPECT_EQ(slurp(out / "previews" / "000003-bev.png").substr(1, 3), "PNG");
}

TEST(DatasetRun, KittiFilesHoldTheReturnsAndPackedLabels) {
  const fs::path out = scratch("kitti");
  runDataset(options(out, 1), fakeCloud, nullptr);
  const std::string bin = slurp(out / "sequences/00/velodyne/000000.bin");
  const std::string labels = slurp(out / "sequences/00/labels/000000.label");
  const std::string pixels = slurp(out / "sequences/00/rowcol/000000.bin");
  const Cloud cloud = fakeCloud(0, 0).cloud;
  std::size_t returns = 0;
  for (const auto& p : cloud.points) returns += std::isfinite(p.x) ? 1 : 0;
  ASSERT_EQ(bin.size(), returns * 16);
  ASSERT_EQ(labels.size(), returns * 4);
  ASSERT_EQ(pixels.size(), returns * 4);
  std::size_t k = 0;
  for (std::size_t i = 0; i < cloud.size(); ++i) {
    const OusterPoint& p = cloud[i];
    if (!std::isfinite(p.x)) continue;
    std::uint16_t rowColumn[2];
    std::memcpy(rowColumn, pixels.data() + 4 * k, 4);
    EXPECT_EQ(rowColumn[0], i / cloud.width);
    EXPECT_EQ(rowColumn[1], i % cloud.width);
    std::uint32_t packed;
    float xyzr[4];
    std::memcpy(&packed, labels.data() + 4 * k, 4);
    std::memcpy(xyzr, bin.data() + 16 * k, 16);
    EXPECT_EQ(packed & 0xFFFF, p.label);
    EXPECT_EQ(packed >> 16, p.instance);
    EXPECT_EQ(xyzr[0], p.x);
    EXPECT_FLOAT_EQ(xyzr[3], 0.2f);
    ++k;
  }
  EXPECT_EQ(slurp(out / "sequences/00/poses.txt"),
            "1.000000000e+00 0.000000000e+00 0.000000000e+00 0.000000000e+00 0.000000000e+00 1.000000000e+00 "
            "0.000000000e+00 0.000000000e+00 0.000000000e+00 0.000000000e+00 1.000000000e+00 1.000000000e+00\n");
  EXPECT_EQ(slurp(out / "sequences/00/times.txt"), "0.000000e+00\n");
}

// The bird's-eye preview is drawn in world axes: a sensor turned 90 degrees about z sees a point
// on its own x axis, which the world has on +y (up in the picture).
TEST(Previews, BirdsEyeViewIsInWorldAxes) {
  Cloud cloud;
  cloud.resize(1);
  cloud.width = 1;
  cloud.height = 1;
  cloud[0].x = 3;
  cloud[0].y = 0;
  cloud[0].z = 0;
  cloud[0].label = static_cast<std::uint32_t>(SemanticClass::kStructure);
  Pose turned = Pose::Identity();
  turned.linear() = Eigen::AngleAxisd(M_PI / 2, Vec3::UnitZ()).toRotationMatrix();
  const RgbImage image = classBirdsEyeImage(cloud, turned, 600);  // 5 m half-extent, 60 px per m
  const Rgb at = image.get(300, 300 - 180), structure = classColour(SemanticClass::kStructure);
  EXPECT_TRUE(at.r == structure.r && at.g == structure.g && at.b == structure.b);
  const Rgb sensorX = image.get(300 + 180, 300);
  EXPECT_FALSE(sensorX.r == structure.r && sensorX.g == structure.g) << "drawn in sensor axes";
}

// Runs shard k/N of a `count`-cloud dataset into its own folder for every k; returns the folders.
std::vector<fs::path> runShards(const std::string& name, std::uint64_t count, std::uint64_t n, const CloudMaker& maker) {
  std::vector<fs::path> shards;
  for (std::uint64_t k = 0; k < n; ++k) {
    DatasetOptions o = options(scratch(name + std::to_string(k)), count);
    o.shard = parseShard(std::to_string(k) + "/" + std::to_string(n), false);
    runDataset(o, maker, nullptr);
    shards.push_back(o.out);
  }
  return shards;
}

// Every file of `whole` has the same bytes in `other`.
void expectSameFiles(const fs::path& whole, const fs::path& other) {
  for (const auto& entry : fs::recursive_directory_iterator(whole)) {
    if (!entry.is_regular_file()) continue;
    const fs::path relative = fs::relative(entry.path(), whole);
    EXPECT_EQ(slurp(other / relative), slurp(entry.path())) << relative;
  }
}

TEST(DatasetRun, ShardsMergeToTheOneProcessRun) {
  const fs::path whole = scratch("whole");
  runDataset(options(whole, 10), fakeCloud, nullptr);
  const std::vector<fs::path> shards = runShards("shard", 10, 4, fakeCloud);
  const fs::path merged = scratch("merged");
  mergeDatasets(shards, merged);
  EXPECT_EQ(slurp(merged / "manifest.jsonl"), slurp(whole / "manifest.jsonl"));
  expectSameFiles(whole, merged);
  EXPECT_THROW(mergeDatasets({shards[0], shards[0]}, scratch("twice")), Error);
}

TEST(DatasetRun, ResumeRemakesOnlyMissingOrCorruptClouds) {
  const fs::path out = scratch("resume");
  runDataset(options(out, 6), fakeCloud, nullptr);
  const std::string manifest = slurp(out / "manifest.jsonl");
  // Corrupt one cloud, delete another, and drop the manifest as a killed run would have.
  std::ofstream(out / "clouds" / "000002.pcd", std::ios::app) << "x";
  fs::remove(out / "clouds" / "000004.pcd");
  auto problems = verifyDataset(out);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("000002.pcd: corrupt"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("000004.pcd: missing"), std::string::npos) << problems[1];
  std::vector<std::uint64_t> made;
  DatasetOptions o = options(out, 6);
  o.resume = true;
  o.workers = 1;
  runDataset(o, [&](std::uint64_t i, std::size_t w) { made.push_back(i); return fakeCloud(i, w); }, nullptr);
  EXPECT_EQ(made, (std::vector<std::uint64_t>{2, 4}));
  EXPECT_EQ(slurp(out / "manifest.jsonl"), manifest);
  EXPECT_TRUE(verifyDataset(out).empty());
}

// fakeCloud with a second return on every other return of the first.
CloudProduct fakeDualCloud(std::uint64_t index, std::size_t worker) {
  CloudProduct product = fakeCloud(index, worker);
  Cloud second = product.cloud;
  for (std::size_t i = 0; i < second.size(); i += 2) second[i].x = std::numeric_limits<float>::quiet_NaN();
  product.secondCloud = second;
  return product;
}

TEST(DatasetRun, SecondReturnsAreListedVerifiedResumedAndMerged) {
  const fs::path out = scratch("dual");
  DatasetOptions o = options(out, 4);
  runDataset(o, fakeDualCloud, nullptr);
  EXPECT_TRUE(verifyDataset(out).empty());
  const std::string manifest = slurp(out / "manifest.jsonl");
  EXPECT_NE(manifest.find("\"clouds2/000003.pcd\": \""), std::string::npos) << manifest;
  // The second returns are no clouds of their own: segment, evaluate and cut read clouds/ only.
  const CloudListing listing = listDatasetClouds(out);
  ASSERT_EQ(listing.clouds.size(), 4u);
  for (const fs::path& cloud : listing.clouds) EXPECT_EQ(cloud.parent_path().filename(), "clouds");
  // A corrupt or missing second return is found, and --resume remakes only its cloud.
  std::ofstream(out / "clouds2" / "000001.pcd", std::ios::app) << "x";
  fs::remove(out / "clouds2" / "000002.pcd");
  const auto problems = verifyDataset(out);
  ASSERT_EQ(problems.size(), 2u);
  EXPECT_NE(problems[0].find("clouds2/000001.pcd: corrupt"), std::string::npos) << problems[0];
  EXPECT_NE(problems[1].find("clouds2/000002.pcd: missing"), std::string::npos) << problems[1];
  std::vector<std::uint64_t> made;
  o.resume = true;
  o.workers = 1;
  runDataset(o, [&](std::uint64_t i, std::size_t w) { made.push_back(i); return fakeDualCloud(i, w); }, nullptr);
  EXPECT_EQ(made, (std::vector<std::uint64_t>{1, 2}));
  EXPECT_EQ(slurp(out / "manifest.jsonl"), manifest);
  EXPECT_TRUE(verifyDataset(out).empty());
  // A stray second return is not part of the dataset.
  std::ofstream(out / "clouds2" / "000009.pcd") << "x";
  EXPECT_EQ(verifyDataset(out).size(), 1u);
  fs::remove(out / "clouds2" / "000009.pcd");
  // Shards merge into the one-process run, second returns included.
  const fs::path merged = scratch("dual-merged");
  mergeDatasets(runShards("dual-shard", 4, 2, fakeDualCloud), merged);
  expectSameFiles(out, merged);
  EXPECT_TRUE(fs::is_regular_file(merged / "clouds2" / "000002.pcd"));
  // A single-return run writes no second-return folder.
  const fs::path single = scratch("single");
  runDataset(options(single, 2), fakeCloud, nullptr);
  EXPECT_FALSE(fs::exists(single / "clouds2"));
}

TEST(DatasetRun, ShardSpecs) {
  EXPECT_THROW(parseShard("4/4", false), Error);
  EXPECT_THROW(parseShard("x", false), Error);
  EXPECT_THROW(parseShard("1/-3", false), Error);  // stoull would wrap -3 to 2^64-3
  EXPECT_THROW(parseShard("+1/3", false), Error);
  EXPECT_THROW(parseShard("0/99999999999999999999", false), Error);
  const ShardSpec contiguous = parseShard("1/3", true);
  EXPECT_FALSE(contiguous.owns(3, 10));
  EXPECT_TRUE(contiguous.owns(4, 10));
  EXPECT_TRUE(contiguous.owns(7, 10));
  EXPECT_FALSE(contiguous.owns(8, 10));
}

TEST(DatasetRun, TemporaryNamesAreExactlyAtomicFilesOwn) {
  EXPECT_TRUE(isTemporaryName(fs::path(temporaryPathFor("out/clouds/000001.pcd")).filename().string()));
  EXPECT_TRUE(isTemporaryName(".manifest.jsonl.tmp42"));
  for (const char* user : {".config.tmpl", ".tmp", ".x.tmp", ".notes.tmp.txt", "a.pcd.tmp12", ".tmp12"})
    EXPECT_FALSE(isTemporaryName(user)) << user;
}

TEST(DatasetRun, ManifestPathsMustStayInsideTheFolder) {
  for (const char* inside : {"clouds/000000.pcd", "velodyne/000000.bin", "a/./b.txt"})
    EXPECT_TRUE(staysInsideFolder(inside)) << inside;
  for (const char* outside : {"../payload.txt", "clouds/../../x", "/etc/passwd", "", "clouds/"})
    EXPECT_FALSE(staysInsideFolder(outside)) << outside;
}

TEST(DatasetRun, ASecondRunOrAnotherDatasetIsRefused) {
  const fs::path out = scratch("owned");
  runDataset(options(out, 2), fakeCloud, nullptr);
  {
    const FolderLock held(out);
    try {
      runDataset(options(out, 2), fakeCloud, nullptr);
      ADD_FAILURE() << "a locked folder was written";
    } catch (const Error& e) {
      EXPECT_NE(std::string(e.what()).find("another trellis run is writing this folder (pid "), std::string::npos)
          << e.what();
    }
  }
  DatasetOptions other = options(out, 2);
  other.dataset.seed = 2;
  other.resume = true;
  EXPECT_THROW(runDataset(other, fakeCloud, nullptr), Error);
  other.resume = false;
  other.force = true;
  std::string note;
  other.onNote = [&](const std::string& text) { note = text; };
  std::ofstream(out / kLockFile) << "pid 999999 on host elsewhere\n";  // left by a killed run
  runDataset(other, fakeCloud, nullptr);
  EXPECT_NE(note.find("took over the lock of pid 999999 on host elsewhere"), std::string::npos) << note;
  EXPECT_EQ(readDatasetInfo(out)->seed, 2u);
  EXPECT_TRUE(verifyDataset(out).empty());
}

TEST(DatasetRun, DifferencesNameEveryFieldThatChangesTheClouds) {
  DatasetInfo held;
  held.scenePath = "scenes/a.yaml";
  held.sceneFile = "a";
  held.seed = 3;
  held.kitti = true;
  DatasetInfo asked = held;
  EXPECT_TRUE(datasetDifferences(held, asked).empty());
  asked.scenePath = "/abs/scenes/a.yaml";  // another path to the same file is the same scene
  EXPECT_TRUE(datasetDifferences(held, asked).empty());
  asked.seed = 4;
  asked.kitti = false;
  asked.sceneFile = "b";
  EXPECT_EQ(datasetDifferences(held, asked),
            (std::vector<std::string>{"scene scenes/a.yaml here, /abs/scenes/a.yaml asked", "seed 3 here, 4 asked",
                                      "kitti true here, false asked"}));
}

TEST(PaperCut, DropsGroundOnly) {
  Cloud cloud;
  for (int i = 0; i < 100; ++i) {
    OusterPoint p{};
    p.x = static_cast<float>(i);
    p.label = i < 70 ? 1u : 2u;
    cloud.push_back(p);
  }
  const PaperCutResult cut = cutGroundToSize(cloud, 50, 1, 0);
  ASSERT_EQ(cut.cloud.size(), 50u);
  EXPECT_EQ(cut.droppedGround, 50u);
  std::size_t structure = 0;
  for (const auto& p : cut.cloud.points) structure += p.label == 2;
  EXPECT_EQ(structure, 30u);
  EXPECT_FALSE(cutGroundToSize(cloud, 10, 1, 0).reachedTarget);
}

}  // namespace
}  // namespace trellis
