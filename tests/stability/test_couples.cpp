// Stability of couples in the implicit solve: stiff links at large steps, zero-length and
// same-fiber links, hands at fiber ends, motors piling up at plus ends, and parameter checks.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <acto/mechanics.hpp>

#include "../physics/test_couples_support.hpp"

namespace stability_couples {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using acto::testing::add_straight_fiber;
using acto::testing::scale;
using acto::testing::v3;

using Crosslinkers = Couples<Hand<Binder>>;
using Myosins = Couples<Hand<Motor>>;

namespace {
// Longest link of a population (µm).
template <class C>
double longest_link(const C& couples, const Objects<3>& o) {
  double worst = 0;
  for (std::size_t i = 0; i < couples.size(); ++i)
    worst = std::max(worst, couples.force_on_hand_a(o, i).norm() / couples.parameters().stiffness);
  return worst;
}
using Network = Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, Myosins>;
Network network(double k, std::size_t fibers, std::size_t couples, double box_side, std::uint64_t seed,
                PlusEnd end = PlusEnd::detach) {
  const Box<3> box(box_side);
  Hand<Binder> binder = paper_binder();
  binder.binding_rate = 50;  // many links quickly: the stiff case is what is tested
  Hand<Motor> motor = paper_motor();
  motor.activity.at_plus_end = end;
  Network scene({.seed = seed}, Bending{}, Confinement<Box<3>>(box, 100), Brownian{},
                Crosslinkers(couples, box, {.stiffness = k}, binder, binder),
                Myosins(couples / 2, box, {.stiffness = k}, motor, motor));
  place_fibers(scene.objects(), fibers, FiberParameters{}, box, seed);
  return scene;
}
}  // namespace

TEST_CASE("stiff links k = 1000 pN/um are stable at dt = 0.016 s", "[couples][stability]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  // τ μ k ≈ 0.016 × 8.4 × 1000 ≈ 130 on a vertex: explicit Euler would diverge at once.
  auto scene = network(1000, 200 / static_cast<std::size_t>(scale), 400 / static_cast<std::size_t>(scale), 1.0, 31);
  ImplicitEuler integrator({.dt = 0.016, .noise = noise});
  double longest = 0;
  for (int step = 0; step < 250; ++step) {
    REQUIRE_NOTHROW(integrator.step(scene));
    REQUIRE(scene.objects().max_segment_error() < 1e-9);
    longest = std::max({longest, longest_link(scene.effect<Crosslinkers>(), scene.objects()),
                        longest_link(scene.effect<Myosins>(), scene.objects())});
  }
  INFO("bridging crosslinkers " << scene.effect<Crosslinkers>().counts().bridging << ", longest link " << longest);
  CHECK(scene.effect<Crosslinkers>().counts().bridging > 20 / static_cast<std::size_t>(scale));
  CHECK(longest < 0.06);  // binding range (≤ 50 nm) plus thermal (2 nm) and stall (6 nm) stretch
  CHECK(std::isfinite(scene.energy()));
}

TEST_CASE("the paper's link stiffness 250 pN/um at dt = 0.004 s", "[couples][stability]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  auto scene = network(250, 250 / static_cast<std::size_t>(scale), 250 / static_cast<std::size_t>(scale), 1.0, 32);
  ImplicitEuler integrator({.dt = 0.004, .noise = noise});
  double longest = 0;
  int iterations = 0;
  for (int step = 0; step < 250; ++step) {
    iterations = std::max(iterations, integrator.step(scene).iterations);
    longest = std::max(longest, longest_link(scene.effect<Myosins>(), scene.objects()));
  }
  INFO("max Krylov iterations " << iterations << ", longest motor link " << longest);
  CHECK(scene.effect<Myosins>().counts().bridging > 10 / static_cast<std::size_t>(scale));
  CHECK(longest < 0.08);
  CHECK(scene.objects().max_segment_error() < 1e-9);
}

TEST_CASE("zero-length and same-fiber links", "[couples][stability]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  Scene<3, Bending, Brownian, Crosslinkers> scene({.seed = 4}, Bending{}, Brownian{},
                                                  Crosslinkers(3, Box<3>(4.0), {.stiffness = 1000, .min_loop = 0},
                                                               Hand<Binder>{.binding_rate = 0, .unbinding = {.rate = 0}},
                                                               Hand<Binder>{.binding_rate = 0, .unbinding = {.rate = 0}}));
  auto& o = scene.objects();
  add_straight_fiber<3>(o, v3(0, 0, 0), 0);
  add_straight_fiber<3>(o, v3(0, 0.5, 0), 0);
  auto& xl = scene.effect<Crosslinkers>();
  xl.attach(o, 0, 0, 0, 0.25, 1.0);  // both hands at the same place: a link of zero length
  xl.attach(o, 0, 1, 0, 0.25, 1.0);
  xl.attach(o, 1, 0, 0, 0.3, 1.0);   // on a vertex
  xl.attach(o, 1, 1, 0, 0.3, 1.0);
  xl.attach(o, 2, 0, 1, 0.02, 1.0);  // a stiff loop on one fiber: it pulls the ends together
  xl.attach(o, 2, 1, 1, 0.48, 1.0);
  ImplicitEuler integrator({.dt = 0.016, .noise = noise});
  for (int step = 0; step < 300; ++step) {
    REQUIRE_NOTHROW(integrator.step(scene));
    REQUIRE(xl.force_on_hand_a(o, 0).norm() == 0.0);
    REQUIRE(xl.force_on_hand_a(o, 1).norm() == 0.0);
  }
  CHECK(o.max_segment_error() < 1e-9);
  // The loop closed as far as bending lets it, without blowing up.
  const double gap = xl.force_on_hand_a(o, 2).norm() / 1000;
  INFO("loop gap " << gap);
  CHECK(gap < 0.3);
  CHECK(std::isfinite(scene.energy()));
}

