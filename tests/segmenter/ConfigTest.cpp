// Segmenter configs: every shipped one loads, unknown keys name file and line, the resolved YAML
// reads back to the same values.
#include <filesystem>
#include <fstream>

#include <unistd.h>

#include <tuple>

#include <gtest/gtest.h>

#include "trellis/core/Error.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

using namespace trellis::segmenter;

namespace {
std::string configPath(const std::string& name) {
  return std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs/" + name + ".yaml";
}
std::string writeTemp(const std::string& name, const std::string& text) {
  // The process id keeps parallel test processes (ctest -j) off each other's files.
  const std::string path = ::testing::TempDir() + std::to_string(::getpid()) + "-" + name;
  std::ofstream(path) << text;
  return path;
}
std::string errorOf(const std::string& path) {
  try {
    loadSegmenterConfig(path);
  } catch (const trellis::Error& e) {
    return e.what();
  }
  return "";
}
}  // namespace

// Every file in segmenter/configs/, found by listing the folder, loads and names itself.
TEST(SegmenterConfig, EveryShippedConfigLoads) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(std::string(TRELLIS_SOURCE_DIR) + "/segmenter/configs")) {
    if (entry.path().extension() != ".yaml") continue;
    ++count;
    SegmenterConfig c;
    ASSERT_NO_THROW(c = loadSegmenterConfig(entry.path().string())) << entry.path();
    EXPECT_EQ(c.name, entry.path().stem().string());
  }
  EXPECT_GE(count, 6);
  const SegmenterConfig ratio = loadSegmenterConfig(configPath("ratio"));
  EXPECT_EQ(ratio.fine.test, ClusterTest::kRatio);
  const SegmenterConfig withoutCoarse = loadSegmenterConfig(configPath("without_coarse"));
  EXPECT_FALSE(withoutCoarse.coarse.enabled);
  EXPECT_DOUBLE_EQ(withoutCoarse.fine.maxRatio, 0.1);
  EXPECT_DOUBLE_EQ(withoutCoarse.fine.maxModule, 2.0);
  EXPECT_FALSE(loadSegmenterConfig(configPath("without_fine")).fine.enabled);
}

TEST(SegmenterConfig, UnknownKeyNamesFileAndLine) {
  const std::string path = writeTemp("bad_key.yaml", "name: x\ncoarse:\n  distance: 0.5\n  distanse: 0.3\n");
  const std::string message = errorOf(path);
  EXPECT_NE(message.find(path + ":4"), std::string::npos) << message;
  EXPECT_NE(message.find("distanse"), std::string::npos) << message;
  EXPECT_NE(message.find("did you mean 'distance'"), std::string::npos) << message;

  const std::string top = writeTemp("bad_top.yaml", "name: x\nimplementation: fast\ndensty: {}\n");
  EXPECT_NE(errorOf(top).find(top + ":3"), std::string::npos) << errorOf(top);
  const std::string impl = writeTemp("bad_impl.yaml", "implementation: quick\n");
  EXPECT_NE(errorOf(impl).find(impl + ":1"), std::string::npos) << errorOf(impl);
  EXPECT_NE(errorOf("/nonexistent/seg.yaml").find("/nonexistent/seg.yaml"), std::string::npos);

  // The improved sections are as strict: a misspelt key, a share above 1, zero planes to try.
  const std::string objects = writeTemp("bad_objects.yaml", "objects:\n  enabled: true\n  max_member_widht: 0.4\n");
  EXPECT_NE(errorOf(objects).find(objects + ":3"), std::string::npos) << errorOf(objects);
  EXPECT_NE(errorOf(objects).find("did you mean 'max_member_width'"), std::string::npos) << errorOf(objects);
  const std::string share = writeTemp("bad_share.yaml", "objects:\n  min_slender_fraction: 2\n");
  EXPECT_NE(errorOf(share).find(share + ":2"), std::string::npos) << errorOf(share);
  const std::string planes = writeTemp("bad_planes.yaml", "coarse:\n  plane_attempts: 0\n");
  EXPECT_NE(errorOf(planes).find(planes + ":2"), std::string::npos) << errorOf(planes);
}

