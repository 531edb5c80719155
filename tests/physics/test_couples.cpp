// Kinetics of hands and couples against their exact per-step laws (docs/model.md,
// docs/validation.md), on fixed fibers (kinetics only, no mechanics), so that every rate is
// measured on a known geometry.
//
// Per step a free hand with k candidates binds with p_on = 1 − (1 − p)^k, p = 1 − exp(−kon τ),
// and a bound hand unbinds with p_off = 1 − exp(−koff τ) (the Exp(1) counter spent at koff τ per
// step). A hand has one transition per step, so its state is a two-state Markov chain: bound a
// fraction π = p_on/(p_on + p_off) of the steps (→ kon/(kon+koff) as τ → 0), bound lifetimes
// geometric: P(T > mτ) = exp(−koff τ m), mean τ/p_off = 1/koff + τ/2 + O(τ²).
//
// Tolerances are 5 standard errors computed from each run's own sample size, so a reduced run
// (ACTO_SANITIZED) keeps the same false-failure rate; each expectation differs from the nearest
// wrong rule (e.g. kon/(kon+koff), both hands tested per step) by more than that.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <acto/mechanics.hpp>

#include "test_couples_support.hpp"

namespace physics_couples {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using acto::testing::add_straight_fiber;
using acto::testing::kinetics_step;
using acto::testing::scale;
using acto::testing::v3;

namespace {

// Standard error of the time-averaged state of a stationary two-state chain over `samples`
// chains × steps: Var = π(1−π)/n · (1+λ)/(1−λ), λ = 1 − p_on − p_off (its autocorrelation).
double chain_standard_error(double p_on, double p_off, double samples) {
  const double pi = p_on / (p_on + p_off), lambda = 1 - p_on - p_off;
  return std::sqrt(pi * (1 - pi) / samples * (1 + lambda) / (1 - lambda));
}
}  // namespace

TEST_CASE("a hand kept in range is bound p_on/(p_on+p_off) of the time", "[couples][kinetics]") {
  const double kon = 10, koff = 5, dt = 0.05, range = 0.02;
  const int hands = 1000 / scale, steps = 2000, burn_in = 100;
  for (int fibers : {1, 2}) {
    CAPTURE(fibers);
    Objects<3> o;
    add_straight_fiber<3>(o, v3(0, 0, 0), 0);
    if (fibers == 2) add_straight_fiber<3>(o, v3(0, 0.01, 0), 0);  // a second candidate, 5 nm away too
    SegmentGrid<3> grid;
    grid.rebuild(o, range);
    std::vector<HandState> state(static_cast<std::size_t>(hands));
    std::vector<BindingCandidate> scratch;
    const double p = binding_probability(kon, dt);
    double bound = 0;
    for (int step = 0; step < steps; ++step) {
      for (int i = 0; i < hands; ++i) {
        HandState& h = state[static_cast<std::size_t>(i)];
        RandomStream random(21, static_cast<std::uint64_t>(step), 16, static_cast<std::uint32_t>(i));
        const Vec3 where = v3(0.05 + 0.4 * i / hands, 0.005, 0);
        if (h.bound()) {
          if (spend_unbinding_counter(h.counter, koff, dt)) h = HandState{};
        } else if (auto site = attempt_binding(o, grid, where, range, p, random, scratch)) {
          h.fiber = site->fiber;
          h.abscissa = site->abscissa;
          h.counter = draw_unbinding_counter(random);
        }
        if (step >= burn_in && h.bound()) bound += 1;
      }
    }
    const double p_on = 1 - std::pow(1 - p, fibers), p_off = -std::expm1(-koff * dt);
    const double samples = double(hands) * (steps - burn_in);
    const double expected = p_on / (p_on + p_off), measured = bound / samples;
    const double sigma = chain_standard_error(p_on, p_off, samples);
    INFO("bound fraction " << measured << " expected " << expected << " ± " << sigma << " (kon/(kon+koff) = "
                           << kon / (kon + koff) << ")");
    CHECK(std::abs(measured - expected) < 5 * sigma);
  }
}

TEST_CASE("a hand with two candidates binds the nearer with p, the farther with (1 - p) p", "[couples][kinetics]") {
  // Cytosim's rule tests the candidates nearest first, each with p: the first success's index is
  // Geometric(p). The nearest wrong rules differ by far more than 5 standard errors: a candidate
  // drawn at random among those in range gives each (1 − (1 − p)²)/2 = 0.32, the reverse order
  // swaps 0.4 and 0.24.
  const double p = 0.4, range = 0.02;
  const int draws = 200000 / scale;
  Objects<3> o;
  add_straight_fiber<3>(o, v3(0, 0, 0), 0);     // 5 nm below the hand
  add_straight_fiber<3>(o, v3(0, 0.015, 0), 0); // 10 nm above it
  SegmentGrid<3> grid;
  grid.rebuild(o, range);
  std::vector<BindingCandidate> scratch;
  double near = 0, far = 0;
  for (int i = 0; i < draws; ++i) {
    RandomStream random(33, 0, 7, static_cast<std::uint32_t>(i));
    if (const auto site = attempt_binding(o, grid, v3(0.3, 0.005, 0), range, p, random, scratch)) (site->fiber == 0 ? near : far) += 1;
  }
  const double n = draws, expected_near = p, expected_far = (1 - p) * p;
  INFO("nearer " << near / n << " (expected " << expected_near << "), farther " << far / n << " (expected " << expected_far << ")");
  CHECK(std::abs(near / n - expected_near) < 5 * std::sqrt(expected_near * (1 - expected_near) / n));
  CHECK(std::abs(far / n - expected_far) < 5 * std::sqrt(expected_far * (1 - expected_far) / n));
}

TEST_CASE("first_success is Geometric(p): P(k) = (1 - p)^k p", "[couples][kinetics]") {
  RandomStream certain(1, 0, 0, 0);
  CHECK(first_success(1.0, certain) == 0);
  const double p = 0.02;  // the paper's kon τ
  const int draws = 100000 / scale;
  double sum = 0, beyond = 0;
  const double tail = 25;  // the tail from 25 failures on
  for (int i = 0; i < draws; ++i) {
    RandomStream random(5, 1, 2, static_cast<std::uint32_t>(i));
    const double k = first_success(p, random);
    REQUIRE(k == std::floor(k));
    REQUIRE(k >= 0);
    sum += k;
    beyond += k >= tail ? 1 : 0;
  }
  const double n = draws, mean = (1 - p) / p, sd = std::sqrt(1 - p) / p;
  CHECK(std::abs(sum / n - mean) < 5 * sd / std::sqrt(n));
  const double skip = std::pow(1 - p, tail);  // P(k ≥ 25) = (1 − p)^25 ≈ 0.60
  CHECK(std::abs(beyond / n - skip) < 5 * std::sqrt(skip * (1 - skip) / n));
}

using Crosslinkers = Couples<Hand<Binder>>;

namespace {
// `n` diffusion-free couples held 5 nm from one fixed fiber: each is always in range of it.
Scene<3, Crosslinkers> couples_near_one_fiber(int n, double kon, double koff, std::uint64_t seed, double kon_b) {
  const Hand<Binder> hand{.binding_rate = kon, .binding_range = 0.02, .unbinding = {.rate = koff}};
  const Hand<Binder> hand_b{.binding_rate = kon_b, .binding_range = 0.02, .unbinding = {.rate = koff}};
  Scene<3, Crosslinkers> scene({.seed = seed},
                               Crosslinkers(static_cast<std::size_t>(n), Box<3>(2.0),
                                            {.diffusion = 0, .fast_diffusion = false}, hand, hand_b));
  add_straight_fiber<3>(scene.objects(), v3(0, 0, 0), 0);
  for (int i = 0; i < n; ++i) scene.effect<Crosslinkers>().place<3>(static_cast<std::size_t>(i), v3(0.05 + 0.4 * i / n, 0.005, 0));
  return scene;
}
}  // namespace

TEST_CASE("a free couple tests one of its two hands per step", "[couples][kinetics]") {
  // One fiber and min_loop = 1 µm: a couple is free or singly bound. From free it tests one hand
  // chosen at random: with two alike hands it binds with p per step (not 1 − (1 − p)², as if
  // both were tested), and with a hand B that never binds, with p/2.
  const double kon = 10, koff = 5, dt = 0.05;
  const int n = 1000 / scale, steps = 2000, burn_in = 100;
  for (double kon_b : {kon, 0.0}) {
    CAPTURE(kon_b);
    auto scene = couples_near_one_fiber(n, kon, koff, 5, kon_b);
    const auto& xl = scene.effect<Crosslinkers>();
    double bound = 0;
    for (int step = 0; step < steps; ++step) {
      kinetics_step(scene, dt);
      const auto c = xl.counts();
      REQUIRE(c.doubly_bound == 0);
      if (step >= burn_in) bound += static_cast<double>(c.singly_bound);
    }
    const double p = binding_probability(kon, dt);
    const double p_on = kon_b > 0 ? p : p / 2, p_off = -std::expm1(-koff * dt);
    const double samples = double(n) * (steps - burn_in);
    const double expected = p_on / (p_on + p_off), measured = bound / samples;
    const double sigma = chain_standard_error(p_on, p_off, samples);
    INFO("bound fraction " << measured << " expected " << expected << " ± " << sigma);
    CHECK(std::abs(measured - expected) < 5 * sigma);
  }
}

TEST_CASE("bound lifetimes are exponential with mean 1/koff", "[couples][kinetics]") {
  const double kon = 50, koff = 1, dt = 0.01;
  const int n = 1000 / scale, steps = 4000, window = 2000;  // episodes starting in the window end before `steps`
  auto scene = couples_near_one_fiber(n, kon, koff, 8, kon);
  const auto& xl = scene.effect<Crosslinkers>();
  std::vector<int> start(static_cast<std::size_t>(n), -1);
  std::vector<double> lifetimes;
  for (int step = 0; step < steps; ++step) {
    kinetics_step(scene, dt);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i) {
      const bool bound = !xl.state(i).free();
      if (bound && start[i] < 0) start[i] = step;
      if (!bound && start[i] >= 0) {
        if (start[i] < window) lifetimes.push_back((step - start[i]) * dt);
        start[i] = -1;
      }
    }
  }
  for (int s : start) REQUIRE((s < 0 || s >= window));  // no censored episode from the window
  const double m = static_cast<double>(lifetimes.size());
  double sum = 0, sum2 = 0, above1 = 0, above2 = 0;
  for (double t : lifetimes) {
    sum += t;
    sum2 += t * t;
    above1 += t > 1 / koff + 1e-9 ? 1 : 0;
    above2 += t > 2 / koff + 1e-9 ? 1 : 0;
  }
  const double mean = sum / m, sd = std::sqrt(sum2 / m - mean * mean);
  const double expected = dt / -std::expm1(-koff * dt);  // 1/koff + τ/2
  INFO(m << " lifetimes, mean " << mean << " s, expected " << expected << " (1/koff = " << 1 / koff << "), sd " << sd);
  CHECK(m > 3000.0 / scale);
  CHECK(std::abs(mean - expected) < 5 * expected / std::sqrt(m));
  // Exponential shape: sd/mean = sqrt(1 − p_off) ≈ 1, survival e^{-1} and e^{-2} at 1/koff, 2/koff.
  CHECK(sd / mean == Approx(std::sqrt(std::exp(-koff * dt))).margin(5 * std::sqrt(2.0 / m)));
  CHECK(std::abs(above1 / m - std::exp(-1.0)) < 5 * std::sqrt(std::exp(-1.0) * (1 - std::exp(-1.0)) / m));
  CHECK(std::abs(above2 / m - std::exp(-2.0)) < 5 * std::sqrt(std::exp(-2.0) * (1 - std::exp(-2.0)) / m));
}

