#include "trellis/segmenter/evaluation/Metrics.hpp"

#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>

#include "trellis/core/Error.hpp"

namespace trellis::eval {

namespace {

Figure ratio(std::uint64_t numerator, std::uint64_t denominator) {
  if (denominator == 0) return std::nullopt;
  return static_cast<double>(numerator) / static_cast<double>(denominator);
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  const auto last = s.find_last_not_of(" \t");
  return s.substr(first, last - first + 1);
}

}  // namespace

BinaryMetrics metricsFrom(const Confusion& c) {
  BinaryMetrics m;
  m.precision = ratio(c.tp, c.tp + c.fp);
  m.recall = ratio(c.tp, c.tp + c.fn);
  m.f1 = ratio(2 * c.tp, 2 * c.tp + c.fp + c.fn);
  m.iou = ratio(c.tp, c.tp + c.fp + c.fn);
  m.accuracy = ratio(c.tp + c.tn, c.total());
  return m;
}

PositiveClasses PositiveClasses::parse(const std::string& list) {
  PositiveClasses result;
  result.positive_.fill(false);
  std::stringstream stream(list);
  std::string item;
  bool any = false;
  while (std::getline(stream, item, ',')) {
    item = trimmed(item);
    if (item.empty()) continue;
    SemanticClass parsed{};
    if (parseClassName(item.c_str(), parsed)) {
      result.positive_[static_cast<std::size_t>(parsed)] = true;
      any = true;
      continue;
    }
    char* end = nullptr;
    errno = 0;
    const long id = std::strtol(item.c_str(), &end, 10);
    if (errno != 0 || end == item.c_str() || *end != '\0' || id < 0 || id >= kClassCount) {
      throw Error("positive classes: '" + item +
                  "' is neither a class name (none, ground, structure, parallelepiped, tree, "
                  "robot, other) nor an id 0-6");
    }
    result.positive_[static_cast<std::size_t>(id)] = true;
    any = true;
  }
  if (!any) throw Error("positive classes: the list '" + list + "' names no class");
  if (result.positive_[0]) {
    throw Error("positive classes: 'none' (0) cannot be positive: it marks unlabelled points");
  }
  return result;
}

PositiveClasses PositiveClasses::of(const std::vector<SemanticClass>& classes) {
  PositiveClasses result;
  result.positive_.fill(false);
  for (const SemanticClass c : classes)
    if (c != SemanticClass::kNone && static_cast<int>(c) < kClassCount) result.positive_[static_cast<std::size_t>(c)] = true;
  return result;
}

std::vector<std::string> PositiveClasses::names() const {
  std::vector<std::string> out;
  for (int i = 0; i < kClassCount; ++i) {
    if (positive_[static_cast<std::size_t>(i)]) out.emplace_back(className(static_cast<SemanticClass>(i)));
  }
  return out;
}

std::vector<Outcome> classifyPoints(const std::vector<Eigen::Vector3f>& points,
                                    const std::vector<std::uint32_t>& truthClasses,
                                    const std::vector<std::uint32_t>& predictedStructure,
                                    const PositiveClasses& positive) {
  if (truthClasses.size() != points.size() || predictedStructure.size() != points.size()) {
    throw Error("point count mismatch: " + std::to_string(points.size()) + " points, " +
                std::to_string(truthClasses.size()) + " truth labels, " +
                std::to_string(predictedStructure.size()) + " predicted labels");
  }
  std::vector<Outcome> outcomes(points.size(), Outcome::kNoReturn);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (!points[i].allFinite()) continue;
    const std::uint32_t truth = truthClasses[i];
    if (truth >= static_cast<std::uint32_t>(kClassCount)) {
      throw Error("point " + std::to_string(i) + " has truth label " + std::to_string(truth) +
                  ", which is not a Trellis class id (0-6)");
    }
    const bool isPositive = positive.contains(truth);
    const bool saidPositive = predictedStructure[i] != 0;
    if (isPositive) {
      outcomes[i] = saidPositive ? Outcome::kTruePositive : Outcome::kFalseNegative;
    } else {
      outcomes[i] = saidPositive ? Outcome::kFalsePositive : Outcome::kTrueNegative;
    }
  }
  return outcomes;
}

