#pragma once
// Counter-based random numbers: every draw is a pure function of its key (seed, cloud, purpose,
// and up to two indices), so results never depend on thread count, run order or sharding.
#include <cmath>
#include <cstdint>

namespace trellis {

// What a random draw is for; part of the key so that unrelated draws never share a stream.
enum class RngPurpose : std::uint64_t {
  kRangeNoise = 1,
  kRandomDropout,
  kGrazingDropout,
  kDivergence,
  kAmbient,
  kSensorPose,
  kSceneDraw,
  kPaperCut,
  // The second return of a dual-return profile draws its own noise and dropout.
  kSecondRangeNoise,
  kSecondRandomDropout,
  kSecondGrazingDropout,
};

inline std::uint64_t mix64(std::uint64_t z) {
  // SplitMix64 finaliser: a bijection with full avalanche, cheap enough for per-pixel keys.
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

class CounterRng {
 public:
  CounterRng(std::uint64_t seed, std::uint64_t cloud, RngPurpose purpose, std::uint64_t a = 0,
             std::uint64_t b = 0)
      : state_(mix64(mix64(mix64(mix64(seed + 0x9e3779b97f4a7c15ULL) ^ cloud) ^
                           static_cast<std::uint64_t>(purpose)) ^ a) ^ b) {}

  std::uint64_t next() {
    state_ += 0x9e3779b97f4a7c15ULL;
    return mix64(state_);
  }
  // Uniform in [0, 1) with 53 random bits.
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  // Standard normal by Box-Muller; both uniforms come from this stream, so it stays keyed. Each
  // pair of uniforms yields two deviates; the second is kept for the next call.
  double normal() {
    if (hasSpare_) {
      hasSpare_ = false;
      return spare_;
    }
    const double u1 = 1.0 - uniform();  // (0, 1], keeps log finite
    const double u2 = uniform();
    const double radius = std::sqrt(-2.0 * std::log(u1));
    spare_ = radius * std::sin(2.0 * M_PI * u2);
    hasSpare_ = true;
    return radius * std::cos(2.0 * M_PI * u2);
  }

 private:
  std::uint64_t state_;
  double spare_ = 0.0;
  bool hasSpare_ = false;
};

}  // namespace trellis
