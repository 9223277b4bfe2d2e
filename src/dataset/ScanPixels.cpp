#include "trellis/dataset/ScanPixels.hpp"

#include <cmath>

namespace trellis {

std::pair<std::uint16_t, std::uint16_t> ScanPixels::of(const Cloud& cloud, std::size_t i) const {
  if (cloud.height > 1)
    return {static_cast<std::uint16_t>(i / cloud.width), static_cast<std::uint16_t>(i % cloud.width)};
  const OusterPoint& p = cloud[i];
  // t = 1e9 * m / (rate * W), rounded to the nanosecond (SensorSpec::columnTimeNs).
  const int fired = static_cast<int>(std::lround(static_cast<double>(p.t) * sensor_.frameRateHz * sensor_.columns * 1e-9)) %
                    sensor_.columns;
  const int column = destaggered_ ? sensor_.destaggeredColumn(p.ring, fired) : fired;
  return {p.ring, static_cast<std::uint16_t>(column)};
}

}  // namespace trellis
