#include "trellis/sensor/PointFrame.hpp"

#include "trellis/core/NamedChoice.hpp"

namespace trellis {

PointFrame pointFrameNamed(const std::string& name, const std::string& option) {
  return namedChoice<PointFrame, 2>(option, name, {{{"sensor", PointFrame::kSensor}, {"lidar", PointFrame::kLidar}}});
}

Pose cloudFromLidar(const SensorSpec& spec, PointFrame frame) {
  return frame == PointFrame::kSensor ? spec.lidarToSensor : Pose::Identity();
}

}  // namespace trellis
