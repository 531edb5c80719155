// The compensated noise (integrate/noise_scheme.hpp, docs/numerics.md): for linear forces the
// step's stationary covariance is kT(−K)⁻¹ at any τ, where Cytosim's noise with θ = 1 keeps
// 2/(2 + λτ) of a mode's variance. Checked on exactly linear systems, a crosslinker between the
// midpoints of two one-segment fibers (the constraints leave a midpoint's translation linear:
// the link is a spring between two free beads of drag ξ) and a bead held outside a box's wall
// by a constant pull (the wall's spring exactly linear there), at τ = 4 and 16 ms; and on the paper's free filament, whose
// length constraints are not linear.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include <acto/mechanics.hpp>

#include "../../support/statistics.hpp"

namespace physics_integrate_compensated_noise {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
using acto::testing::MeanError;
using acto::testing::mean_error;
constexpr int scale = acto::testing::sanitizer_scale(8);  // sanitizer builds: 8× fewer samples, tolerances √8 wider

// Per-axis variance of a crosslinker's extension over kT/k: `pairs` independent links, each
// averaged over `steps` steps after a burn-in of 20 relaxation times.
MeanError link_variance(NoiseScheme noise, double dt, int pairs, int steps) {
  const Hand<Binder> hand{.binding_rate = 0, .binding_range = 0.02, .unbinding = {.rate = 0}};  // stays bound
  const double k = 250;
  Scene<3, Bending, Brownian, Crosslinkers> scene({.medium = {}, .seed = 38}, Bending{}, Brownian{},
                                                  Crosslinkers(static_cast<std::size_t>(pairs), Box<3>(1000.0), {.stiffness = k}, hand, hand));
  auto& o = scene.objects();
  auto& xl = scene.effect<Crosslinkers>();
  const FiberParameters p{.length = 0.2, .segmentation = 0.2};  // one segment
  for (int i = 0; i < pairs; ++i) {
    const Vec3 base(3.0 * i, 0, 0);
    o.add_fiber(p, base + Vec3(0, -0.1, 0), Vec3(0, 1, 0));
    o.add_fiber(p, base + Vec3(-0.1, 0, 0.01), Vec3(1, 0, 0));
    xl.attach(o, static_cast<std::size_t>(i), 0, static_cast<std::size_t>(2 * i), 0.1, 1.0);
    xl.attach(o, static_cast<std::size_t>(i), 1, static_cast<std::size_t>(2 * i + 1), 0.1, 1.0);
  }
  ImplicitEuler integrate({.dt = dt, .noise = noise});
  const double rate = 2 * k / fiber_drag(p.length, p.radius, units::viscosity_paper);
  const int burn = static_cast<int>(std::ceil(20 / (rate * dt)));
  std::vector<double> sum(static_cast<std::size_t>(pairs), 0.0);
  for (int s = 0; s < burn + steps; ++s) {
    integrate.step(scene);
    if (s < burn) continue;
    for (int i = 0; i < pairs; ++i)
      sum[static_cast<std::size_t>(i)] += xl.force_on_hand_a(o, static_cast<std::size_t>(i)).squaredNorm() / (3 * k * units::kT_default);
  }
  for (double& v : sum) v /= steps;
  return mean_error(sum);
}

// Per-axis variance of beads in a harmonic confinement k over kT/k: each bead pulled out through
// a corner of the box by a constant force F per axis, so that it sits F/k = 0.1 µm (15 spreads
// √(kT/k)) outside every face, where the wall's spring is exactly linear (inside it would be free).
MeanError well_variance(NoiseScheme noise, double dt, int beads, int steps, double* rate_dt) {
  const double k = 100, radius = 0.006, pull = 10, half = 1;
  using Scene3 = Scene<3, Confinement<Box<3>>, Brownian, Clamps<3>>;
  Scene3 scene({.medium = {}, .seed = 39}, Confinement<Box<3>>(Box<3>(2 * half), k), Brownian{}, Clamps<3>{});
  const Vec3 rest = Vec3::Constant(half + pull / k);
  for (int i = 0; i < beads; ++i) {
    const std::size_t s = scene.objects().add_solid({rest}, {radius});
    scene.effect<Clamps<3>>().pull(scene.objects(), ScenePoint::solid(s), Vec3::Constant(pull));
  }
  *rate_dt = k / (6 * units::pi * units::viscosity_paper * radius) * dt;
  ImplicitEuler integrate({.dt = dt, .noise = noise});
  const int burn = static_cast<int>(std::ceil(20 / *rate_dt));
  std::vector<double> sum(static_cast<std::size_t>(beads), 0.0);
  for (int s = 0; s < burn + steps; ++s) {
    integrate.step(scene);
    if (s < burn) continue;
    for (int i = 0; i < beads; ++i)
      sum[static_cast<std::size_t>(i)] += (Vec3(scene.objects().point(static_cast<std::size_t>(i))) - rest).squaredNorm() * k / (3 * units::kT_default);
  }
  for (double& v : sum) v /= steps;
  return mean_error(sum);
}

// 1 − ⟨cos⟩ of consecutive segments of free paper filaments (5 segments of 0.1 µm), per-fiber
// time averages over 0.5 s, against the chain of independent angles, coth a − 1/a (a = κ/ℓkT).
MeanError bending_fluctuation(NoiseScheme noise, double dt, int fibers) {
  Scene<3, Bending, Brownian> scene({.medium = {}, .seed = 40}, Bending{}, Brownian{});
  const FiberParameters p{};
  for (int f = 0; f < fibers; ++f) scene.objects().add_fiber(p, Vec3(2.0 * f, 0, 0), Vec3(0, 1, 0));
  ImplicitEuler integrate({.dt = dt, .noise = noise});
  const int n = p.segments(), burn = static_cast<int>(std::lround(0.02 / dt)), steps = static_cast<int>(std::lround(0.5 / dt));
  std::vector<double> sum(static_cast<std::size_t>(fibers), 0.0);
  for (int s = 0; s < burn + steps; ++s) {
    integrate.step(scene);
    if (s < burn) continue;
    for (int f = 0; f < fibers; ++f) {
      const auto fiber = scene.objects().fiber(static_cast<std::size_t>(f));
      double c = 0;
      for (int i = 0; i + 1 < n; ++i)
        c += (fiber.point(i + 1) - fiber.point(i)).normalized().dot((fiber.point(i + 2) - fiber.point(i + 1)).normalized());
      sum[static_cast<std::size_t>(f)] += 1 - c / (n - 1);
    }
  }
  const double a = p.rigidity / ((p.length / n) * units::kT_default), exact = 1 - (1 / std::tanh(a) - 1 / a);
  for (double& v : sum) v /= steps * exact;
  return mean_error(sum);
}

struct UserSpring {  // a user's effect: a stiffness, no add_thermal_force
  static constexpr std::string_view name = "UserSpring";
  void add_force(const Objects<3>& o, Coordinates& f) const { f.head<3>() -= 10 * Vec3(o.point(0)); }
  void add_stiffness(const Objects<3>&, const Coordinates& v, Coordinates& out) const { out.head<3>() -= 10 * v.head<3>(); }
};
}  // namespace

