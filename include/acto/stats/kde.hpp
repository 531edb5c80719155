#pragma once
// Gaussian kernel density estimate of a 1-D sample, as scipy.stats.gaussian_kde:
//   p̂(x) = Σ_i w_i φ((x − x_i)/h) / h,   φ(z) = exp(−z²/2)/√(2π),   Σ_i w_i = 1,
// with kernel width h = factor × σ̂, σ̂ the sample standard deviation with ddof = 1 (weighted:
// σ̂² = Σ w_i (x_i − x̄_w)² / (1 − Σ w_i²), NumPy's cov with aweights) and the factor
//   Scott (1992, "Multivariate Density Estimation", Eq. 6.42):   n_eff^(−1/(d+4)),
//   Silverman (1986, "Density Estimation", Eq. 3.31):            (n_eff (d+2)/4)^(−1/(d+4)),
// d = 1 and n_eff = (Σ w_i)² / Σ w_i² (= n without weights), or a factor given by the caller (scipy's
// scalar bw_method). scikit-learn's KernelDensity(bandwidth=h) is the same estimate with
// factor = h / σ̂.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <numbers>
#include <numeric>
#include <span>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/stats/input.hpp"

namespace acto {

/// Rule choosing the bandwidth factor of a GaussianKde from the effective sample size.
enum class BandwidthRule {
  scott,     ///< n_eff^(−1/(d+4)) (scipy's default)
  silverman  ///< (n_eff (d+2)/4)^(−1/(d+4))
};

/// Scott's bandwidth factor n_eff^(−1/(d+4)) (Scott 1992), d the dimension.
inline double scott_factor(double neff, int dim = 1) { return std::pow(neff, -1.0 / (dim + 4)); }

/// Silverman's bandwidth factor (n_eff (d+2)/4)^(−1/(d+4)) (Silverman 1986), d the dimension.
inline double silverman_factor(double neff, int dim = 1) {
  return std::pow(neff * (dim + 2.0) / 4.0, -1.0 / (dim + 4));
}

/// Gaussian kernel density estimate of a 1-D sample (scipy.stats.gaussian_kde, d = 1).
class GaussianKde {
 public:
  /// Estimate with a rule's factor; weights (optional, ≥ 0, any scale) as many as the sample.
  explicit GaussianKde(std::span<const double> sample, BandwidthRule rule = BandwidthRule::scott,
                       std::span<const double> weights = {}) {
    init(sample, weights);
    set_factor(rule == BandwidthRule::scott ? scott_factor(neff_) : silverman_factor(neff_));
  }
  /// Estimate with a given factor > 0: kernel width = factor × sample std (scipy's scalar
  /// bw_method).
  GaussianKde(std::span<const double> sample, double factor, std::span<const double> weights = {}) {
    require_positive("bandwidth factor", factor);
    init(sample, weights);
    set_factor(factor);
  }

  /// Density p̂(x), in 1/(unit of the sample).
  double operator()(double x) const {
    // terms beyond 40 h are exp(−800) = 0 in double precision: skipping them is exact
    const double reach = 40.0 * bandwidth_;
    const auto first = std::lower_bound(points_.begin(), points_.end(), x - reach);
    const auto last = std::upper_bound(first, points_.end(), x + reach);
    const double inv_h = 1.0 / bandwidth_;
    double sum = 0.0;
    for (auto it = first; it != last; ++it) {
      const double z = (x - *it) * inv_h;
      sum += weights_[static_cast<std::size_t>(it - points_.begin())] * std::exp(-0.5 * z * z);
    }
    return sum * inv_h / std::sqrt(2.0 * std::numbers::pi);
  }
  /// Density at each point.
  std::vector<double> evaluate(std::span<const double> x) const {
    std::vector<double> out(x.size());
    std::transform(x.begin(), x.end(), out.begin(), [this](double v) { return (*this)(v); });
    return out;
  }
  /// Probability mass in [lo, hi] (±infinity allowed): Σ w_i [Φ((hi−x_i)/h) − Φ((lo−x_i)/h)].
  double integrate_box(double lo, double hi) const {
    const double s = 1.0 / (bandwidth_ * std::numbers::sqrt2);
    double sum = 0.0;
    for (std::size_t i = 0; i < points_.size(); ++i)
      sum += weights_[i] * 0.5 *
             (std::erfc(-(hi - points_[i]) * s) - std::erfc(-(lo - points_[i]) * s));
    return sum;
  }
  /// `count` ≥ 2 evenly spaced points from min − cut·h to max + cut·h (seaborn's cut = 3 default).
  std::vector<double> grid(std::size_t count, double cut = 3.0) const {
    if (count < 2) throw_parameter("grid points", count, ">= 2");
    require_non_negative("grid cut", cut);
    const double lo = points_.front() - cut * bandwidth_, hi = points_.back() + cut * bandwidth_;
    std::vector<double> out(count);
    const double step = (hi - lo) / static_cast<double>(count - 1);
    for (std::size_t i = 0; i < count; ++i) out[i] = lo + step * static_cast<double>(i);
    out.back() = hi;
    return out;
  }

