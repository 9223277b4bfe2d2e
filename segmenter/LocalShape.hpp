#pragma once
// Small geometric helpers both implementations share, so the stages they share agree bit for bit.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <unordered_map>
#include <vector>

#include <Eigen/Core>
#include <Eigen/LU>

#include "trellis/segmenter/SegmenterConfig.hpp"

namespace trellis::segmenter {

// Surface normal and PCL curvature lambda0 / (lambda0 + lambda1 + lambda2) of points[ids[..]],
// the same arithmetic as pcl::NormalEstimation (float, shifted by the first point, eigen33).
void localNormal(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                 Eigen::Vector3f& normal, float& curvature);
// The same normal and curvature, and the neighbourhood's centroid (the plane it spans passes
// through it).
void localPlane(const std::vector<Eigen::Vector3f>& points, const int* ids, int count,
                Eigen::Vector3f& normal, float& curvature, Eigen::Vector3f& centroid);

// Unit normals of any points, computed once per point on first use (the improved floods visit a
// small part of the cloud): nearest(i, out) writes point i's neighbours (at most `capacity`) and
// returns how many of them the normal uses; fewer than 3 give a zero normal.
template <typename Nearest>
class LazyNormals {
 public:
  LazyNormals(const std::vector<Eigen::Vector3f>& points, int capacity, Nearest nearest)
      : points_(points), nearest_(nearest), normals_(points.size()), centroids_(points.size()),
        known_(points.size(), 0), ids_(static_cast<std::size_t>(capacity)) {}
  const Eigen::Vector3f& operator()(int i) {
    const auto u = static_cast<std::size_t>(i);
    if (!known_[u]) {
      known_[u] = 1;
      normals_[u].setZero();
      centroids_[u] = points_[u];
      const int n = nearest_(i, ids_.data());
      float curvature = 0;
      if (n >= 3) localPlane(points_, ids_.data(), n, normals_[u], curvature, centroids_[u]);
    }
    return normals_[u];
  }
  // Signed distance of point j to the plane through point i's neighbourhood (0 when i has no
  // normal).
  float offset(int i, int j) {
    const Eigen::Vector3f& n = (*this)(i);
    return n.dot(points_[static_cast<std::size_t>(j)] - centroids_[static_cast<std::size_t>(i)]);
  }

