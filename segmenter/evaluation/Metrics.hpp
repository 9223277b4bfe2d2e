#pragma once
// Binary "structure vs not" scoring (ARCHITECTURE.md, "Evaluation"): confusion over points with a return, the figures
// derived from it, and the breakdowns (by true class, by range band) the report is built from.
// A figure whose denominator is zero is std::nullopt, never NaN: callers count and report it.
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "trellis/core/Types.hpp"

namespace trellis::eval {

struct Confusion {
  std::uint64_t tp = 0;
  std::uint64_t fp = 0;
  std::uint64_t tn = 0;
  std::uint64_t fn = 0;

  std::uint64_t total() const { return tp + fp + tn + fn; }
  std::uint64_t truePositives() const { return tp + fn; }  // points whose truth is positive
  Confusion& operator+=(const Confusion& o) {
    tp += o.tp;
    fp += o.fp;
    tn += o.tn;
    fn += o.fn;
    return *this;
  }
};

// nullopt = undefined (0/0).
using Figure = std::optional<double>;

struct BinaryMetrics {
  Figure precision;  // TP / (TP + FP)
  Figure recall;     // TP / (TP + FN)
  // 2PR / (P + R) computed as 2TP / (2TP + FP + FN): the same value wherever P and R are defined,
  // and 0 (not undefined) for a cloud with structure where nothing was predicted, so that such a
  // miss pulls the macro F1 down instead of dropping out of it. Undefined when TP + FP + FN = 0.
  Figure f1;
  Figure iou;        // TP / (TP + FP + FN)
  Figure accuracy;   // (TP + TN) / all
};

BinaryMetrics metricsFrom(const Confusion& c);

// Which true classes count as positive. The paper's evaluation scenes use {structure}; its training
// scenes also label the parallelepipeds positive (ARCHITECTURE.md, "Labels").
class PositiveClasses {
 public:
  PositiveClasses() { positive_[static_cast<int>(SemanticClass::kStructure)] = true; }
  // "structure,parallelepiped" or ids "2,3" (mixed is fine); throws trellis::Error on a bad entry.
  static PositiveClasses parse(const std::string& list);
  // As a dataset.yaml lists them (io/DatasetFolder.hpp, which checked each entry).
  static PositiveClasses of(const std::vector<SemanticClass>& classes);

  bool contains(std::uint32_t classId) const {
    return classId < kClassCount && positive_[classId];
  }
  std::vector<std::string> names() const;

 private:
  std::array<bool, kClassCount> positive_{};
};

// Per-point outcome; kNoReturn pixels (non-finite xyz) take no part in any figure.
enum class Outcome : std::uint8_t { kNoReturn, kTruePositive, kFalsePositive, kTrueNegative, kFalseNegative };

// truthClasses are SemanticClass ids; predictedStructure is non-zero where the segmenter said
// structure. Throws trellis::Error if the sizes differ or a truth id is not a Trellis class.
std::vector<Outcome> classifyPoints(const std::vector<Eigen::Vector3f>& points,
                                    const std::vector<std::uint32_t>& truthClasses,
                                    const std::vector<std::uint32_t>& predictedStructure,
                                    const PositiveClasses& positive);

// How the points of one true class were predicted (a row of the confusion matrix by class).
struct ClassOutcome {
  std::uint64_t predictedStructure = 0;
  std::uint64_t predictedNot = 0;
  std::uint64_t total() const { return predictedStructure + predictedNot; }
};
using ClassMatrix = std::array<ClassOutcome, kClassCount>;

// Range bands [k·width, (k+1)·width) m from the sensor origin (norm of xyz).
std::size_t rangeBandOf(const Eigen::Vector3f& point, double bandWidth);

struct CloudScore {
  std::string name;  // basename without .pcd
  std::uint64_t pixels = 0;       // all points in the file, returns or not
  std::uint64_t withReturn = 0;   // finite xyz
  Confusion confusion;
  ClassMatrix byClass{};
  std::vector<Confusion> bands;   // index = range band; trailing bands may be absent
  BinaryMetrics metrics() const { return metricsFrom(confusion); }
};

CloudScore scoreCloud(std::string name, const std::vector<Eigen::Vector3f>& points,
                      const std::vector<std::uint32_t>& truthClasses,
                      const std::vector<Outcome>& outcomes, double bandWidth);

// Mean over the clouds where the figure is defined, with the count of the others.
struct MacroFigure {
  Figure mean;
  std::size_t defined = 0;
  std::size_t undefined = 0;
};
struct MacroMetrics {
  MacroFigure precision, recall, f1, iou, accuracy;
};
MacroMetrics macroAverage(const std::vector<CloudScore>& clouds);

// Everything summed over the dataset (micro, SemanticKITTI style).
struct DatasetTotals {
  std::uint64_t pixels = 0;
  std::uint64_t withReturn = 0;
  Confusion confusion;
  ClassMatrix byClass{};
  std::vector<Confusion> bands;
};
DatasetTotals sumOver(const std::vector<CloudScore>& clouds);

}  // namespace trellis::eval