TEST_CASE("compensated noise: a crosslinker's variance is kT/k at 4 and 16 ms", "[physics][integrate][noise]") {
  const double dt = GENERATE(0.004, 0.016);
  CAPTURE(dt);
  // 64 links × 3200 steps × 3 axes; the link's step-to-step correlation is g = 1/(1 + λτ) ≤ 0.26:
  // about 5.7·10⁵ independent squares, a standard error of 0.2% (asserted below 0.3%), so a
  // bias of 2% is ten of them.
  const MeanError e = link_variance(NoiseScheme::compensated, dt, 64, 3200 / scale);
  INFO("variance / (kT/k) = " << e.mean << " ± " << e.error);
  CHECK(e.error < 0.003 * std::sqrt(scale));
  CHECK(std::abs(e.mean - 1) < 0.02 * std::sqrt(scale));
  // The same with Cytosim's noise: 2/(2 + λτ) of it, which the test tells apart.
  const MeanError c = link_variance(NoiseScheme::cytosim, dt, 64, 3200 / scale);
  const double h = 2 * 250 / fiber_drag(0.2, 0.0125, units::viscosity_paper) * dt;
  INFO("cytosim: " << c.mean << " ± " << c.error << ", predicted " << 2 / (2 + h));
  CHECK(std::abs(c.mean - 2 / (2 + h)) < 4 * c.error + 0.01);
}

