#pragma once
// Per-stage wall time on the monotonic clock, appended to a SegmentResult.
#include <chrono>

#include "trellis/segmenter/Segmenter.hpp"

namespace trellis::segmenter {

class StageClock {
 public:
  explicit StageClock(SegmentResult& result)
      : result_(result), start_(Clock::now()), last_(start_) {}
  // Closes the stage that ran since the previous mark.
  void mark(const char* stage) {
    const Clock::time_point now = Clock::now();
    result_.stages.push_back({stage, std::chrono::duration<double, std::milli>(now - last_).count()});
    last_ = now;
  }
  void finish() {
    result_.totalMs = std::chrono::duration<double, std::milli>(Clock::now() - start_).count();
  }

 private:
  using Clock = std::chrono::steady_clock;
  SegmentResult& result_;
  Clock::time_point start_;
  Clock::time_point last_;
};

}  // namespace trellis::segmenter