// A config with every field off its default is written and read back to the same struct.
TEST(SegmenterConfig, ResolvedYamlRoundTrips) {
  SegmenterConfig c;
  c.name = "every_field";
  c.implementation = Implementation::kReference;
  c.coarse = {false, 0.07, 0.45, 900, false, true, true, 0.15, 1000, true, 3.5, 0.06, true, 2, true};
  c.fine = {false, 25, 12.0, 0.9, 8, 40, 20000, ClusterTest::kModule, 0.3, 0.6};
  c.flood = {true, 25.0, 12.0, 9, 20, true, 0.8, 3.0, 40.0};
  c.objects = {true, 0.35, 0.6, false, 2.5, 0.12, 0.25, 1024, 64, 33.0, 0.04, 0.02, true};
  c.feet = {true, 50.0, 25.0, 0.25, 9, 12};
  c.density = {false, 0.15, 4, true, 2.0, 2048};
  c.fast = {2.5, 5.0, 2.5, 0.12, false, false, true};
  const SegmenterConfig b = loadSegmenterConfig(writeTemp("resolved.yaml", toYaml(c)));
  EXPECT_EQ(b.name, c.name);
  EXPECT_EQ(b.implementation, c.implementation);
  const auto& x = c.coarse;
  const auto& y = b.coarse;
  EXPECT_EQ(std::tie(y.enabled, y.voxelLeaf, y.distance, y.iterations, y.optimizeCoefficients, y.areaWeighted,
                     y.oneSidedScore, y.scoreDistance, y.scoreSamples, y.adaptiveBand, y.bandSigmas, y.minBand,
                     y.rejectLatticePlanes, y.planeAttempts, y.localBand),
            std::tie(x.enabled, x.voxelLeaf, x.distance, x.iterations, x.optimizeCoefficients, x.areaWeighted,
                     x.oneSidedScore, x.scoreDistance, x.scoreSamples, x.adaptiveBand, x.bandSigmas, x.minBand,
                     x.rejectLatticePlanes, x.planeAttempts, x.localBand));
  const auto& f = c.fine;
  const auto& g = b.fine;
  EXPECT_EQ(std::tie(g.enabled, g.normalsK, g.smoothnessDeg, g.curvatureThreshold, g.neighbours, g.minClusterSize,
                     g.maxClusterSize, g.test, g.maxRatio, g.maxModule),
            std::tie(f.enabled, f.normalsK, f.smoothnessDeg, f.curvatureThreshold, f.neighbours, f.minClusterSize,
                     f.maxClusterSize, f.test, f.maxRatio, f.maxModule));
  EXPECT_EQ(std::tie(b.flood.enabled, b.flood.maxSlopeDeg, b.flood.smoothnessDeg, b.flood.neighbours, b.flood.normalsK,
                     b.flood.onSurface, b.flood.groundCell, b.flood.surfaceSigmas, b.flood.surfaceMaxSlopeDeg),
            std::tie(c.flood.enabled, c.flood.maxSlopeDeg, c.flood.smoothnessDeg, c.flood.neighbours, c.flood.normalsK,
                     c.flood.onSurface, c.flood.groundCell, c.flood.surfaceSigmas, c.flood.surfaceMaxSlopeDeg));
  const auto& o = c.objects;
  const auto& q = b.objects;
  EXPECT_EQ(std::tie(q.enabled, q.maxMemberWidth, q.minSlenderFraction, q.rejectLoneMembers, q.linkPixels, q.minLink, q.joinDistance,
                     q.columns, q.rows, q.verticalFovDeg, q.lidarHeight, q.beamRadius, q.bridgeGaps),
            std::tie(o.enabled, o.maxMemberWidth, o.minSlenderFraction, o.rejectLoneMembers, o.linkPixels, o.minLink, o.joinDistance,
                     o.columns, o.rows, o.verticalFovDeg, o.lidarHeight, o.beamRadius, o.bridgeGaps));
  EXPECT_EQ(std::tie(b.feet.enabled, b.feet.minSteepDeg, b.feet.smoothnessDeg, b.feet.reach, b.feet.neighbours,
                     b.feet.normalsK),
            std::tie(c.feet.enabled, c.feet.minSteepDeg, c.feet.smoothnessDeg, c.feet.reach, c.feet.neighbours,
                     c.feet.normalsK));
  EXPECT_EQ(std::tie(b.density.enabled, b.density.radius, b.density.minNeighbours, b.density.rangeAdaptive,
                     b.density.rangeFactor, b.density.columns),
            std::tie(c.density.enabled, c.density.radius, c.density.minNeighbours, c.density.rangeAdaptive,
                     c.density.rangeFactor, c.density.columns));
  EXPECT_EQ(std::tie(b.fast.nearestHalfDeg, b.fast.radiusHalfDeg, b.fast.distanceColumns, b.fast.minDistance,
                     b.fast.exactNeighbours, b.fast.projectDense, b.fast.pclGround),
            std::tie(c.fast.nearestHalfDeg, c.fast.radiusHalfDeg, c.fast.distanceColumns, c.fast.minDistance,
                     c.fast.exactNeighbours, c.fast.projectDense, c.fast.pclGround));
}

// Sizes the segmenter allocates or computes with are bounded where the config is read (issue 12):
// a 1e8-row grid ended as "internal error: std::bad_alloc", a 1e-300 m cell overflowed int64.
TEST(SegmenterConfig, GridAndCellSizesAreBounded) {
  const std::string rows = writeTemp("huge_rows.yaml", "objects:\n  rows: 100000000\n");
  EXPECT_NE(errorOf(rows).find(rows + ":2: 'rows' must be 2..65535"), std::string::npos) << errorOf(rows);
  const std::string grid = writeTemp("huge_grid.yaml", "objects:\n  columns: 16384\n  rows: 65535\n");
  EXPECT_NE(errorOf(grid).find(grid + ":3: 'rows' x 'columns' must be at most 4194304 pixels"), std::string::npos)
      << errorOf(grid);
  const std::string cell = writeTemp("tiny_cell.yaml", "objects:\n  join_distance: 1e-300\n");
  EXPECT_NE(errorOf(cell).find(cell + ":2: 'join_distance' must be at least 0.001 m"), std::string::npos)
      << errorOf(cell);
  const std::string leaf = writeTemp("tiny_leaf.yaml", "coarse:\n  voxel_leaf: 1e-9\n");
  EXPECT_NE(errorOf(leaf).find(leaf + ":2: 'voxel_leaf' must be at least 0.001 m (or 0 = off)"), std::string::npos)
      << errorOf(leaf);
  EXPECT_EQ(errorOf(writeTemp("leaf_off.yaml", "coarse:\n  voxel_leaf: 0\n")), "");
}
