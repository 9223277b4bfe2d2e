#pragma once
// The machine-readable outputs of `trellis evaluate`: per_cloud.csv and summary.json (field by
// field in segmenter/evaluation/README.md). Undefined figures are empty CSV cells and JSON null.
#include <string>
#include <vector>

#include "trellis/segmenter/evaluation/Evaluation.hpp"

namespace trellis::eval {

// Where a sample cloud's pictures go inside OUT (relative paths, also used by the report).
std::string birdsEyePicturePath(const SampleCloud& sample);
std::string rangePicturePath(const SampleCloud& sample);  // organized clouds only
std::string classesPicturePath(const SampleCloud& sample);  // truth and prediction in class colours

// "0-5 m" for band 0 at width 5.
std::string rangeBandLabel(std::size_t band, double width);

std::string perCloudCsv(const EvaluationResult& result);
std::string summaryJson(const EvaluationResult& result);

}  // namespace trellis::eval
