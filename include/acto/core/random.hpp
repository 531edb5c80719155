#pragma once
// Counter-based random numbers: Philox4x32-10 (Salmon, Moraes, Dror & Shaw, SC'11, "Parallel
// random numbers: as easy as 1, 2, 3"). A stream is named by (seed, step, channel, index), so a
// draw never depends on the order in which objects are visited: the same seed gives the same
// trajectory, whether the work is done by one thread or split across many, and a restart needs
// only the seed and the step number.
#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "acto/core/ziggurat.hpp"

namespace acto {

namespace detail {
inline std::array<std::uint32_t, 4> philox4x32_10(std::array<std::uint32_t, 4> c,
                                                  std::array<std::uint32_t, 2> k) {
  constexpr std::uint64_t M0 = 0xD2511F53u, M1 = 0xCD9E8D57u;
  constexpr std::uint32_t W0 = 0x9E3779B9u, W1 = 0xBB67AE85u;
  for (int round = 0; round < 10; ++round) {
    const std::uint64_t p0 = M0 * c[0], p1 = M1 * c[2];
    c = {static_cast<std::uint32_t>(p1 >> 32) ^ c[1] ^ k[0], static_cast<std::uint32_t>(p1),
         static_cast<std::uint32_t>(p0 >> 32) ^ c[3] ^ k[1], static_cast<std::uint32_t>(p0)};
    k[0] += W0;
    k[1] += W1;
  }
  return c;
}
}  // namespace detail

/// One independent stream of random numbers, named by (seed, step, channel, index).
class RandomStream {
 public:
  RandomStream(std::uint64_t seed, std::uint64_t step, std::uint32_t channel, std::uint32_t index)
      : key_{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)},
        counter_{0, index, static_cast<std::uint32_t>(step),
                 (channel & 0xFFFFu) | (static_cast<std::uint32_t>(step >> 32) << 16)} {}

  /// 32 uniformly distributed bits.
  std::uint32_t next_u32() {
    if (used_ == 4) refill();
    return block_[used_++];
  }
  /// 64 uniformly distributed bits.
  std::uint64_t next_u64() {
    const std::uint64_t hi = next_u32();
    return (hi << 32) | next_u32();
  }
  /// Uniform in [0, 1), 53 random bits.
  double uniform() { return static_cast<double>(next_u64() >> 11) * 0x1.0p-53; }
  /// Uniform in (0, 1]: safe under a logarithm.
  double uniform_open0() { return 1.0 - uniform(); }
  /// Standard normal deviate (the ziggurat: core/ziggurat.hpp).
  double gaussian() {
    const auto& z = detail::NormalZiggurat::table();
    for (;;) {
      const std::uint64_t bits = next_u64();
      const int strip = static_cast<int>(bits & (detail::NormalZiggurat::strips - 1));
      const double u = static_cast<double>(bits >> 11) * 0x1.0p-52 - 1.0;  // [−1, 1), 53 bits
      if (std::abs(u) < z.core(strip)) return u * z.x(strip);
      if (strip == 0) return normal_tail(u < 0);
      // The wedge: (x, y) uniform in the strip lies under the curve when y < f(x); scaled by f(x).
      const double x = u * z.x(strip), x0 = z.x(strip), x1 = z.x(strip + 1);
      const double bottom = std::exp(-0.5 * (x0 * x0 - x * x)), top = std::exp(-0.5 * (x1 * x1 - x * x));
      if (bottom + uniform() * (top - bottom) < 1.0) return x;
    }
  }
  /// Exp(1) deviate.
  double exponential() { return -std::log(uniform_open0()); }
  /// True with probability p.
  bool bernoulli(double p) { return uniform() < p; }
  /// Uniform integer in [0, n), n > 0 (Lemire's multiply-shift; bias below 2^-32 for n < 2^32
  /// is removed by rejection).
  std::uint32_t below(std::uint32_t n) {
    std::uint64_t m = std::uint64_t(next_u32()) * n;
    auto low = static_cast<std::uint32_t>(m);
    if (low < n) {
      const std::uint32_t threshold = static_cast<std::uint32_t>(-n) % n;
      while (low < threshold) {
        m = std::uint64_t(next_u32()) * n;
        low = static_cast<std::uint32_t>(m);
      }
    }
    return static_cast<std::uint32_t>(m >> 32);
  }
  /// Poisson deviate with mean `mean` (inversion for small means, normal approximation with
  /// continuity correction above 500, where its error is far below the sampling noise).
  std::uint64_t poisson(double mean) {
    if (!(mean > 0)) return 0;
    if (mean > 500) {
      const double v = std::floor(mean + std::sqrt(mean) * gaussian() + 0.5);
      return v < 0 ? 0 : static_cast<std::uint64_t>(v);
    }
    double p = std::exp(-mean), cumulative = p;
    const double u = uniform();
    std::uint64_t k = 0;
    while (u > cumulative && k < 100000) {
      ++k;
      p *= mean / static_cast<double>(k);
      cumulative += p;
      if (p < std::numeric_limits<double>::min() && cumulative >= 1.0) break;
    }
    return k;
  }

 private:
  // |x| > R by Marsaglia's method (Ann. Math. Stat. 35, 1964): x = R + e₁/R, kept when
  // 2e₂ > (e₁/R)², e exponential.
  double normal_tail(bool negative) {
    constexpr double r = detail::NormalZiggurat::tail_start;
    double x, y;
    do {
      x = exponential() / r;
      y = exponential();
    } while (2 * y <= x * x);
    return negative ? -(r + x) : r + x;
  }
  void refill() {
    block_ = detail::philox4x32_10(counter_, key_);
    ++counter_[0];
    used_ = 0;
  }
  std::array<std::uint32_t, 2> key_;
  std::array<std::uint32_t, 4> counter_;
  std::array<std::uint32_t, 4> block_{};
  int used_ = 4;
};

/// Channels that name what a stream is for, so that two users of one step never share draws.
/// Effects use channel_effect_base + their position in the scene's list.
namespace channel {
inline constexpr std::uint32_t noise = 1;
inline constexpr std::uint32_t setup = 2;
inline constexpr std::uint32_t effect_base = 16;
/// Or-ed onto an effect's channel: its random forces of the compensated noise
/// (integrate/noise_scheme.hpp), streams apart from every draw of the default scheme.
inline constexpr std::uint32_t thermal_force = 0x8000;
}  // namespace channel

}  // namespace acto
