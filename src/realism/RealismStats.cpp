#include "trellis/realism/RealismStats.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numeric>

#include <Eigen/Eigenvalues>

#include "trellis/core/Error.hpp"
#include "trellis/core/Percentile.hpp"

namespace trellis {

namespace {

std::size_t rangeBandOf(double rangeM, const std::vector<double>& edges) {
  const auto above = std::upper_bound(edges.begin(), edges.end(), rangeM);
  return static_cast<std::size_t>(std::max<std::ptrdiff_t>(0, above - edges.begin() - 1));
}

Quantiles quantilesOf(const std::vector<double>& values) {
  Quantiles q;
  q.count = values.size();
  if (values.empty()) return q;
  q.p10 = *percentile(values, 0.1);
  q.p50 = *percentile(values, 0.5);
  q.p90 = *percentile(values, 0.9);
  return q;
}

std::vector<double> histogramOf(const std::vector<double>& values, double maxValue, int bins) {
  std::vector<double> histogram(static_cast<std::size_t>(bins), 0.0);
  if (values.empty() || !(maxValue > 0)) return histogram;
  for (double v : values) {
    const int bin = std::clamp(static_cast<int>(v / maxValue * bins), 0, bins - 1);
    histogram[static_cast<std::size_t>(bin)] += shareOf(1, values.size());
  }
  return histogram;
}

// Range noise from one 3 x 3 patch centred on (row, column): the plane fit's residual along its
// normal, corrected for the 3 fitted parameters and projected back onto the ray. NaN when the
// patch is not a surface (a hole, an edge, a grazing view).
double patchRangeSigma(const ScanImage& scan, int row, int column, const RealismOptions& o) {
  Eigen::Vector3d points[9];
  int n = 0;
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const std::size_t i = scan.at(row + dr, column + dc);
      if (!scan.hasReturn(i)) return NAN;
      points[n++] = scan.xyz[i].cast<double>();
    }
  // A step between 4-neighbours larger than a fraction of the range is an edge.
  for (int dr = -1; dr <= 1; ++dr)
    for (int dc = -1; dc <= 1; ++dc) {
      const float r = scan.rangeM[scan.at(row + dr, column + dc)];
      if (dc < 1 && std::abs(scan.rangeM[scan.at(row + dr, column + dc + 1)] - r) > o.patchMaxStepFraction * r)
        return NAN;
      if (dr < 1 && std::abs(scan.rangeM[scan.at(row + dr + 1, column + dc)] - r) > o.patchMaxStepFraction * r)
        return NAN;
    }
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& p : points) mean += p;
  mean /= 9.0;
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  for (const auto& p : points) covariance += (p - mean) * (p - mean).transpose();
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(covariance);
  const Eigen::Vector3d normal = solver.eigenvectors().col(0);
  const Eigen::Vector3d ray = points[4].normalized();
  const double cosIncidence = std::abs(normal.dot(ray));
  if (cosIncidence < o.minCosIncidence) return NAN;
  // Sum of squared normal residuals = smallest eigenvalue; 9 points, 3 parameters of the plane.
  const double normalSigma = std::sqrt(std::max(0.0, solver.eigenvalues()(0)) / 6.0);
  return normalSigma / cosIncidence;
}

enum class EdgeKind { kNone, kClean, kMixed, kDropped };

// A depth edge between columns c and c + 1 of `row`: pixels c - 2, c - 1 agree (one surface),
// c + 2, c + 3 agree (another), the two surfaces far apart. The two pixels between are then on
// one side each (clean), one of them between the surfaces (mixed: the veil), or missing.
EdgeKind edgeAt(const ScanImage& scan, int row, int c, const RealismOptions& o) {
  auto range = [&](int column) { return scan.rangeM[scan.at(row, column)]; };
  auto tolerance = [&](double r) { return std::max(o.plateauToleranceM, o.plateauToleranceFraction * r); };
  const double a = range(c - 2), b = range(c - 1), d = range(c + 2), e = range(c + 3);
  if (a <= 0 || b <= 0 || d <= 0 || e <= 0) return EdgeKind::kNone;
  if (std::abs(a - b) > tolerance(b) || std::abs(d - e) > tolerance(d)) return EdgeKind::kNone;
  const double nearM = std::min(b, d), farM = std::max(b, d);
  if (farM - nearM < std::max(o.edgeMinJumpM, o.edgeMinJumpFraction * nearM)) return EdgeKind::kNone;
  const double inner[2] = {range(c), range(c + 1)};
  auto onLeft = [&](double r) { return r > 0 && std::abs(r - b) <= tolerance(b); };
  auto onRight = [&](double r) { return r > 0 && std::abs(r - d) <= tolerance(d); };
  // Both inner pixels on one side: the edge is elsewhere (found at another c).
  if ((onLeft(inner[0]) && onLeft(inner[1])) || (onRight(inner[0]) && onRight(inner[1]))) return EdgeKind::kNone;
  bool mixed = false, dropped = false;
  for (double r : inner) {
    if (r <= 0) dropped = true;
    else if (r > nearM + tolerance(nearM) && r < farM - tolerance(farM)) mixed = true;
  }
  if (mixed) return EdgeKind::kMixed;
  if (dropped) return EdgeKind::kDropped;
  return EdgeKind::kClean;
}