TEST_CASE("Bell unbinding under a constant load has mean lifetime 1/(koff exp(F/f0))", "[couples][kinetics]") {
  // Couples stretched across two fixed parallel fibers 30 nm apart: F = k d = 100 × 0.03 = 3 pN.
  // A hand that lets go is put back at once (with a fresh counter), so the load stays F.
  using Bell = Couples<Hand<Binder, BellUnbinding>>;
  const double k = 100, d = 0.03, f0 = 2, koff = 0.5, dt = 0.004;
  const int n = 500 / scale, steps = 5000, window = 2500;
  const Hand<Binder, BellUnbinding> hand{.binding_rate = 0, .binding_range = 0.02, .unbinding = {.rate = koff, .force = f0}};
  Scene<3, Bell> scene({.seed = 3}, Bell(static_cast<std::size_t>(n), Box<3>(2.0), {.stiffness = k}, hand, hand));
  auto& o = scene.objects();
  add_straight_fiber<3>(o, v3(0, 0, 0), 0);
  add_straight_fiber<3>(o, v3(0, d, 0), 0);
  auto& couples = scene.effect<Bell>();
  RandomStream random(77, 0, 1, 0);
  auto abscissa = [&](std::size_t i) { return 0.05 + 0.4 * static_cast<double>(i) / n; };
  std::vector<std::array<int, 2>> start(static_cast<std::size_t>(n), {0, 0});
  for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
    for (int h = 0; h < 2; ++h) couples.attach(o, i, h, static_cast<std::size_t>(h), abscissa(i), random);
  REQUIRE(couples.force_on_hand_a(o, 0).norm() == Approx(k * d));
  std::vector<double> lifetimes;
  for (int step = 1; step <= steps; ++step) {
    kinetics_step(scene, dt);
    for (std::size_t i = 0; i < static_cast<std::size_t>(n); ++i)
      for (int h = 0; h < 2; ++h) {
        if (couples.state(i).hands[static_cast<std::size_t>(h)].bound()) continue;
        if (start[i][static_cast<std::size_t>(h)] < window) lifetimes.push_back((step - start[i][static_cast<std::size_t>(h)]) * dt);
        couples.attach(o, i, h, static_cast<std::size_t>(h), abscissa(i), random);
        start[i][static_cast<std::size_t>(h)] = step;
      }
  }
  const double m = static_cast<double>(lifetimes.size());
  double sum = 0;
  for (double t : lifetimes) sum += t;
  const double rate = koff * std::exp(k * d / f0), expected = dt / -std::expm1(-rate * dt), mean = sum / m;
  INFO(m << " lifetimes, mean " << mean << " s, expected " << expected << " (1/(koff e^{F/f0}) = " << 1 / rate << ")");
  CHECK(std::abs(mean - expected) < 5 * expected / std::sqrt(m));
}