TEST_CASE("hands at fiber ends", "[couples][stability]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  using MotorBinder = Couples<Hand<Motor>, Hand<Binder>>;
  Hand<Motor> stay{.binding_rate = 0, .unbinding = {.rate = 0}, .activity = {.at_plus_end = PlusEnd::stay}};
  Hand<Binder> binder{.binding_rate = 0, .unbinding = {.rate = 0}};
  Scene<3, Bending, Brownian, Crosslinkers, MotorBinder> scene(
      {.seed = 6}, Bending{}, Brownian{}, Crosslinkers(2, Box<3>(4.0), {.stiffness = 1000}, binder, binder),
      MotorBinder(2, Box<3>(4.0), {.stiffness = 1000}, stay, binder));
  auto& o = scene.objects();
  add_straight_fiber<3>(o, v3(0, 0, 0), 0);      // plus end at (0.5, 0, 0)
  add_straight_fiber<3>(o, v3(0.51, 0, 0), 0);   // minus end 10 nm further
  add_straight_fiber<3>(o, v3(0, 0.02, 0), 0);
  auto& xl = scene.effect<Crosslinkers>();
  auto& m = scene.effect<MotorBinder>();
  xl.attach(o, 0, 0, 0, 0.5, 1.0);  // plus end to minus end
  xl.attach(o, 0, 1, 1, 0.0, 1.0);
  xl.attach(o, 1, 0, 2, 0.0, 1.0);  // minus end to minus end
  xl.attach(o, 1, 1, 0, 0.0, 1.0);
  m.attach(o, 0, 0, 2, 0.5, 1.0);   // a motor already at the plus end, told to stay
  m.attach(o, 0, 1, 0, 0.5, 1.0);
  m.attach(o, 1, 0, 2, 0.45, 1.0);  // one that will get there
  ImplicitEuler integrator({.dt = 0.016, .noise = noise});
  for (int step = 0; step < 300; ++step) REQUIRE_NOTHROW(integrator.step(scene));
  CHECK(o.max_segment_error() < 1e-9);
  CHECK(xl.counts().doubly_bound == 2);
  CHECK(m.state(0).hands[0].abscissa == 0.5);
  CHECK(m.state(1).hands[0].abscissa == 0.5);
  CHECK(longest_link(xl, o) < 0.02);
  CHECK(longest_link(m, o) < 0.02);
}

