// Stability of multilinkers and steric (docs/validation.md): all hands on one fiber, stiff
// links at large dt, objects outside the box at start, coincident multilinkers.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include "acto/effect/bending.hpp"
#include "acto/effect/brownian.hpp"
#include "acto/effect/confinement.hpp"
#include "acto/effect/multilinkers.hpp"
#include "acto/effect/steric.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/object/placement.hpp"
#include "acto/scene.hpp"
#include "acto/space/box.hpp"

#include "step_schemes.hpp"

namespace stability_multilinker_stability {  // each file its own namespace: a folder's files compile as one unit

using acto::Vec3;

namespace {
using ML = acto::Multilinkers<6>;
using Scene = acto::Scene<3, acto::Bending, acto::Brownian, acto::Confinement<acto::Box<3>>, acto::Steric, ML>;

Scene make_scene(std::uint64_t seed, acto::Hand<acto::Binder> hand = acto::paper_multilinker_hand()) {
  return Scene({.medium = {}, .seed = seed}, acto::Bending{}, acto::Brownian{},
               acto::Confinement<acto::Box<3>>(acto::Box<3>(1.0), 100), acto::Steric{}, ML({}, hand));
}
// A hand that never binds nor unbinds: states stay as attached.
acto::Hand<acto::Binder> frozen_hand() { return {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}; }

double longest_link(const Scene& scene) {
  const auto& ml = scene.effect<ML>();
  double worst = 0;
  for (std::size_t m = 0; m < ml.size(); ++m)
    for (int a = 0; a < 6; ++a) worst = std::max(worst, ml.force_on_hand(scene.objects(), m, a).norm() / 200);
  return worst;
}
}  // namespace

TEST_CASE("All V hands of a multilinker on one fiber, at one point, stay finite", "[stability][multilinker]") {
  const auto scheme = stability_support::step_scheme(GENERATE(0, 1, 2));
  CAPTURE(scheme.name());
  for (double dt : {0.004, 0.05}) {
    INFO("dt = " << dt);
    Scene scene = make_scene(21, frozen_hand());
    auto& o = scene.objects();
    o.add_fiber({}, Vec3(-0.25, 0, 0), Vec3(1, 0, 0));
    auto& ml = scene.effect<ML>();
    ml.add(o, Vec3(0, 0.01, 0));
    for (int a = 0; a < 6; ++a) ml.attach(o, 0, a, 0, 0.25, 1.0);
    acto::ImplicitEuler integrate({.dt = dt, .noise = scheme.noise, .solid_motion = scheme.motion});
    for (int s = 0; s < 300; ++s) {
      integrate.step(scene);
      REQUIRE(o.positions().allFinite());
      REQUIRE(o.max_shape_error() < 1e-9 * 0.012);
      REQUIRE(o.max_segment_error() < 1e-9);
    }
    // Anchors sit 6 nm around the centre and the hands share a point: links ≲ 2R + thermal.
    CHECK(longest_link(scene) < 0.03);
  }
}

TEST_CASE("Multilinkers outside the box at start are brought back", "[stability][multilinker]") {
  const auto scheme = stability_support::step_scheme(GENERATE(0, 1, 2));
  CAPTURE(scheme.name());
  Scene scene = make_scene(5);
  auto& o = scene.objects();
  auto& ml = scene.effect<ML>();
  for (int i = 0; i < 10; ++i) ml.add(o, Vec3(0.6 + 0.05 * i, -0.7, 0.9));
  acto::ImplicitEuler integrate({.dt = 0.004, .noise = scheme.noise, .solid_motion = scheme.motion});
  for (int s = 0; s < 100; ++s) integrate.step(scene);
  // Confinement 100 pN/µm on a 0.0565 pN·s/µm sphere relaxes at 1770 /s; thermal excess
  // √(kT/k) ≈ 6.5 nm: allow 5×.
  for (std::size_t m = 0; m < ml.size(); ++m) CHECK(acto::Box<3>(1.0).contains(o.point(ml.solid(m).centre_point()), -0.033));
}

TEST_CASE("Coincident multilinkers separate under steric repulsion", "[stability][steric]") {
  const auto scheme = stability_support::step_scheme(GENERATE(0, 1, 2));
  CAPTURE(scheme.name());
  Scene scene = make_scene(8);
  auto& o = scene.objects();
  auto& ml = scene.effect<ML>();
  for (int i = 0; i < 12; ++i) ml.add(o, Vec3(0.1, 0.1, 0.1));
  acto::ImplicitEuler integrate({.dt = 0.004, .noise = scheme.noise, .solid_motion = scheme.motion});
  for (int s = 0; s < 100; ++s) {
    integrate.step(scene);
    REQUIRE(o.positions().allFinite());
  }
  double closest = INFINITY;
  for (std::size_t a = 0; a < ml.size(); ++a)
    for (std::size_t b = a + 1; b < ml.size(); ++b)
      closest = std::min(closest, (Vec3(o.point(ml.solid(a).centre_point())) - Vec3(o.point(ml.solid(b).centre_point()))).norm());
  // Contact 12 nm; thermal overlap √(kT/k₊) ≈ 2.9 nm: allow 4×.
  CHECK(closest > 0.012 - 4 * std::sqrt(0.0042 / 500));
}

TEST_CASE("Paper multilinkers among filaments: bound hands stay near their anchors", "[stability][multilinker]") {
  const auto scheme = stability_support::step_scheme(GENERATE(0, 1, 2));
  CAPTURE(scheme.name());
#ifdef ACTO_SANITIZED
  const int filaments = 40, multilinkers = 40, steps = 100;
#else
  const int filaments = 150, multilinkers = 150, steps = 400;
#endif
  // Fast binding so that many hands are bound within the run.
  Scene scene = make_scene(13, {.binding_rate = 200, .binding_range = 0.006, .unbinding = {.rate = 0.1}});
  auto& o = scene.objects();
  acto::place_fibers(o, filaments, {}, acto::Box<3>(1.0), 13);
  scene.effect<ML>().place(o, multilinkers, acto::Box<3>(1.0), 13);
  acto::ImplicitEuler integrate({.dt = 0.004, .noise = scheme.noise, .solid_motion = scheme.motion});
  for (int s = 0; s < steps; ++s) {
    integrate.step(scene);
    REQUIRE(o.positions().allFinite());
  }
  const auto& ml = scene.effect<ML>();
  INFO("bound hands " << ml.num_bound_hands() << " of " << 6 * multilinkers);
  CHECK(ml.num_bound_hands() > 0);
  // 200 pN/µm: thermal stretch √(3kT/k) ≈ 8 nm; a binding capture adds ≤ 6 nm.
  CHECK(longest_link(scene) < 0.04);
  CHECK(o.max_shape_error() < 1e-9 * 0.012);
}

}  // namespace stability_multilinker_stability
