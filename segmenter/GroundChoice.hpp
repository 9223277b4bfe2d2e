#pragma once
// The coarse stage's plane, shared by both implementations. RANSAC returns a plane even when the
// ground is out of view (a sensor high on a pylon) or when a face of the lattice outscores rolling
// terrain; improved (reject_lattice_planes) therefore asks whether the plane's near-ground band
// looks like ground: a band that would pass the object test as a lattice (LatticeObjects.hpp) is a
// face, its inlier voxels are dropped and RANSAC runs again, up to plane_attempts planes.
#include <cmath>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "trellis/core/LabelledCloud.hpp"
#include "trellis/segmenter/GroundPlane.hpp"
#include "trellis/segmenter/LatticeObjects.hpp"
#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

struct GroundChoice {
  PlaneFit fit;          // fit.found = false when no plane was accepted
  float band = 0;        // near-ground half band, m
};

// fitPlane(voxels) -> PlaneFit: the implementation's RANSAC. `image`: the cloud's scan image
// (scanImageOf), read only with reject_lattice_planes; one image serves every plane's check.
template <typename FitPlane>
GroundChoice chooseGround(const LabelledCloud& cloud, const ScanImage& image, std::vector<Eigen::Vector3f> voxels, const CoarseConfig& coarse,
                          const ObjectConfig& objects, FitPlane fitPlane) {
  GroundChoice choice;
  const int attempts = coarse.rejectLatticePlanes ? coarse.planeAttempts : 1;
  for (int attempt = 0; attempt < attempts; ++attempt) {
    const PlaneFit fit = fitPlane(voxels);
    if (!fit.found) break;
    const float band = nearGroundBand(cloud.points, fit.plane, coarse);
    const auto height = [&](const Eigen::Vector3f& p) { return fit.plane.head<3>().dot(p) + fit.plane[3]; };
    if (coarse.rejectLatticePlanes) {
      std::vector<std::uint8_t> inBand(cloud.points.size(), 0);
      for (std::size_t i = 0; i < cloud.points.size(); ++i)
        inBand[i] = cloud.hasReturn(i) && std::fabs(height(cloud.points[i])) <= band;
      if (slenderShare(cloud, image, inBand, objects) > objects.minSlenderFraction) {
        const float drop = scoreBand(coarse);
        std::vector<Eigen::Vector3f> rest;
        for (const auto& v : voxels)
          if (std::fabs(height(v)) > drop) rest.push_back(v);
        voxels.swap(rest);
        continue;
      }
    }
    choice.fit = fit;
    choice.band = band;
    return choice;
  }
  return choice;  // no plane accepted: fit.found stays false
}

}  // namespace trellis::segmenter
