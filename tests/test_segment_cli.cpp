// `trellis segment` from the CLI on generated clouds: both implementations agree, the authors'
// layouts (PointXYZL, PointXYZLNormal, PointXYZI) are read, and bad input is one line naming the
// file with nothing written.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <string>

#include <gtest/gtest.h>
#include <pcl/io/pcd_io.h>
#include <pcl/point_types.h>

#include "CliRunner.hpp"

using namespace trellis::test;

namespace {
// The micro F1 of an evaluate run's summary.json.
double microF1(const fs::path& summary) {
  const std::string json = slurp(summary);
  const std::size_t micro = json.find("\"micro\"");
  const std::size_t f1 = json.find("\"f1\": ", micro);
  EXPECT_NE(f1, std::string::npos) << summary;
  return std::stod(json.substr(f1 + 6));
}

// The number after `key` in `text` (e.g. "median " in segment's line, "\"p50_ms\": " in the summary).
double numberAfter(const std::string& text, const std::string& key, std::size_t from = 0) {
  const std::size_t at = text.find(key, from);
  EXPECT_NE(at, std::string::npos) << key << " in " << text;
  return at == std::string::npos ? -1.0 : std::stod(text.substr(at + key.size()));
}

double segmentAndScore(const fs::path& dir, const std::string& data, const std::string& config,
                       const std::string& implementation) {
  const std::string pred = (dir / ("pred-" + config + "-" + implementation)).string();
  const CliRun segment = runTrellis("segment --config " + config + " --implementation " + implementation +
                                        " --in " + data + " --out " + pred, dir);
  EXPECT_EQ(segment.exitCode, 0) << segment.err;
  const fs::path report = dir / ("eval-" + config + "-" + implementation);
  const CliRun evaluate = runTrellis("evaluate --truth " + data + " --pred " + pred + " --out " + report.string(), dir);
  EXPECT_EQ(evaluate.exitCode, 0) << evaluate.err;
  // One percentile definition: segment's printed median (4 decimals) is the report's total p50
  // (3 decimals), also for an even count of clouds.
  const std::string summary = slurp(report / "summary.json");
  const std::size_t total = summary.find("\"total\": {", summary.find("\"stages\""));
  EXPECT_NEAR(numberAfter(segment.out, "median "), numberAfter(summary, "\"p50_ms\": ", total), 0.00051);
  EXPECT_NE(summary.find("\"segmenter_variant\": \"" + config + "\""), std::string::npos) << summary;
  return microF1(report / "summary.json");
}
}  // namespace

TEST(SegmentCli, ImplementationsAgreeOnAGeneratedSet) {
  // improved picks its plane by area, so both implementations take the same one; the paper's
  // RANSAC variants are compared on the 904-cloud set by tools/table1.sh (their count-based
  // RANSAC is a lottery in beam-layer clouds, which only a large set averages out).
  const fs::path dir = scratch("segment-agree");
  const std::string data = (dir / "data").string();
  ASSERT_EQ(runTrellis("generate --scene scenes/eval_reticular.yaml --count 4 --seed 21 --out " + data, dir).exitCode, 0);
  const double reference = segmentAndScore(dir, data, "improved", "reference");
  const double fast = segmentAndScore(dir, data, "improved", "fast");
  EXPECT_NEAR(fast, reference, 0.005);
  EXPECT_GT(fast, 0.98);
  // Predictions keep the input's layout (organized 512 x 128) and carry a label field.
  pcl::PointCloud<pcl::PointXYZL> pred;
  ASSERT_EQ(pcl::io::loadPCDFile((dir / "pred-improved-fast" / "clouds" / "000000.pcd").string(), pred), 0);
  EXPECT_EQ(pred.width, 512u);
  EXPECT_EQ(pred.height, 128u);
  EXPECT_NE(slurp(dir / "pred-improved-fast" / "timings.csv").find("000003,objects,"), std::string::npos);
}

