// The manifest's pose (README, "Pose"): world from the cloud's own frame, for every --frame. On
// flat ground at z = 0 a noiseless sensor's ground returns land on z = 0 once transformed.
#include <cmath>
#include <fstream>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include "CliRunner.hpp"
#include "trellis/core/Point.hpp"
#include "trellis/io/Manifest.hpp"

namespace {

using namespace trellis::test;

// The nominal OS1-128 (lidar frame turned and raised 36.18 mm) without range noise.
constexpr const char* kNoiselessOs1 = R"(name: OS1-128 without noise
beams: {count: 128, altitude_top_deg: 22.5, altitude_bottom_deg: -22.5, azimuth_deg: [4.25, 1.42, -1.42, -4.25]}
beam_origin_mm: 15.806
columns_per_frame: 512
lidar_to_sensor_transform: [-1, 0, 0, 0, 0, -1, 0, 0, 0, 0, 1, 36.18, 0, 0, 0, 1]
range: {min_m: 0.8, max_m: 30.0, noise_sigma_m: 0, resolution_m: 0.001}
)";

class PoseCli : public ::testing::TestWithParam<const char*> {};

TEST_P(PoseCli, GroundPointsLandOnZeroInTheWorld) {
  const fs::path dir = scratch(std::string("pose-") + GetParam());
  std::ofstream(dir / "sensor.yaml") << kNoiselessOs1;
  // eval_reticular_bare: flat ground at z = 0, sensor at a random position and orientation.
  const CliRun run = runTrellis("generate --scene scenes/eval_reticular_bare.yaml --count 4 --seed 9 --sensor " +
                                    (dir / "sensor.yaml").string() + " --frame " + GetParam() + " --out " +
                                    (dir / "out").string(),
                                dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  std::ifstream manifest(dir / "out" / "manifest.jsonl");
  std::string line;
  int clouds = 0;
  while (std::getline(manifest, line)) {
    const trellis::CloudRecord record = trellis::parseRecordLine(line, "manifest");
    trellis::Cloud cloud;
    ASSERT_EQ(pcl::io::loadPCDFile((dir / "out" / record.files.front().first).string(), cloud), 0);
    std::size_t ground = 0;
    double worst = 0;
    for (const auto& p : cloud.points) {
      if (p.label != 1) continue;
      const trellis::Vec3 world = record.sensorPose * trellis::Vec3(p.x, p.y, p.z);
      worst = std::max(worst, std::abs(world.z()));
      ++ground;
    }
    EXPECT_GT(ground, 1000u) << "cloud " << record.index;
    EXPECT_LT(worst, 0.01) << "cloud " << record.index << ": a ground point " << worst << " m off z = 0";
    ++clouds;
  }
  EXPECT_EQ(clouds, 4);
}

INSTANTIATE_TEST_SUITE_P(EveryFrame, PoseCli, ::testing::Values("sensor", "lidar"));

}  // namespace
