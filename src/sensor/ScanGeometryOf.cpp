#include "trellis/sensor/ScanGeometryOf.hpp"

namespace trellis {

ScanGeometry scanGeometryOf(const SensorSpec& spec, PointFrame frame) {
  ScanGeometry scan;
  scan.rows = spec.beams();
  scan.columns = spec.columns;
  scan.elevationsDeg = spec.altitudeDeg;
  // The beams leave a ring of radius beamOriginM around the lidar origin, in its x-y plane
  // (BeamTable): that origin, seen from the cloud's frame, is where they start.
  scan.lidarHeight = cloudFromLidar(spec, frame).translation().z();
  scan.beamRadius = spec.beamOriginM;
  return scan;
}

}  // namespace trellis
