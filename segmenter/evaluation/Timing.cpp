#include "segmenter/evaluation/Timing.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <numeric>

#include "core/Error.hpp"

namespace trellis::eval {

namespace {

std::string stripped(std::string s) {
  while (!s.empty() && (s.back() == '\r' || s.back() == ' ' || s.back() == '\t')) s.pop_back();
  const auto first = s.find_first_not_of(" \t");
  return first == std::string::npos ? std::string() : s.substr(first);
}

std::string withoutPcdSuffix(std::string name) {
  const std::string suffix = ".pcd";
  if (name.size() > suffix.size() && name.compare(name.size() - suffix.size(), suffix.size(), suffix) == 0) {
    name.resize(name.size() - suffix.size());
  }
  return name;
}

}  // namespace

Timings readTimingsCsv(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open");
  Timings timings;
  std::string line;
  std::size_t lineNumber = 0;
  while (std::getline(in, line)) {
    ++lineNumber;
    line = stripped(line);
    if (line.empty()) continue;
    const auto c1 = line.find(',');
    const auto c2 = c1 == std::string::npos ? c1 : line.find(',', c1 + 1);
    const std::string where = path + ":" + std::to_string(lineNumber) + ": ";
    if (c2 == std::string::npos || line.find(',', c2 + 1) != std::string::npos) {
      throw Error(where + "expected 3 columns cloud,stage,ms, got '" + line + "'");
    }
    const std::string cloud = withoutPcdSuffix(stripped(line.substr(0, c1)));
    const std::string stage = stripped(line.substr(c1 + 1, c2 - c1 - 1));
    const std::string msText = stripped(line.substr(c2 + 1));
    if (lineNumber == 1 && cloud == "cloud" && stage == "stage") continue;  // header
    char* end = nullptr;
    const double ms = std::strtod(msText.c_str(), &end);
    if (msText.empty() || *end != '\0' || !std::isfinite(ms) || ms < 0) {
      throw Error(where + "'" + msText + "' is not a time in ms");
    }
    if (cloud.empty() || stage.empty()) throw Error(where + "empty cloud or stage name");
    if (stage != "total" &&
        std::find(timings.stages.begin(), timings.stages.end(), stage) == timings.stages.end()) {
      timings.stages.push_back(stage);  // a handful of stages: linear search is fine here
    }
    timings.byCloud[cloud][stage] += ms;
  }
  return timings;
}

std::optional<double> percentile(std::vector<double> values, double q) {
  if (values.empty()) return std::nullopt;
  std::sort(values.begin(), values.end());
  const double position = std::clamp(q, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

TimingStats timingStats(const std::vector<double>& values) {
  TimingStats stats;
  stats.count = values.size();
  if (values.empty()) return stats;
  stats.mean = std::accumulate(values.begin(), values.end(), 0.0) / static_cast<double>(values.size());
  stats.p50 = percentile(values, 0.50);
  stats.p90 = percentile(values, 0.90);
  stats.p99 = percentile(values, 0.99);
  stats.min = *std::min_element(values.begin(), values.end());
  stats.max = *std::max_element(values.begin(), values.end());
  return stats;
}

}  // namespace trellis::eval
