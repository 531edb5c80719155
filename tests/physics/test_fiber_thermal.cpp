// Thermal shape of a soft fiber against the discrete chain's own prediction (docs/validation.md).
//
// The bending energy (κ/2ℓ³)Σ|xᵢ₊₁ − 2xᵢ + xᵢ₋₁|² equals (κ/ℓ)Σ(1 − cos θᵢ) for the angles θᵢ
// between consecutive unit segments, a = κ/(ℓ kT) = Lp/ℓ. A chain of independent bond directions
// (a chain of stiff springs) then has independent angles of weight exp(a cos θ), ⟨tᵢ·tᵢ₊ₘ⟩ = cᵐ
// with c = coth a − 1/a in 3D and c = I₁(a)/I₀(a) in 2D. Segments of fixed length, as here
// (and in Cytosim: the constraints are exact and the noise is projected on them), sample instead
// the Boltzmann weight on the constraint manifold with its own surface measure, which is the
// independent bonds' measure times √det(JJᵀ), J the constraints' gradient (equal mobilities:
// JJᵀ is tridiagonal, 2 on the diagonal and −tᵢ·tᵢ₊₁ beside it; the metric factor of rigid
// constraints, Fixman, PNAS 71, 3050, 1974; Hinch, J. Fluid Mech. 271, 219, 1994). It favours
// bent chains: at Lp = 5ℓ, 1 − c is 8% larger in 2D and 5% in 3D than with independent angles.
// The expectations are computed here by weighting independent-angle chains with √det(JJᵀ)
// (importance sampling), and the simulation matches them at dt = 10⁻⁴ and 2.5·10⁻⁵ s alike
// (2D lag 1: 0.8847 ± 0.0011 and 0.8855 ± 0.0012 over 4 s and 2 s, against 0.8851; 3D 0.7904 ±
// 0.0010 against 0.7890; independent angles 0.8936 and 0.7999): the difference is the measure,
// not the integrator. Backward Euler damps the fluctuations of a mode of rate λ by 1/(1 + λτ/2);
// dt is chosen so that λτ ≤ 0.03 for the stiffest bending mode, hence a budget of 2% of 1 − cᵐ.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include <acto/mechanics.hpp>

