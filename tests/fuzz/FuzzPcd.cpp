// Fuzz target: the PCD reader `segment` and `evaluate` read clouds with (io/CloudReader).
#include <pcl/console/print.h>

#include "FuzzInput.hpp"
#include "trellis/core/Error.hpp"
#include "trellis/io/CloudReader.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // As the CLI: PCL's own diagnostics stay quiet, failures arrive as trellis::Error.
  static const bool quiet = (pcl::console::setVerbosityLevel(pcl::console::L_ALWAYS), true);
  (void)quiet;
  const std::string path = trellis::fuzz::writeInput(data, size, "cloud.pcd");
  try {
    trellis::readLabelledCloud(path);
  } catch (const trellis::Error&) {
  }
  return 0;
}
