#pragma once
// The one JSON writer of Trellis: string escaping and number formatting for every JSON file
// (manifest.jsonl records, the scene draws in them, the evaluator's summary.json), and a small
// pretty-printer for whole documents. Writing only: Trellis reads JSON back with yaml-cpp.
#include <cstdint>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

namespace trellis {

// "text" with '"', '\' and control characters escaped (RFC 8259); other bytes pass unchanged, so
// UTF-8 stays UTF-8.
std::string jsonString(const std::string& text);
// Shortest round-trip-safe form of a float-sized value ("%.9g"), never "-0"; non-finite -> null.
std::string jsonNumber(double value);
// Fixed decimals ("%.*f"); undefined or non-finite -> null (JSON has no NaN).
std::string jsonFixed(const std::optional<double>& value, int decimals);

// Pretty-printed JSON, two spaces per level, keys in the order written.
class JsonWriter {
 public:
  std::string str() const { return out_.str() + "\n"; }

  // An empty key is an array element (or the document itself).
  JsonWriter& beginObject(const std::string& key = "") { return open(key, '{'); }
  JsonWriter& beginArray(const std::string& key = "") { return open(key, '['); }
  JsonWriter& end();
  JsonWriter& raw(const std::string& key, const std::string& json);
  JsonWriter& text(const std::string& key, const std::string& value) { return raw(key, jsonString(value)); }
  JsonWriter& count(const std::string& key, std::uint64_t value) { return raw(key, std::to_string(value)); }
  JsonWriter& number(const std::string& key, const std::optional<double>& value, int decimals = 6) {
    return raw(key, jsonFixed(value, decimals));
  }
  JsonWriter& boolean(const std::string& key, bool value) { return raw(key, value ? "true" : "false"); }

 private:
  JsonWriter& open(const std::string& key, char bracket);
  void separate(const std::string& key);
  void newline() { out_ << '\n' << std::string(2 * closers_.size(), ' '); }

  std::ostringstream out_;
  std::vector<char> closers_;
  std::vector<bool> first_;
};

}  // namespace trellis
