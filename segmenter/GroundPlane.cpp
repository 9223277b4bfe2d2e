#include "trellis/segmenter/GroundPlane.hpp"

#include <algorithm>
#include <array>
#include <cmath>

#include <pcl/common/eigen.h>

namespace trellis::segmenter {

namespace {

// splitmix64: a tiny counter-style generator; quality is ample for picking samples.
struct SampleRng {
  std::uint64_t state;
  std::uint64_t next() {
    std::uint64_t z = (state += 0x9E3779B97F4A7C15ull);
    z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
    z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
    return z ^ (z >> 31);
  }
  int below(int n) { return static_cast<int>(next() % static_cast<std::uint64_t>(n)); }
};

struct Score {
  int inliers = 0;
  double value = -1e300;  // what hypotheses are ranked by
};

}  // namespace

Eigen::Vector4f refinePlane(const std::vector<Eigen::Vector3f>& points, const std::vector<int>& indices) {
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (int i : indices) mean += points[static_cast<std::size_t>(i)].cast<double>();
  mean /= static_cast<double>(indices.size());
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (int i : indices) {
    const Eigen::Vector3d d = points[static_cast<std::size_t>(i)].cast<double>() - mean;
    cov.noalias() += d * d.transpose();
  }
  double eigenvalue = 0;
  Eigen::Vector3d normal;
  pcl::eigen33(cov, eigenvalue, normal);
  normal.normalize();
  return {static_cast<float>(normal.x()), static_cast<float>(normal.y()),
          static_cast<float>(normal.z()), static_cast<float>(-normal.dot(mean))};
}

float nearGroundBand(const std::vector<Eigen::Vector3f>& points, const Eigen::Vector4f& plane,
                     const CoarseConfig& config) {
  const float wide = static_cast<float>(config.distance);
  if (!config.adaptiveBand) return wide;
  std::vector<float> residuals;
  residuals.reserve(points.size());
  for (const auto& p : points) {
    const float s = std::fabs(plane.head<3>().dot(p) + plane[3]);
    if (s <= wide) residuals.push_back(s);  // NaN (no return) fails the test
  }
  if (residuals.size() < 10) return wide;
  // |residual| median is the MAD of a zero-centred ground; 1.4826 x MAD estimates sigma robustly
  // even with bar feet and clutter inside the wide band (a high quantile would count them).
  const auto mid = residuals.begin() + static_cast<std::ptrdiff_t>(residuals.size() / 2);
  std::nth_element(residuals.begin(), mid, residuals.end());
  const double sigma = 1.4826 * *mid;
  return static_cast<float>(std::clamp(config.bandSigmas * sigma, config.minBand, config.distance));
}

PlaneFit fitGroundPlane(const std::vector<Eigen::Vector3f>& points, const CoarseConfig& config,
                        double pixelSolidAngle, std::uint64_t seed) {
  PlaneFit fit;
  const int n = static_cast<int>(points.size());
  if (n < 3) return fit;
  // The points hypotheses are scored on: all, or (improved) a fixed random subset, since an area
  // sum over a few thousand voxels already ranks the ground against a beam layer by a wide margin.
  std::vector<int> scored;
  const bool improvedScore = config.areaWeighted || config.oneSidedScore;
  if (improvedScore && config.scoreSamples > 0 && n > config.scoreSamples) {
    SampleRng pick{seed ^ 0x5EED5EEDull};
    scored.resize(static_cast<std::size_t>(config.scoreSamples));
    for (int& i : scored) i = pick.below(n);
  } else {
    scored.resize(points.size());
    for (std::size_t i = 0; i < points.size(); ++i) scored[i] = static_cast<int>(i);
  }
  // Structure of arrays so the inlier count vectorises.
  const std::size_t m = scored.size();
  std::vector<float> xs(m), ys(m), zs(m), area(m, 1.0f);
  const float leafArea = static_cast<float>(config.voxelLeaf * config.voxelLeaf);
  for (std::size_t k = 0; k < m; ++k) {
    const Eigen::Vector3f& p = points[static_cast<std::size_t>(scored[k])];
    xs[k] = p.x();
    ys[k] = p.y();
    zs[k] = p.z();
    if (config.areaWeighted) area[k] = std::max(leafArea, static_cast<float>(p.squaredNorm() * pixelSolidAngle));
  }
  const float band = scoreBand(config);
  SampleRng rng{seed};
  const double logProbability = std::log(1.0 - 0.99);  // PCL's default confidence
  double needed = static_cast<double>(config.iterations);
  int skipped = 0;
  const int maxSkip = 10 * config.iterations;
  Score best;
  Eigen::Vector4f bestPlane = Eigen::Vector4f::Zero();
  int iteration = 0;
  const auto going = [&] { return iteration < needed && iteration < config.iterations && skipped < maxSkip; };
  // Hypotheses are drawn kBatch at a time and scored in one pass over the points: the samples do
  // not depend on the scores, each hypothesis's sums still add up point by point in order (the
  // same floats), and a pass over the points per hypothesis was bound by the latency of its three
  // sums. The loop's bookkeeping (skips, stop, best) is then replayed hypothesis by hypothesis as
  // before, so a hypothesis drawn beyond the stop is never counted.
  constexpr int kBatch = 8;
  struct Drawn {
    float nx, ny, nz, d;
    int skipsBefore;  // degenerate samples drawn before it
  };
  std::array<Drawn, kBatch> drawn;
  while (going()) {
    int count = 0, skips = 0, ahead = skipped;
    while (count < kBatch && ahead < maxSkip && iteration + count < config.iterations) {
      const int a = rng.below(n), b = rng.below(n), c = rng.below(n);
      const Eigen::Vector3f ab = points[static_cast<std::size_t>(b)] - points[static_cast<std::size_t>(a)];
      const Eigen::Vector3f ac = points[static_cast<std::size_t>(c)] - points[static_cast<std::size_t>(a)];
      Eigen::Vector3f normal = ab.cross(ac);
      const float norm = normal.norm();
      if (a == b || a == c || b == c || !(norm > 1e-6f)) {
        ++skips;
        ++ahead;
        continue;
      }
      normal /= norm;
      drawn[static_cast<std::size_t>(count++)] = {normal.x(), normal.y(), normal.z(),
                                                  -normal.dot(points[static_cast<std::size_t>(a)]), skips};
      skips = 0;
    }
    std::array<float, kBatch> nx{}, ny{}, nz{}, dd{}, in{}, above{}, below{};
    std::array<int, kBatch> inliers{};
    for (int h = 0; h < count; ++h) {
      nx[static_cast<std::size_t>(h)] = drawn[static_cast<std::size_t>(h)].nx;
      ny[static_cast<std::size_t>(h)] = drawn[static_cast<std::size_t>(h)].ny;
      nz[static_cast<std::size_t>(h)] = drawn[static_cast<std::size_t>(h)].nz;
      dd[static_cast<std::size_t>(h)] = drawn[static_cast<std::size_t>(h)].d;
    }
    if (count > 0) {
      if (!config.areaWeighted && !config.oneSidedScore) {  // the paper: count inliers
        for (std::size_t i = 0; i < m; ++i)
          for (std::size_t h = 0; h < kBatch; ++h)
            inliers[h] += std::fabs(nx[h] * xs[i] + ny[h] * ys[i] + nz[h] * zs[i] + dd[h]) <= band;
      } else {
        // Float sums, branch-free; areas are ~1e-3..1 m^2, ~1e5 of them.
        for (std::size_t i = 0; i < m; ++i) {
          const float x = xs[i], y = ys[i], z = zs[i], w = area[i];
          for (std::size_t h = 0; h < kBatch; ++h) {
            const float s = nx[h] * x + ny[h] * y + nz[h] * z + dd[h];
            const bool isIn = std::fabs(s) <= band;
            inliers[h] += isIn;
            in[h] += isIn ? w : 0.0f;
            above[h] += s > band ? w : 0.0f;
            below[h] += s < -band ? w : 0.0f;
          }
        }
      }
    }
    // The loop as it was, one draw at a time.
    bool stop = false;
    for (int h = 0; h < count && !stop; ++h) {
      const auto k = static_cast<std::size_t>(h);
      for (int s = 0; s < drawn[k].skipsBefore && !stop; ++s) {
        if (!going()) stop = true;
        else ++skipped;
      }
      if (stop || !going()) break;
      double score = inliers[k];
      // One-sided: the ground has (almost) the whole scene on one side; a layer of beams has the
      // ground under it, so its minority side is large and its score collapses.
      if (config.areaWeighted || config.oneSidedScore)
        score = static_cast<double>(in[k]) - (config.oneSidedScore ? std::min(above[k], below[k]) : 0.0f);
      ++iteration;
      if (score > best.value) {
        best.value = score;
        best.inliers = inliers[k];
        bestPlane = {drawn[k].nx, drawn[k].ny, drawn[k].nz, drawn[k].d};
        const double w = static_cast<double>(inliers[k]) / static_cast<double>(m);
        const double pNoOutliers = std::clamp(1.0 - w * w * w, 1e-12, 1.0 - 1e-12);
        needed = logProbability / std::log(pNoOutliers);
      }
    }
    for (int s = 0; s < skips && going(); ++s) ++skipped;  // degenerate draws after the last one
  }
  if (best.value == -1e300) return fit;
  fit.found = true;
  fit.iterations = iteration;
  fit.plane = bestPlane;
  if (config.optimizeCoefficients) {
    std::vector<int> inlierIndices;
    inlierIndices.reserve(static_cast<std::size_t>(best.inliers));
    for (std::size_t i = 0; i < points.size(); ++i)
      if (std::fabs(bestPlane.head<3>().dot(points[i]) + bestPlane[3]) <= band)
        inlierIndices.push_back(static_cast<int>(i));
    if (inlierIndices.size() >= 3) fit.plane = refinePlane(points, inlierIndices);
  }
  // Orient: most points above (positive side).
  int positive = 0;
  for (const auto& p : points) positive += fit.plane.head<3>().dot(p) + fit.plane[3] > 0;
  if (positive * 2 < n) fit.plane = -fit.plane;
  fit.inliers = 0;
  for (const auto& p : points) fit.inliers += std::fabs(fit.plane.head<3>().dot(p) + fit.plane[3]) <= band;
  return fit;
}

}  // namespace trellis::segmenter
