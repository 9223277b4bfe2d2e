#include "cli/Commands.hpp"
namespace trellis::cli {
void addBenchCommand(CLI::App& /*app*/) {}
}  // namespace trellis::cli
