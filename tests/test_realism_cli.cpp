// `trellis realism` end to end: a generated street dataset beside itself, and its bad input.
#include <algorithm>

#include <gtest/gtest.h>

#include "CliRunner.hpp"

namespace {

using namespace trellis::test;

TEST(RealismCli, TablesADatasetAndWritesThePlots) {
  const fs::path dir = scratch("realism");
  const std::string data = (dir / "street").string();
  const CliRun made = runTrellis("generate --scene scenes/street_os1.yaml --sensor sensors/os1-128-street.yaml --count 1 --seed 2 --out " + data, dir);
  ASSERT_EQ(made.exitCode, 0) << made.err;
  const std::string report = (dir / "report").string();
  const CliRun run = runTrellis("realism --set a=" + data + " --set b=" + data + "/clouds/000000.pcd --out " + report, dir);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("| statistic | a | b |"), std::string::npos) << run.out;
  // The street sensor reports range in 8 mm steps (the low-bandwidth profile).
  EXPECT_NE(run.out.find("| range step (gcd, mm) | 8 | 8 |"), std::string::npos) << run.out;
  EXPECT_EQ(slurp(fs::path(report) / "realism.md"), run.out.substr(0, run.out.find("wrote ")));
  for (const char* plot : {"returns-and-noise.png", "reflectivity.png", "near-ir.png"})
    EXPECT_TRUE(fs::is_regular_file(fs::path(report) / plot)) << plot;
}

TEST(RealismCli, BadSetIsOneLine) {
  const fs::path dir = scratch("realism-bad");
  for (const std::string& args : {std::string("realism --set nothing"), std::string("realism --set a=") + (dir / "absent.pcd").string()}) {
    const CliRun run = runTrellis(args, dir);
    EXPECT_EQ(run.exitCode, 1) << args;
    EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
    EXPECT_NE(run.err.find(args.find('=') == std::string::npos ? "NAME=PATH" : "absent.pcd: no such cloud file"),
              std::string::npos) << run.err;
  }
}

}  // namespace