TEST_CASE("motors reaching plus ends: detach, or pile up and stay", "[couples][stability][motor]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  for (PlusEnd end : {PlusEnd::detach, PlusEnd::stay}) {
    CAPTURE(static_cast<int>(end));
    auto scene = network(250, 100 / static_cast<std::size_t>(scale), 400 / static_cast<std::size_t>(scale), 0.8, 41, end);
    ImplicitEuler integrator({.dt = 0.004, .noise = noise});
    std::size_t at_end = 0;
    for (int step = 0; step < 400; ++step) {
      REQUIRE_NOTHROW(integrator.step(scene));
      for (const auto& s : scene.effect<Myosins>().states())
        for (const auto& h : s.hands) {
          REQUIRE(h.abscissa <= 0.5);
          at_end += h.bound() && h.abscissa == 0.5 ? 1 : 0;
        }
    }
    CHECK(scene.objects().max_segment_error() < 1e-9);
    if (end == PlusEnd::detach) CHECK(at_end == 0);
    else CHECK(at_end > 0);
  }
}

TEST_CASE("every invalid couple or hand parameter throws acto::error naming it", "[couples][parameters]") {
  const Box<3> box(2.0);
  const double nan = std::numeric_limits<double>::quiet_NaN(), inf = std::numeric_limits<double>::infinity();
  auto couples = [&](CouplesParameters p) { return Crosslinkers(10, box, p); };
  for (double bad : {0.0, -1.0, nan, inf}) CHECK_THROWS_WITH(couples({.stiffness = bad}), Catch::Contains("stiffness"));
  for (double bad : {-1.0, nan, inf}) {
    CHECK_THROWS_WITH(couples({.rest_length = bad}), Catch::Contains("rest_length"));
    CHECK_THROWS_WITH(couples({.diffusion = bad}), Catch::Contains("diffusion"));
    CHECK_THROWS_WITH(couples({.min_loop = bad}), Catch::Contains("min_loop"));
  }
  auto binder = [&](Hand<Binder> h) { return Crosslinkers(10, box, {}, paper_binder(), h); };
  for (double bad : {-1.0, nan, inf}) {
    CHECK_THROWS_WITH(binder({.binding_rate = bad}), Catch::Contains("hand B binding_rate"));
    CHECK_THROWS_WITH(binder({.unbinding = {.rate = bad}}), Catch::Contains("hand B unbinding rate"));
  }
  for (double bad : {0.0, -1.0, nan, inf}) CHECK_THROWS_WITH(binder({.binding_range = bad}), Catch::Contains("binding_range"));
  using Bell = Couples<Hand<Binder, BellUnbinding>>;
  for (double bad : {0.0, -2.0, nan})
    CHECK_THROWS_WITH(Bell(1, box, {}, Hand<Binder, BellUnbinding>{.unbinding = {.force = bad}}),
                      Catch::Contains("unbinding force f0"));
  CHECK_NOTHROW(Bell(1, box, {}, Hand<Binder, BellUnbinding>{.unbinding = {.force = inf}}));
  auto motor = [&](Motor m) { return Myosins(10, box, {}, Hand<Motor>{.activity = m}); };
  for (double bad : {0.0, -0.2, nan, inf}) {
    CHECK_THROWS_WITH(motor({.unloaded_speed = bad}), Catch::Contains("hand A unloaded_speed"));
    CHECK_THROWS_WITH(motor({.stall_force = bad}), Catch::Contains("stall_force"));
  }
  CHECK_THROWS_WITH(motor({.at_plus_end = static_cast<PlusEnd>(7)}), Catch::Contains("at_plus_end"));
  CHECK_THROWS_WITH(Crosslinkers(std::numeric_limits<std::uint32_t>::max(), box), Catch::Contains("count"));
  CHECK_THROWS_AS(Crosslinkers(1, Box<3>(0.0)), acto::error);
  // A population built for 2D used in a 3D scene.
  Scene<3, Crosslinkers> scene({}, Crosslinkers(1, Box<2>(2.0)));
  add_straight_fiber<3>(scene.objects(), v3(0, 0, 0), 0);
  ImplicitEuler integrator;
  CHECK_THROWS_WITH(integrator.step(scene), Catch::Contains("dimension"));
}

}  // namespace stability_couples
