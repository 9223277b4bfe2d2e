#include "trellis/scene/Param.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace trellis {

namespace {

const char* kParamHelp = "a number, {uniform: [lo, hi]}, {normal: [mean, sd]} or {choice: [a, b, ...]}";

std::string show(double v) {
  std::ostringstream s;
  s << v;
  return s.str();
}

YAML::Node childOf(const YamlMap& map, const std::string& key) {
  const YAML::Node& node = map.node();
  return node[key];
}

}  // namespace

double Param::lowest() const {
  switch (kind) {
    case Kind::kFixed: return a;
    case Kind::kUniform: return a;
    case Kind::kNormal: return integer ? std::round(a - 3 * b) : a - 3 * b;
    case Kind::kChoice: return *std::min_element(choices.begin(), choices.end());
  }
  return a;
}

double Param::highest() const {
  switch (kind) {
    case Kind::kFixed: return a;
    case Kind::kUniform: return b;
    case Kind::kNormal: return integer ? std::round(a + 3 * b) : a + 3 * b;
    case Kind::kChoice: return *std::max_element(choices.begin(), choices.end());
  }
  return a;
}

double Param::draw(CounterRng& rng) const {
  switch (kind) {
    case Kind::kFixed: return a;
    case Kind::kUniform:
      if (integer) return std::min(b, std::floor(a + (b - a + 1) * rng.uniform()));
      return rng.uniform(a, b);
    case Kind::kNormal: {
      const double v = std::clamp(a + b * rng.normal(), a - 3 * b, a + 3 * b);
      return integer ? std::round(v) : v;
    }
    case Kind::kChoice: {
      const auto i = static_cast<std::size_t>(rng.uniform() * static_cast<double>(choices.size()));
      return choices[std::min(i, choices.size() - 1)];
    }
  }
  return a;
}

double Drawer::operator()(const Param& p, const char* name) {
  const double v = p.draw(rng_);
  if (record_ && p.random()) record_->push_back({prefix_ + "." + name, v, {}});
  return v;
}

Vec3 Drawer::operator()(const Vec3Param& p, const char* name) {
  Vec3 v;
  static const char* kAxis[3] = {"x", "y", "z"};
  for (int k = 0; k < 3; ++k) {
    const Param& axis = p.axes[static_cast<std::size_t>(k)];
    v[k] = axis.draw(rng_);
    if (record_ && axis.random()) record_->push_back({prefix_ + "." + name + "." + kAxis[k], v[k], {}});
  }
  return v;
}

const std::string& Drawer::operator()(const TextParam& p, const char* name) {
  if (!p.random()) return p.options.front();
  const auto i = std::min(p.options.size() - 1,
                          static_cast<std::size_t>(rng_.uniform() * static_cast<double>(p.options.size())));
  if (record_) record_->push_back({prefix_ + "." + name, static_cast<double>(i), p.options[i]});
  return p.options[i];
}