 private:
  const std::vector<Eigen::Vector3f>& points_;
  Nearest nearest_;
  std::vector<Eigen::Vector3f> normals_, centroids_;
  std::vector<std::uint8_t> known_;
  std::vector<int> ids_;
};

// Breadth-first flood shared by the improved floods: from `queue`, over neighboursOf(i, out)
// (writes up to `neighbours` point indices, returns the count); j is taken, and floods further,
// when take(i, j) says so (take marks j, so it is not taken twice).
template <typename NeighboursOf, typename Take>
void flood(std::vector<int> queue, int neighbours, NeighboursOf neighboursOf, Take take) {
  std::vector<int> list(static_cast<std::size_t>(neighbours));
  for (std::size_t head = 0; head < queue.size(); ++head) {
    const int i = queue[head];
    const int count = neighboursOf(i, list.data());
    for (int m = 0; m < count; ++m)
      if (take(i, list[static_cast<std::size_t>(m)])) queue.push_back(list[static_cast<std::size_t>(m)]);
  }
}

// The ground flood starts from near-ground points in the outer half of the band (at `height`
// from the plane): terrain leaves the band through it, and the band's middle, most of the
// ground, has nothing but more band around it.
inline bool floodSeed(float height, float band) { return std::fabs(height) > 0.5f * band; }

// The improved ground flood (FloodConfig), shared by both implementations: normalOf(i) returns
// point i's unit normal (zero when undefined). Seeds are near-ground points that are not
// structure (floodSeed); flooded candidates get structure[j] = 0.
// With config.onSurface, j is taken instead when it lies within `band` of the plane through i's
// neighbourhood (normalOf.offset(i, j)) and that plane is within max_slope_deg of the ground's:
// a member lying on the ground has the ground's normal around it but stands off its surface, and
// ground beside a member, whose normal the member's points tilt, still lies on the surface.
template <typename NeighboursOf, typename NormalOf>
void floodGround(const std::vector<int>& seeds, const Eigen::Vector3f& groundNormal,
                 const FloodConfig& config, float band, std::vector<std::uint8_t>& structure,
                 NeighboursOf&& neighboursOf, NormalOf&& normalOf) {
  const float slope = static_cast<float>(std::cos(config.maxSlopeDeg * M_PI / 180.0));
  const float smooth = static_cast<float>(std::cos(config.smoothnessDeg * M_PI / 180.0));
  flood(seeds, config.neighbours, neighboursOf, [&](int i, int j) {
    if (!structure[static_cast<std::size_t>(j)]) return false;  // not a candidate, or flooded
    if (config.onSurface) {
      // j lies on i's surface, and that surface is gently sloped ground; j's own normal is not
      // asked (beside a member it is tilted by the member's points).
      if (std::fabs(normalOf(i).dot(groundNormal)) < slope || std::fabs(normalOf.offset(i, j)) > band) return false;
      structure[static_cast<std::size_t>(j)] = 0;
      return true;
    }
    const Eigen::Vector3f nj = normalOf(j);
    if (std::fabs(nj.dot(groundNormal)) < slope || std::fabs(nj.dot(normalOf(i))) < smooth) return false;
    structure[static_cast<std::size_t>(j)] = 0;
    return true;
  });
}

// The ground as a surface, not only as what the flood reached (FloodConfig::groundCell): terrain
// seen through a lattice (between the members of a girder lying on it, inside a mast's footing)
// is cut off from the flooded ground in the scan by the members in front of it, but lies on the
// same surface. The ground found so far (valid returns that are not candidates) is binned in
// cells of `cell` metres over the plane; each cell's ground is a least-squares surface
// h = a + b u + c v over it and its 8 neighbours. Its fit error is the ground's roughness at that
// scale: a candidate within band_sigmas robust sigmas of it (and at least `band`) whose normal is
// gently sloped is ground, and is returned to seed another flood. Members stand off it by their
// section.
template <typename NormalOf>
std::vector<int> groundSurface(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& validIds,
                               const Eigen::Vector4f& ground, float band, double cell, double sigmas,
                               double maxSlopeDeg, const std::vector<std::uint8_t>& structure, NormalOf&& normalOf) {
  const Eigen::Vector3f n = ground.head<3>(), u = n.unitOrthogonal(), v = n.cross(u);
  const float inv = static_cast<float>(1.0 / cell);
  struct Sums {
    double n = 0, u = 0, v = 0, h = 0, uu = 0, uv = 0, vv = 0, uh = 0, vh = 0;
  };
  // Cells in a hash map keyed by their two indices (the scene spans a few hundred cells a side).
  // (Unsigned: shifting a negative index is undefined.)
  std::unordered_map<std::uint64_t, Sums> cells;
  const auto keyOf = [](std::int64_t a, std::int64_t b) {
    return (static_cast<std::uint64_t>(a) << 32) ^ (static_cast<std::uint64_t>(b) & 0xFFFFFFFFu);
  };
  const auto coords = [&](const Eigen::Vector3f& p, float& pu, float& pv, float& ph) {
    pu = u.dot(p);
    pv = v.dot(p);
    ph = n.dot(p) + ground[3];
  };
  for (int i : validIds) {
    if (structure[static_cast<std::size_t>(i)]) continue;
    float pu, pv, ph;
    coords(points[static_cast<std::size_t>(i)], pu, pv, ph);
    // Relative to the cell's corner, so the sums stay well conditioned far from the origin.
    const auto a = static_cast<std::int64_t>(std::floor(pu * inv)), b = static_cast<std::int64_t>(std::floor(pv * inv));
    Sums& c = cells[keyOf(a, b)];
    const double x = pu - static_cast<double>(a) * cell, y = pv - static_cast<double>(b) * cell;
    c.n += 1; c.u += x; c.v += y; c.h += ph; c.uu += x * x; c.uv += x * y; c.vv += y * y; c.uh += x * ph; c.vh += y * ph;
  }
  // The surface at (pu, pv): the fit over the 3 x 3 cells around it, coordinates relative to its
  // own cell's corner. False when they hold too little ground to span a surface.
  const auto surfaceAt = [&](float pu, float pv, float& h) {
    const auto a = static_cast<std::int64_t>(std::floor(pu * inv)), b = static_cast<std::int64_t>(std::floor(pv * inv));
    Sums s;
    for (int da = -1; da <= 1; ++da)
      for (int db = -1; db <= 1; ++db) {
        const auto it = cells.find(keyOf(a + da, b + db));
        if (it == cells.end()) continue;
        const Sums& c = it->second;
        const double ox = da * cell, oy = db * cell;  // shift the cell's sums to the centre cell's corner
        s.n += c.n; s.u += c.u + ox * c.n; s.v += c.v + oy * c.n; s.h += c.h;
        s.uu += c.uu + 2 * ox * c.u + ox * ox * c.n; s.vv += c.vv + 2 * oy * c.v + oy * oy * c.n;
        s.uv += c.uv + ox * c.v + oy * c.u + ox * oy * c.n;
        s.uh += c.uh + ox * c.h; s.vh += c.vh + oy * c.h;
      }
    if (s.n < 10) return false;
    Eigen::Matrix3d m;
    m << s.n, s.u, s.v, s.u, s.uu, s.uv, s.v, s.uv, s.vv;
    const Eigen::Vector3d r(s.h, s.uh, s.vh);
    const Eigen::FullPivLU<Eigen::Matrix3d> lu(m);
    if (lu.rank() < 3) return false;
    const Eigen::Vector3d k = lu.solve(r);
    h = static_cast<float>(k[0] + k[1] * (pu - static_cast<double>(a) * cell) + k[2] * (pv - static_cast<double>(b) * cell));
    return true;
  };
  // The fit error of the ground itself, on an even sample of it.
  std::vector<float> errors;
  const std::size_t step = std::max<std::size_t>(1, validIds.size() / 4096);
  for (std::size_t m = 0; m < validIds.size(); m += step) {
    const int i = validIds[m];
    if (structure[static_cast<std::size_t>(i)]) continue;
    float pu, pv, ph, h;
    coords(points[static_cast<std::size_t>(i)], pu, pv, ph);
    if (surfaceAt(pu, pv, h)) errors.push_back(std::fabs(ph - h));
  }
  std::vector<int> taken;
  if (errors.size() < 10) return taken;
  const auto mid = errors.begin() + static_cast<std::ptrdiff_t>(errors.size() / 2);
  std::nth_element(errors.begin(), mid, errors.end());
  const float tolerance = std::max(band, static_cast<float>(sigmas * 1.4826 * *mid));
  const float slope = static_cast<float>(std::cos(maxSlopeDeg * M_PI / 180.0));
  for (int i : validIds) {
    if (!structure[static_cast<std::size_t>(i)]) continue;
    float pu, pv, ph, h;
    coords(points[static_cast<std::size_t>(i)], pu, pv, ph);
    if (!surfaceAt(pu, pv, h) || std::fabs(ph - h) > tolerance) continue;
    if (std::fabs(normalOf(i).dot(n)) < slope) continue;
    taken.push_back(i);
  }
  return taken;
}

// The split's band from the ground's local roughness (CoarseConfig::localBand): band_sigmas x
// 1.4826 x the median distance of `sample` (near-ground points) to the plane through their own
// neighbourhood (normalOf.offset(i, i)), within [minBand, band]. A member lying on the ground is
// off its neighbourhood's plane, but a minority: the median is the ground's.
template <typename NormalOf>
float localGroundBand(const std::vector<int>& sample, const CoarseConfig& config, float band, NormalOf&& normalOf) {
  std::vector<float> residuals;
  residuals.reserve(sample.size());
  for (int i : sample)
    if (!normalOf(i).isZero()) residuals.push_back(std::fabs(normalOf.offset(i, i)));
  if (residuals.size() < 10) return band;
  const auto mid = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), mid, residuals.end());
  const double sigma = 1.4826 * *mid;
  return static_cast<float>(std::clamp(config.bandSigmas * sigma, config.minBand, static_cast<double>(band)));
}