using MotorBinder = Couples<Hand<Motor>, Hand<Binder>>;

namespace {
// A motor hand on fiber 0 (along +x) linked to a binder on fiber 1 (parallel, 20 nm away);
// both fibers fixed, nothing binds or unbinds spontaneously.
Scene<3, MotorBinder> motor_against_binder(double motor_at, double binder_at, PlusEnd end = PlusEnd::detach) {
  const Hand<Motor> motor{.binding_rate = 0, .binding_range = 0.05, .unbinding = {.rate = 0},
                          .activity = {.unloaded_speed = 0.2, .stall_force = 6, .at_plus_end = end}};
  const Hand<Binder> binder{.binding_rate = 0, .binding_range = 0.05, .unbinding = {.rate = 0}};
  Scene<3, MotorBinder> scene({}, MotorBinder(1, Box<3>(2.0), {.stiffness = 250}, motor, binder));
  add_straight_fiber<3>(scene.objects(), v3(0, 0, 0), 0);
  add_straight_fiber<3>(scene.objects(), v3(0, 0.02, 0), 0);
  if (motor_at >= 0) scene.effect<MotorBinder>().attach(scene.objects(), 0, 0, 0, motor_at, 1.0);
  if (binder_at >= 0) scene.effect<MotorBinder>().attach(scene.objects(), 0, 1, 1, binder_at, 1.0);
  return scene;
}
}  // namespace

