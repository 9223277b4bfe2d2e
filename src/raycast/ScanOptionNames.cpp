// scanOptionsNamed (Scanner.hpp): the one table of ScanOptions' names, for the CLI and Python.
#include "trellis/core/NamedChoice.hpp"
#include "trellis/raycast/Scanner.hpp"

namespace trellis {

ScanOptions scanOptionsNamed(const std::string& frame, const std::string& layout, const std::string& order,
                             const std::string& optionPrefix) {
  ScanOptions options;
  options.frame = pointFrameNamed(frame, optionPrefix + "frame");
  options.layout = namedChoice<CloudLayoutKind, 2>(
      optionPrefix + "layout", layout, {{{"organized", CloudLayoutKind::kOrganized}, {"dense", CloudLayoutKind::kDense}}});
  options.order = namedChoice<ColumnOrder, 2>(
      optionPrefix + "order", order, {{{"destaggered", ColumnOrder::kDestaggered}, {"staggered", ColumnOrder::kStaggered}}});
  return options;
}

}  // namespace trellis
