#pragma once
// Number and text formatting shared by the CSV, JSON and HTML writers. Undefined figures become
// the caller's chosen text (empty cell, null, "n/a"); nothing here can produce "nan".
#include <string>

#include "trellis/segmenter/evaluation/Metrics.hpp"

namespace trellis::eval {

std::string formatFixed(double value, int decimals);
std::string formatFigure(const Figure& value, int decimals, const std::string& undefinedText);
std::string htmlEscape(const std::string& text);

}  // namespace trellis::eval