TEST_CASE("an unloaded motor walks at v0 and detaches at the plus end", "[couples][motor]") {
  const double dt = 0.004, v0 = 0.2, s0 = 0.05;
  auto scene = motor_against_binder(s0, -1);  // singly bound: no load
  const auto& c = scene.effect<MotorBinder>();
  const int last = static_cast<int>(std::ceil((0.5 - s0) / (v0 * dt) - 1e-9));  // first step reaching L
  for (int step = 1; step < last; ++step) {
    kinetics_step(scene, dt);
    REQUIRE(c.state(0).hands[0].bound());
    REQUIRE(c.state(0).hands[0].abscissa == Approx(s0 + step * v0 * dt).epsilon(1e-12));
  }
  kinetics_step(scene, dt);
  CHECK_FALSE(c.state(0).hands[0].bound());
  CHECK(c.counts().free == 1);
}

TEST_CASE("a loaded motor follows v0(1 - F/Fs) up to stall, not beyond, and is capped at 2 v0", "[couples][motor]") {
  const double dt = 0.004, v0 = 0.2, fs = 6, k = 250;
  SECTION("load rising from 0 to stall") {
    auto scene = motor_against_binder(0.1, 0.1);
    const auto& c = scene.effect<MotorBinder>();
    const Vec3 t = v3(1, 0, 0);
    double worst = 0;
    for (int step = 0; step < 1500; ++step) {
      const double load = -c.force_on_hand_a(scene.objects(), 0).dot(t);  // opposing, pN
      const double before = c.state(0).hands[0].abscissa;
      kinetics_step(scene, dt);
      const double speed = (c.state(0).hands[0].abscissa - before) / dt;
      worst = std::max(worst, std::abs(speed - v0 * (1 - load / fs)));
    }
    CHECK(worst < 1e-9);
    // The motor stalls where k Δs = Fs.
    CHECK(c.state(0).hands[0].abscissa - 0.1 == Approx(fs / k).epsilon(1e-9));
  }
  SECTION("half the stall force halves the speed") {
    auto scene = motor_against_binder(0.1 + 0.5 * fs / k, 0.1);
    kinetics_step(scene, dt);
    CHECK((scene.effect<MotorBinder>().state(0).hands[0].abscissa - 0.1 - 0.5 * fs / k) / dt ==
          Approx(0.5 * v0).epsilon(1e-9));
  }
  SECTION("beyond stall the motor does not move") {
    const double s = 0.1 + 1.5 * fs / k;
    auto scene = motor_against_binder(s, 0.1);
    for (int step = 0; step < 200; ++step) kinetics_step(scene, dt);
    CHECK(scene.effect<MotorBinder>().state(0).hands[0].abscissa == s);
  }
  SECTION("an assisting load speeds it up to 2 v0 at most") {
    auto scene = motor_against_binder(0.1, 0.1 + 0.5 * fs / k);  // +3 pN along t
    kinetics_step(scene, dt);
    CHECK((scene.effect<MotorBinder>().state(0).hands[0].abscissa - 0.1) / dt == Approx(1.5 * v0).epsilon(1e-9));
    auto pulled = motor_against_binder(0.1, 0.1 + 3 * fs / k);  // +18 pN: clamped
    kinetics_step(pulled, dt);
    CHECK((pulled.effect<MotorBinder>().state(0).hands[0].abscissa - 0.1) / dt == Approx(2 * v0).epsilon(1e-9));
  }
}

