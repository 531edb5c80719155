#pragma once
// What the statistical tests share: fewer samples under the sanitizers (CONTRIBUTING.md: their
// tolerances widen by the square root of the samples lost) and the mean of independent samples
// with its standard error.
#include <cmath>
#include <vector>

namespace acto::testing {

#ifdef ACTO_SANITIZED
inline constexpr bool sanitized = true;
#else
inline constexpr bool sanitized = false;
#endif

/// `shrink` in a sanitizer build, 1 otherwise: there a test takes 1/shrink of its samples.
constexpr int sanitizer_scale(int shrink) { return sanitized ? shrink : 1; }

/// The mean of independent samples and its standard error, √(Σ(x − m)² / (n − 1) / n).
struct MeanError {
  double mean = 0, error = 0;
};

inline MeanError mean_error(const std::vector<double>& x) {
  double s = 0, ss = 0;
  for (double v : x) s += v;
  const double n = static_cast<double>(x.size()), m = s / n;
  for (double v : x) ss += (v - m) * (v - m);
  return {m, std::sqrt(ss / (n - 1) / n)};
}

}  // namespace acto::testing
