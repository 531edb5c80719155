// Unit tests of the actin-binding proteins: motor law, unbinding laws, link springs (force =
// −∇E, Jacobian, preconditioner blocks), the binding candidate rule and its grid, the Couples
// API and observables, reproducibility.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include <acto/mechanics.hpp>

#include "../../physics/test_couples_support.hpp"

namespace unit_hands {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using acto::testing::add_straight_fiber;
using acto::testing::kinetics_step;
using acto::testing::v3;

TEST_CASE("motor step follows the clamped linear force-velocity law", "[hands]") {
  const Motor m{.unloaded_speed = 0.2, .stall_force = 6};
  const double dt = 0.004, free_step = 0.2 * dt;
  CHECK(m.step_length(0, dt) == Approx(free_step).epsilon(1e-14));
  CHECK(m.step_length(-3, dt) == Approx(0.5 * free_step).epsilon(1e-14));  // v0 (1 − F/Fs)
  CHECK(m.step_length(-6, dt) == 0);                                         // stall
  CHECK(m.step_length(-20, dt) == 0);                                        // beyond stall: no backward step
  CHECK(m.step_length(3, dt) == Approx(1.5 * free_step).epsilon(1e-14));    // assisted
  CHECK(m.step_length(50, dt) == Approx(2 * free_step).epsilon(1e-14));     // clamped at 2 τ v0
}

TEST_CASE("motor act moves along the fiber direction and handles the plus end", "[hands]") {
  Objects<3> objects;
  add_straight_fiber<3>(objects, v3(0, 0, 0), 1);  // along +y
  const auto fiber = objects.fiber(0);
  Motor m{.unloaded_speed = 1, .stall_force = 2};
  double s = 0.1;
  REQUIRE(m.act<3>(fiber, s, v3(5, -1, 0), 0.01));  // x force is perpendicular; −1 pN along
  CHECK(s == Approx(0.1 + 0.01 * 0.5).epsilon(1e-13));
  s = 0.495;
  CHECK_FALSE(m.act<3>(fiber, s, Vec3::Zero(), 0.01));  // reaches L: detach
  CHECK(s == 0.5);
  m.at_plus_end = PlusEnd::stay;
  s = 0.495;
  CHECK(m.act<3>(fiber, s, Vec3::Zero(), 0.01));
  CHECK(s == 0.5);
  CHECK(m.act<3>(fiber, s, Vec3::Zero(), 0.01));  // stays at the end
  CHECK(s == 0.5);
}

TEST_CASE("unbinding laws and the Exp(1) counter", "[hands]") {
  CHECK(ConstantUnbinding{.rate = 0.3}.rate_at(100) == 0.3);
  CHECK(BellUnbinding{.rate = 0.3}.rate_at(100) == 0.3);  // f0 = inf
  CHECK(BellUnbinding{.rate = 0.3, .force = 2}.rate_at(-3) == Approx(0.3 * std::exp(1.5)).epsilon(1e-14));
  double counter = 1.0;
  CHECK_FALSE(spend_unbinding_counter(counter, 10, 0.05));
  CHECK(counter == Approx(0.5));
  CHECK_FALSE(spend_unbinding_counter(counter, 10, 0.05));  // exactly 0 is not below 0
  CHECK(spend_unbinding_counter(counter, 10, 0.05));
  CHECK(binding_probability(5, 0.004) == Approx(1 - std::exp(-0.02)).epsilon(1e-14));
}

namespace {
// Three fibers (bent ones included) to put spring ends on.
Objects<3> spring_fixture() {
  Objects<3> o;
  std::vector<Vec3> bent = {v3(0, 0, 0), v3(0.1, 0.01, 0), v3(0.2, 0.03, 0.01), v3(0.3, 0.02, 0.03), v3(0.4, 0.0, 0.05),
                            v3(0.5, -0.02, 0.04)};
  o.add_fiber(FiberParameters{}, bent);
  add_straight_fiber<3>(o, v3(0.05, 0.02, 0.01), 0);
  add_straight_fiber<3>(o, v3(0.1, -0.2, 0.03), 1);
  return o;
}
Coordinates finite_difference_force(const LinkSpring& s, const Coordinates& x) {
  Coordinates f(x.size());
  Coordinates y = x;
  const double h = 1e-7;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    y[i] = x[i] + h;
    const double ep = s.energy<3>(y);
    y[i] = x[i] - h;
    const double em = s.energy<3>(y);
    y[i] = x[i];
    f[i] = -(ep - em) / (2 * h);
  }
  return f;
}
}  // namespace

