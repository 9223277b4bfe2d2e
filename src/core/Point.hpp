#pragma once
// The labelled LiDAR point Trellis writes: ouster-ros's point fields plus labels
// (ARCHITECTURE.md, "Sensor").
#define PCL_NO_PRECOMPILE
#include <cstdint>

#include <pcl/point_cloud.h>
#include <pcl/point_types.h>

namespace trellis {

struct EIGEN_ALIGN16 OusterPoint {
  PCL_ADD_POINT4D;
  float intensity;            // signal (photon counts)
  std::uint32_t t;            // ns since the start of the scan, at this pixel's firing time
  std::uint16_t reflectivity; // calibrated reflectivity, 0-100 Lambertian
  std::uint16_t ring;         // beam row, 0 = top beam
  std::uint16_t ambient;      // ambient (sunlight) counts
  std::uint32_t range;        // mm, vendor convention (measured from the lidar origin)
  std::uint32_t label;        // SemanticClass
  std::uint32_t instance;     // object / member id, 0 = none
  PCL_MAKE_ALIGNED_OPERATOR_NEW
};

using Cloud = pcl::PointCloud<OusterPoint>;

}  // namespace trellis

POINT_CLOUD_REGISTER_POINT_STRUCT(trellis::OusterPoint,
                                  (float, x, x)(float, y, y)(float, z, z)(float, intensity, intensity)
                                  (std::uint32_t, t, t)(std::uint16_t, reflectivity, reflectivity)
                                  (std::uint16_t, ring, ring)(std::uint16_t, ambient, ambient)
                                  (std::uint32_t, range, range)(std::uint32_t, label, label)
                                  (std::uint32_t, instance, instance))