namespace physics_fiber_thermal {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {

double bessel_ratio_i1_i0(double a) {
  // Power series of I₀ and I₁ (Abramowitz & Stegun 9.6.10), converged for a ≤ 20.
  double i0 = 0, i1 = 0, term0 = 1, term1 = a / 2;
  for (int k = 0; k < 200; ++k) {
    i0 += term0;
    i1 += term1;
    term0 *= (a * a / 4) / ((k + 1.0) * (k + 1.0));
    term1 *= (a * a / 4) / ((k + 1.0) * (k + 2.0));
  }
  return i1 / i0;
}

struct ThermalResult {
  std::vector<double> correlation, correlation_error;  // by lag m = 1..n−1
  double r2 = 0, r2_error = 0;
};

// The constrained chain's expectations (see the top) for n segments of length ℓ: chains of
// independent angles (weight exp(a cos θ)) weighted by √det(JJᵀ), with the weighted estimate's
// standard error; `unweighted` gets the lag-1 correlation of the chains drawn, and its error.
template <int D>
ThermalResult constrained_chain(double a, int n, double segment, int samples, std::pair<double, double>& unweighted) {
  RandomStream random(2026, 12, 17, static_cast<std::uint32_t>(D));
  const auto lags = static_cast<std::size_t>(n - 1);
  std::vector<double> swx(lags + 1, 0), sw2x(lags + 1, 0), sw2x2(lags + 1, 0);
  double total = 0, sw2 = 0, plain = 0, plain2 = 0;
  std::vector<Vec<D>> t(static_cast<std::size_t>(n));
  for (int k = 0; k < samples; ++k) {
    t[0] = Vec<D>::Zero();
    t[0][D - 1] = 1;
    for (int i = 1; i < n; ++i) {
      const Vec<D>& prev = t[static_cast<std::size_t>(i - 1)];
      if constexpr (D == 3) {
        // cos θ by inverting its distribution ∝ exp(a x) on [−1, 1]; the azimuth uniform.
        const double u = random.uniform(), x = 1 + std::log(u + (1 - u) * std::exp(-2 * a)) / a;
        const double phi = 2 * units::pi * random.uniform(), sine = std::sqrt(std::max(0.0, 1 - x * x));
        const Vec<3> e1 = (std::abs(prev[0]) < 0.9 ? prev.cross(Vec<3>::UnitX()) : prev.cross(Vec<3>::UnitY())).normalized();
        const Vec<3> e2 = prev.cross(e1);
        t[static_cast<std::size_t>(i)] = x * prev + sine * (std::cos(phi) * e1 + std::sin(phi) * e2);
      } else {
        double theta;
        do theta = units::pi * (2 * random.uniform() - 1);
        while (random.uniform() > std::exp(a * (std::cos(theta) - 1)));
        t[static_cast<std::size_t>(i)] = Eigen::Rotation2D<double>(theta) * prev;
      }
    }
    // det(JJᵀ) by the tridiagonal recurrence Dₖ = 2Dₖ₋₁ − cₖ₋₁² Dₖ₋₂.
    double before = 1, det = 2;
    for (int i = 1; i < n; ++i) {
      const double c = t[static_cast<std::size_t>(i - 1)].dot(t[static_cast<std::size_t>(i)]);
      const double next = 2 * det - c * c * before;
      before = det;
      det = next;
    }
    const double w = std::sqrt(det);
    total += w;
    sw2 += w * w;
    auto add = [&](std::size_t q, double x) {
      swx[q] += w * x;
      sw2x[q] += w * w * x;
      sw2x2[q] += w * w * x * x;
    };
    for (int m = 1; m < n; ++m) {
      double c = 0;
      for (int i = 0; i + m < n; ++i) c += t[static_cast<std::size_t>(i)].dot(t[static_cast<std::size_t>(i + m)]);
      add(static_cast<std::size_t>(m - 1), c / (n - m));
      if (m == 1) {
        plain += c / (n - 1);
        plain2 += c * c / ((n - 1) * (n - 1));
      }
    }
    Vec<D> end = Vec<D>::Zero();
    for (const auto& b : t) end += segment * b;
    add(lags, end.squaredNorm());
  }
  const double mean1 = plain / samples;
  unweighted = {mean1, std::sqrt((plain2 / samples - mean1 * mean1) / samples)};
  ThermalResult out;
  for (std::size_t q = 0; q <= lags; ++q) {
    const double mean = swx[q] / total;
    const double error = std::sqrt(std::max(0.0, sw2x2[q] - 2 * mean * sw2x[q] + mean * mean * sw2)) / total;
    if (q < lags) {
      out.correlation.push_back(mean);
      out.correlation_error.push_back(error);
    } else {
      out.r2 = mean;
      out.r2_error = error;
    }
  }
  return out;
}

template <int D>
ThermalResult simulate(int fibers, int steps, int burn_in, double kappa, std::uint64_t seed) {
  Scene<D, Bending, Brownian> scene({.medium = {}, .seed = seed}, Bending{}, Brownian{});
  FiberParameters p{.length = 0.5, .segmentation = 0.1, .rigidity = kappa, .radius = 0.0125};
  for (int f = 0; f < fibers; ++f) {
    Vec<D> start = Vec<D>::Zero();
    start[0] = 2.0 * f;  // far apart: they do not interact anyway
    Vec<D> dir = Vec<D>::Zero();
    dir[1] = 1;
    scene.objects().add_fiber(p, start, dir);
  }
  ImplicitEuler integrator({.dt = 1e-4});
  const int n = p.segments();
  // Per-fiber time averages are independent samples: the error is their spread / √fibers.
  std::vector<std::vector<double>> corr(static_cast<std::size_t>(n), std::vector<double>(static_cast<std::size_t>(fibers), 0.0));
  std::vector<double> r2(static_cast<std::size_t>(fibers), 0.0);
  int samples = 0;
  for (int s = 0; s < steps; ++s) {
    integrator.step(scene);
    if (s < burn_in || s % 10) continue;
    ++samples;
    for (int f = 0; f < fibers; ++f) {
      const auto fiber = scene.objects().fiber(static_cast<std::size_t>(f));
      std::vector<Vec<D>> t(static_cast<std::size_t>(n));
      for (int i = 0; i < n; ++i) t[static_cast<std::size_t>(i)] = (fiber.point(i + 1) - fiber.point(i)).normalized();
      for (int m = 1; m < n; ++m) {
        double c = 0;
        for (int i = 0; i + m < n; ++i) c += t[static_cast<std::size_t>(i)].dot(t[static_cast<std::size_t>(i + m)]);
        corr[static_cast<std::size_t>(m)][static_cast<std::size_t>(f)] += c / (n - m);
      }
      r2[static_cast<std::size_t>(f)] += fiber.end_to_end().squaredNorm();
    }
  }
  auto mean_and_error = [&](std::vector<double> v) {
    double m = 0, m2 = 0;
    for (double& x : v) {
      x /= samples;
      m += x;
    }
    m /= fibers;
    for (double x : v) m2 += (x - m) * (x - m);
    return std::pair{m, std::sqrt(m2 / (fibers - 1) / fibers)};
  };
  ThermalResult out;
  for (int m = 1; m < n; ++m) {
    auto [value, error] = mean_and_error(corr[static_cast<std::size_t>(m)]);
    out.correlation.push_back(value);
    out.correlation_error.push_back(error);
  }
  std::tie(out.r2, out.r2_error) = mean_and_error(r2);
  return out;
}

template <int D>
void check_thermal_shape() {
#ifdef ACTO_SANITIZED
  const int fibers = 40, steps = 6000, samples = 20000;
#else
  const int fibers = 160, steps = 16000, samples = 400000;
#endif
  const double kT = units::kT_default, lp = 0.5;  // Lp = L: strongly bent
  const double kappa = lp * kT, a = lp / 0.1;
  const double independent = D == 3 ? 1 / std::tanh(a) - 1 / a : bessel_ratio_i1_i0(a);
  const int n = 5;
  std::pair<double, double> drawn;
  const auto expected = constrained_chain<D>(a, n, 0.1, samples, drawn);
  // The chains drawn follow the independent angles' law (their lag-1 correlation is c, within 4
  // standard errors), and weighted they are more bent.
  CHECK(std::abs(drawn.first - independent) < 4 * drawn.second);
  CHECK(expected.correlation[0] < independent - 10 * expected.correlation_error[0]);
  const auto result = simulate<D>(fibers, steps, steps / 4, kappa, 7 + D);
  for (int m = 1; m < n; ++m) {
    const auto q = static_cast<std::size_t>(m - 1);
    const double target = expected.correlation[q], measured = result.correlation[q];
    const double error = std::hypot(result.correlation_error[q], expected.correlation_error[q]);
    INFO("dimension " << D << ", lag " << m << ": measured " << measured << " ± " << result.correlation_error[q]
                      << ", constrained chain " << target << " ± " << expected.correlation_error[q] << ", independent angles "
                      << std::pow(independent, m) << ", continuum " << std::exp(-m * 0.1 / ((D == 3 ? 1 : 2) * lp)));
    // 4 standard errors, plus the integrator's damping (≤ 2% of 1 − cᵐ: see the top).
    CHECK(std::abs(measured - target) < 4 * error + 0.02 * (1 - target));
  }
  INFO("⟨R²⟩ measured " << result.r2 << " ± " << result.r2_error << ", constrained chain " << expected.r2 << " ± "
                        << expected.r2_error);
  CHECK(std::abs(result.r2 - expected.r2) < 4 * std::hypot(result.r2_error, expected.r2_error) + 0.015 * (0.25 - expected.r2));
}

}  // namespace

TEST_CASE("thermal shape of a soft fiber in 3D: tangent correlation and ⟨R²⟩", "[physics][thermal]") {
  check_thermal_shape<3>();
}

TEST_CASE("thermal shape of a soft fiber in 2D: tangent correlation and ⟨R²⟩", "[physics][thermal]") {
  check_thermal_shape<2>();
}

}  // namespace physics_fiber_thermal
