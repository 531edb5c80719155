#pragma once
// Empirical cumulative distribution function of a sample x_1..x_n:
//   F_n(x) = #{i : x_i ≤ x} / n   (right-continuous step function; e.g. van der Vaart 1998,
//   "Asymptotic Statistics", §19.1),
// stored as the sorted values x_(1) ≤ … ≤ x_(n) with F = i/n at x_(i) (ties kept: at a repeated
// value the last of its steps is the value of F there).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/stats/input.hpp"

namespace acto {

/// Empirical cumulative distribution function of a sample (finite values, at least one).
class Ecdf {
 public:
  /// Sorts a copy of the sample.
  explicit Ecdf(std::span<const double> sample) : sorted_(sample.begin(), sample.end()) {
    detail::require_sample("sample", sample, 1);
    std::sort(sorted_.begin(), sorted_.end());
  }

  /// Sorted sample values x_(1) ≤ … ≤ x_(n).
  const std::vector<double>& values() const { return sorted_; }
  /// F at the sorted values: i/n for i = 1..n.
  std::vector<double> probabilities() const {
    std::vector<double> p(sorted_.size());
    for (std::size_t i = 0; i < p.size(); ++i) p[i] = fraction(i + 1);
    return p;
  }
  /// F_n(x): the fraction of the sample ≤ x.
  double operator()(double x) const {
    return fraction(static_cast<std::size_t>(
        std::upper_bound(sorted_.begin(), sorted_.end(), x) - sorted_.begin()));
  }
  /// F_n at each point.
  std::vector<double> evaluate(std::span<const double> x) const {
    std::vector<double> out(x.size());
    std::transform(x.begin(), x.end(), out.begin(), [this](double v) { return (*this)(v); });
    return out;
  }
  /// Survival function 1 − F_n(x): the fraction of the sample > x.
  double survival(double x) const {
    return fraction(static_cast<std::size_t>(
        sorted_.end() - std::upper_bound(sorted_.begin(), sorted_.end(), x)));
  }
  /// Generalised inverse: the smallest x_(i) with F_n(x_(i)) = i/n ≥ p, p in [0, 1].
  double quantile(double p) const {
    require_in_range("probability", p, 0.0, 1.0);
    const std::size_t n = sorted_.size();
    auto i = static_cast<std::size_t>(std::ceil(p * static_cast<double>(n)));
    i = std::clamp<std::size_t>(i, 1, n);
    while (i > 1 && fraction(i - 1) >= p) --i;  // ceil may round up past an exact i/n
    while (i < n && fraction(i) < p) ++i;
    return sorted_[i - 1];
  }
  /// Sample size n.
  std::size_t size() const { return sorted_.size(); }

 private:
  double fraction(std::size_t count) const {
    return static_cast<double>(count) / static_cast<double>(sorted_.size());
  }
  std::vector<double> sorted_;
};

}  // namespace acto
