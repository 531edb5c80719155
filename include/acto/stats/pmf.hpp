#pragma once
// Potential of mean force of a reaction coordinate ξ from its probability density:
//   U(ξ) = −ln P(ξ)   (in units of kT; Kirkwood 1935, J. Chem. Phys. 3, 300),
// P estimated with a Gaussian kernel density estimate (acto/stats/kde.hpp) on a grid of ξ.
// U is defined up to an additive constant: by default it is the plain −ln P (so that
// ∫ exp(−U) dξ = 1); PmfOptions::zero_minimum shifts it so that its minimum over the grid is 0.
// Where P = 0 (far beyond the sample, where every kernel underflows) U = +infinity; those points
// are left out of the minimum, and an all-zero density stays all +infinity.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>
#include <string>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/stats/kde.hpp"

namespace acto {

/// Options of a potential of mean force.
struct PmfOptions {
  bool zero_minimum = false;  ///< shift U so that its minimum over the grid is 0
};

/// A potential of mean force on a grid: ξ, the density P(ξ) and U(ξ) = −ln P(ξ) in kT.
struct Pmf {
  std::vector<double> xi;       ///< grid of the reaction coordinate (unit of the sample)
  std::vector<double> density;  ///< P(ξ), 1/(unit of ξ)
  std::vector<double> energy;   ///< U(ξ), kT; +infinity where P = 0
};

/// U = −ln P for each density value (≥ 0, finite), kT; +infinity where P = 0.
inline std::vector<double> pmf_from_density(std::span<const double> density,
                                            PmfOptions options = {}) {
  std::vector<double> u(density.size());
  double lowest = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < density.size(); ++i) {
    const double p = density[i];
    if (!(std::isfinite(p) && p >= 0))
      throw_parameter("density[" + detail::to_text(i) + "]", p, "a finite value >= 0");
    u[i] = p > 0 ? -std::log(p) : std::numeric_limits<double>::infinity();
    lowest = std::min(lowest, u[i]);
  }
  if (options.zero_minimum && std::isfinite(lowest))
    for (double& v : u) v -= lowest;
  return u;
}

/// U(ξ) on the given grid from a kernel density estimate.
inline Pmf potential_of_mean_force(const GaussianKde& kde, std::span<const double> grid,
                                   PmfOptions options = {}) {
  detail::require_sample("grid", grid, 1);
  Pmf out;
  out.xi.assign(grid.begin(), grid.end());
  out.density = kde.evaluate(grid);
  out.energy = pmf_from_density(out.density, options);
  return out;
}

/// U(ξ) of a sample on `grid_points` points from min − 3h to max + 3h, the bandwidth by `rule`.
inline Pmf potential_of_mean_force(std::span<const double> sample, std::size_t grid_points = 200,
                                   BandwidthRule rule = BandwidthRule::scott,
                                   PmfOptions options = {}) {
  const GaussianKde kde(sample, rule);
  const std::vector<double> grid = kde.grid(grid_points);
  return potential_of_mean_force(kde, grid, options);
}

}  // namespace acto