long long gcd(long long a, long long b) {
  while (b) {
    const long long t = a % b;
    a = b;
    b = t;
  }
  return a;
}

}  // namespace

RealismStats realismStats(const std::vector<ScanImage>& scans, const RealismOptions& o) {
  if (scans.empty()) throw Error("realism statistics need at least one scan");
  if (o.rowBands < 1 || o.rangeEdgesM.empty() || o.histogramBins < 1)
    throw Error("realism options need row bands, range edges and histogram bins");
  const std::size_t bands = o.rangeEdgesM.size();
  RealismStats s;
  s.scans = scans.size();
  std::vector<std::size_t> rowBandPixels(static_cast<std::size_t>(o.rowBands)), rowBandReturns(rowBandPixels);
  std::vector<std::size_t> rangeBandReturns(bands);
  std::vector<std::vector<double>> patchSigmas(bands), reflectivity(bands), nearIr(bands);
  std::vector<double> allNearIr;
  std::size_t near = 0, multipleOf8 = 0;
  double minRange = std::numeric_limits<double>::infinity();
  long long step = 0;
  s.hasReflectivity = s.hasNearIr = true;

  for (const ScanImage& scan : scans) {
    s.hasReflectivity = s.hasReflectivity && !scan.reflectivity.empty();
    s.hasNearIr = s.hasNearIr && !scan.nearIr.empty();
    for (int row = 0; row < scan.rows; ++row) {
      const auto band = static_cast<std::size_t>(row * o.rowBands / scan.rows);
      for (int column = 0; column < scan.columns; ++column) {
        const std::size_t i = scan.at(row, column);
        ++s.pixels;
        ++rowBandPixels[band];
        if (!scan.hasReturn(i)) continue;
        ++s.returns;
        ++rowBandReturns[band];
        const double r = scan.rangeM[i];
        const std::size_t rangeBand = rangeBandOf(r, o.rangeEdgesM);
        ++rangeBandReturns[rangeBand];
        minRange = std::min(minRange, r);
        if (r < o.nearRangeM) ++near;
        const long long mm = std::llround(r * 1000.0);
        step = gcd(step, mm);
        if (mm % 8 == 0) ++multipleOf8;
        if (!scan.reflectivity.empty()) reflectivity[rangeBand].push_back(scan.reflectivity[i]);
        if (!scan.nearIr.empty()) {
          nearIr[rangeBand].push_back(scan.nearIr[i]);
          allNearIr.push_back(scan.nearIr[i]);
        }
      }
    }
    for (int row = 1; row + 1 < scan.rows; row += 3)
      for (int column = 1; column + 1 < scan.columns; column += 3) {
        const double sigma = patchRangeSigma(scan, row, column, o);
        if (std::isfinite(sigma))
          patchSigmas[rangeBandOf(scan.rangeM[scan.at(row, column)], o.rangeEdgesM)].push_back(sigma * 1e3);
      }
    for (int row = 0; row < scan.rows; ++row)
      for (int c = 2; c + 3 < scan.columns; ++c) {
        const EdgeKind kind = edgeAt(scan, row, c, o);
        if (kind == EdgeKind::kNone) continue;
        ++s.edges;
        if (kind == EdgeKind::kMixed) ++s.mixedEdges;
        if (kind == EdgeKind::kDropped) ++s.droppedEdges;
        c += 2;  // one edge is seen from at most three neighbouring c
      }
  }

  for (std::size_t b = 0; b < rowBandPixels.size(); ++b)
    s.returnFractionByRowBand.push_back(shareOf(rowBandReturns[b], rowBandPixels[b]));
  if (!s.hasReflectivity) reflectivity.assign(bands, {});
  if (!s.hasNearIr) nearIr.assign(bands, {}), allNearIr.clear();
  s.nearIrMax = allNearIr.empty() ? 0.0 : std::max(1.0, *percentile(allNearIr, 0.99));
  for (std::size_t b = 0; b < bands; ++b) {
    s.returnShareByRangeBand.push_back(shareOf(rangeBandReturns[b], s.returns));
    s.planePatchesByRangeBand.push_back(patchSigmas[b].size());
    s.planeNoiseMmByRangeBand.push_back(patchSigmas[b].empty() ? NAN : median(patchSigmas[b]));
    s.reflectivityByRangeBand.push_back(quantilesOf(reflectivity[b]));
    s.nearIrByRangeBand.push_back(quantilesOf(nearIr[b]));
    s.reflectivityHistogram.push_back(histogramOf(reflectivity[b], 256.0, o.histogramBins));
    s.nearIrHistogram.push_back(histogramOf(nearIr[b], s.nearIrMax, o.histogramBins));
  }
  s.minRangeM = s.returns ? minRange : 0.0;
  s.nearFraction = shareOf(near, s.returns);
  s.rangeStepMm = step;
  s.fractionMultipleOf8Mm = shareOf(multipleOf8, s.returns);
  return s;
}