TEST_CASE("link spring force is minus the gradient of its energy, Jacobian matches", "[hands][link]") {
  Objects<3> o = spring_fixture();
  const Coordinates x = o.positions();
  for (double rest : {0.0, 0.02, 0.5}) {
    CAPTURE(rest);
    const LinkSpring s{o.fiber(0).interpolate(0.23), o.fiber(1).interpolate(0.41), 250, rest};
    Coordinates f = Coordinates::Zero(x.size());
    s.add_force<3>(x, f);
    const Coordinates expected = finite_difference_force(s, x);
    CHECK((f - expected).lpNorm<Eigen::Infinity>() < 1e-6 * std::max(1.0, expected.lpNorm<Eigen::Infinity>()));
    CHECK(f.sum() == Approx(0).margin(1e-10));  // internal force: no net force

    // Jacobian–vector product against the finite difference of the force (exact when
    // stretched; rest 0.5 is compressed and keeps only the longitudinal part, by design).
    std::vector<double> g(9);
    s.tangent<3>(x, g.data());
    Coordinates v = Coordinates::Random(x.size());
    Coordinates kv = Coordinates::Zero(x.size());
    if (rest == 0) s.add_stiffness<3>(v, kv);
    else s.add_stiffness<3>(g.data(), v, kv);
    const double h = 1e-6;
    Coordinates fp = Coordinates::Zero(x.size()), fm = Coordinates::Zero(x.size());
    s.add_force<3>(x + h * v, fp);
    s.add_force<3>(x - h * v, fm);
    const Coordinates fd = (fp - fm) / (2 * h);
    if (rest < 0.4) CHECK((kv - fd).lpNorm<Eigen::Infinity>() < 1e-5 * fd.lpNorm<Eigen::Infinity>());
    else CHECK(kv.dot(v) <= 0);  // compressed: still a contraction
  }
}

TEST_CASE("link spring preconditioner blocks equal the same-body part of its stiffness", "[hands][link]") {
  Objects<3> o = spring_fixture();
  o.prepare();
  const Coordinates x = o.positions();
  for (double rest : {0.0, 0.02}) {
    for (auto [fb, sb] : {std::pair{1, 0.41}, std::pair{0, 0.31}, std::pair{0, 0.5}}) {
      CAPTURE(rest, fb, sb);
      const LinkSpring s{o.fiber(0).interpolate(0.23), o.fiber(static_cast<std::size_t>(fb)).interpolate(sb), 250, rest};
      std::vector<double> g(9);
      s.tangent<3>(x, g.data());
      BlockStiffness<3> blocks;
      blocks.reset(o);
      if (rest == 0) s.add_preconditioner<3>(blocks);
      else s.add_preconditioner<3>(g.data(), blocks);
      // Column by column: the stiffness applied to a unit vector on body b, restricted to b.
      for (std::size_t b = 0; b < o.bodies().size(); ++b) {
        const auto& body = o.bodies()[b];
        for (std::size_t c = 0; c < 3 * body.num_points; ++c) {
          Coordinates e = Coordinates::Zero(x.size()), kv = Coordinates::Zero(x.size());
          e[static_cast<Eigen::Index>(3 * body.first_point + c)] = 1;
          if (rest == 0) s.add_stiffness<3>(e, kv);
          else s.add_stiffness<3>(g.data(), e, kv);
          const Eigen::VectorXd column = kv.segment(static_cast<Eigen::Index>(3 * body.first_point),
                                                    static_cast<Eigen::Index>(3 * body.num_points));
          CHECK((blocks.block(b).col(static_cast<Eigen::Index>(c)) - column).norm() < 1e-9);
        }
      }
    }
  }
}

