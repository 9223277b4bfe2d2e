#include "trellis/core/Yaml.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>

#include "trellis/core/Error.hpp"

namespace trellis {

std::string where(const std::string& file, const YAML::Node& node) {
  const YAML::Mark mark = node.Mark();
  if (mark.line < 0) return file;
  return file + ":" + std::to_string(mark.line + 1);
}

YAML::Node loadYamlFile(const std::string& path) {
  // A folder opens as a stream on Linux, then fails deep in the parser ("basic_filebuf::underflow").
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec)) throw Error(path + ": is a folder, not a file");
  std::ifstream in(path);
  if (!in) throw Error(path + ": cannot open file");
  try {
    return YAML::Load(in);
  } catch (const YAML::Exception& e) {
    throw Error(path + ":" + std::to_string(e.mark.line + 1) + ": YAML syntax error: " + e.msg);
  } catch (const std::ios_base::failure&) {
    throw Error(path + ": cannot read the file (I/O error)");
  }
}

namespace {
std::size_t editDistance(const std::string& a, const std::string& b) {
  std::vector<std::size_t> row(b.size() + 1);
  for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
  for (std::size_t i = 1; i <= a.size(); ++i) {
    std::size_t diagonal = row[0];
    row[0] = i;
    for (std::size_t j = 1; j <= b.size(); ++j) {
      const std::size_t above = row[j];
      row[j] = std::min({row[j] + 1, row[j - 1] + 1, diagonal + (a[i - 1] == b[j - 1] ? 0u : 1u)});
      diagonal = above;
    }
  }
  return row[b.size()];
}
}  // namespace

std::string nearestName(const std::string& name, const std::vector<std::string>& candidates) {
  std::string best;
  std::size_t bestDistance = std::max<std::size_t>(3, name.size() / 2) + 1;
  for (const auto& c : candidates) {
    const std::size_t d = editDistance(name, c);
    if (d < bestDistance) {
      bestDistance = d;
      best = c;
    }
  }
  return best;
}

YamlMap::YamlMap(const YAML::Node& node, std::string file, std::string what)
    : node_(node), file_(std::move(file)), what_(std::move(what)) {
  if (!node_.IsMap()) fail(node_, what_ + " must be a mapping of key: value");
}

void YamlMap::fail(const YAML::Node& at, const std::string& message) const {
  throw Error(where(file_, at) + ": " + message);
}

bool YamlMap::has(const std::string& key) const { return static_cast<bool>(node_[key]); }

YAML::Node YamlMap::child(const std::string& key) {
  read_.push_back(key);
  const YAML::Node& constNode = node_;
  return constNode[key];
}

YAML::Node YamlMap::requireChild(const std::string& key) {
  YAML::Node n = child(key);
  if (!n) fail(node_, what_ + " needs the key '" + key + "'");
  return n;
}

double YamlMap::asNumber(const YAML::Node& n, const std::string& key) const {
  double value = 0;
  if (!n.IsScalar() || !YAML::convert<double>::decode(n, value))
    fail(n, "'" + key + "' must be a number");
  if (!std::isfinite(value)) fail(n, "'" + key + "' must be finite");
  return value;
}

long long YamlMap::asInteger(const YAML::Node& n, const std::string& key) const {
  long long value = 0;
  if (!n.IsScalar() || !YAML::convert<long long>::decode(n, value))
    fail(n, "'" + key + "' must be a whole number");
  return value;
}

Vec3 YamlMap::asVec3(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence() || n.size() != 3) fail(n, "'" + key + "' must be a list of 3 numbers [x, y, z]");
  return {asNumber(n[0], key), asNumber(n[1], key), asNumber(n[2], key)};
}

std::vector<double> YamlMap::asNumbers(const YAML::Node& n, const std::string& key) const {
  if (!n.IsSequence()) fail(n, "'" + key + "' must be a list of numbers");
  std::vector<double> values;
  values.reserve(n.size());
  for (const auto& item : n) values.push_back(asNumber(item, key));
  return values;
}

double YamlMap::number(const std::string& key, double fallback) {
  const YAML::Node n = child(key);
  return n ? asNumber(n, key) : fallback;
}

double YamlMap::requireNumber(const std::string& key) { return asNumber(requireChild(key), key); }

long long YamlMap::integer(const std::string& key, long long fallback) {
  const YAML::Node n = child(key);
  return n ? asInteger(n, key) : fallback;
}

bool YamlMap::boolean(const std::string& key, bool fallback) {
  const YAML::Node n = child(key);
  if (!n) return fallback;
  bool value = false;
  if (!n.IsScalar() || !YAML::convert<bool>::decode(n, value))
    fail(n, "'" + key + "' must be true or false");
  return value;
}

std::string YamlMap::text(const std::string& key, const std::string& fallback) {
  const YAML::Node n = child(key);
  if (!n) return fallback;
  if (!n.IsScalar()) fail(n, "'" + key + "' must be a single value");
  return n.Scalar();
}

std::string YamlMap::requireText(const std::string& key) {
  const YAML::Node n = requireChild(key);
  if (!n.IsScalar()) fail(n, "'" + key + "' must be a single value");
  return n.Scalar();
}

Vec3 YamlMap::vec3(const std::string& key, const Vec3& fallback) {
  const YAML::Node n = child(key);
  return n ? asVec3(n, key) : fallback;
}

Vec3 YamlMap::requireVec3(const std::string& key) { return asVec3(requireChild(key), key); }

std::vector<double> YamlMap::numbers(const std::string& key, const std::vector<double>& fallback) {
  const YAML::Node n = child(key);
  return n ? asNumbers(n, key) : fallback;
}

void YamlMap::finish(const std::vector<std::string>& alsoValid) const {
  std::vector<std::string> valid = read_;
  valid.insert(valid.end(), alsoValid.begin(), alsoValid.end());
  expectOnly(valid);
}

void YamlMap::expectOnly(const std::vector<std::string>& valid) const {
  for (const auto& entry : node_) {
    const std::string key = entry.first.Scalar();
    if (std::find(valid.begin(), valid.end(), key) != valid.end()) continue;
    const std::string suggestion = nearestName(key, valid);
    fail(entry.first, "unknown key '" + key + "' in " + what_ +
                          (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)"));
  }
}

}  // namespace trellis
