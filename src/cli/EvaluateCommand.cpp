// Placeholder until the evaluate subcommand lands.
#include "cli/Commands.hpp"

namespace trellis::cli {
void addEvaluateCommand(CLI::App& /*app*/) {}
}  // namespace trellis::cli
