// Multilinkers<V>: singles' force = −∇E, linked filaments and pairs, at most V filaments per
// multilinker, the preconditioner's single terms, parameter checks.
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdlib>

#include "acto/effect/bending.hpp"
#include "acto/effect/brownian.hpp"
#include "acto/effect/confinement.hpp"
#include "acto/effect/multilinkers.hpp"
#include "acto/effect/steric.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/scene.hpp"
#include "acto/space/box.hpp"

#include "../support/finite_difference.hpp"

namespace physics_multilinkers {  // each file its own namespace: a folder's files compile as one unit

using acto::Vec3;

namespace {
acto::FiberParameters fiber_parameters() { return {}; }  // the paper's 0.5 µm filament
}  // namespace

TEST_CASE("Single link force is minus the gradient of its energy", "[physics][multilinker]") {
  using ML = acto::Multilinkers<4>;
  acto::Scene<3, ML> scene({}, ML{});
  auto& o = scene.objects();
  o.add_fiber(fiber_parameters(), Vec3(-0.25, 0.004, 0.001), Vec3(1, 0.05, 0.02));
  o.add_fiber(fiber_parameters(), Vec3(0.003, -0.25, -0.005), Vec3(0.1, 1, -0.03));
  auto& ml = scene.effect<ML>();
  ml.add(o, Vec3(0.001, 0.002, 0.003));
  ml.attach(o, 0, 0, 0, 0.2437, 1.0);
  ml.attach(o, 0, 1, 1, 0.2611, 1.0);
  ml.attach(o, 0, 3, 1, 0.2302, 1.0);
  // Linear springs: the force is −∇E and the stiffness product its exact derivative.
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::srand(seed);
    const acto::Coordinates u = acto::Coordinates::Random(o.positions().size());
    const auto check = acto::testing::check_gradient(ml, o, u, 1e-7);
    INFO("direction " << seed << ": f·u = " << check.force_along << ", errors " << check.force_error << ", "
                      << check.stiffness_error);
    CHECK(std::abs(check.force_along) > 1e-3);
    CHECK(check.force_error < 1e-6);
    CHECK(check.stiffness_error < 1e-6);
  }
}

TEST_CASE("A multilinker bound to k filaments links all k", "[physics][multilinker]") {
  using ML = acto::Multilinkers<6>;
  acto::Scene<3, ML> scene({}, ML{});
  auto& o = scene.objects();
  for (int i = 0; i < 6; ++i) o.add_fiber(fiber_parameters(), Vec3(-0.25, 0.01 * i, 0), Vec3(1, 0, 0));
  auto& ml = scene.effect<ML>();
  ml.add(o, Vec3(0, 0.02, 0));
  ml.add(o, Vec3(0.1, 0.02, 0));
  ml.add(o, Vec3(0.2, 0.02, 0));
  ml.attach(o, 0, 0, 3, 0.1, 1.0);
  ml.attach(o, 0, 1, 1, 0.1, 1.0);
  ml.attach(o, 0, 2, 3, 0.2, 1.0);
  ml.attach(o, 0, 5, 5, 0.1, 1.0);
  ml.attach(o, 1, 0, 1, 0.3, 1.0);
  ml.attach(o, 1, 4, 3, 0.3, 1.0);
  ml.attach(o, 2, 2, 4, 0.3, 1.0);
  CHECK(ml.bound_filaments(0) == std::vector<std::uint32_t>{1, 3, 5});
  CHECK(ml.bound_filaments(2) == std::vector<std::uint32_t>{4});
  using P = std::pair<std::uint32_t, std::uint32_t>;
  CHECK(ml.linked_pairs() == std::vector<P>{{1, 3}, {1, 5}, {3, 5}});  // (1, 3) once
  const auto c = ml.counts();
  CHECK(c.bound_hands == 7);
  CHECK(c.free_hands == 18 - 7);
  CHECK(c.by_filaments == std::vector<std::size_t>{0, 1, 1, 1, 0, 0, 0});
  CHECK(ml.num_bound_hands() == 7);
  ml.detach(0, 1);
  CHECK(ml.linked_pairs() == std::vector<P>{{1, 3}, {3, 5}});
}

TEST_CASE("A multilinker links at most V filaments, binding in a dense bundle", "[physics][multilinker]") {
  // Fast-binding hands (kon 500 /s) next to 12 parallel fibers: the hands saturate, and no
  // multilinker ever holds more than V filaments or more than V hands.
  using ML = acto::Multilinkers<3>;
  acto::Hand<acto::Binder> hand{.binding_rate = 500, .binding_range = 0.006, .unbinding = {.rate = 5}};
  acto::Scene<3, acto::Bending, acto::Brownian, ML> scene({.medium = {}, .seed = 9}, acto::Bending{}, acto::Brownian{},
                                                          ML({}, hand));
  auto& o = scene.objects();
  for (int i = 0; i < 12; ++i)
    o.add_fiber(fiber_parameters(), Vec3(-0.25, 0.008 * (i % 4) - 0.012, 0.008 * (i / 4) - 0.008), Vec3(1, 0, 0));
  auto& ml = scene.effect<ML>();
  for (int i = 0; i < 20; ++i) ml.add(o, Vec3(-0.2 + 0.02 * i, 0.0, 0.0));
  acto::ImplicitEuler integrate({.dt = 0.004});
  std::size_t most = 0;
  for (int s = 0; s < 200; ++s) {
    integrate.step(scene);
    for (std::size_t m = 0; m < ml.size(); ++m) {
      const auto f = ml.bound_filaments(m);
      REQUIRE(f.size() <= 3);
      most = std::max(most, f.size());
    }
    REQUIRE(ml.num_bound_hands() <= 3 * ml.size());
  }
  CHECK(most >= 2);
  CHECK(ml.num_bound_hands() > ml.size());
  CHECK(o.positions().allFinite());
}