std::size_t rangeBandOf(const Eigen::Vector3f& point, double bandWidth) {
  const double range = static_cast<double>(point.norm());
  return static_cast<std::size_t>(std::floor(range / bandWidth));
}

CloudScore scoreCloud(std::string name, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::uint32_t>& truthClasses,
                      const std::vector<Outcome>& outcomes, double bandWidth) {
  if (!(bandWidth > 0.0)) throw Error("range band width must be positive");
  if (outcomes.size() != points.size() || truthClasses.size() != points.size()) {
    throw Error("point count mismatch while scoring " + name);
  }
  CloudScore score;
  score.name = std::move(name);
  score.pixels = points.size();
  for (std::size_t i = 0; i < points.size(); ++i) {
    const Outcome o = outcomes[i];
    if (o == Outcome::kNoReturn) continue;
    ++score.withReturn;
    const std::size_t band = rangeBandOf(points[i], bandWidth);
    if (band >= score.bands.size()) score.bands.resize(band + 1);
    Confusion& inBand = score.bands[band];
    ClassOutcome& row = score.byClass[truthClasses[i]];
    switch (o) {
      case Outcome::kTruePositive:
        ++score.confusion.tp, ++inBand.tp, ++row.predictedStructure;
        break;
      case Outcome::kFalsePositive:
        ++score.confusion.fp, ++inBand.fp, ++row.predictedStructure;
        break;
      case Outcome::kTrueNegative:
        ++score.confusion.tn, ++inBand.tn, ++row.predictedNot;
        break;
      case Outcome::kFalseNegative:
        ++score.confusion.fn, ++inBand.fn, ++row.predictedNot;
        break;
      case Outcome::kNoReturn:
        break;
    }
  }
  return score;
}

namespace {

void accumulate(MacroFigure& figure, const Figure& value, double& sum) {
  if (value) {
    sum += *value;
    ++figure.defined;
  } else {
    ++figure.undefined;
  }
}

void finishMean(MacroFigure& figure, double sum) {
  if (figure.defined > 0) figure.mean = sum / static_cast<double>(figure.defined);
}

}  // namespace

MacroMetrics macroAverage(const std::vector<CloudScore>& clouds) {
  MacroMetrics macro;
  double p = 0, r = 0, f = 0, j = 0, a = 0;
  for (const CloudScore& cloud : clouds) {
    const BinaryMetrics m = cloud.metrics();
    accumulate(macro.precision, m.precision, p);
    accumulate(macro.recall, m.recall, r);
    accumulate(macro.f1, m.f1, f);
    accumulate(macro.iou, m.iou, j);
    accumulate(macro.accuracy, m.accuracy, a);
  }
  finishMean(macro.precision, p);
  finishMean(macro.recall, r);
  finishMean(macro.f1, f);
  finishMean(macro.iou, j);
  finishMean(macro.accuracy, a);
  return macro;
}

DatasetTotals sumOver(const std::vector<CloudScore>& clouds) {
  DatasetTotals totals;
  for (const CloudScore& cloud : clouds) {
    totals.pixels += cloud.pixels;
    totals.withReturn += cloud.withReturn;
    totals.confusion += cloud.confusion;
    for (std::size_t c = 0; c < totals.byClass.size(); ++c) {
      totals.byClass[c].predictedStructure += cloud.byClass[c].predictedStructure;
      totals.byClass[c].predictedNot += cloud.byClass[c].predictedNot;
    }
    if (cloud.bands.size() > totals.bands.size()) totals.bands.resize(cloud.bands.size());
    for (std::size_t b = 0; b < cloud.bands.size(); ++b) totals.bands[b] += cloud.bands[b];
  }
  return totals;
}

}  // namespace trellis::eval