TEST_CASE("a spring on a solid anchor (weight 0) never touches the next point", "[hands][link]") {
  Objects<3> o;
  add_straight_fiber<3>(o, v3(0, 0, 0), 0);
  o.add_solid({v3(0.2, 0.1, 0)}, {0.006});  // the last stored point: point + 1 does not exist
  const std::size_t anchor = o.num_points() - 1;
  const LinkSpring s{Interpolation{anchor, 0}, o.fiber(0).interpolate(0.2), 200, 0};
  Coordinates f = Coordinates::Zero(o.positions().size());
  s.add_force<3>(o.positions(), f);
  CHECK(f.segment<3>(3 * static_cast<Eigen::Index>(anchor)).isApprox(200 * (o.fiber(0).position(0.2) - o.point(anchor))));
  CHECK(f.sum() == Approx(0).margin(1e-12));
}

namespace {
template <int Dim>
void check_grid_equals_brute_force(std::uint64_t seed) {
  // Dense random fibers in a small box, some pressed against walls and corners.
  Objects<Dim> o;
  const Box<Dim> box(1.0);
  place_fibers(o, 60, FiberParameters{}, box, seed);
  RandomStream random(seed, 1, 99, 0);
  const double h = 0.5;
  for (int k = 0; k < 8; ++k) {  // fibers along the walls and through the corners
    Vec<Dim> start = Vec<Dim>::Constant(-h);
    Vec<Dim> dir = Vec<Dim>::Zero();
    dir[k % Dim] = 1;
    if (k >= 4) {
      dir = Vec<Dim>::Ones().normalized();
      start = Vec<Dim>::Constant(-h + 0.01 * k);
    }
    start[(k + 1) % Dim] = (k % 2 ? h : -h);
    o.add_fiber(FiberParameters{}, start, dir);
  }
  for (double reach : {0.006, 0.0175, 0.05, 0.12}) {
    SegmentGrid<Dim> grid;
    grid.rebuild(o, reach);
    std::vector<BindingCandidate> a, b;
    std::size_t found = 0;
    for (int q = 0; q < 4000; ++q) {
      Vec<Dim> p;
      if (q % 4 == 0) {  // near a fiber: the interesting case
        const auto fiber = o.fiber(random.below(static_cast<std::uint32_t>(o.num_fibers())));
        p = fiber.position(fiber.length() * random.uniform());
        for (int d = 0; d < Dim; ++d) p[d] += reach * (2 * random.uniform() - 1);
      } else if (q % 4 == 1) {  // near walls and corners, also outside
        for (int d = 0; d < Dim; ++d) p[d] = (random.bernoulli(0.5) ? 1 : -1) * (h + 0.2 * (random.uniform() - 0.5));
      } else {
        for (int d = 0; d < Dim; ++d) p[d] = 1.3 * (2 * random.uniform() - 1) * h;
      }
      for (double range : {reach, 0.5 * reach}) {
        binding_candidates(o, grid, p, range, a);
        binding_candidates_brute_force(o, p, range, b);
        REQUIRE(a == b);
        found += a.size();
        // Binding with probability 1 marks every segment of the cell: the nearest candidate.
        RandomStream certain(1, 2, 3, static_cast<std::uint32_t>(q));
        const auto site = attempt_binding(o, grid, p, range, 1.0, certain, a);
        REQUIRE(site.has_value() == !b.empty());
        if (site) {
          REQUIRE(site->fiber == b.front().fiber);
          REQUIRE(site->abscissa == b.front().abscissa);
        }
      }
    }
    CHECK(found > 500);  // the comparison saw many non-empty candidate lists
  }
}
}  // namespace

TEST_CASE("grid binding candidates equal brute-force candidates", "[hands][grid]") {
  check_grid_equals_brute_force<3>(11);
  check_grid_equals_brute_force<3>(12);
  check_grid_equals_brute_force<2>(13);
}

