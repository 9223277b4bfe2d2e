#pragma once
// Synthetic clouds the segmenter tests build for themselves: an analytic OS1-like scan of a ground
// plane with a few vertical bars (organized 128 x 512), plus small dense helpers.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include <Eigen/Core>

#include "trellis/core/LabelledCloud.hpp"

namespace trellis::test {

struct Box {
  Eigen::Vector3f lo, hi;
  std::uint32_t label = 2;  // structure
};

// Ray from the origin against an axis-aligned box (slab test); +inf when missed.
inline float hitBox(const Eigen::Vector3f& d, const Box& b) {
  float t0 = 0, t1 = std::numeric_limits<float>::infinity();
  for (int a = 0; a < 3; ++a) {
    if (std::fabs(d[a]) < 1e-9f) {
      if (0 < b.lo[a] || 0 > b.hi[a]) return std::numeric_limits<float>::infinity();
      continue;
    }
    float ta = b.lo[a] / d[a], tb = b.hi[a] / d[a];
    if (ta > tb) std::swap(ta, tb);
    t0 = std::max(t0, ta);
    t1 = std::min(t1, tb);
  }
  return t0 <= t1 && t0 > 0 ? t0 : std::numeric_limits<float>::infinity();
}

struct Ball {
  Eigen::Vector3f centre;
  float radius;
};

// Ray from the origin against a sphere; +inf when missed.
inline float hitBall(const Eigen::Vector3f& d, const Ball& b) {
  const float along = d.dot(b.centre);
  const float miss2 = b.centre.squaredNorm() - along * along;
  if (miss2 > b.radius * b.radius) return std::numeric_limits<float>::infinity();
  const float t = along - std::sqrt(b.radius * b.radius - miss2);
  return t > 0 ? t : std::numeric_limits<float>::infinity();
}

// An analytic OS1-like scan (128 x 512, +-22.5 deg, 30 m, 8 mm range noise) from the origin of
// a ground plane at z = -groundDepth with boxes (class 2, structure) and balls (class 4, tree
// crowns) on it. Labels: 1 ground, 2 structure, 4 tree, 0 no return.
inline LabelledCloud scanScene(const std::vector<Box>& boxes, const std::vector<Ball>& balls,
                               float groundDepth, unsigned seed) {
  const std::uint32_t rows = 128, cols = 512;
  const float ground = -groundDepth;
  std::mt19937 rng(seed);
  std::normal_distribution<float> noise(0.0f, 0.008f);
  LabelledCloud cloud;
  cloud.width = cols;
  cloud.height = rows;
  cloud.labels = LabelConvention::kTrellis;
  cloud.points.assign(rows * cols, Eigen::Vector3f::Constant(std::numeric_limits<float>::quiet_NaN()));
  cloud.classes.assign(rows * cols, 0);
  cloud.instances.assign(rows * cols, 0);
  for (std::uint32_t r = 0; r < rows; ++r) {
    const float elevation = static_cast<float>((22.5 - 45.0 * r / (rows - 1)) * M_PI / 180.0);
    for (std::uint32_t c = 0; c < cols; ++c) {
      const float azimuth = static_cast<float>(2.0 * M_PI * (1.0 - static_cast<double>(c) / cols));
      const Eigen::Vector3f d(std::cos(azimuth) * std::cos(elevation),
                              std::sin(azimuth) * std::cos(elevation), std::sin(elevation));
      float t = d.z() < 0 ? ground / d.z() : std::numeric_limits<float>::infinity();
      std::uint32_t label = 1;
      for (const Box& b : boxes) {
        const float tb = hitBox(d, b);
        if (tb < t) {
          t = tb;
          label = b.label;
        }
      }
      for (const Ball& b : balls) {
        const float tb = hitBall(d, b);
        if (tb < t) {
          t = tb;
          label = 4;
        }
      }
      if (!(t < 30.0f)) continue;
      const std::size_t i = r * cols + c;
      cloud.points[i] = d * (t + noise(rng));
      cloud.classes[i] = label;
    }
  }
  return cloud;
}

// Six vertical 0.2 m posts 4 m tall standing on the ground at z = ground, each with a 1 m arm at
// 3 m (a lattice is members joined at nodes: a lone post is not one), and a beam across two.
inline std::vector<Box> barsAndBeam(float ground) {
  std::vector<Box> bars;
  for (const auto& xy : std::vector<Eigen::Vector2f>{{2.0f, 0.5f}, {-2.0f, 1.5f}, {0.5f, -3.0f},
                                                     {3.0f, 3.0f}, {-4.0f, -4.0f}, {6.0f, -1.0f}}) {
    bars.push_back({{xy.x() - 0.1f, xy.y() - 0.1f, ground}, {xy.x() + 0.1f, xy.y() + 0.1f, ground + 4.0f}});
    // The arm runs across the line of sight (along y for posts off along x), so it is seen.
    if (std::fabs(xy.x()) > std::fabs(xy.y()))
      bars.push_back({{xy.x() - 0.1f, xy.y() + 0.1f, ground + 3.0f}, {xy.x() + 0.1f, xy.y() + 1.1f, ground + 3.2f}});
    else
      bars.push_back({{xy.x() + 0.1f, xy.y() - 0.1f, ground + 3.0f}, {xy.x() + 1.1f, xy.y() + 0.1f, ground + 3.2f}});
  }
  bars.push_back({{-2.0f, 1.4f, ground + 2.0f}, {2.0f, 1.6f, ground + 2.2f}});  // the beam
  return bars;
}

// Ground at z = -groundDepth with barsAndBeam on it.
inline LabelledCloud scanBarsOnGround(float groundDepth = 1.8f, unsigned seed = 1) {
  return scanScene(barsAndBeam(-groundDepth), {}, groundDepth, seed);
}

// scanBarsOnGround plus two tree crowns (balls of 1.5 and 2 m radius, 8 and 12 m away, clear of
// the ground) and a 0.15 m bar lying on the ground from the foot of a post (a bottom chord).
inline LabelledCloud scanBarsAndCrowns(unsigned seed = 1) {
  const float depth = 1.8f, ground = -depth;
  std::vector<Box> bars = barsAndBeam(ground);
  bars.push_back({{-2.6f, -3.075f, ground}, {0.4f, -2.925f, ground + 0.15f}});  // lying on the ground
  const std::vector<Ball> crowns = {{{-6.0f, 5.0f, ground + 4.5f}, 1.5f}, {{9.0f, -8.0f, ground + 5.0f}, 2.0f}};
  return scanScene(bars, crowns, depth, seed);
}

// A dense (height 1) cloud from a list of points, labelled 0.
inline LabelledCloud denseCloud(const std::vector<Eigen::Vector3f>& points) {
  LabelledCloud cloud;
  cloud.width = static_cast<std::uint32_t>(points.size());
  cloud.height = 1;
  cloud.points = points;
  return cloud;
}

// F1 of predictions (1 = structure) against classes (2 = structure) over returns.
inline double structureF1(const LabelledCloud& cloud, const std::vector<std::uint8_t>& predicted) {
  double tp = 0, fp = 0, fn = 0;
  for (std::size_t i = 0; i < cloud.points.size(); ++i) {
    if (!cloud.hasReturn(i)) continue;
    const bool truth = cloud.classes[i] == 2, pred = predicted[i] == 1;
    tp += truth && pred;
    fp += !truth && pred;
    fn += truth && !pred;
  }
  return tp > 0 ? 2 * tp / (2 * tp + fp + fn) : 0.0;
}

}  // namespace trellis::test