// The improved feet growth (FeetConfig), shared by both implementations: from structure points
// within `reach` above the band, near-ground points on steep surfaces smoothly connected to them
// become structure. `height(i)` is the signed distance of point i to the ground plane.
template <typename NeighboursOf, typename NormalOf, typename Height>
void growFeet(const std::vector<int>& candidates, float band, const Eigen::Vector3f& groundNormal,
              const FeetConfig& config, const std::vector<std::uint8_t>& nearGround,
              std::vector<std::uint8_t>& structure, NeighboursOf&& neighboursOf, NormalOf&& normalOf,
              Height height) {
  const float steep = static_cast<float>(std::cos(config.minSteepDeg * M_PI / 180.0));
  const float smooth = static_cast<float>(std::cos(config.smoothnessDeg * M_PI / 180.0));
  std::vector<int> seeds;
  for (int i : candidates)
    if (structure[static_cast<std::size_t>(i)] && std::fabs(height(i)) <= band + config.reach) seeds.push_back(i);
  flood(seeds, config.neighbours, neighboursOf, [&](int i, int j) {
    const auto u = static_cast<std::size_t>(j);
    if (!nearGround[u] || structure[u]) return false;
    const Eigen::Vector3f nj = normalOf(j);
    if (nj.isZero() || std::fabs(nj.dot(groundNormal)) > steep || std::fabs(nj.dot(normalOf(i))) < smooth)
      return false;
    structure[u] = 1;
    return true;
  });
}

// The density filter's radius at a point: fixed, or (improved) grown with range so that
// "isolated" means the same number of scan pixels at every range (`columns` per revolution).
inline float densityRadius(const DensityConfig& config, const Eigen::Vector3f& p, int columns) {
  if (!config.rangeAdaptive) return static_cast<float>(config.radius);
  const double spacing = 2.0 * M_PI / columns;
  return static_cast<float>(std::max(config.radius, config.rangeFactor * p.norm() * spacing));
}

}  // namespace trellis::segmenter