std::vector<std::string> rangeBandNames(const RealismOptions& o) {
  std::vector<std::string> names;
  for (std::size_t b = 0; b < o.rangeEdgesM.size(); ++b) {
    char text[48];
    if (b + 1 < o.rangeEdgesM.size())
      std::snprintf(text, sizeof text, "%g-%g m", o.rangeEdgesM[b], o.rangeEdgesM[b + 1]);
    else
      std::snprintf(text, sizeof text, "%g+ m", o.rangeEdgesM[b]);
    names.emplace_back(text);
  }
  return names;
}

namespace {

std::string number(double value, const char* format) {
  if (!std::isfinite(value)) return "n/a";
  char text[48];
  std::snprintf(text, sizeof text, format, value);
  return text;
}

}  // namespace

std::string formatRealismTable(const std::vector<std::string>& names, const std::vector<RealismStats>& stats,
                               const RealismOptions& o) {
  std::string table = "| statistic |";
  std::string rule = "|---|";
  for (const auto& name : names) table += " " + name + " |", rule += "---|";
  table += "\n" + rule + "\n";
  auto line = [&](const std::string& label, auto&& cell) {
    table += "| " + label + " |";
    for (const RealismStats& s : stats) table += " " + cell(s) + " |";
    table += "\n";
  };
  line("scans", [](const RealismStats& s) { return std::to_string(s.scans); });
  line("return fraction", [](const RealismStats& s) { return number(s.returnFraction(), "%.3f"); });
  for (int b = 0; b < o.rowBands; ++b)
    line("returns, row band " + std::to_string(b + 1) + "/" + std::to_string(o.rowBands), [&](const RealismStats& s) {
      return number(s.returnFractionByRowBand[static_cast<std::size_t>(b)], "%.3f");
    });
  const std::vector<std::string> bandNames = rangeBandNames(o);
  for (std::size_t b = 0; b < bandNames.size(); ++b)
    line("share of returns, " + bandNames[b], [&](const RealismStats& s) { return number(s.returnShareByRangeBand[b], "%.3f"); });
  for (std::size_t b = 0; b < bandNames.size(); ++b)
    line("range noise sigma (mm, plane fits), " + bandNames[b], [&](const RealismStats& s) {
      return number(s.planeNoiseMmByRangeBand[b], "%.1f") + " (" + std::to_string(s.planePatchesByRangeBand[b]) + ")";
    });
  line("depth edges (per scan)", [](const RealismStats& s) { return number(shareOf(s.edges, s.scans), "%.0f"); });
  line("mixed-pixel rate at edges", [](const RealismStats& s) { return number(s.mixedPixelRate(), "%.3f"); });
  line("missing-pixel rate at edges", [](const RealismStats& s) { return number(s.droppedEdgeRate(), "%.3f"); });
  line("min range (m)", [](const RealismStats& s) { return number(s.minRangeM, "%.3f"); });
  line("share of returns below " + number(o.nearRangeM, "%g") + " m",
       [](const RealismStats& s) { return number(s.nearFraction, "%.4f"); });
  line("range step (gcd, mm)", [](const RealismStats& s) { return std::to_string(s.rangeStepMm); });
  line("ranges on the 8 mm grid", [](const RealismStats& s) { return number(s.fractionMultipleOf8Mm, "%.3f"); });
  for (std::size_t b = 0; b < bandNames.size(); ++b)
    line("reflectivity p10/p50/p90, " + bandNames[b], [&](const RealismStats& s) {
      const Quantiles& q = s.reflectivityByRangeBand[b];
      return s.hasReflectivity && q.count ? number(q.p10, "%.0f") + "/" + number(q.p50, "%.0f") + "/" + number(q.p90, "%.0f")
                                          : std::string("n/a");
    });
  for (std::size_t b = 0; b < bandNames.size(); ++b)
    line("near-IR p10/p50/p90, " + bandNames[b], [&](const RealismStats& s) {
      const Quantiles& q = s.nearIrByRangeBand[b];
      return s.hasNearIr && q.count ? number(q.p10, "%.0f") + "/" + number(q.p50, "%.0f") + "/" + number(q.p90, "%.0f")
                                    : std::string("n/a");
    });
  return table;
}

}  // namespace trellis
