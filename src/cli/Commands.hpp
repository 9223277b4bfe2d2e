#pragma once
// One function per subcommand; each registers its options and a callback on the app.
// Callbacks report failures by throwing trellis::Error; main() prints them and exits non-zero.
#include <CLI/CLI.hpp>

namespace trellis::cli {

void addGenerateCommand(CLI::App& app);
void addSegmentCommand(CLI::App& app);
void addEvaluateCommand(CLI::App& app);
void addBenchCommand(CLI::App& app);
void addSceneCommands(CLI::App& app);  // validate, scene export, scene bench
void addDatasetCommand(CLI::App& app);
void addExportCommand(CLI::App& app);  // clouds as PLY
void addRealismCommand(CLI::App& app);  // real vs simulated scan statistics

}  // namespace trellis::cli