TEST_CASE("The block preconditioner holds the singles' terms", "[physics][multilinker]") {
  // A multilinker bound by one or six hands to one filament: τμk ≈ 14 per hand on the sphere.
  // With its anchor and hand terms in the blocks, BiCGStab needs fewer iterations.
  using ML = acto::Multilinkers<6>;
  auto run = [](acto::Preconditioner preconditioner, int hands) {
    acto::Scene<3, acto::Bending, acto::Brownian, ML> scene({.medium = {}, .seed = 4}, acto::Bending{}, acto::Brownian{},
                                                            ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}));
    auto& o = scene.objects();
    o.add_fiber(fiber_parameters(), Vec3(-0.25, 0, 0), Vec3(1, 0, 0));
    auto& ml = scene.effect<ML>();
    ml.add(o, Vec3(0, 0.007, 0));
    for (int a = 0; a < hands; ++a) ml.attach(o, 0, a, 0, 0.24 + 0.004 * a, 1.0);
    acto::ImplicitEuler integrate({.dt = 0.004, .preconditioner = preconditioner, .solver = acto::Solver::bicgstab});
    int most = 0;
    for (int s = 0; s < 50; ++s) most = std::max(most, integrate.step(scene).iterations);
    return most;
  };
  for (int hands : {1, 6}) {
    const int with = run(acto::Preconditioner::block, hands), without = run(acto::Preconditioner::none, hands);
    INFO(hands << " hands bound; most iterations per step: block " << with << ", none " << without);
    CHECK(with < without);
    // The sphere–fiber coupling itself (τμk ≈ 14 on the sphere, 7 on the fiber per hand) lies
    // across bodies, outside any per-body block: it bounds how far the blocks can help.
    CHECK(with <= 8);
  }
}

TEST_CASE("Multilinkers: placement in a box is uniform, deterministic and inside", "[physics][multilinker]") {
  using ML = acto::Multilinkers<6>;
  auto make = [] {
    acto::Scene<3, ML> scene({}, ML{});
    scene.effect<ML>().place(scene.objects(), 500, acto::Box<3>(2.0), 42);
    return scene;
  };
  const auto a = make(), b = make();
  CHECK(a.objects().positions() == b.objects().positions());
  const auto& ml = a.effect<ML>();
  REQUIRE(ml.size() == 500);
  Vec3 mean = Vec3::Zero();
  for (std::size_t m = 0; m < ml.size(); ++m) {
    const Vec3 c = a.objects().point(ml.solid(m).centre_point());
    CHECK(acto::Box<3>(2.0).contains(c, 0.006));
    mean += c / 500.0;
  }
  CHECK(mean.norm() < 0.15);  // uniform in [−1, 1]³: each mean coordinate has SE 0.026
  CHECK(ml.num_free_hands() == 3000);
}

TEST_CASE("Multilinkers reject invalid parameters, naming them", "[physics][multilinker]") {
  using ML = acto::Multilinkers<2>;
  CHECK_THROWS_WITH(ML({.stiffness = 0}), Catch::Contains("stiffness"));
  CHECK_THROWS_WITH(ML({.stiffness = 200, .radius = -1}), Catch::Contains("radius"));
  CHECK_THROWS_WITH(ML({}, {.binding_rate = -1}), Catch::Contains("binding_rate"));
  CHECK_THROWS_WITH(ML({}, {.binding_range = 0}), Catch::Contains("binding_range"));
  CHECK_THROWS_WITH(ML({}, {.unbinding = {.rate = NAN}}), Catch::Contains("unbinding"));
  acto::Scene<3, ML> scene({}, ML{});
  auto& o = scene.objects();
  o.add_fiber(fiber_parameters(), Vec3(0, 0, 0), Vec3(1, 0, 0));
  auto& ml = scene.effect<ML>();
  ml.add(o, Vec3(0, 0, 0));
  CHECK_THROWS_WITH(ml.attach(o, 0, 2, 0, 0.1, 1.0), Catch::Contains("anchor"));
  CHECK_THROWS_WITH(ml.attach(o, 1, 0, 0, 0.1, 1.0), Catch::Contains("multilinker index"));
  CHECK_THROWS_WITH(ml.attach(o, 0, 0, 1, 0.1, 1.0), Catch::Contains("fiber index"));
  CHECK_THROWS_WITH(ml.attach(o, 0, 0, 0, 0.7, 1.0), Catch::Contains("abscissa"));
  CHECK_THROWS_WITH(ml.attach(o, 0, 0, 0, 0.1, -1.0), Catch::Contains("counter"));
}

}  // namespace physics_multilinkers
