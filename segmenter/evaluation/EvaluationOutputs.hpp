#pragma once
// Writes OUT/per_cloud.csv, OUT/summary.json, OUT/report.html and OUT/pictures/*.png. Everything
// is rendered in memory first, then written as temporary files and renamed into place, so a
// failure never leaves a half-written output behind.
#include <string>
#include <vector>

#include "trellis/segmenter/evaluation/Evaluation.hpp"

namespace trellis::eval {

struct OutputFile {
  std::string relativePath;  // inside OUT, e.g. "pictures/000003_birdseye.png"
  std::string bytes;
};

std::vector<OutputFile> renderEvaluationOutputs(const EvaluationResult& result);

// Creates outDir if needed; throws trellis::Error naming the file that could not be written, after
// removing every temporary it made.
void writeOutputFiles(const std::string& outDir, const std::vector<OutputFile>& files);

// Renders and writes everything, then removes sample pictures (OUT/pictures/*_birdseye.png,
// *_range.png) left by an earlier run on other samples, so the folder matches this report.
void writeEvaluationOutputs(const EvaluationResult& result, const std::string& outDir);

}  // namespace trellis::eval
