#pragma once
// Numbers of a scene template: fixed, or drawn afresh for every cloud from a distribution
// written in the YAML as {uniform: [lo, hi]}, {normal: [mean, sd]} or {choice: [a, b, ...]}.
// Draws come from a CounterRng keyed by (seed, cloud, kSceneDraw, object, copy), so cloud i is
// a pure function of (scene file, seed, i) and one object's draws never shift another's.
#include <array>
#include <string>
#include <vector>

#include "trellis/core/Rng.hpp"
#include "trellis/core/Types.hpp"
#include "trellis/core/Yaml.hpp"

namespace trellis {

struct Param {
  enum class Kind { kFixed, kUniform, kNormal, kChoice };
  Kind kind = Kind::kFixed;
  double a = 0;  // fixed value, uniform low, normal mean
  double b = 0;  // uniform high, normal sd
  std::vector<double> choices;
  bool integer = false;  // counts: uniform over whole numbers a..b inclusive, normal rounded

  static Param fixed(double value) { return Param{Kind::kFixed, value, value, {}, false}; }
  bool random() const { return kind != Kind::kFixed; }
  // The support of the draw. Normal draws are clipped to mean +- 3 sd, so ranges stay checkable.
  double lowest() const;
  double highest() const;
  double draw(CounterRng& rng) const;
};

struct Vec3Param {
  std::array<Param, 3> axes;
  static Vec3Param fixed(const Vec3& v) { return {{Param::fixed(v.x()), Param::fixed(v.y()), Param::fixed(v.z())}}; }
  bool random() const { return axes[0].random() || axes[1].random() || axes[2].random(); }
  Vec3 lowest() const { return {axes[0].lowest(), axes[1].lowest(), axes[2].lowest()}; }
  Vec3 highest() const { return {axes[0].highest(), axes[1].highest(), axes[2].highest()}; }
};

// A word picked from a list (a species, a profile); one option = fixed.
struct TextParam {
  std::vector<std::string> options;
  bool random() const { return options.size() > 1; }
};

// One value drawn for a cloud, for the manifest: "objects[2].boxes[7].size.x: 0.83".
struct DrawnValue {
  std::string name;
  double number = 0;
  std::string text;  // set for TextParam draws
};

// The random stream of one object in one cloud, recording what it draws.
class Drawer {
 public:
  Drawer(std::uint64_t seed, std::uint64_t cloud, std::uint64_t object, std::uint64_t copy,
         std::string prefix, std::vector<DrawnValue>* record)
      : rng_(seed, cloud, RngPurpose::kSceneDraw, object, copy), seed_(seed), cloud_(cloud),
        object_(object), prefix_(std::move(prefix)), record_(record) {}

  // The stream of copy k of this object (a box of a set, a tree of a grove).
  Drawer copy(std::uint64_t k, const std::string& name) const {
    return Drawer(seed_, cloud_, object_, k + 1, record_ ? prefix_ + "." + name : std::string(), record_);
  }
  double operator()(const Param& p, const char* name);
  Vec3 operator()(const Vec3Param& p, const char* name);
  const std::string& operator()(const TextParam& p, const char* name);
  CounterRng& rng() { return rng_; }

 private:
  CounterRng rng_;
  std::uint64_t seed_, cloud_, object_;
  std::string prefix_;
  std::vector<DrawnValue>* record_;
};

// Reading from YAML; every problem is one "FILE:LINE: ..." error naming the fix.
Param readParam(const YamlMap& map, const YAML::Node& n, const std::string& key, bool integer = false);
Param param(YamlMap& map, const std::string& key, double fallback, bool integer = false);
Param requireParam(YamlMap& map, const std::string& key, bool integer = false);
// [x, y, z] where each is a number or a distribution; or {uniform: [[x0,y0,z0], [x1,y1,z1]]}.
Vec3Param readVec3Param(const YamlMap& map, const YAML::Node& n, const std::string& key);
Vec3Param vec3Param(YamlMap& map, const std::string& key, const Vec3& fallback);
// A word from `allowed`, or {choice: [w1, w2, ...]} of them.
TextParam textParam(YamlMap& map, const std::string& key, const std::string& fallback,
                    const std::vector<std::string>& allowed);

// Range checks against the whole support, at the key's line: "'size' must be > 0 (its draws reach
// -0.2); ...".
void requireAtLeast(const YamlMap& map, const std::string& key, const Param& p, double lo, bool strict);
void requireAtMost(const YamlMap& map, const std::string& key, const Param& p, double hi);
void requireAtLeast(const YamlMap& map, const std::string& key, const Vec3Param& p, double lo, bool strict);

}  // namespace trellis
