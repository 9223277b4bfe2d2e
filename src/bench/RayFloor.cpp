#include "trellis/bench/RayFloor.hpp"

#include <atomic>

#include <pmmintrin.h>
#include <xmmintrin.h>

#include <tbb/blocked_range.h>
#include <tbb/parallel_for.h>

namespace trellis {

RayBatch scanRays(const Scanner& scanner, const Pose& sensorPose) {
  const BeamTable& beams = scanner.beams();
  const SensorSpec& spec = scanner.spec();
  RayBatch batch;
  batch.columns = beams.columns();
  batch.rows = beams.rows();
  batch.rays.resize(static_cast<std::size_t>(batch.columns) * static_cast<std::size_t>(batch.rows));
  const Pose worldFromLidar = sensorPose * spec.lidarToSensor;
  const Eigen::Matrix3f rotation = worldFromLidar.linear().cast<float>();
  const auto maxCast = static_cast<float>(spec.maxRange + 6.0 * spec.rangeNoiseSigma + 1.0);
  for (int m = 0; m < batch.columns; ++m) {
    const Eigen::Vector3f origin = (worldFromLidar * beams.origin(m).cast<double>()).cast<float>();
    for (int row = 0; row < batch.rows; ++row) {
      RTCRayHit& rh = batch.rays[static_cast<std::size_t>(m) * static_cast<std::size_t>(batch.rows) +
                                 static_cast<std::size_t>(row)];
      const Eigen::Vector3f d = rotation * beams.direction(row, m);
      rh.ray = {origin.x(), origin.y(), origin.z(), 0.0f, d.x(), d.y(), d.z(), 0.0f, maxCast,
                0xFFFFFFFFu, 0, 0};
      rh.hit.geomID = RTC_INVALID_GEOMETRY_ID;
      rh.hit.instID[0] = RTC_INVALID_GEOMETRY_ID;
    }
  }
  return batch;
}

std::size_t traceRays(const EmbreeScene& scene, RayBatch& batch) {
  std::atomic<std::size_t> hits{0};
  tbb::parallel_for(tbb::blocked_range<int>(0, batch.columns, 8), [&](const tbb::blocked_range<int>& block) {
    _MM_SET_FLUSH_ZERO_MODE(_MM_FLUSH_ZERO_ON);
    _MM_SET_DENORMALS_ZERO_MODE(_MM_DENORMALS_ZERO_ON);
    RTCIntersectContext context;
    rtcInitIntersectContext(&context);
    std::size_t local = 0;
    for (int m = block.begin(); m != block.end(); ++m)
      for (int row = 0; row < batch.rows; ++row) {
        RTCRayHit& rh = batch.rays[static_cast<std::size_t>(m) * static_cast<std::size_t>(batch.rows) +
                                   static_cast<std::size_t>(row)];
        rtcIntersect1(scene.handle(), &context, &rh);
        local += rh.hit.geomID != RTC_INVALID_GEOMETRY_ID;
      }
    hits += local;
  });
  return hits;
}

}  // namespace trellis
