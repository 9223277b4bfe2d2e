#pragma once
// Measurement statistics of organized scans, the same for a real sensor's frames and a
// simulation's, so that the two can be set side by side (`trellis realism`). Each statistic
// pools every scan of a set; definitions (windows, thresholds) are in RealismOptions.
#include <cstddef>
#include <string>
#include <vector>

#include "trellis/realism/ScanImage.hpp"

namespace trellis {

struct RealismOptions {
  int rowBands = 8;  // return fraction per band of rows, top band first
  // Range bands (m): band k holds [edges[k], edges[k+1]); the last is open.
  std::vector<double> rangeEdgesM = {0.0, 2.0, 5.0, 10.0, 20.0, 40.0};
  // Plane patches: 3 x 3 pixels, every 3rd row and column, all returns, no neighbour-to-neighbour
  // range step above this fraction of the range (an edge, not a surface), incidence cosine at
  // least minCosIncidence (noise along the ray is seen as cos * noise on the plane's normal).
  double patchMaxStepFraction = 0.05;
  double minCosIncidence = 0.3;
  // Depth edges along a row: two pixels on each side agreeing within plateauTolerance(r), the
  // two sides apart by more than max(edgeMinJumpM, edgeMinJumpFraction * near).
  double edgeMinJumpM = 1.0;
  double edgeMinJumpFraction = 0.2;
  double plateauToleranceM = 0.05;
  double plateauToleranceFraction = 0.02;
  double nearRangeM = 2.0;  // "near-field" returns: range below this
  int histogramBins = 32;   // reflectivity 0..255 and near-IR 0..nearIrMax in this many bins
};

// part / whole, 0 for an empty whole.
inline double shareOf(std::size_t part, std::size_t whole) {
  return whole ? static_cast<double>(part) / static_cast<double>(whole) : 0.0;
}

struct Quantiles {
  double p10 = 0, p50 = 0, p90 = 0;
  std::size_t count = 0;
};

struct RealismStats {
  std::size_t scans = 0;
  std::size_t pixels = 0;
  std::size_t returns = 0;
  double returnFraction() const { return shareOf(returns, pixels); }

  std::vector<double> returnFractionByRowBand;
  std::vector<double> returnShareByRangeBand;  // of all returns, the share in each range band
  // Range noise sigma (mm) estimated from plane-fit residuals, median over patches, per range
  // band; NaN where no patch qualified.
  std::vector<double> planeNoiseMmByRangeBand;
  std::vector<std::size_t> planePatchesByRangeBand;

  std::size_t edges = 0;        // depth edges found
  std::size_t mixedEdges = 0;   // ...with a pixel between the near and the far surface (veil)
  std::size_t droppedEdges = 0; // ...with a pixel at the edge missing (no return)
  double mixedPixelRate() const { return shareOf(mixedEdges, edges); }
  double droppedEdgeRate() const { return shareOf(droppedEdges, edges); }

  double minRangeM = 0;          // smallest range reported (0 when no return)
  double nearFraction = 0;       // share of returns closer than options.nearRangeM

  // Range quantisation: the greatest common divisor of all ranges in mm (8 = low-bandwidth
  // profile), and the share of ranges that are a multiple of 8 mm.
  long long rangeStepMm = 0;
  double fractionMultipleOf8Mm = 0;

  bool hasReflectivity = false;
  bool hasNearIr = false;
  std::vector<Quantiles> reflectivityByRangeBand;
  std::vector<Quantiles> nearIrByRangeBand;
  // Normalised histograms per range band (each sums to 1 or is all 0); near-IR bins span 0..nearIrMax.
  std::vector<std::vector<double>> reflectivityHistogram;
  std::vector<std::vector<double>> nearIrHistogram;
  double nearIrMax = 0;
};

// Statistics of a set of scans (at least one). Throws trellis::Error for an empty set or bad options.
RealismStats realismStats(const std::vector<ScanImage>& scans, const RealismOptions& options = {});

// "0-2 m", "40+ m": names of the range bands, for tables and plots.
std::vector<std::string> rangeBandNames(const RealismOptions& options);

// Plain-text (Markdown) table of several named sets side by side; one row per statistic.
std::string formatRealismTable(const std::vector<std::string>& names, const std::vector<RealismStats>& stats,
                               const RealismOptions& options = {});

}  // namespace trellis