TEST_CASE("candidate rule: orthogonal projection, nearest first, ends not captured", "[hands][grid]") {
  Objects<3> o;
  add_straight_fiber<3>(o, v3(0, 0, 0), 0);        // x ∈ [0, 0.5]
  add_straight_fiber<3>(o, v3(0, 0.01, 0.0), 0);   // parallel, 10 nm away
  SegmentGrid<3> grid;
  grid.rebuild(o, 0.05);
  std::vector<BindingCandidate> c;
  binding_candidates(o, grid, v3(0.23, 0.007, 0.0), 0.05, c);
  REQUIRE(c.size() == 2);
  CHECK(c[0].fiber == 1);  // 3 nm from fiber 1, 7 nm from fiber 0
  CHECK(c[0].abscissa == Approx(0.23));
  CHECK(c[0].segment == 2);
  CHECK(c[1].fiber == 0);
  CHECK(c[1].distance2 == Approx(0.007 * 0.007));
  // A vertex is counted once (the segment that starts there), the last vertex by the last segment.
  binding_candidates(o, grid, v3(0.2, -0.01, 0.0), 0.015, c);
  REQUIRE(c.size() == 1);
  CHECK(c[0].segment == 2);
  binding_candidates(o, grid, v3(0.5, -0.01, 0.0), 0.015, c);
  REQUIRE(c.size() == 1);
  CHECK(c[0].segment == 4);
  CHECK(c[0].abscissa == Approx(0.5));
  // Beyond an end: not captured, even within range of the end point.
  binding_candidates(o, grid, v3(0.51, -0.01, 0.0), 0.05, c);
  CHECK(c.empty());
  binding_candidates(o, grid, v3(-0.001, 0.0, 0.0), 0.05, c);
  CHECK(c.empty());
  // An exclusion (min_loop) removes sites.
  binding_candidates(o, grid, v3(0.23, 0.007, 0.0), 0.05, c, [](std::uint32_t f, double) { return f != 1; });
  REQUIRE(c.size() == 1);
  CHECK(c[0].fiber == 0);
  CHECK_THROWS_AS(binding_candidates(o, grid, v3(0, 0, 0), 0.06, c), acto::error);  // beyond the grid's reach
}

using Crosslinkers = Couples<Hand<Binder>>;
using Myosins = Couples<Hand<Motor>>;

TEST_CASE("couples: placement API, counts and linked filament pairs", "[hands][couples]") {
  Objects<3> o;
  for (int f = 0; f < 4; ++f) add_straight_fiber<3>(o, v3(0, 0.01 * f, 0), 0);
  Crosslinkers xl(6, Box<3>(2.0));
  CHECK(xl.counts().free == 6);
  xl.attach(o, 0, 0, 2, 0.1, 1.0);
  xl.attach(o, 0, 1, 1, 0.1, 1.0);  // pair (1, 2)
  xl.attach(o, 1, 0, 1, 0.2, 1.0);
  xl.attach(o, 1, 1, 2, 0.3, 1.0);  // pair (1, 2) again
  xl.attach(o, 2, 1, 3, 0.0, 1.0);  // singly bound, at the minus end
  xl.attach(o, 3, 0, 0, 0.5, 1.0);
  xl.attach(o, 3, 1, 3, 0.5, 1.0);  // pair (0, 3), plus ends
  const CoupleCounts n = xl.counts();
  CHECK(n.free == 2);
  CHECK(n.singly_bound == 1);
  CHECK(n.doubly_bound == 3);
  CHECK(n.bridging == 3);
  CHECK(xl.num_bound_hands(0) == 3);
  CHECK(xl.num_bound_hands(1) == 4);
  using P = std::pair<std::uint32_t, std::uint32_t>;
  CHECK(xl.linked_pairs() == std::vector<P>{P{0, 3}, P{1, 2}});
  CHECK(xl.state(0).hands[0].fiber == 2);
  CHECK(xl.state(0).hands[0].abscissa == 0.1);
  // min_loop (1 µm) forbids both hands on one fiber of 0.5 µm.
  CHECK_THROWS_WITH(xl.attach(o, 2, 0, 3, 0.4, 1.0), Catch::Contains("min_loop"));
  CHECK_THROWS_WITH(xl.attach(o, 4, 0, 9, 0.1, 1.0), Catch::Contains("fiber index"));
  CHECK_THROWS_WITH(xl.attach(o, 4, 0, 0, 0.6, 1.0), Catch::Contains("abscissa"));
  CHECK_THROWS_WITH(xl.attach(o, 9, 0, 0, 0.1, 1.0), Catch::Contains("couple index"));
  CHECK_THROWS_WITH(xl.attach(o, 4, 2, 0, 0.1, 1.0), Catch::Contains("hand index"));
  CHECK_THROWS_WITH(xl.attach(o, 4, 0, 0, 0.1, -1.0), Catch::Contains("unbinding counter"));
  xl.detach(1, 0);
  CHECK(xl.linked_pairs() == std::vector<P>{P{0, 3}, P{1, 2}});
  xl.detach(0, 1);
  CHECK(xl.linked_pairs() == std::vector<P>{P{0, 3}});
  Objects<2> flat;
  CHECK_THROWS_WITH(xl.attach(flat, 5, 0, 0, 0.1, 1.0), Catch::Contains("dimension"));
}