TEST_CASE("second hands bind within range of the first, never on the same fiber within min_loop", "[couples][kinetics]") {
  const Box<3> box(1.0);
  using Myosins = Couples<Hand<Motor>>;
  Scene<3, Crosslinkers, Myosins> scene({.seed = 9}, Crosslinkers(300, box, {}, paper_binder(), paper_binder()),
                                        Myosins(300, box, {.fast_diffusion = false}, paper_motor(), paper_motor()));
  place_fibers(scene.objects(), 300, FiberParameters{}, box, 9);
  std::size_t checked = 0;
  for (int step = 0; step < 300 / scale; ++step) {
    kinetics_step(scene, 0.004);
    const auto& x = scene.objects().positions();
    for (const auto& s : scene.effect<Crosslinkers>().states()) {
      if (!s.doubly_bound()) continue;
      REQUIRE(s.hands[0].fiber != s.hands[1].fiber);
      // Within range of the first hand (binders stay put and the fibers are fixed here).
      REQUIRE((s.hands[0].at.position<3>(x) - s.hands[1].at.position<3>(x)).norm() <= paper_binder().binding_range * (1 + 1e-12));
      ++checked;
    }
    for (const auto& s : scene.effect<Myosins>().states()) REQUIRE(!(s.doubly_bound() && s.hands[0].fiber == s.hands[1].fiber));
  }
  CHECK(checked > 100);
}

