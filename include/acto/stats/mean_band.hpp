#pragma once
// The mean of a sample of independent trajectories' values, its sample standard deviation and
// the confidence band of the mean from Student's t:
//   x̄ ∓ t((1 + level)/2, n − 1) · s / √n,   s² = Σ (x_i − x̄)² / (n − 1),
// as numpy's mean and std(ddof=1) with scipy.stats.t.ppf. One value has no spread: its sd and band
// are NaN; an empty sample has a NaN mean too.
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include "acto/core/error.hpp"
#include "acto/stats/input.hpp"
#include "acto/stats/student_t.hpp"

namespace acto {

/// A sample's size, mean, sample standard deviation (ddof 1) and confidence band [lo, hi] of the mean.
struct MeanBand {
  std::size_t n = 0;
  double mean = std::numeric_limits<double>::quiet_NaN();
  double sd = std::numeric_limits<double>::quiet_NaN();
  double lo = std::numeric_limits<double>::quiet_NaN();
  double hi = std::numeric_limits<double>::quiet_NaN();
};

/// The mean, sd and `level` confidence band (in (0, 1); 0.9: the 90% band) of finite values.
inline MeanBand mean_band(std::span<const double> sample, double level = 0.9) {
  if (!(level > 0 && level < 1)) throw_parameter("confidence level", level, "a value in (0, 1)");
  detail::require_sample("sample", sample, 0);
  MeanBand b;
  b.n = sample.size();
  if (b.n == 0) return b;
  double sum = 0;
  for (double x : sample) sum += x;
  b.mean = sum / static_cast<double>(b.n);
  if (b.n == 1) return b;
  double squares = 0;  // two passes: no cancellation when the spread is small against the mean
  for (double x : sample) squares += (x - b.mean) * (x - b.mean);
  b.sd = std::sqrt(squares / static_cast<double>(b.n - 1));
  const double half = student_t_quantile(0.5 + 0.5 * level, static_cast<double>(b.n - 1)) * b.sd / std::sqrt(static_cast<double>(b.n));
  b.lo = b.mean - half;
  b.hi = b.mean + half;
  return b;
}

}  // namespace acto
