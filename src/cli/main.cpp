// trellis: synthetic labelled LiDAR of lattice structures, the segmenter, and its evaluator.
#include <iostream>

#include <pcl/console/print.h>

#include "trellis/cli/AppSetup.hpp"
#include "trellis/cli/Commands.hpp"
#include "trellis/core/Error.hpp"

int main(int argc, char** argv) {
  // PCL prints its own diagnostics; every failure reaches the user once, as our own error line.
  pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS);

  CLI::App app{
      "trellis - labelled OS1-128 LiDAR datasets of lattice structures, a segmenter and its "
      "evaluator.\n\nExample:\n  trellis generate --scene scenes/eval_reticular.yaml --count 10 "
      "--seed 1 --out out/eval\n  trellis segment --config segmenter/configs/hybrid.yaml --in "
      "out/eval --out out/pred\n  trellis evaluate --truth out/eval --pred out/pred --out "
      "out/report",
      "trellis"};
  trellis::cli::setUpApp(app, std::string("trellis ") + TRELLIS_VERSION);
  app.require_subcommand(1);
  trellis::cli::addGenerateCommand(app);
  trellis::cli::addSegmentCommand(app);
  trellis::cli::addEvaluateCommand(app);
  trellis::cli::addBenchCommand(app);
  trellis::cli::addSceneCommands(app);
  trellis::cli::addDatasetCommand(app);
  trellis::cli::addExportCommand(app);
  trellis::cli::addRealismCommand(app);

  try {
    app.parse(argc, argv);
  } catch (const CLI::CallForHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForAllHelp& e) {
    return app.exit(e);
  } catch (const CLI::CallForVersion& e) {
    return app.exit(e);
  } catch (const CLI::ParseError& e) {
    // One line, like every other error, instead of CLI11's two.
    std::cerr << "trellis: " << e.what()
              << trellis::cli::suggestionFor(app, std::vector<std::string>(argv + 1, argv + argc)) << " (see --help)\n";
    return e.get_exit_code();
  } catch (const trellis::Error& e) {
    std::cerr << "trellis: " << e.what() << "\n";
    return 1;
  } catch (const std::exception& e) {
    std::cerr << "trellis: internal error: " << e.what() << "\n";
    return 2;
  }
  return 0;
}