TEST_CASE("compensated noise: a bead against a confinement wall has variance kT/k at 4 and 16 ms", "[physics][integrate][noise]") {
  const double dt = GENERATE(0.004, 0.016);
  CAPTURE(dt);
  double h = 0;
  // 256 beads × 1600 steps × 3 axes, g = 1/(1 + λτ) ≤ 0.13 (λτ = 7.1 at 4 ms): 1.2·10⁶
  // independent squares, a standard error of 0.13% (asserted below 0.25%).
  const MeanError e = well_variance(NoiseScheme::compensated, dt, 256, 1600 / scale, &h);
  INFO("λτ = " << h << ", variance / (kT/k) = " << e.mean << " ± " << e.error);
  CHECK(e.error < 0.0025 * std::sqrt(scale));
  CHECK(std::abs(e.mean - 1) < 0.02 * std::sqrt(scale));
  const MeanError c = well_variance(NoiseScheme::cytosim, dt, 256, 1600 / scale, &h);
  INFO("cytosim: " << c.mean << " ± " << c.error << ", predicted " << 2 / (2 + h));
  CHECK(std::abs(c.mean - 2 / (2 + h)) < 4 * c.error + 0.01);
}

TEST_CASE("compensated noise: a free filament's bending fluctuations at 4 ms, constraints and all", "[physics][integrate][noise]") {
  // The length constraints are not linear: restoring them after a step takes some of the
  // fluctuation (docs/numerics.md), −11% at 4 ms (−75% with Cytosim's noise). Asserted: within
  // 15% of coth a − 1/a, and at least five times closer than Cytosim's noise; the standard error
  // of each ratio (128 fibers' time averages) is about 0.5%.
  const MeanError e = bending_fluctuation(NoiseScheme::compensated, 0.004, 128 / scale);
  const MeanError c = bending_fluctuation(NoiseScheme::cytosim, 0.004, 128 / scale);
  INFO("(1 − ⟨cos⟩) / (1 − (coth a − 1/a)): compensated " << e.mean << " ± " << e.error << ", cytosim " << c.mean << " ± " << c.error);
  CHECK(e.error < 0.01 * std::sqrt(scale));
  CHECK(std::abs(e.mean - 1) < 0.15);
  CHECK(std::abs(e.mean - 1) < std::abs(c.mean - 1) / 5);
}

TEST_CASE("compensated noise: an effect with a stiffness but no random force is an error", "[physics][integrate][noise]") {
  Scene<3, Brownian, UserSpring> scene({.medium = {}, .seed = 1}, Brownian{}, UserSpring{});
  scene.objects().add_solid({Vec3::Zero()}, {0.01});
  ImplicitEuler cytosim({.dt = 0.004});
  CHECK_NOTHROW(cytosim.step(scene));
  ImplicitEuler compensated({.dt = 0.004, .noise = NoiseScheme::compensated});
  CHECK_THROWS_WITH(compensated.step(scene), Catch::Matchers::Contains("UserSpring") && Catch::Matchers::Contains("add_thermal_force"));
}

TEST_CASE("noise scheme names", "[physics][integrate][noise]") {
  CHECK(parse_noise_scheme("cytosim") == NoiseScheme::cytosim);
  CHECK(parse_noise_scheme("compensated") == NoiseScheme::compensated);
  CHECK(std::string(name_of(NoiseScheme::compensated)) == "compensated");
  CHECK(std::string(name_of(NoiseScheme::cytosim)) == "cytosim");
  CHECK_THROWS_WITH(parse_noise_scheme("exact"), Catch::Matchers::Contains("exact") && Catch::Matchers::Contains("cytosim or compensated"));
}

}  // namespace physics_integrate_compensated_noise
