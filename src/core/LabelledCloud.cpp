#include "trellis/core/LabelledCloud.hpp"

#include <algorithm>
#include <cmath>

namespace trellis {

double ScanGeometry::verticalFov() const {
  if (elevationsDeg.size() < 2) return 0;
  const auto [low, high] = std::minmax_element(elevationsDeg.begin(), elevationsDeg.end());
  return (*high - *low) * M_PI / 180.0;
}

}  // namespace trellis
