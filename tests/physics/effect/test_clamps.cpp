// Clamps against their exact laws (effect/clamps.hpp, docs/validation.md):
//  - a bead held by a clamp of stiffness k fluctuates by ⟨δx²⟩ = kT/k per axis and gives way by
//    F/k under a load F. Backward Euler samples a linear mode of rate λ = k/ξ with variance
//    (kT/k)/(1 + λτ/2) exactly (x' = (x + ξ⁻¹τF + noise)/(1 + λτ)), and its mean F/k exactly;
//  - a free bead pulled by a constant force F drifts by F t/ξ (exactly, per step: no stiffness);
//  - a filament fixed exactly at its minus end and pulled by F at its plus end reaches the mean
//    extension of the chain acto simulates: n rigid bonds of length ℓ, bending energy
//    (κ/ℓ) Σ (1 − tᵢ·tᵢ₋₁), the load −F ℓ Σ tᵢ·x̂, and fixed lengths that sample the constraint
//    manifold's own measure, √det(J W Jᵀ) times that of independent bonds (docs/numerics.md; with
//    the minus end fixed, W drops its point: JWJᵀ is tridiagonal with 1 then 2 on the diagonal and
//    −tᵢ·tᵢ₊₁ beside it). Its expectation is computed here by Metropolis sampling of the bonds
//    (checked on one bond against the Langevin function coth b − 1/b). The constrained step has a
//    first-order time-step bias (the restoration after a noisy step: ~1.2 % of L per 10 ms here,
//    measured at τ = 20, 10, 5 and 2.5 ms); the test removes it by Richardson extrapolation,
//    2x(τ/2) − x(τ), and compares within 4 standard errors (independent bonds, without the metric
//    factor, would reach 0.844 L instead of 0.836 L: closer than this test resolves). (Marko–Siggia's
//    continuum interpolation, F Lp/kT = ¼(1 − x/L)⁻² − ¼ + x/L, gives 0.837 L at F Lp/kT = 10:
//    for a chain two persistence lengths long in five bonds it is no law to test against.)
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include <acto/effect/clamps.hpp>
#include <acto/mechanics.hpp>

#include "../../support/statistics.hpp"

