#pragma once
// report.html: one self-contained page (inline CSS and SVG, pictures embedded as base64 PNG) that
// a reviewer can open from anywhere, mail, or attach to CI results.
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include "trellis/segmenter/evaluation/Evaluation.hpp"

namespace trellis::eval {

// Relative picture path (as from ResultFiles.hpp) -> PNG bytes.
using PictureFiles = std::map<std::string, std::vector<std::uint8_t>>;

std::string htmlReport(const EvaluationResult& result, const PictureFiles& pictures);

std::string base64(const std::vector<std::uint8_t>& bytes);

}  // namespace trellis::eval
