// The segmenter (segmenter/Segmenter.hpp) on clouds held as numpy arrays, and the evaluator
// (segmenter/evaluation/) on folders, as `trellis evaluate` runs it, or on clouds in memory. The
// figures come back as summary.json holds them (ResultFiles.hpp's summaryJson), so they are the
// CLI's numbers by construction.
#include <cstring>
#include <optional>

#include <pybind11/numpy.h>
#include <pybind11/stl.h>

#include "trellis/core/Error.hpp"
#include "trellis/python/Bindings.hpp"
#include "trellis/segmenter/Segmenter.hpp"
#include "trellis/segmenter/evaluation/Evaluation.hpp"
#include "trellis/segmenter/evaluation/EvaluationOutputs.hpp"
#include "trellis/segmenter/evaluation/ResultFiles.hpp"

namespace trellis::python {

namespace {

namespace py = pybind11;
namespace seg = trellis::segmenter;
using FloatArray = py::array_t<float, py::array::c_style | py::array::forcecast>;
using ClassArray = py::array_t<std::uint32_t, py::array::c_style | py::array::forcecast>;

// (rows, columns, 3) for an organized cloud, (points, 3) for a dense one.
LabelledCloud cloudOfPoints(const FloatArray& points, const std::optional<ScanGeometry>& scan) {
  if ((points.ndim() != 3 && points.ndim() != 2) || points.shape(points.ndim() - 1) != 3)
    throw Error("points must be an array of shape (rows, columns, 3) or (points, 3)");
  LabelledCloud cloud;
  cloud.height = points.ndim() == 3 ? static_cast<std::uint32_t>(points.shape(0)) : 1;
  cloud.width = static_cast<std::uint32_t>(points.ndim() == 3 ? points.shape(1) : points.shape(0));
  cloud.points.resize(static_cast<std::size_t>(cloud.width) * cloud.height);
  const float* data = points.data();
  for (std::size_t i = 0; i < cloud.points.size(); ++i) cloud.points[i] = {data[3 * i], data[3 * i + 1], data[3 * i + 2]};
  if (scan) cloud.scan = *scan;
  return cloud;
}

std::vector<std::uint32_t> values(const ClassArray& array) {
  return std::vector<std::uint32_t>(array.data(), array.data() + array.size());
}

class PythonSegmenter {
 public:
  PythonSegmenter(const std::string& configPath, const std::string& implementation)
      : config_(seg::loadSegmenterConfig(configPath)) {
    if (!implementation.empty()) config_.implementation = seg::parseImplementation(implementation);
    segmenter_ = seg::makeSegmenter(config_);
  }

  py::dict segment(const FloatArray& points, const std::optional<ScanGeometry>& scan) const {
    const LabelledCloud cloud = cloudOfPoints(points, scan);
    seg::SegmentResult result;
    {
      py::gil_scoped_release released;
      result = segmenter_->segment(cloud);
    }
    std::vector<py::ssize_t> shape{static_cast<py::ssize_t>(cloud.height), static_cast<py::ssize_t>(cloud.width)};
    if (points.ndim() == 2) shape = {static_cast<py::ssize_t>(cloud.width)};
    py::array_t<std::uint8_t> structure(shape);
    std::memcpy(structure.mutable_data(), result.structure.data(), result.structure.size());
    py::dict stages;
    for (const seg::StageTime& stage : result.stages) stages[py::str(stage.stage)] = stage.ms;
    py::dict out;
    out["structure"] = structure;
    out["stages_ms"] = stages;
    out["total_ms"] = result.totalMs;
    out["ground"] = result.groundFound
                        ? py::object(py::make_tuple(result.ground[0], result.ground[1], result.ground[2], result.ground[3]))
                        : py::object(py::none());
    return out;
  }

  const seg::SegmenterConfig& config() const { return config_; }

