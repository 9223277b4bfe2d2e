// `trellis evaluate` end to end through the real executable: the summary it prints, and the one
// clear error line (with nothing written to OUT) when an input is wrong.
#include <algorithm>
#include <cstdlib>

#include <sys/wait.h>

#include <gtest/gtest.h>

#include "EvaluationTestData.hpp"

namespace td = trellis::testdata;
namespace fs = std::filesystem;

namespace {

struct CommandResult {
  int exitCode = -1;
  std::string out, err;
};

std::string slurp(const fs::path& path) {
  std::ifstream in(path);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

CommandResult runTrellis(const std::string& args, const fs::path& work) {
  const fs::path out = work / "stdout.txt", err = work / "stderr.txt";
  const std::string command = std::string(TRELLIS_BINARY) + " " + args + " > " + out.string() + " 2> " + err.string();
  CommandResult run;
  const int status = std::system(command.c_str());
  run.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  run.out = slurp(out);
  run.err = slurp(err);
  return run;
}

}  // namespace

class EvaluateCommand : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(TRELLIS_BINARY)) GTEST_SKIP() << TRELLIS_BINARY << " not built yet";
  }
};

TEST_F(EvaluateCommand, WritesOutputsAndPrintsSummary) {
  const td::CraftedDataset d = td::writeDataset("cli", 3, 16, 128);
  const fs::path out = d.root / "out";
  const CommandResult run = runTrellis("evaluate --truth " + d.truth.string() + " --pred " + d.pred.string() + " --out " +
                                 out.string() + " --positive structure,parallelepiped",
                             d.root);
  ASSERT_EQ(run.exitCode, 0) << run.err;
  EXPECT_NE(run.out.find("micro"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("macro"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("p99"), std::string::npos) << run.out;
  EXPECT_EQ(run.out.find("nan"), std::string::npos) << run.out;
  for (const char* name : {"per_cloud.csv", "summary.json", "report.html"}) {
    EXPECT_TRUE(fs::is_regular_file(out / name)) << name;
  }
  EXPECT_NE(slurp(out / "summary.json").find("\"parallelepiped\""), std::string::npos);
}

TEST_F(EvaluateCommand, MissingPredictionIsOneLineAndWritesNothing) {
  const td::CraftedDataset d = td::writeDataset("cli_missing", 2, 8, 32);
  const fs::path missing = d.pred / "clouds" / "000001.pcd";
  fs::remove(missing);
  const fs::path out = d.root / "out";
  const CommandResult run = runTrellis("evaluate --truth " + d.truth.string() + " --pred " + d.pred.string() + " --out " +
                                 out.string(),
                             d.root);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find(missing.string()), std::string::npos) << run.err;
  EXPECT_EQ(std::count(run.err.begin(), run.err.end(), '\n'), 1) << run.err;
  EXPECT_FALSE(fs::exists(out) && !fs::is_empty(out));
}

TEST_F(EvaluateCommand, BadPositiveListIsAnError) {
  const td::CraftedDataset d = td::writeDataset("cli_positive", 1, 8, 32);
  const CommandResult run = runTrellis("evaluate --truth " + d.truth.string() + " --pred " + d.pred.string() + " --out " +
                                 (d.root / "out").string() + " --positive strcture",
                             d.root);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find("strcture"), std::string::npos) << run.err;
}