Param readParam(const YamlMap& map, const YAML::Node& n, const std::string& key, bool integer) {
  Param p;
  p.integer = integer;
  if (n.IsScalar()) {
    p.a = p.b = integer ? static_cast<double>(map.asInteger(n, key)) : map.asNumber(n, key);
    return p;
  }
  if (!n.IsMap() || n.size() != 1) map.fail(n, "'" + key + "' must be " + kParamHelp);
  const std::string kind = n.begin()->first.Scalar();
  const YAML::Node values = n.begin()->second;
  auto number = [&](const YAML::Node& v) {
    return integer ? static_cast<double>(map.asInteger(v, key)) : map.asNumber(v, key);
  };
  if (kind == "uniform" || kind == "normal") {
    if (!values.IsSequence() || values.size() != 2)
      map.fail(n, "'" + key + "': " + kind + " takes two numbers, e.g. {" + kind +
                      (kind == "uniform" ? ": [0.5, 2.0]}" : ": [1.0, 0.1]}"));
    p.kind = kind == "uniform" ? Param::Kind::kUniform : Param::Kind::kNormal;
    p.a = number(values[0]);
    p.b = kind == "normal" ? map.asNumber(values[1], key) : number(values[1]);
    if (p.kind == Param::Kind::kUniform && p.a > p.b)
      map.fail(n, "'" + key + "': uniform range [" + show(p.a) + ", " + show(p.b) +
                      "] has lo > hi; write [" + show(p.b) + ", " + show(p.a) + "]");
    if (p.kind == Param::Kind::kNormal && p.b < 0)
      map.fail(n, "'" + key + "': normal sd must be >= 0 (got " + show(p.b) + ")");
  } else if (kind == "choice") {
    if (!values.IsSequence() || values.size() == 0)
      map.fail(n, "'" + key + "': choice takes a non-empty list, e.g. {choice: [1.0, 1.5, 2.0]}");
    p.kind = Param::Kind::kChoice;
    for (const auto& v : values) p.choices.push_back(number(v));
    p.a = p.choices.front();
  } else {
    const std::string suggestion = nearestName(kind, {"uniform", "normal", "choice"});
    map.fail(n, "'" + key + "': unknown distribution '" + kind + "'" +
                    (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                    "; use uniform, normal or choice");
  }
  return p;
}

Param param(YamlMap& map, const std::string& key, double fallback, bool integer) {
  const YAML::Node n = map.child(key);
  if (!n) {
    Param p = Param::fixed(fallback);
    p.integer = integer;
    return p;
  }
  return readParam(map, n, key, integer);
}

Param requireParam(YamlMap& map, const std::string& key, bool integer) {
  return readParam(map, map.requireChild(key), key, integer);
}

Vec3Param readVec3Param(const YamlMap& map, const YAML::Node& n, const std::string& key) {
  Vec3Param p;
  if (n.IsMap() && n.size() == 1 && n.begin()->first.Scalar() == "uniform") {
    const YAML::Node v = n.begin()->second;
    if (!v.IsSequence() || v.size() != 2)
      map.fail(n, "'" + key + "': uniform takes [[x0, y0, z0], [x1, y1, z1]]");
    const Vec3 lo = map.asVec3(v[0], key), hi = map.asVec3(v[1], key);
    for (int k = 0; k < 3; ++k) {
      if (lo[k] > hi[k])
        map.fail(n, "'" + key + "': uniform corner [x0, y0, z0] must be <= [x1, y1, z1] in every axis");
      p.axes[static_cast<std::size_t>(k)] = {Param::Kind::kUniform, lo[k], hi[k], {}, false};
    }
    return p;
  }
  if (!n.IsSequence() || n.size() != 3)
    map.fail(n, "'" + key + "' must be [x, y, z], each " + kParamHelp +
                    ", or {uniform: [[x0, y0, z0], [x1, y1, z1]]}");
  for (std::size_t k = 0; k < 3; ++k) p.axes[k] = readParam(map, n[k], key);
  return p;
}

Vec3Param vec3Param(YamlMap& map, const std::string& key, const Vec3& fallback) {
  const YAML::Node n = map.child(key);
  return n ? readVec3Param(map, n, key) : Vec3Param::fixed(fallback);
}

TextParam textParam(YamlMap& map, const std::string& key, const std::string& fallback,
                    const std::vector<std::string>& allowed) {
  const YAML::Node n = map.child(key);
  if (!n) return {{fallback}};
  auto check = [&](const YAML::Node& v) {
    if (!v.IsScalar()) map.fail(v, "'" + key + "' must be a word or {choice: [a, b]}");
    const std::string word = v.Scalar();
    if (std::find(allowed.begin(), allowed.end(), word) != allowed.end()) return word;
    std::string list;
    for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
    const std::string suggestion = nearestName(word, allowed);
    map.fail(v, "'" + key + "': unknown value '" + word + "'" +
                    (suggestion.empty() ? "" : " (did you mean '" + suggestion + "'?)") +
                    "; use one of " + list);
  };
  TextParam p;
  if (n.IsMap() && n.size() == 1 && n.begin()->first.Scalar() == "choice") {
    const YAML::Node list = n.begin()->second;
    if (!list.IsSequence() || list.size() == 0)
      map.fail(n, "'" + key + "': choice takes a non-empty list, e.g. {choice: [oak, pine]}");
    for (const auto& v : list) p.options.push_back(check(v));
  } else {
    p.options.push_back(check(n));
  }
  return p;
}

void requireAtLeast(const YamlMap& map, const std::string& key, const Param& p, double lo, bool strict) {
  const double low = p.lowest();
  if (strict ? low > lo : low >= lo) return;
  const YAML::Node n = childOf(map, key);
  map.fail(n ? n : map.node(),
           "'" + key + "' must be " + (strict && lo == 0 ? std::string("positive (> 0)") : (strict ? "> " : ">= ") + show(lo)) +
               (p.random() ? " over its whole range (its draws reach " + show(low) + ")" : " (got " + show(low) + ")") +
               (p.kind == Param::Kind::kNormal ? "; normal draws span mean +- 3 sd, narrow the sd or use uniform" : ""));
}

void requireAtMost(const YamlMap& map, const std::string& key, const Param& p, double hi) {
  const double high = p.highest();
  if (high <= hi) return;
  const YAML::Node n = childOf(map, key);
  map.fail(n ? n : map.node(), "'" + key + "' must be <= " + show(hi) +
                                   (p.random() ? " over its whole range (its draws reach " : " (got ") +
                                   show(high) + ")");
}

void requireAtLeast(const YamlMap& map, const std::string& key, const Vec3Param& p, double lo, bool strict) {
  for (const auto& axis : p.axes) requireAtLeast(map, key, axis, lo, strict);
}

}  // namespace trellis
