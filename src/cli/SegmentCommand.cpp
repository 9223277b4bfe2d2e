// Placeholder until the segment subcommand lands.
#include "cli/Commands.hpp"

namespace trellis::cli {
void addSegmentCommand(CLI::App& /*app*/) {}
}  // namespace trellis::cli
