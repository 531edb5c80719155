#pragma once
// The exponent of a power law y ∝ x^k fitted to measurements: the benchmarks' growth against N
// (docs/performance.md). Least squares of log y against log x.
#include <cmath>
#include <cstddef>
#include <vector>

namespace acto::bench {

/// k of y ∝ x^k (NaN for fewer than two points).
inline double power_law_exponent(const std::vector<double>& x, const std::vector<double>& y) {
  if (x.size() < 2 || y.size() != x.size()) return std::nan("");
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) {
    const double a = std::log(x[i]), b = std::log(y[i]);
    sx += a, sy += b, sxx += a * a, sxy += a * b;
  }
  const double k = static_cast<double>(x.size());
  return (k * sxy - sx * sy) / (k * sxx - sx * sx);
}

}  // namespace acto::bench
