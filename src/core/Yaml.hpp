#pragma once
// Strict YAML reading for every Trellis file format: each problem becomes one trellis::Error line
// "FILE:LINE: what is wrong", unknown keys are errors with the nearest valid key suggested.
#include <string>
#include <vector>

#include <yaml-cpp/yaml.h>

#include "trellis/core/Types.hpp"

namespace trellis {

// Parses a YAML (or JSON) file; a missing file or a syntax error throws with file and line.
YAML::Node loadYamlFile(const std::string& path);

// Levenshtein-nearest candidate, or "" when nothing is close enough to be a plausible typo.
std::string nearestName(const std::string& name, const std::vector<std::string>& candidates);

// One YAML mapping being read. Keys read through it are remembered; finish() rejects the rest.
class YamlMap {
 public:
  YamlMap(const YAML::Node& node, std::string file, std::string what);

  bool has(const std::string& key) const;
  // The raw child (marked as read); an undefined node when absent.
  YAML::Node child(const std::string& key);
  YAML::Node requireChild(const std::string& key);

  double number(const std::string& key, double fallback);
  double requireNumber(const std::string& key);
  long long integer(const std::string& key, long long fallback);
  bool boolean(const std::string& key, bool fallback);
  std::string text(const std::string& key, const std::string& fallback);
  std::string requireText(const std::string& key);
  Vec3 vec3(const std::string& key, const Vec3& fallback);
  Vec3 requireVec3(const std::string& key);
  std::vector<double> numbers(const std::string& key, const std::vector<double>& fallback);

  // Rejects, before anything is read, keys outside `valid`: a mistyped required key then reads
  // "unknown key 'too' (did you mean 'to'?)" rather than "needs the key 'to'".
  void expectOnly(const std::vector<std::string>& valid) const;
  // Throws for every key that was never read, naming the nearest key that would have been.
  void finish(const std::vector<std::string>& alsoValid = {}) const;

  [[noreturn]] void fail(const YAML::Node& at, const std::string& message) const;
  [[noreturn]] void fail(const std::string& message) const { fail(node_, message); }
  const std::string& file() const { return file_; }
  const YAML::Node& node() const { return node_; }

  // Conversions usable on any node of this file.
  double asNumber(const YAML::Node& n, const std::string& key) const;
  long long asInteger(const YAML::Node& n, const std::string& key) const;
  Vec3 asVec3(const YAML::Node& n, const std::string& key) const;
  std::vector<double> asNumbers(const YAML::Node& n, const std::string& key) const;

 private:
  YAML::Node node_;
  std::string file_;
  std::string what_;
  mutable std::vector<std::string> read_;
};

// "FILE:LINE" of a node (line 1-based); just FILE when the node carries no position.
std::string where(const std::string& file, const YAML::Node& node);

}  // namespace trellis
