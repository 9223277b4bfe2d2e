// `trellis generate` end to end: files PCL and Open3D read, byte-identical reruns, and bad input.
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include <gtest/gtest.h>

#include "CliRunner.hpp"
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "trellis/core/Point.hpp"

namespace {

using namespace trellis::test;

TEST(GenerateCli, WritesPcdsThatPclReadsWithLabels) {
  const fs::path dir = scratch("pcl");
  const CliRun run = runTrellis("generate --scene scenes/eval_reticular_bare.yaml --count 2 --seed 3 --out " +
                              (dir / "out").string(), dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("000001.pcd"), std::string::npos);
  for (const char* name : {"000000.pcd", "000001.pcd"}) {
    const std::string path = (dir / "out" / "clouds" / name).string();
    pcl::PointCloud<pcl::PointXYZL> xyzl;
    ASSERT_EQ(pcl::io::loadPCDFile(path, xyzl), 0);
    EXPECT_EQ(xyzl.width, 512u);
    EXPECT_EQ(xyzl.height, 128u);
    trellis::Cloud full;
    ASSERT_EQ(pcl::io::loadPCDFile(path, full), 0);
    std::size_t ground = 0, structure = 0;
    for (std::size_t i = 0; i < xyzl.size(); ++i) {
      ASSERT_EQ(xyzl[i].label, full[i].label);
      const bool hit = std::isfinite(full[i].x);
      EXPECT_EQ(hit, full[i].label != 0) << "labels exactly where there is a return";
      ground += full[i].label == 1;
      structure += full[i].label == 2;
      ASSERT_LE(full[i].label, 2u) << "only ground and structure in this scene";
    }
    EXPECT_GT(ground, 1000u);
    EXPECT_GT(structure, 1000u);
  }
}

TEST(GenerateCli, SameSeedSameBytesAnyThreadCount) {
  const fs::path dir = scratch("seed");
  const std::string base = "generate --scene scenes/eval_reticular.yaml --count 3 --seed 11 ";
  ASSERT_EQ(runTrellis(base + "--threads 1 --out " + (dir / "a").string(), dir).exitCode, 0);
  ASSERT_EQ(runTrellis(base + "--threads 2 --out " + (dir / "b").string(), dir).exitCode, 0);
  ASSERT_EQ(runTrellis("generate --scene scenes/eval_reticular.yaml --count 1 --seed 12 --out " +
                        (dir / "c").string(), dir).exitCode, 0);
  for (const char* name : {"000000.pcd", "000001.pcd", "000002.pcd"})
    EXPECT_EQ(slurp(dir / "a" / "clouds" / name), slurp(dir / "b" / "clouds" / name)) << name;
  EXPECT_NE(slurp(dir / "a" / "clouds" / "000000.pcd"), slurp(dir / "c" / "clouds" / "000000.pcd"));
}

TEST(GenerateCli, Open3DKeepsTheLabelField) {
  if (std::system("/usr/bin/python3 -c 'import open3d' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-open3d is not installed (tools/install-deps.sh installs it)";
  const fs::path dir = scratch("open3d");
  ASSERT_EQ(runTrellis("generate --scene scenes/eval_reticular_bare.yaml --count 1 --seed 4 --out " +
                        (dir / "out").string(), dir).exitCode, 0);
  const std::string script =
      "import open3d as o3d, numpy as np\n"
      "pc = o3d.t.io.read_point_cloud('" + (dir / "out/clouds/000000.pcd").string() + "')\n"
      "labels = pc.point['label'].numpy().ravel()\n"
      "assert pc.point['label'].dtype == o3d.core.uint32\n"
      "assert labels.size == 65536 and set(np.unique(labels)) <= {0, 1, 2}, np.unique(labels)\n"
      "assert (labels == 2).sum() > 1000\n"
      "print('ok')\n";
  std::ofstream(dir / "check.py") << script;
  EXPECT_EQ(std::system(("/usr/bin/python3 '" + (dir / "check.py").string() + "'").c_str()), 0);
}

// Bad input: one line on stderr naming the file, a non-zero exit, nothing written.
void expectCleanFailure(const std::string& name, const std::string& args, const std::string& mention) {
  SCOPED_TRACE(name);
  const fs::path dir = scratch("bad-" + name);
  const CliRun run = runTrellis(args + " --out " + (dir / "out").string(), dir);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find(mention), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_TRUE(run.out.empty()) << run.out;
  if (fs::exists(dir / "out")) {
    for (const auto& entry : fs::recursive_directory_iterator(dir / "out"))
      EXPECT_TRUE(entry.is_directory()) << "left behind: " << entry.path();
  }
}

TEST(GenerateCli, BadInputFailsCleanly) {
  const fs::path dir = scratch("inputs");
  std::ofstream(dir / "syntax.yaml") << "ground: {z: 0\nsensor: [\n";
  std::ofstream(dir / "unknown.yaml") << "ground: {z: 0}\nsensor:\n  region: {min: [0,0,1], max: [1,1,2]}\n  clearence: 0.2\n";
  std::ofstream(dir / "file") << "not a folder\n";
  const std::string scene = " --scene scenes/eval_reticular.yaml";
  expectCleanFailure("missing", "generate --scene /nonexistent/scene.yaml", "/nonexistent/scene.yaml: cannot open file");
  expectCleanFailure("syntax", "generate --scene " + (dir / "syntax.yaml").string(),
                     (dir / "syntax.yaml").string() + ":2: YAML syntax error");
  expectCleanFailure("unknown", "generate --scene " + (dir / "unknown.yaml").string(),
                     (dir / "unknown.yaml").string() + ":4: unknown key 'clearence' in 'sensor' (did you mean 'clearance'?)");
  expectCleanFailure("negative", "generate --count -3" + scene, "--count must be at least 1");
  expectCleanFailure("sensor", "generate --sensor /nonexistent/s.yaml" + scene, "/nonexistent/s.yaml: cannot open file");
  // An output folder that cannot exist: its parent is a regular file.
  const CliRun run = runTrellis("generate" + scene + " --out " + (dir / "file" / "out").string(), dir);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find((dir / "file" / "out").string()), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
}

TEST(GenerateCli, HelpExplainsEveryOption) {
  const fs::path dir = scratch("help");
  const CliRun run = runTrellis("generate --help", dir);
  EXPECT_EQ(run.exitCode, 0);
  for (const char* option : {"--scene", "--sensor", "--count", "--seed", "--out", "--threads",
                             "--frame", "--layout", "--order", "--encoding", "--resume", "--force", "Example"})
    EXPECT_NE(run.out.find(option), std::string::npos) << option;
}

}  // namespace

namespace {

const std::string kTrain = "generate --scene scenes/train_parallelepipeds.yaml --count 8 --seed 21 --kitti ";

TEST(DatasetCli, ThreadsAndShardsGiveTheSameBytes) {
  const fs::path dir = scratch("shards");
  ASSERT_EQ(runTrellis(kTrain + "--threads 1 --out " + (dir / "one").string(), dir).exitCode, 0);
  ASSERT_EQ(runTrellis(kTrain + "--threads 2 --out " + (dir / "two").string(), dir).exitCode, 0);
  EXPECT_EQ(treeDigest(dir / "one"), treeDigest(dir / "two"));
  std::string shards;
  for (int k = 0; k < 4; ++k) {
    const std::string shard = (dir / ("s" + std::to_string(k))).string();
    ASSERT_EQ(runTrellis(kTrain + "--shard " + std::to_string(k) + "/4 --out " + shard, dir).exitCode, 0);
    shards += " " + shard;
  }
  const CliRun merge = runTrellis("dataset merge --out " + (dir / "merged").string() + shards, dir);
  ASSERT_EQ(merge.exitCode, 0) << merge.err;
  EXPECT_EQ(treeDigest(dir / "merged"), treeDigest(dir / "one"));
  EXPECT_EQ(runTrellis("dataset verify " + (dir / "merged").string(), dir).exitCode, 0);
}

TEST(DatasetCli, DualReturnSensorWritesASecondCloudPerFirst) {
  const fs::path dir = scratch("dual");
  const std::string args = "generate --scene scenes/eval_reticular.yaml --count 2 --seed 4 --out ";
  const CliRun dual = runTrellis(args + (dir / "dual").string() + " --sensor sensors/os1-128-dual.yaml", dir);
  ASSERT_EQ(dual.exitCode, 0) << dual.err;
  EXPECT_NE(dual.out.find("clouds2/000001.pcd"), std::string::npos) << dual.out;
  EXPECT_NE(slurp(dir / "dual" / "manifest.jsonl").find("\"clouds2/000001.pcd\": \""), std::string::npos);
  EXPECT_EQ(runTrellis("dataset verify " + (dir / "dual").string(), dir).exitCode, 0);
  // The first return is the single-return sensor's (the same file without the profile).
  ASSERT_EQ(runTrellis(args + (dir / "single").string() + " --sensor sensors/os1-128-realistic.yaml", dir).exitCode, 0);
  EXPECT_EQ(slurp(dir / "dual" / "clouds" / "000001.pcd"), slurp(dir / "single" / "clouds" / "000001.pcd"));
  EXPECT_FALSE(fs::exists(dir / "single" / "clouds2"));
  // Organized like the first, with second returns where the footprint meets two surfaces.
  trellis::Cloud first, second;
  ASSERT_EQ(pcl::io::loadPCDFile((dir / "dual" / "clouds" / "000001.pcd").string(), first), 0);
  ASSERT_EQ(pcl::io::loadPCDFile((dir / "dual" / "clouds2" / "000001.pcd").string(), second), 0);
  ASSERT_EQ(second.width, first.width);
  ASSERT_EQ(second.height, first.height);
  std::size_t seconds = 0;
  for (std::size_t i = 0; i < first.size(); ++i) {
    if (!std::isfinite(second[i].x)) continue;
    ++seconds;
    EXPECT_TRUE(std::isfinite(first[i].x));
    EXPECT_NE(second[i].label, 0u);
  }
  EXPECT_GT(seconds, 50u);
  // Segment reads the first returns only.
  const CliRun segment = runTrellis("segment --config improved --in " + (dir / "dual").string() + " --out " +
                                    (dir / "pred").string(), dir);
  ASSERT_EQ(segment.exitCode, 0) << segment.err;
  EXPECT_FALSE(fs::exists(dir / "pred" / "clouds2"));
  EXPECT_EQ(std::distance(fs::directory_iterator(dir / "pred" / "clouds"), fs::directory_iterator()), 2);
}

TEST(DatasetCli, ResumeAfterSigkillEqualsAnUninterruptedRun) {
  const fs::path dir = scratch("sigkill");
  const std::string args = "generate --scene scenes/eval_reticular.yaml --count 120 --seed 8 --out ";
  ASSERT_EQ(runTrellis(args + (dir / "whole").string(), dir).exitCode, 0);
  // Kill a run as soon as some clouds exist, then resume it.
  const std::string killed = (dir / "killed").string();
  const std::string command = "cd '" + kSource + "' && ('" + kTrellis + "' " + args + killed +
                              " > /dev/null 2>&1 & pid=$!; while [ $(ls '" + killed +
                              "/clouds' 2> /dev/null | wc -l) -lt 8 ]; do sleep 0.005; done; kill -9 $pid; wait $pid)";
  std::system(command.c_str());
  ASSERT_FALSE(fs::exists(dir / "killed" / "manifest.jsonl")) << "the run finished before the kill";
  EXPECT_NE(runTrellis("dataset verify " + killed, dir).exitCode, 0);
  const CliRun resumed = runTrellis(args + killed + " --resume", dir);
  ASSERT_EQ(resumed.exitCode, 0) << resumed.err;
  EXPECT_NE(resumed.out.find("already complete"), std::string::npos) << resumed.out;
  EXPECT_EQ(treeDigest(dir / "killed"), treeDigest(dir / "whole"));
}

TEST(DatasetCli, KittiFilesReadBackWithNumpy) {
  if (std::system("/usr/bin/python3 -c 'import numpy' > /dev/null 2>&1") != 0)
    GTEST_SKIP() << "python3-numpy is not installed (tools/install-deps.sh installs it)";
  const fs::path dir = scratch("kitti");
  ASSERT_EQ(runTrellis(kTrain + "--out " + (dir / "out").string(), dir).exitCode, 0);
  const std::string script =
      "import numpy as np, sys\n"
      "sys.path.insert(0, '')\n"
      "root = '" + (dir / "out").string() + "'\n"
      "for i in range(8):\n"
      "    scan = np.fromfile(f'{root}/sequences/00/velodyne/{i:06d}.bin', dtype=np.float32).reshape(-1, 4)\n"
      "    label = np.fromfile(f'{root}/sequences/00/labels/{i:06d}.label', dtype=np.uint32)\n"
      "    assert len(scan) == len(label) > 1000, (len(scan), len(label))\n"
      "    assert set(np.unique(label & 0xFFFF)) <= {1, 3, 4}, np.unique(label & 0xFFFF)\n"
      "    assert np.isfinite(scan).all() and (scan[:, 3] >= 0).all() and (scan[:, 3] <= 1).all()\n"
      "print('ok')\n";
  std::ofstream(dir / "check.py") << script;
  ASSERT_EQ(std::system(("/usr/bin/python3 '" + (dir / "check.py").string() + "' > '" + (dir / "py.txt").string() + "' 2>&1").c_str()), 0)
      << slurp(dir / "py.txt");
  // The KITTI counts equal the PCD's returns, cloud by cloud.
  for (int i = 0; i < 8; ++i) {
    trellis::Cloud cloud;
    char stem[16];
    std::snprintf(stem, sizeof stem, "%06d", i);
    ASSERT_EQ(pcl::io::loadPCDFile((dir / "out" / "clouds" / (std::string(stem) + ".pcd")).string(), cloud), 0);
    std::size_t returns = 0;
    for (const auto& p : cloud.points) returns += std::isfinite(p.x) ? 1 : 0;
    EXPECT_EQ(fs::file_size(dir / "out" / "sequences/00/labels" / (std::string(stem) + ".label")), 4 * returns);
  }
}

}  // namespace