TEST_CASE("couples effect: force = -grad E and its Jacobian through the effect hooks", "[hands][couples]") {
  Scene<3, Crosslinkers> scene({}, Crosslinkers(4, Box<3>(2.0), {.stiffness = 250, .min_loop = 0}));
  Objects<3>& o = scene.objects();
  add_straight_fiber<3>(o, v3(0, 0, 0), 0);
  add_straight_fiber<3>(o, v3(0.02, 0.01, 0.005), 1);
  auto& xl = scene.effect<Crosslinkers>();
  xl.attach(o, 0, 0, 0, 0.13, 1.0);
  xl.attach(o, 0, 1, 1, 0.02, 1.0);
  xl.attach(o, 1, 0, 0, 0.1, 1.0);
  xl.attach(o, 1, 1, 0, 0.37, 1.0);  // same fiber (min_loop 0)
  xl.attach(o, 2, 0, 1, 0.5, 1.0);   // singly bound: no force
  o.prepare();
  xl.prepare(o, scene.context(0.004, 16));
  const Coordinates x = o.positions();
  Coordinates f = Coordinates::Zero(x.size());
  xl.add_force(o, f);
  const double h = 1e-7;
  for (Eigen::Index i = 0; i < x.size(); ++i) {
    o.positions()[i] = x[i] + h;
    const double ep = xl.energy(o);
    o.positions()[i] = x[i] - h;
    const double em = xl.energy(o);
    o.positions()[i] = x[i];
    CHECK(f[i] == Approx(-(ep - em) / (2 * h)).margin(1e-5));
  }
  Coordinates v = Coordinates::Random(x.size()), kv = Coordinates::Zero(x.size());
  xl.add_stiffness(o, v, kv);
  Coordinates fp = Coordinates::Zero(x.size());
  o.positions() = x + 1e-3 * v;
  xl.add_force(o, fp);
  o.positions() = x;
  CHECK((kv - (fp - f) / 1e-3).norm() < 1e-8 * kv.norm());  // linear in x for rest length 0
  CHECK(xl.energy(o) > 0);
}