namespace physics_clamps {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
using acto::testing::MeanError;
using acto::testing::mean_error;
constexpr int scale = acto::testing::sanitizer_scale(8);

// log √det(J W Jᵀ) for bonds t with the first point fixed: Dₖ = aₖ Dₖ₋₁ − cₖ₋₁² Dₖ₋₂, a = 1, 2, 2, …
double log_metric(const std::vector<Vec3>& t) {
  double before = 1, det = 1;
  for (std::size_t i = 1; i < t.size(); ++i) {
    const double c = t[i - 1].dot(t[i]);
    const double next = 2 * det - c * c * before;
    before = det;
    det = next;
  }
  return 0.5 * std::log(det);
}

// ⟨Σ tᵢ·x̂⟩ / n for n bonds of weight exp(a Σ tᵢ·tᵢ₋₁ + b Σ tᵢ·x̂) (× the metric), by Metropolis:
// single-bond turns and pivots of the chain's tail, each by an isotropic random rotation (a
// symmetric proposal); the error from 40 batch means.
MeanError chain_extension(int n, double a, double b, bool metric, long sweeps, std::uint64_t seed) {
  RandomStream random(seed, 0, 0, 0);
  std::vector<Vec3> t(static_cast<std::size_t>(n), Vec3::UnitX()), trial;
  auto log_weight = [&](const std::vector<Vec3>& u) {
    double w = metric ? log_metric(u) : 0.0;
    for (std::size_t i = 0; i < u.size(); ++i) w += b * u[i][0] + (i ? a * u[i].dot(u[i - 1]) : 0.0);
    return w;
  };
  double current = log_weight(t);
  const double step = 0.5 / std::sqrt(a + b + 1);
  const int batches = 40;
  std::vector<double> batch(batches, 0.0);
  const long burn_in = sweeps / 10, counted = sweeps - burn_in;
  for (long s = 0; s < sweeps; ++s) {
    for (int move = 0; move < 2 * n; ++move) {
      const auto i = static_cast<std::size_t>(random.below(static_cast<std::uint32_t>(n)));
      Vec3 w(random.gaussian(), random.gaussian(), random.gaussian());
      w *= step;
      const Eigen::Matrix3d turn = Eigen::AngleAxisd(w.norm(), w.normalized()).toRotationMatrix();
      trial = t;
      const std::size_t last = move % 2 ? t.size() : i + 1;  // a pivot turns the tail from bond i
      for (std::size_t j = i; j < last; ++j) trial[j] = (turn * t[j]).normalized();
      const double proposed = log_weight(trial);
      if (std::log(random.uniform_open0()) < proposed - current) {
        t.swap(trial);
        current = proposed;
      }
    }
    if (s < burn_in) continue;
    double x = 0;
    for (const auto& v : t) x += v[0];
    batch[static_cast<std::size_t>((s - burn_in) * batches / counted)] += x / n / static_cast<double>(counted / batches);
  }
  return mean_error(batch);
}

// Mean extension along x / L of `fibers` filaments, minus end fixed, plus end pulled by F along x.
MeanError simulated_extension(const FiberParameters& p, double force, int fibers, double dt, double time, std::uint64_t seed) {
  Scene<3, Bending, Brownian, Clamps<3>> scene({.medium = {}, .seed = seed}, Bending{}, Brownian{}, Clamps<3>{});
  auto& clamps = scene.effect<Clamps<3>>();
  for (int f = 0; f < fibers; ++f) {
    scene.objects().add_fiber(p, Vec3(0, 2.0 * f, 0), Vec3(1, 0, 0));
    clamps.fix(scene.objects(), ScenePoint::minus_end(static_cast<std::size_t>(f)));
    clamps.pull(scene.objects(), ScenePoint::plus_end(static_cast<std::size_t>(f)), Vec3(force, 0, 0));
  }
  ImplicitEuler integrate({.dt = dt});
  const auto steps = static_cast<long>(std::round(time / dt)), burn_in = steps / 10;
  std::vector<double> extension(static_cast<std::size_t>(fibers), 0.0);
  long samples = 0;
  for (long s = 0; s < steps; ++s) {
    integrate.step(scene);
    if (s < burn_in || s % 5) continue;
    ++samples;
    for (int f = 0; f < fibers; ++f)
      extension[static_cast<std::size_t>(f)] += scene.objects().fiber(static_cast<std::size_t>(f)).end_to_end()[0] / p.length;
  }
  for (double& e : extension) e /= static_cast<double>(samples);
  return mean_error(extension);  // per-filament time averages: independent
}
}  // namespace

TEST_CASE("a clamped bead holds within kT/k per axis and gives way by F/k under a load", "[physics][clamps]") {
  using S = Scene<3, Brownian, Clamps<3>>;
  S scene({.medium = {}, .seed = 21}, Brownian{}, Clamps<3>{});
  auto& o = scene.objects();
  auto& clamps = scene.effect<Clamps<3>>();
  const double radius = 0.05, k = 10, load = 0.05, dt = 0.001;
  const int beads = 200 / scale, steps = 20000 / scale, burn_in = 500;
  for (int b = 0; b < beads; ++b) {
    const Vec3 target(0, 1.0 * b, 0);
    o.add_solid({target}, {radius});
    clamps.hold(o, ScenePoint::solid(static_cast<std::size_t>(b)), target, k);
    clamps.pull(o, ScenePoint::solid(static_cast<std::size_t>(b)), Vec3(load, 0, 0));
  }
  const double drag = 6 * units::pi * o.medium().viscosity * radius, lambda = k / drag;
  const double variance = o.medium().kT / k / (1 + lambda * dt / 2);
  std::vector<double> offset(static_cast<std::size_t>(beads), 0.0), spread(offset);
  ImplicitEuler integrate({.dt = dt});
  for (int s = 0; s < burn_in + steps; ++s) {
    integrate.step(scene);
    if (s < burn_in) continue;
    for (std::size_t b = 0; b < static_cast<std::size_t>(beads); ++b) {
      const Vec3 d = clamps.position(o, b) - clamps.target(b);
      offset[b] += d[0] / steps;
      spread[b] += (d[1] * d[1] + d[2] * d[2]) / 2 / steps;
    }
  }
  const MeanError x = mean_error(offset), v = mean_error(spread);
  INFO("offset " << x.mean << " ± " << x.error << " µm against F/k = " << load / k << "; variance " << v.mean << " ± " << v.error
                 << " µm² against kT/k/(1 + λτ/2) = " << variance);
  CHECK(std::abs(x.mean - load / k) < 5 * x.error);
  CHECK(std::abs(v.mean - variance) < 5 * v.error);
#ifndef ACTO_SANITIZED
  CHECK(x.error < 0.05 * load / k);  // the test can tell F/k from 0 or 2F/k
  CHECK(v.error < 0.02 * variance);
#endif
}

