// `trellis export`: clouds as binary PLY with every PCD field as a vertex property (what
// CloudCompare loads as scalar fields), only the returns, each with its organized pixel.
#include <cmath>
#include <cstring>
#include <fstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>

#include "CliRunner.hpp"
#include "trellis/core/Point.hpp"

namespace {

using namespace trellis::test;

struct Ply {
  std::string header;
  std::string body;
};

Ply readPly(const fs::path& path) {
  const std::string bytes = slurp(path);
  const std::size_t end = bytes.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  return {bytes.substr(0, end + 11), bytes.substr(end + 11)};
}

TEST(ExportCli, PlyHoldsEveryFieldOfEveryReturnWithItsPixel) {
  const fs::path dir = scratch("export");
  ASSERT_EQ(runTrellis("generate --scene scenes/eval_reticular.yaml --count 2 --seed 3 --out " + (dir / "d").string(), dir)
                .exitCode,
            0);
  const CliRun one = runTrellis("export " + (dir / "d/clouds/000001.pcd").string() + " --out " + (dir / "one.ply").string(), dir);
  ASSERT_EQ(one.exitCode, 0) << one.err;
  trellis::Cloud cloud;
  ASSERT_EQ(pcl::io::loadPCDFile((dir / "d/clouds/000001.pcd").string(), cloud), 0);
  std::size_t returns = 0;
  for (const auto& p : cloud.points) returns += std::isfinite(p.x) ? 1 : 0;

  const Ply ply = readPly(dir / "one.ply");
  EXPECT_EQ(ply.header.rfind("ply\nformat binary_little_endian 1.0\n", 0), 0u);
  EXPECT_NE(ply.header.find("element vertex " + std::to_string(returns) + "\n"
                            "property float x\nproperty float y\nproperty float z\nproperty float scalar_intensity\n"
                            "property uint scalar_t\nproperty ushort scalar_reflectivity\nproperty ushort scalar_ring\n"
                            "property ushort scalar_ambient\nproperty uint scalar_range\nproperty uint scalar_label\n"
                            "property uint scalar_instance\nproperty ushort scalar_row\nproperty ushort scalar_column\n"
                            "end_header\n"),
            std::string::npos)
      << ply.header;
  constexpr std::size_t kVertex = 4 * 4 + 4 + 2 * 3 + 4 * 3 + 2 * 2;
  ASSERT_EQ(ply.body.size(), returns * kVertex);
  for (std::size_t k = 0; k < returns; k += 97) {
    const char* v = ply.body.data() + k * kVertex;
    float x, z;
    std::uint32_t label;
    std::uint16_t ring, row, column;
    std::memcpy(&x, v, 4);
    std::memcpy(&z, v + 8, 4);
    std::memcpy(&ring, v + 22, 2);
    std::memcpy(&label, v + 30, 4);
    std::memcpy(&row, v + 38, 2);
    std::memcpy(&column, v + 40, 2);
    const trellis::OusterPoint& p = cloud.at(column, row);
    ASSERT_EQ(p.x, x);
    ASSERT_EQ(p.z, z);
    ASSERT_EQ(p.ring, ring);
    ASSERT_EQ(p.label, label);
  }
  // A whole dataset folder: one PLY per cloud.
  const CliRun all = runTrellis("export " + (dir / "d").string() + " --out " + (dir / "ply").string(), dir);
  ASSERT_EQ(all.exitCode, 0) << all.err;
  EXPECT_EQ(slurp(dir / "ply" / "000001.ply"), slurp(dir / "one.ply"));
  EXPECT_TRUE(fs::is_regular_file(dir / "ply" / "000000.ply"));
  // Bad input is one line naming the file.
  const CliRun bad = runTrellis("export " + (dir / "d/manifest.jsonl").string() + " --out " + (dir / "x.ply").string(), dir);
  EXPECT_NE(bad.exitCode, 0);
  EXPECT_NE(bad.err.find("manifest.jsonl"), std::string::npos) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "x.ply"));
}

TEST(ExportCli, AFolderWithABadCloudLeavesNoPly) {
  const fs::path dir = scratch("export_bad");
  ASSERT_EQ(runTrellis("generate --scene scenes/eval_reticular.yaml --count 3 --seed 3 --out " + (dir / "d").string(), dir)
                .exitCode,
            0);
  std::ofstream(dir / "d/clouds/000002.pcd", std::ios::trunc) << "VERSION 0.7\nFIELDS x\n";
  // A new folder is not left behind, with the first two clouds in it.
  const CliRun fresh = runTrellis("export " + (dir / "d").string() + " --out " + (dir / "ply").string(), dir);
  EXPECT_NE(fresh.exitCode, 0);
  EXPECT_NE(fresh.err.find("000002.pcd"), std::string::npos) << fresh.err;
  EXPECT_FALSE(fs::exists(dir / "ply"));
  // An existing folder keeps exactly what it held.
  fs::create_directories(dir / "kept");
  std::ofstream(dir / "kept/000000.ply") << "mine";
  const CliRun kept = runTrellis("export " + (dir / "d").string() + " --out " + (dir / "kept").string(), dir);
  EXPECT_NE(kept.exitCode, 0);
  std::vector<std::string> names;
  for (const auto& entry : fs::directory_iterator(dir / "kept")) names.push_back(entry.path().filename().string());
  EXPECT_EQ(names, std::vector<std::string>{"000000.ply"});
  EXPECT_EQ(slurp(dir / "kept/000000.ply"), "mine");
}

}  // namespace