TEST_CASE("couples kinetics are reproducible from the seed", "[hands][couples]") {
  auto run = [](std::uint64_t seed) {
    const Box<3> box(1.0);
    Scene<3, Bending, Brownian, Confinement<Box<3>>, Crosslinkers, Myosins> scene(
        {.seed = seed}, Bending{}, Brownian{}, Confinement<Box<3>>(box, 100),
        Crosslinkers(100, box, {.fast_diffusion = false}, paper_binder(), paper_binder()),
        Myosins(100, box, {}, paper_motor(), paper_motor()));
    place_fibers(scene.objects(), 60, FiberParameters{}, box, 5);
    ImplicitEuler integrator;
    for (int i = 0; i < 60; ++i) integrator.step(scene);
    std::vector<double> out;
    for (const auto& s : scene.effect<Crosslinkers>().states())
      for (const auto& hs : s.hands) out.push_back(hs.bound() ? hs.fiber + hs.abscissa : -1);
    for (const auto& s : scene.effect<Myosins>().states())
      for (const auto& hs : s.hands) out.push_back(hs.bound() ? hs.fiber + hs.abscissa : -1);
    return out;
  };
  const auto a = run(3), b = run(3), c = run(4);
  CHECK(a == b);
  CHECK(a != c);
  CHECK(std::count(a.begin(), a.end(), -1.0) < static_cast<std::ptrdiff_t>(a.size()));  // something bound
}

TEST_CASE("couples run in 2D, with and without fast diffusion", "[hands][couples]") {
  const Box<2> box(1.0);
  using Scene2 = Scene<2, Bending, Brownian, Confinement<Box<2>>, Crosslinkers, Myosins>;
  Scene2 scene({.seed = 2}, Bending{}, Brownian{}, Confinement<Box<2>>(box, 100),
               Crosslinkers(100, box, {}, paper_binder(), paper_binder()),
               Myosins(100, box, {.rest_length = 0.01, .fast_diffusion = false}, paper_motor(), paper_motor()));
  place_fibers(scene.objects(), 40, FiberParameters{}, box, 2);
  ImplicitEuler integrator;
  for (int i = 0; i < 200; ++i) integrator.step(scene);
  CHECK(scene.effect<Crosslinkers>().counts().free < 100);
  CHECK(scene.effect<Myosins>().counts().doubly_bound > 0);
  for (const auto& s : scene.effect<Myosins>().states())
    if (s.free()) CHECK(box.contains(Vec2(s.position[0], s.position[1])));
  CHECK(scene.objects().max_segment_error() < 1e-9);
}

TEST_CASE("couples: a restart from saved states continues the same trajectory", "[hands][couples]") {
  const Box<3> box(1.0);
  using S = Scene<3, Crosslinkers, Myosins>;
  auto make = [&] {
    S scene({.seed = 8}, Crosslinkers(200, box, {.fast_diffusion = false}, paper_binder(), paper_binder()),
            Myosins(200, box, {}, paper_motor(), paper_motor()));
    place_fibers(scene.objects(), 150, FiberParameters{}, box, 8);
    return scene;
  };
  S a = make(), b = make();
  for (int i = 0; i < 50; ++i) kinetics_step(a, 0.004);
  b.set_clock(a.step_count(), a.time());
  b.effect<Crosslinkers>().set_states(b.objects(), a.effect<Crosslinkers>().states());
  b.effect<Myosins>().set_states(b.objects(), a.effect<Myosins>().states());
  for (int i = 0; i < 50; ++i) {
    kinetics_step(a, 0.004);
    kinetics_step(b, 0.004);
  }
  auto same = [](const auto& x, const auto& y) {
    for (std::size_t i = 0; i < x.size(); ++i)
      for (std::size_t h = 0; h < 2; ++h) {
        const auto &p = x.state(i).hands[h], &q = y.state(i).hands[h];
        if (p.fiber != q.fiber || p.abscissa != q.abscissa || p.counter != q.counter) return false;
      }
    return true;
  };
  CHECK(a.effect<Myosins>().counts().doubly_bound > 0);
  CHECK(same(a.effect<Crosslinkers>(), b.effect<Crosslinkers>()));
  CHECK(same(a.effect<Myosins>(), b.effect<Myosins>()));
  CHECK_THROWS_WITH(b.effect<Myosins>().set_states(b.objects(), std::vector<CoupleState>(3)),
                    Catch::Contains("number of couple states"));
}

}  // namespace unit_hands