 private:
  seg::SegmenterConfig config_;
  std::unique_ptr<seg::Segmenter> segmenter_;
};

py::object figure(const eval::Figure& f) { return f ? py::object(py::float_(*f)) : py::object(py::none()); }

// Each cloud's confusion and figures (what per_cloud.csv holds, as numbers).
py::list perCloud(const eval::EvaluationResult& result) {
  py::list clouds;
  for (const eval::CloudScore& score : result.clouds) {
    const eval::BinaryMetrics m = score.metrics();
    py::dict d;
    d["name"] = score.name;
    d["pixels"] = score.pixels;
    d["points_with_return"] = score.withReturn;
    d["tp"] = score.confusion.tp;
    d["fp"] = score.confusion.fp;
    d["tn"] = score.confusion.tn;
    d["fn"] = score.confusion.fn;
    d["precision"] = figure(m.precision);
    d["recall"] = figure(m.recall);
    d["f1"] = figure(m.f1);
    d["iou"] = figure(m.iou);
    d["accuracy"] = figure(m.accuracy);
    clouds.append(d);
  }
  return clouds;
}

eval::EvaluationConfig evaluationConfig(const std::optional<std::string>& positive, double rangeBand) {
  eval::EvaluationConfig config;
  if (positive) {
    config.positive = eval::PositiveClasses::parse(*positive);
    config.positiveSource = "positive=";
  }
  config.rangeBandWidth = rangeBand;
  return config;
}

py::tuple evaluateFolders(const std::string& truth, const std::string& pred, const std::optional<std::string>& positive,
                          double rangeBand, const std::optional<std::string>& out) {
  eval::EvaluationConfig config = evaluationConfig(positive, rangeBand);
  config.truthDir = truth;
  config.predictionDir = pred;
  std::string summary;
  eval::EvaluationResult result;
  {
    py::gil_scoped_release released;
    result = eval::evaluateDataset(config);
    if (out) eval::writeEvaluationOutputs(result, *out);
    summary = eval::summaryJson(result);
  }
  return py::make_tuple(summary, perCloud(result));
}

using CloudTruth = std::tuple<std::string, FloatArray, ClassArray, ClassArray>;

py::tuple scoreClouds(const std::vector<CloudTruth>& clouds, const std::optional<std::string>& positive,
                      double rangeBand) {
  if (!(rangeBand > 0.0)) throw Error("range band width must be positive");
  const eval::EvaluationConfig config = evaluationConfig(positive, rangeBand);
  std::vector<eval::CloudScore> scores;
  for (const auto& [name, points, truth, predicted] : clouds) {
    const LabelledCloud cloud = cloudOfPoints(points, std::nullopt);
    try {
      const std::vector<std::uint32_t> classes = values(truth);
      const std::vector<eval::Outcome> outcomes = eval::classifyPoints(cloud.points, classes, values(predicted), config.positive);
      scores.push_back(eval::scoreCloud(name, cloud.points, classes, outcomes, config.rangeBandWidth));
    } catch (const Error& e) {
      throw Error(name + ": " + e.what());
    }
  }
  const eval::EvaluationResult result = eval::summarize(config, std::move(scores), {});
  return py::make_tuple(eval::summaryJson(result), perCloud(result));
}

}  // namespace

void bindSegmenting(py::module_& m) {
  py::class_<PythonSegmenter>(m, "Segmenter", "The ICINCO 2023 segmenter with one config")
      .def(py::init<const std::string&, const std::string&>(), py::arg("config"), py::arg("implementation"))
      .def("segment", &PythonSegmenter::segment, py::arg("points"), py::arg("scan"),
           "points (rows, columns, 3) float32 in file order; NaN = no return")
      .def_property_readonly("name", [](const PythonSegmenter& s) { return s.config().name; })
      .def_property_readonly("implementation",
                             [](const PythonSegmenter& s) { return seg::implementationName(s.config().implementation); })
      .def_property_readonly("config_yaml", [](const PythonSegmenter& s) { return seg::toYaml(s.config()); });
  m.def("evaluate", &evaluateFolders, py::arg("truth"), py::arg("pred"), py::arg("positive"), py::arg("range_band"),
        py::arg("out"), "(summary.json text, per-cloud figures) of `trellis evaluate`");
  m.def("score", &scoreClouds, py::arg("clouds"), py::arg("positive"), py::arg("range_band"),
        "(summary.json text, per-cloud figures) for [(name, points, truth classes, predicted structure)]");
}

}  // namespace trellis::python
