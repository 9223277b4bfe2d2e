#include "trellis/io/Json.hpp"

#include <cmath>
#include <cstdio>

namespace trellis {

std::string jsonString(const std::string& text) {
  std::string quoted = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') {
      quoted += '\\';
      quoted += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      char escaped[8];
      std::snprintf(escaped, sizeof escaped, "\\u%04x", static_cast<unsigned>(static_cast<unsigned char>(c)));
      quoted += escaped;
    } else {
      quoted += c;
    }
  }
  return quoted + "\"";
}

std::string jsonNumber(double value) {
  if (!std::isfinite(value)) return "null";
  char text[32];
  std::snprintf(text, sizeof text, "%.9g", value == 0 ? 0.0 : value);  // no "-0"
  return text;
}

std::string jsonFixed(const std::optional<double>& value, int decimals) {
  if (!value || !std::isfinite(*value)) return "null";
  char text[64];
  std::snprintf(text, sizeof text, "%.*f", decimals, *value);
  return text;
}

JsonWriter& JsonWriter::end() {
  const char close = closers_.back();
  closers_.pop_back();
  const bool wasEmpty = first_.back();
  first_.pop_back();
  if (!wasEmpty) newline();
  out_ << close;
  return *this;
}

JsonWriter& JsonWriter::raw(const std::string& key, const std::string& json) {
  separate(key);
  out_ << json;
  return *this;
}

JsonWriter& JsonWriter::open(const std::string& key, char bracket) {
  separate(key);
  out_ << bracket;
  closers_.push_back(bracket == '{' ? '}' : ']');
  first_.push_back(true);
  return *this;
}

void JsonWriter::separate(const std::string& key) {
  if (!first_.empty()) {
    if (!first_.back()) out_ << ',';
    first_.back() = false;
    newline();
  }
  if (!key.empty()) out_ << jsonString(key) << ": ";
}

}  // namespace trellis