TEST_CASE("fast diffusion binds at the rate of uniformly spread diffusing couples", "[couples][kinetics]") {
  // Fixed straight fibers well inside the box (capture cylinders entirely inside), couples
  // freed again after each step so the reservoir stays full. Expected attachments per step:
  // N σ L p / V (both hands alike: two halves of N σ L p / 2V), σ = π r². The explicit model
  // (couples diffusing with D = 10 µm²/s, hence spread uniformly) must give the same, minus the
  // rare overlaps of capture cylinders (a few 1e-3 here). Poisson counts: 5 σ = 5/√events.
  const double dt = 0.004, range = 0.05, kon = 100;
  const int n = 2000, steps = 1000 / scale;
  const Hand<Binder> hand{.binding_rate = kon, .binding_range = range, .unbinding = {.rate = 0}};
  const Box<3> box(2.0);
  double measured[2] = {0, 0}, total_length = 0;
  for (int fast = 0; fast < 2; ++fast) {
    Scene<3, Crosslinkers> scene({.seed = 17}, Crosslinkers(n, box, {.fast_diffusion = fast == 1}, hand, hand));
    place_fibers(scene.objects(), 50, FiberParameters{}, Box<3>(1.6), 4);
    auto& xl = scene.effect<Crosslinkers>();
    double events = 0;
    for (int step = 0; step < steps; ++step) {
      kinetics_step(scene, dt);
      for (std::size_t i = 0; i < xl.size(); ++i)
        for (int h = 0; h < 2; ++h)
          if (xl.state(i).hands[static_cast<std::size_t>(h)].bound()) {
            events += 1;
            xl.detach(i, h);
          }
    }
    measured[fast] = events;
    total_length = 50 * 0.5;
  }
  const double expected = steps * n * units::pi * range * range * total_length * binding_probability(kon, dt) / box.volume();
  INFO("attachments: explicit diffusion " << measured[0] << ", fast diffusion " << measured[1] << ", expected " << expected);
  CHECK(std::abs(measured[1] - expected) < 5 * std::sqrt(expected));
  CHECK(std::abs(measured[0] - expected) < 5 * std::sqrt(expected) + 0.01 * expected);
}

}  // namespace physics_couples
