#pragma once
// Pictures of RealismStats for the report: each a line chart with one line per set (real,
// simulated, ...), as PNG bytes. Nothing is written here; the CLI saves the bytes.
#include <cstdint>
#include <string>
#include <vector>

#include "trellis/realism/RealismStats.hpp"

namespace trellis {

struct RealismPlot {
  std::string name;  // file stem, e.g. "range-noise"
  std::vector<std::uint8_t> png;
};

// Return fraction per row band, range-noise sigma per range band, share of returns per range
// band, and the reflectivity and near-IR histograms (one panel per range band).
std::vector<RealismPlot> realismPlots(const std::vector<std::string>& names, const std::vector<RealismStats>& stats,
                                      const RealismOptions& options = {});

}  // namespace trellis
