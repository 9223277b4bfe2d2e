// What every subcommand shares (cli/AppSetup.hpp): suggestions for mistyped subcommands and
// options, --version, and help wrapped to the terminal's width.
#include <cstdlib>
#include <sstream>

#include <gtest/gtest.h>

#include "CliRunner.hpp"

namespace {

using namespace trellis::test;

TEST(CliApp, SuggestsTheNearestSubcommand) {
  const fs::path dir = scratch("suggest-command");
  const CliRun run = runTrellis("generat --scene scenes/pylon.yaml", dir);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find("did you mean 'generate'?"), std::string::npos) << run.err;
  const CliRun nested = runTrellis("scene exprt scenes/pylon.yaml", dir);
  EXPECT_NE(nested.err.find("did you mean 'export'?"), std::string::npos) << nested.err;
  const CliRun far = runTrellis("xyzzyplugh", dir);
  EXPECT_EQ(far.err.find("did you mean"), std::string::npos) << "nothing is close: " << far.err;
}

TEST(CliApp, SuggestsTheNearestOption) {
  const fs::path dir = scratch("suggest-option");
  const CliRun run = runTrellis("generate --scene scenes/pylon.yaml --cout 5 --out " + (dir / "out").string(), dir);
  EXPECT_NE(run.exitCode, 0);
  EXPECT_NE(run.err.find("did you mean --count?"), std::string::npos) << run.err;
  EXPECT_FALSE(fs::exists(dir / "out"));
  const CliRun segment = runTrellis("segment --confg hybrid --in a --out b", dir);
  EXPECT_NE(segment.err.find("did you mean --config?"), std::string::npos) << segment.err;
}

TEST(CliApp, PrintsItsVersion) {
  const fs::path dir = scratch("version");
  const CliRun run = runTrellis("--version", dir);
  EXPECT_EQ(run.exitCode, 0);
  EXPECT_EQ(run.out.rfind("trellis ", 0), 0u) << run.out;
}

TEST(CliApp, HelpFitsTheTerminalWidth) {
  const fs::path dir = scratch("help-width");
  setenv("COLUMNS", "80", 1);  // help goes to a file here, so the width comes from COLUMNS
  for (const char* command : {"--help", "generate --help", "segment --help", "export --help", "scene export --help"}) {
    const CliRun run = runTrellis(command, dir);
    ASSERT_EQ(run.exitCode, 0) << command;
    std::istringstream lines(run.out);
    std::string line;
    while (std::getline(lines, line)) {
      // Example commands are kept whole, so that they can be copied.
      if (line.find("trellis ") != std::string::npos && line.rfind("  ", 0) == 0) continue;
      EXPECT_LE(line.size(), 80u) << command << ": " << line;
    }
  }
  unsetenv("COLUMNS");
}

TEST(CliApp, SegmentHelpSaysWhichLabelIsStructure) {
  const fs::path dir = scratch("segment-help");
  const CliRun run = runTrellis("segment --help", dir);
  // As one line of words, wherever the help wrapped.
  std::istringstream words(run.out);
  std::string word, text;
  while (words >> word) text += word + " ";
  EXPECT_NE(text.find("structure (label 1)"), std::string::npos) << text;
  EXPECT_NE(text.find("truth clouds use the class ids (structure = 2)"), std::string::npos) << text;
}

}  // namespace
