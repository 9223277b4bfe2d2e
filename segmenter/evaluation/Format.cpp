#include "trellis/segmenter/evaluation/Format.hpp"

#include <cmath>
#include <cstdio>

namespace trellis::eval {

std::string formatFixed(double value, int decimals) {
  if (!std::isfinite(value)) return "";  // never reached by our own figures; guards the promise
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, value);
  return text;
}

std::string formatFigure(const Figure& value, int decimals, const std::string& undefinedText) {
  return value && std::isfinite(*value) ? formatFixed(*value, decimals) : undefinedText;
}

std::string htmlEscape(const std::string& text) {
  std::string out;
  out.reserve(text.size());
  for (const char c : text) {
    switch (c) {
      case '&': out += "&amp;"; break;
      case '<': out += "&lt;"; break;
      case '>': out += "&gt;"; break;
      case '"': out += "&quot;"; break;
      default: out += c;
    }
  }
  return out;
}

}  // namespace trellis::eval
