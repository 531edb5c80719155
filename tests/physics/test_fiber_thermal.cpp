// Thermal shape of a soft fiber against the discrete chain's own prediction (SPEC §5).
//
// The bending energy (κ/2ℓ³)Σ|xᵢ₊₁ − 2xᵢ + xᵢ₋₁|² equals (κ/ℓ)Σ(1 − cos θᵢ) for the angles θᵢ
// between consecutive unit segments, so for a free chain the angles are independent with
// weight exp(a cos θ), a = κ/(ℓ kT) = Lp/ℓ. Then ⟨tᵢ·tᵢ₊ₘ⟩ = cᵐ with c = coth a − 1/a in 3D
// and c = I₁(a)/I₀(a) in 2D (the continuum limits exp(−s/Lp), exp(−s/2Lp)), and
// ⟨R²⟩ = ℓ²[n + 2Σₘ (n − m) cᵐ].
//
// Backward Euler damps the fluctuations of a mode of rate λ by 1/(1 + λτ/2): dt is chosen so
// that λτ ≤ 0.03 for the stiffest bending mode. The bias measured is larger: in 2D at lag 1 the
// correlation falls short by 6–8% of 1 − c at dt = 10⁻⁴ s (three seeds, two generators), about
// 2% at dt = 2.5·10⁻⁵ s (it shrinks with dt, so it is the integrator's), hence a budget of 8%.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <acto/mechanics.hpp>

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
  const int fibers = 40, steps = 6000;
#else
  const int fibers = 160, steps = 16000;
#endif
  const double kT = units::kT_default, lp = 0.5;  // Lp = L: strongly bent
  const double kappa = lp * kT, a = lp / 0.1;
  const double c = D == 3 ? 1 / std::tanh(a) - 1 / a : bessel_ratio_i1_i0(a);
  const auto result = simulate<D>(fibers, steps, steps / 4, kappa, 7 + D);
  const int n = 5;
  double r2 = n;
  for (int m = 1; m < n; ++m) r2 += 2 * (n - m) * std::pow(c, m);
  r2 *= 0.01;
  for (int m = 1; m < n; ++m) {
    const double expected = std::pow(c, m);
    const double measured = result.correlation[static_cast<std::size_t>(m - 1)];
    INFO("dimension " << D << ", lag " << m << ": measured " << measured << " ± " << result.correlation_error[static_cast<std::size_t>(m - 1)]
                      << ", discrete chain " << expected << ", continuum " << std::exp(-m * 0.1 / ((D == 3 ? 1 : 2) * lp)));
    // 4 standard errors, plus the integrator's bias (≤ 8% of 1 − cᵐ, measured: see the top).
    CHECK(std::abs(measured - expected) < 4 * result.correlation_error[static_cast<std::size_t>(m - 1)] + 0.08 * (1 - expected));
  }
  INFO("⟨R²⟩ measured " << result.r2 << " ± " << result.r2_error << ", discrete chain " << r2);
  CHECK(std::abs(result.r2 - r2) < 4 * result.r2_error + 0.015 * (0.25 - r2));
}

}  // namespace

TEST_CASE("thermal shape of a soft fiber in 3D: tangent correlation and ⟨R²⟩", "[physics][thermal]") {
  check_thermal_shape<3>();
}

TEST_CASE("thermal shape of a soft fiber in 2D: tangent correlation and ⟨R²⟩", "[physics][thermal]") {
  check_thermal_shape<2>();
}