TEST_CASE("a free bead pulled by a constant force drifts at F/ξ", "[physics][clamps]") {
  using S = Scene<3, Brownian, Clamps<3>>;
  S scene({.medium = {}, .seed = 22}, Brownian{}, Clamps<3>{});
  auto& o = scene.objects();
  const double radius = 0.05, force = 0.05, dt = 0.01, time = 20;
  const int beads = 200 / scale;
  for (int b = 0; b < beads; ++b) {
    o.add_solid({Vec3(0, 1.0 * b, 0)}, {radius});
    scene.effect<Clamps<3>>().pull(o, ScenePoint::solid(static_cast<std::size_t>(b)), Vec3(force, 0, 0));
  }
  ImplicitEuler integrate({.dt = dt});
  for (int s = 0; s < static_cast<int>(time / dt); ++s) integrate.step(scene);
  std::vector<double> drift;
  for (std::size_t b = 0; b < static_cast<std::size_t>(beads); ++b) drift.push_back(o.point(b)[0] / time);
  const double drag = 6 * units::pi * o.medium().viscosity * radius;
  const MeanError v = mean_error(drift);
  const double expected_error = std::sqrt(2 * o.medium().kT / drag / time / beads);
  INFO("drift " << v.mean << " ± " << v.error << " µm/s against F/ξ = " << force / drag);
  CHECK(std::abs(v.mean - force / drag) < 5 * expected_error);
  CHECK(v.error == Approx(expected_error).epsilon(scale == 1 ? 0.3 : 0.6));  // and the spread is the thermal one
}

TEST_CASE("a filament fixed at one end and pulled at the other reaches the chain's force–extension law", "[physics][clamps][thermal]") {
  // L = 1 µm in 5 bonds of 0.2 µm, Lp = 0.5 µm (a = Lp/ℓ = 2.5), F = 0.084 pN (F Lp/kT = 10, b = Fℓ/kT = 4).
  const double kT = units::kT_default, lp = 0.5, force = 0.084;
  const FiberParameters p{.length = 1.0, .segmentation = 0.2, .rigidity = lp * kT, .radius = 0.0125};
  const int n = p.segments();
  const double a = lp / (p.length / n), b = force * (p.length / n) / kT;
  // The sampler on one bond: the Langevin function.
  const MeanError one = chain_extension(1, 0, b, false, 200000 / scale, 1);
  CHECK(std::abs(one.mean - (1 / std::tanh(b) - 1 / b)) < 5 * one.error);
  const MeanError expected = chain_extension(n, a, b, true, 400000 / scale, 2);
  const MeanError independent = chain_extension(n, a, b, false, 400000 / scale, 3);
  CHECK(independent.mean - expected.mean > 5 * std::hypot(independent.error, expected.error));  // the metric matters
  const int fibers = 64 / scale;
  const double time = 150.0 / scale, dt = 0.004;
  const MeanError coarse = simulated_extension(p, force, fibers, dt, time, 31);
  const MeanError fine = simulated_extension(p, force, fibers, dt / 2, time, 32);
  const double extrapolated = 2 * fine.mean - coarse.mean;
  const double error = std::sqrt(4 * fine.error * fine.error + coarse.error * coarse.error);
  INFO("x/L at τ = " << dt << ": " << coarse.mean << " ± " << coarse.error << ", at τ/2: " << fine.mean << " ± " << fine.error
                     << "; extrapolated " << extrapolated << " ± " << error << "; the chain: " << expected.mean << " ± "
                     << expected.error << " (independent bonds " << independent.mean << ")");
  CHECK(std::abs(extrapolated - expected.mean) < 4 * std::hypot(error, expected.error));
  CHECK(coarse.mean > fine.mean - 3 * std::hypot(coarse.error, fine.error));  // the bias is first order, positive
#ifndef ACTO_SANITIZED
  CHECK(error < 0.1 * (1 - expected.mean));  // the test resolves the extension's deficit to 10%
#endif
}

}  // namespace physics_clamps
