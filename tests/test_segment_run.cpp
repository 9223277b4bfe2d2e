// segmentDataset (segmenter/run/SegmentRun.hpp): the clouds of a Trellis dataset reach the
// segmenter with their sensor's grid (cloud.scan) from dataset.yaml, in the frame the points are
// in; a folder without dataset.yaml gives none; the prediction folder it writes reads back
// through io/PredictionFolder, and the median it reports is the one the evaluator computes.
#include <algorithm>
#include <fstream>
#include <map>
#include <mutex>

#include <gtest/gtest.h>

#include "CliRunner.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/core/Percentile.hpp"
#include "trellis/io/AtomicFile.hpp"
#include "trellis/io/DatasetFolder.hpp"
#include "trellis/io/PredictionFolder.hpp"
#include "trellis/segmenter/run/SegmentRun.hpp"
#include "trellis/sensor/SensorFile.hpp"
#include "trellis/sensor/SensorSpec.hpp"

using namespace trellis;
using namespace trellis::segmenter;
namespace fs = std::filesystem;

namespace {

// Records what each cloud brought and reports its first point's x as its total time; marks
// every point with x > 0 structure.
class RecordingSegmenter : public Segmenter {
 public:
  RecordingSegmenter() : Segmenter(SegmenterConfig{}) { config_.name = "recording"; }
  SegmentResult segment(const LabelledCloud& cloud) const override {
    SegmentResult result;
    for (const auto& p : cloud.points) result.structure.push_back(p.x() > 0 ? 1 : 0);
    result.totalMs = static_cast<double>(cloud.points.front().x());
    result.stages = {{"voxel", result.totalMs / 4}, {"density", result.totalMs / 2}};
    const std::lock_guard<std::mutex> lock(mutex_);
    scans_.push_back(cloud.scan);
    return result;
  }
  std::vector<ScanGeometry> scans() const {
    const std::lock_guard<std::mutex> lock(mutex_);
    return scans_;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::vector<ScanGeometry> scans_;
};

std::string cloudStemOf(std::size_t i) {
  std::string stem = std::to_string(i);
  return std::string(6 - stem.size(), '0') + stem;
}

// A folder of tiny clouds whose first x is its "time" (a plain x y z label PCD reads as a cloud).
void writeClouds(const fs::path& folder, const std::vector<float>& firstX) {
  fs::create_directories(folder);
  for (std::size_t i = 0; i < firstX.size(); ++i) {
    LabelledCloud cloud;
    cloud.width = 4;
    cloud.height = 1;
    cloud.points = {{firstX[i], 0, 0}, {-1, 0, 0}, {2, 1, 0}, {3, 1, 1}};
    writePredictionCloud((folder / (cloudStemOf(i) + ".pcd")).string(), cloud, {0, 0, 0, 0});
  }
}

DatasetInfo datasetWithSensor(const std::string& sensorFile, const std::string& frame) {
  DatasetInfo info;
  info.tool = "trellis test";
  info.sensorPath = sensorFile;
  info.sensorFile = readWholeFile(test::kSource + "/" + sensorFile);
  info.frame = frame;
  return info;
}

void expectGeometry(const ScanGeometry& scan, const SensorSpec& sensor, double lidarHeight) {
  EXPECT_EQ(scan.rows, sensor.beams());
  EXPECT_EQ(scan.columns, sensor.columns);
  EXPECT_EQ(scan.elevationsDeg, sensor.altitudeDeg);
  EXPECT_NEAR(scan.lidarHeight, lidarHeight, 1e-12);
  EXPECT_NEAR(scan.beamRadius, sensor.beamOriginM, 1e-12);
}

}  // namespace

TEST(SegmentRun, DatasetCloudsGetTheirSensorsGeometryInTheirFrame) {
  const SensorSpec os1 = loadSensorFile(test::kSource + "/sensors/os1-128.yaml");
  for (const char* frame : {"sensor", "lidar"}) {
    SCOPED_TRACE(frame);
    const fs::path dir = test::uniqueTempFolder("segment-run-geometry");
    writeClouds(dir / "data" / kCloudsFolder, {1, 2, 3});
    writeDatasetYaml(dir / "data", datasetWithSensor("sensors/os1-128.yaml", frame));
    RecordingSegmenter segmenter;
    SegmentRunOptions options;
    options.inputDir = (dir / "data").string();
    options.outputDir = (dir / "pred").string();
    options.threads = 2;
    const SegmentRunResult result = segmentDataset(segmenter, options);
    EXPECT_EQ(result.scanSource, (dir / "data" / kDatasetYamlFile).string());
    // The beams start 36.18 mm above the sensor frame's origin (Ouster's lidar_to_sensor_transform)
    // and at the lidar frame's origin.
    const double height = std::string(frame) == "sensor" ? 0.03618 : 0.0;
    expectGeometry(result.scan, os1, height);
    const std::vector<ScanGeometry> scans = segmenter.scans();
    ASSERT_GE(scans.size(), 3u);  // plus each worker's warm-up run
    for (const ScanGeometry& scan : scans) expectGeometry(scan, os1, height);
    EXPECT_EQ(scans.front().rows, 128);
    EXPECT_EQ(scans.front().columns, 512);
    EXPECT_DOUBLE_EQ(scans.front().elevationsDeg.front(), 22.5);
  }
}

TEST(SegmentRun, FoldersWithoutDatasetYamlLeaveTheGeometryUnknown) {
  const fs::path dir = test::uniqueTempFolder("segment-run-authors");
  writeClouds(dir / "authors", {1, 2});
  RecordingSegmenter segmenter;
  const SegmentRunResult result = segmentDataset(segmenter, {(dir / "authors").string(), (dir / "pred").string(), 1});
  EXPECT_FALSE(result.scan.known());
  EXPECT_TRUE(result.scanSource.empty());
  for (const ScanGeometry& scan : segmenter.scans()) EXPECT_FALSE(scan.known());
  EXPECT_FALSE(datasetScanGeometry((dir / "authors").string()).has_value());
}

TEST(SegmentRun, WritesAPredictionFolderWhoseMedianIsTheEvaluatorsP50) {
  const fs::path dir = test::uniqueTempFolder("segment-run-outputs");
  // An even count: the median is the mean of the middle two (2.5 and 3.75), not the upper one.
  writeClouds(dir / "data", {10, 1.25, 3.75, 2.5});
  RecordingSegmenter segmenter;
  const SegmentRunResult result = segmentDataset(segmenter, {(dir / "data").string(), (dir / "pred").string(), 2});
  ASSERT_EQ(result.clouds.size(), 4u);
  EXPECT_EQ(result.clouds[0].name, "000000");
  EXPECT_EQ(result.clouds[0].structure, 3u);
  EXPECT_DOUBLE_EQ(result.medianTotalMs, 3.125);

  const Timings timings = readTimingsCsv((dir / "pred" / kTimingsFile).string());
  std::vector<double> totals;
  for (const auto& [cloud, stages] : timings.byCloud) totals.push_back(stages.at("total"));
  EXPECT_EQ(result.medianTotalMs, *percentile(totals, 0.5));
  EXPECT_EQ(timings.stages, (std::vector<std::string>{"voxel", "density"}));
  EXPECT_DOUBLE_EQ(timings.byCloud.at("000001").at("voxel"), 0.3125);

  const SegmentYaml segment = readSegmentYaml((dir / "pred" / kSegmentYamlFile).string());
  EXPECT_EQ(segment.name, "recording");
  EXPECT_EQ(segment.implementation, "fast");
  const PredictedLabels labels = readPredictionCloud((dir / "pred" / kCloudsFolder / "000002.pcd").string());
  EXPECT_EQ(labels.structure, (std::vector<std::uint32_t>{1, 0, 1, 1}));
}

TEST(SegmentRun, AFailingCloudLeavesNoPredictions) {
  const fs::path dir = test::uniqueTempFolder("segment-run-failure");
  writeClouds(dir / "data", {1, 2, 3});
  std::ofstream(dir / "data" / "000001.pcd") << "not a point cloud\n";
  RecordingSegmenter segmenter;
  try {
    segmentDataset(segmenter, {(dir / "data").string(), (dir / "pred").string(), 2});
    FAIL() << "expected an error";
  } catch (const Error& e) {
    EXPECT_NE(std::string(e.what()).find("000001.pcd"), std::string::npos) << e.what();
  }
  EXPECT_FALSE(fs::exists(dir / "pred")) << "a rejected run leaves no (empty) folder behind";
}

// Through `trellis generate`: a real unit's calibrated beam table (42.4 deg, uneven rows) in the
// lidar frame, and a 1024-column, 16-beam sensor in the sensor frame.
TEST(SegmentRun, GeneratedDatasetsCarryTheirSensorToTheSegmenter) {
  if (test::kTrellis.empty() || !fs::exists(test::kTrellis)) GTEST_SKIP() << "the trellis CLI is not built";
  const fs::path dir = test::uniqueTempFolder("segment-run-generated");
  const std::string calibrated = (dir / "calibrated").string();
  const test::CliRun run = test::runTrellis("generate --scene scenes/eval_reticular_bare.yaml --sensor "
                                            "sensors/os1-128-calibrated.yaml --frame lidar --count 2 --seed 5 --out " +
                                                calibrated,
                                            dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  const SensorSpec unit = loadSensorFile(test::kSource + "/sensors/os1-128-calibrated.yaml");
  ASSERT_EQ(unit.beams(), 128);
  EXPECT_NE(unit.altitudeDeg.front(), 22.5);  // the calibrated table, not the nominal one
  // dataset.yaml holds the metadata file the sensor YAML names, so it stands on its own.
  const DatasetInfo info = readDatasetYaml(calibrated + "/dataset.yaml");
  EXPECT_EQ(info.sensorMetadataFile, readWholeFile(test::kSource + "/sensors/os1-128-calibrated.json"));
  RecordingSegmenter segmenter;
  const SegmentRunResult result = segmentDataset(segmenter, {calibrated, (dir / "pred").string(), 1});
  expectGeometry(result.scan, unit, 0.0);
  for (const ScanGeometry& scan : segmenter.scans()) expectGeometry(scan, unit, 0.0);

  const fs::path sensor = dir / "wide.yaml";
  std::ofstream(sensor) << "name: wide\nbeams:\n  count: 16\n  altitude_top_deg: 15\n  altitude_bottom_deg: -15\n"
                           "columns_per_frame: 1024\nlidar_to_sensor_transform: [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 50, "
                           "0, 0, 0, 1]\n";
  const std::string wide = (dir / "wide").string();
  ASSERT_EQ(test::runTrellis("generate --scene scenes/eval_reticular_bare.yaml --sensor " + sensor.string() +
                                 " --count 1 --seed 5 --out " + wide,
                             dir)
                .exitCode,
            0);
  RecordingSegmenter wideSegmenter;
  const SegmentRunResult wideResult = segmentDataset(wideSegmenter, {wide, (dir / "pred-wide").string(), 1});
  EXPECT_EQ(wideResult.scan.rows, 16);
  EXPECT_EQ(wideResult.scan.columns, 1024);
  EXPECT_DOUBLE_EQ(wideResult.scan.elevationsDeg.back(), -15.0);
  EXPECT_NEAR(wideResult.scan.lidarHeight, 0.05, 1e-12);  // 50 mm, in the sensor frame
  for (const ScanGeometry& scan : wideSegmenter.scans()) EXPECT_EQ(scan.columns, 1024);
}
