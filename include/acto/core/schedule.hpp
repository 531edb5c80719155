#pragma once
// Schedule: "every T seconds" of simulated time as a whole number of steps of dt, so that programs
// and recorders never divide by dt themselves. T is rounded to the nearest step (at least one).
#include <algorithm>
#include <cmath>
#include <cstdint>

#include "acto/core/error.hpp"

namespace acto {

/// The number of steps of `dt` in `duration` seconds, rounded to the nearest.
inline std::uint64_t steps_in(double duration, double dt) {
  require_non_negative("duration (s)", duration);
  require_positive("dt (s)", dt);
  return static_cast<std::uint64_t>(std::llround(duration / dt));
}

class Schedule {
 public:
  /// Never due.
  Schedule() = default;
  /// Due every `interval` seconds at time step `dt`: at steps 0, n, 2n, ... with n = round(interval / dt) >= 1.
  Schedule(double interval, double dt) {
    require_positive("interval (s)", interval);
    every_ = std::max<std::uint64_t>(1, steps_in(interval, dt));
  }
  bool due(std::uint64_t step) const { return every_ != 0 && step % every_ == 0; }
  /// Steps between two due steps (0: never).
  std::uint64_t every() const { return every_; }

 private:
  std::uint64_t every_ = 0;
};

}  // namespace acto
