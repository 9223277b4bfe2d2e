#include "trellis/sensor/BeamTable.hpp"

#include <cmath>

namespace trellis {

BeamTable::BeamTable(const SensorSpec& spec)
    : rows_(spec.beams()),
      columns_(spec.columns),
      // The SDK's xyz model: the range offset is the full beam-to-lidar distance.
      beamOrigin_(static_cast<float>(std::hypot(spec.beamOriginM, spec.beamOriginZM))) {
  const double degree = M_PI / 180.0;
  origins_.resize(static_cast<std::size_t>(columns_));
  directions_.resize(static_cast<std::size_t>(rows_) * static_cast<std::size_t>(columns_));
  for (int m = 0; m < columns_; ++m) {
    const double encoder = 2.0 * M_PI * (1.0 - static_cast<double>(m) / columns_);
    origins_[static_cast<std::size_t>(m)] =
        Eigen::Vector3d(spec.beamOriginM * std::cos(encoder), spec.beamOriginM * std::sin(encoder),
                        spec.beamOriginZM)
            .cast<float>();
    for (int row = 0; row < rows_; ++row) {
      const double azimuth = encoder - spec.azimuthDeg[static_cast<std::size_t>(row)] * degree;
      const double altitude = spec.altitudeDeg[static_cast<std::size_t>(row)] * degree;
      directions_[static_cast<std::size_t>(row) * static_cast<std::size_t>(columns_) +
                  static_cast<std::size_t>(m)] =
          Eigen::Vector3d(std::cos(azimuth) * std::cos(altitude),
                          std::sin(azimuth) * std::cos(altitude), std::sin(altitude))
              .cast<float>();
    }
  }
}

}  // namespace trellis