TEST(SegmentCli, ReadsTheAuthorsLayouts) {
  const fs::path dir = scratch("segment-authors");
  const std::string data = (dir / "data").string();
  ASSERT_EQ(runTrellis("generate --scene scenes/eval_reticular_bare.yaml --count 1 --seed 2 --out " + data, dir).exitCode, 0);
  pcl::PointCloud<pcl::PointXYZL> scan;
  ASSERT_EQ(pcl::io::loadPCDFile(data + "/clouds/000000.pcd", scan), 0);
  // The authors' files hold returns only; label > 0 (a face id) is structure.
  pcl::PointCloud<pcl::PointXYZL> xyzl;
  pcl::PointCloud<pcl::PointXYZLNormal> xyzlNormal;
  pcl::PointCloud<pcl::PointXYZI> xyzi;
  for (const auto& p : scan) {
    if (!std::isfinite(p.x)) continue;
    const std::uint32_t label = p.label == 2 ? 9u : 0u;
    pcl::PointXYZL l;
    l.x = p.x, l.y = p.y, l.z = p.z, l.label = label;
    xyzl.push_back(l);
    pcl::PointXYZLNormal n;
    n.x = p.x, n.y = p.y, n.z = p.z, n.label = label;
    xyzlNormal.push_back(n);
    pcl::PointXYZI i;
    i.x = p.x, i.y = p.y, i.z = p.z, i.intensity = static_cast<float>(label);
    xyzi.push_back(i);
  }
  const fs::path authors = dir / "authors";
  fs::create_directories(authors);
  pcl::io::savePCDFileBinary((authors / "xyzl.pcd").string(), xyzl);
  pcl::io::savePCDFileBinary((authors / "xyzl_normal.pcd").string(), xyzlNormal);
  pcl::io::savePCDFileBinary((authors / "xyzi.pcd").string(), xyzi);

  const fs::path pred = dir / "pred";
  const CliRun run = runTrellis("segment --config improved --in " + authors.string() + " --out " + pred.string(), dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  for (const char* name : {"xyzl.pcd", "xyzl_normal.pcd", "xyzi.pcd"}) {
    pcl::PointCloud<pcl::PointXYZL> out;
    ASSERT_EQ(pcl::io::loadPCDFile((pred / "clouds" / name).string(), out), 0) << name;
    EXPECT_EQ(out.size(), xyzl.size()) << name;
  }
  const fs::path report = dir / "report";
  const CliRun evaluate = runTrellis("evaluate --truth " + authors.string() + " --pred " + pred.string() +
                                         " --out " + report.string(), dir);
  ASSERT_EQ(evaluate.exitCode, 0) << evaluate.err;
  EXPECT_GT(microF1(report / "summary.json"), 0.95);
}

TEST(SegmentCli, BadInputIsOneLineNamingTheFileAndWritesNothing) {
  const fs::path dir = scratch("segment-bad");
  const std::string data = (dir / "data").string();
  ASSERT_EQ(runTrellis("generate --scene scenes/eval_reticular_bare.yaml --count 1 --seed 3 --out " + data, dir).exitCode, 0);
  const auto expectOneLineError = [&](const std::string& args, const std::string& named) {
    const fs::path out = dir / "out";
    const CliRun run = runTrellis(args + " --out " + out.string(), dir);
    EXPECT_NE(run.exitCode, 0) << args;
    EXPECT_NE(run.err.find(named), std::string::npos) << run.err;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_FALSE(fs::exists(out / "clouds") && !fs::is_empty(out / "clouds")) << args;
  };
  const fs::path config = dir / "bad.yaml";
  std::ofstream(config) << "name: bad\nobjects:\n  enabled: true\n  max_member_widht: 0.4\n";
  expectOneLineError("segment --config " + config.string() + " --in " + data, config.string() + ":4");
  const fs::path garbage = dir / "garbage";
  fs::create_directories(garbage);
  std::ofstream(garbage / "broken.pcd") << "not a point cloud\n";
  expectOneLineError("segment --config hybrid --in " + garbage.string(), "broken.pcd");
  expectOneLineError("segment --config hybrid --in " + (dir / "missing").string(), (dir / "missing").string());
}