  /// Bandwidth factor (kernel width / sample std).
  double factor() const { return factor_; }
  /// Kernel width h = factor × sample std, in the unit of the sample (scipy: √covariance).
  double bandwidth() const { return bandwidth_; }
  /// Sample standard deviation σ̂ (ddof = 1, weighted as NumPy's cov with aweights).
  double sample_std() const { return std_; }
  /// Effective sample size n_eff = (Σ w)² / Σ w².
  double neff() const { return neff_; }
  /// Number of sample points.
  std::size_t size() const { return points_.size(); }

 private:
  void init(std::span<const double> sample, std::span<const double> weights) {
    detail::require_sample("sample", sample, 2);
    const std::size_t n = sample.size();
    std::vector<double> w;
    if (weights.empty()) {
      w.assign(n, 1.0 / static_cast<double>(n));
    } else {
      if (weights.size() != n)
        throw_parameter("weights size", weights.size(), "the sample size " + detail::to_text(n));
      for (std::size_t i = 0; i < n; ++i) {
        if (!(std::isfinite(weights[i]) && weights[i] >= 0))
          throw_parameter("weights[" + detail::to_text(i) + "]", weights[i], "a finite value >= 0");
      }
      const double total = std::accumulate(weights.begin(), weights.end(), 0.0);
      if (!(total > 0)) throw_parameter("weights sum", total, "> 0");
      w.resize(n);
      for (std::size_t i = 0; i < n; ++i) w[i] = weights[i] / total;
    }
    double sum_w2 = 0.0, mean = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      sum_w2 += w[i] * w[i];
      mean += w[i] * sample[i];
    }
    neff_ = 1.0 / sum_w2;
    if (!(neff_ > 1.0 + 1e-12))
      throw_parameter("effective sample size", neff_, "> 1 (more than one point with weight > 0)");
    double ss = 0.0;
    for (std::size_t i = 0; i < n; ++i) ss += w[i] * (sample[i] - mean) * (sample[i] - mean);
    std_ = std::sqrt(ss / (1.0 - sum_w2));
    if (!(std_ > 0))
      throw_parameter("bandwidth", 0.0, "> 0: the sample has zero variance (all values equal)");
    // sort points (weights alongside) so evaluation visits only the kernels in reach
    std::vector<std::size_t> order(n);
    std::iota(order.begin(), order.end(), std::size_t{0});
    std::sort(order.begin(), order.end(),
              [&](std::size_t a, std::size_t b) { return sample[a] < sample[b]; });
    points_.resize(n);
    weights_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      points_[i] = sample[order[i]];
      weights_[i] = w[order[i]];
    }
  }
  void set_factor(double factor) {
    factor_ = factor;
    bandwidth_ = factor * std_;
    if (!(std::isfinite(bandwidth_) && bandwidth_ > 0))
      throw_parameter("bandwidth", bandwidth_, "a finite value > 0");
  }

  std::vector<double> points_;   // sorted sample
  std::vector<double> weights_;  // normalised weights, in the order of points_
  double neff_ = 0, std_ = 0, factor_ = 0, bandwidth_ = 0;
};

}  // namespace acto
