// Couples in the implicit mechanics: motors sliding antiparallel fibers, and the thermal
// fluctuation of a link (docs/validation.md).
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <acto/mechanics.hpp>

#include "test_couples_support.hpp"

namespace physics_couples_mechanics {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using acto::testing::add_straight_fiber;
using acto::testing::scale;
using acto::testing::v3;

using Myosins = Couples<Hand<Motor>>;

TEST_CASE("motors bridging antiparallel fibers slide them apart at 2 v0", "[couples][motor][mechanics]") {
  // Two colinear fibers of opposite polarity, N motors bridging them, no noise. In steady
  // sliding each fiber moves at u with drag force ξu = N f, and each hand walks on its fiber at
  // v0(1 − f/Fs) = u (its link keeps its stretch), so u = v0 / (1 + ξ v0 / (N Fs)): the relative
  // speed 2u is 2 v0 up to the drag load, 0.24% for N = 10 (ξ = 0.711 pN·s/µm). The run is
  // deterministic: only the solver tolerance and the start-up transient limit the agreement.
  const double v0 = 0.2, fs = 6, dt = 0.004;
  const int motors = 10;
  const Hand<Motor> hand{.binding_rate = 0, .binding_range = 0.05, .unbinding = {.rate = 0},
                         .activity = {.unloaded_speed = v0, .stall_force = fs}};
  Scene<3, Bending, Myosins> scene({}, Bending{}, Myosins(motors, Box<3>(4.0), {.stiffness = 250}, hand, hand));
  auto& o = scene.objects();
  add_straight_fiber<3>(o, v3(-0.25, 0, 0), 0, +1);  // fiber 0: minus at −0.25, plus at +0.25
  add_straight_fiber<3>(o, v3(0.25, 0, 0), 0, -1);   // fiber 1: the reverse
  auto& m = scene.effect<Myosins>();
  for (int i = 0; i < motors; ++i) {
    const double x = -0.1 + 0.2 * i / (motors - 1);
    m.attach(o, static_cast<std::size_t>(i), 0, 0, x + 0.25, 1.0);
    m.attach(o, static_cast<std::size_t>(i), 1, 1, 0.25 - x, 1.0);
  }
  ImplicitEuler integrator({.dt = dt, .tolerance = 1e-6});
  auto centre = [&](std::size_t f) -> Vec3 { return 0.5 * (o.fiber(f).minus_end() + o.fiber(f).plus_end()); };
  for (int i = 0; i < 25; ++i) integrator.step(scene);  // reach steady sliding
  const double gap0 = (centre(1) - centre(0))[0];
  const int steps = 150;
  for (int i = 0; i < steps; ++i) integrator.step(scene);
  REQUIRE(m.counts().doubly_bound == static_cast<std::size_t>(motors));
  const double speed = ((centre(1) - centre(0))[0] - gap0) / (steps * dt);
  const double xi = o.fiber(0).drag();
  const double expected = 2 * v0 / (1 + xi * v0 / (motors * fs));
  INFO("sliding speed " << speed << " µm/s, expected " << expected << ", 2 v0 = " << 2 * v0);
  CHECK(speed == Approx(expected).epsilon(1e-4));
  CHECK(speed == Approx(2 * v0).epsilon(3e-3));
  // Nothing but sliding: the fibers stay on their axis.
  CHECK(std::abs(centre(0)[1]) + std::abs(centre(1)[1]) < 1e-9);
}

using Crosslinkers = Couples<Hand<Binder>>;

TEST_CASE("a doubly bound couple fluctuates with <x^2> = kT/k per dimension", "[couples][mechanics][thermal]") {
  // Pairs of free fibers joined at their centres by one link: translating one fiber changes
  // only the link extension d, so the marginal of d is exactly exp(−k d²/2kT): ⟨d_i²⟩ = kT/k on
  // every axis. Backward Euler damps a mode of rate λ by 1/(1 + λτ/2); for the relative
  // translation λ = 2k/ξ = 28 /s and τ = 0.5 ms, a 0.7% bias (≈ 1% measured with the faster
  // bending modes included; 2% at τ = 1 ms). Sampling: decorrelation time 1/λ ≈ 36 ms, so
  // 24 pairs × 16 s give ≈ 10⁴ independent samples per axis, a standard error of 1.4% on ⟨d²⟩:
  // the 5% tolerance is bias + 3 standard errors (10% for the 5× shorter ACTO_SANITIZED run).
  const double k = 10, dt = 0.0005;
  const int pairs = 24, steps = 32000 / scale, burn_in = 1000;
  const double tolerance = scale == 1 ? 0.05 : 0.1;
  const Hand<Binder> hand{.binding_rate = 0, .binding_range = 0.02, .unbinding = {.rate = 0}};
  Scene<3, Bending, Brownian, Crosslinkers> scene({.seed = 12}, Bending{}, Brownian{},
                                                  Crosslinkers(pairs, Box<3>(100.0), {.stiffness = k}, hand, hand));
  auto& o = scene.objects();
  auto& xl = scene.effect<Crosslinkers>();
  for (int p = 0; p < pairs; ++p) {
    const Vec3 base = v3(2.0 * p, 0, 0);
    add_straight_fiber<3>(o, base + v3(0, -0.25, 0), 1);
    add_straight_fiber<3>(o, base + v3(-0.25, 0, 0.01), 0);
    xl.attach(o, static_cast<std::size_t>(p), 0, static_cast<std::size_t>(2 * p), 0.25, 1.0);
    xl.attach(o, static_cast<std::size_t>(p), 1, static_cast<std::size_t>(2 * p + 1), 0.25, 1.0);
  }
  ImplicitEuler integrator({.dt = dt});
  Vec3 sum2 = Vec3::Zero();
  double samples = 0;
  for (int step = 0; step < steps; ++step) {
    integrator.step(scene);
    if (step < burn_in) continue;
    for (int p = 0; p < pairs; ++p) sum2 += xl.force_on_hand_a(o, static_cast<std::size_t>(p)).cwiseAbs2() / (k * k);
    samples += pairs;
  }
  const double kT = o.medium().kT;
  const Vec3 variance = sum2 / samples;
  INFO("<d^2> per axis " << variance.transpose() << " µm², kT/k = " << kT / k);
  for (int d = 0; d < 3; ++d) CHECK(variance[d] == Approx(kT / k).epsilon(tolerance));
  REQUIRE(xl.counts().bridging == static_cast<std::size_t>(pairs));
}

}  // namespace physics_couples_mechanics
