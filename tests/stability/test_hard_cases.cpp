// Hard cases of the paper's scene (issue 6): each asserts a finite state, constraints held, and
// a report or a clear error where the physics cannot hold; with both solvers (conjugate
// gradients must keep every step: the effects' Jacobians are symmetric, negative semi-definite),
// with both noise schemes (the compensated noise adds each stiffness term's random force), and
// the compensated one also with the held solid motion (integrate/solid_motion.hpp).
#include <catch2/catch.hpp>

#include <string>

#include <acto/abp.hpp>
#include <acto/mechanics.hpp>

#include "step_schemes.hpp"
#include "stiff_scene.hpp"

namespace stability_hard_cases {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using Catch::Matchers::Contains;

namespace {
using Crosslinkers = Couples<Hand<Binder>>;
using Motors = Couples<Hand<Motor>>;

template <class Scene>
void check_state(const Scene& scene, double confinement_slack, double half_side) {
  REQUIRE(scene.objects().positions().allFinite());
  REQUIRE(scene.objects().max_segment_error() < 1e-9);
  REQUIRE(scene.objects().max_shape_error() < 1e-9);
  for (std::size_t i = 0; i < scene.objects().num_points(); ++i)
    if (scene.objects().confined(i)) REQUIRE(scene.objects().point(i).cwiseAbs().maxCoeff() < half_side + confinement_slack);
}
}  // namespace

TEST_CASE("the paper scene at dt = 0.016 s with every stiffness ×4 stays finite and constrained", "[stability][hard]") {
  auto scene = stability_support::make_stiff_scene();
  const Solver solver = GENERATE(Solver::bicgstab, Solver::conjugate_gradient);
  const auto scheme = stability_support::step_scheme(GENERATE(0, 1, 2));
  CAPTURE(static_cast<int>(solver), scheme.name());
  ImplicitEuler integrate({.dt = 0.016, .solver = solver, .noise = scheme.noise, .solid_motion = scheme.motion});
  int max_iterations = 0;
  for (int s = 0; s < 60; ++s) {
    const StepReport report = integrate.step(scene);
    REQUIRE_FALSE(report.fell_back);
    max_iterations = std::max(max_iterations, report.iterations);
    // Not a confinement test: 1000 pN/µm links against a 400 pN/µm wall can hold points outside
    // by F/k ~ 0.1 µm, and a point inside at a step's start may overshoot by a Brownian step
    // (0.05 µm at τ = 16 ms). 0.5 µm only rules out a blow-up.
    check_state(scene, 0.5, 0.5);
  }
  INFO("largest iteration count " << max_iterations);
  CHECK(scene.effect<Motors>().counts().bridging > 0);  // the stiff links were exercised
  CHECK(max_iterations < 1000);
}

TEST_CASE("all hands of multilinkers on one filament, and 1000 motors on one filament", "[stability][hard]") {
  const Box<3> box(2.0);
  using ML = Multilinkers<6>;
  Scene<3, Bending, Confinement<Box<3>>, Brownian, Motors, ML, Steric> scene(
      {.medium = {}, .seed = 3}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
      Motors(1000, box, {.stiffness = 250, .fast_diffusion = true, .min_loop = 0}, paper_motor(), paper_motor()), ML{}, Steric{});
  auto& objects = scene.objects();
  objects.add_fiber(FiberParameters{}, Vec3(-0.25, 0, 0), Vec3::UnitX());
  objects.add_fiber(FiberParameters{}, Vec3(-0.25, 0.3, 0), Vec3::UnitX());
  // Five multilinkers with all six hands on filament 0, at one abscissa each.
  auto& ml = scene.effect<ML>();
  for (int m = 0; m < 5; ++m) {
    const double s = 0.05 + 0.1 * m;
    ml.add(objects, Vec3(-0.25 + s, 0.003, 0));
    for (int a = 0; a < 6; ++a) ml.attach(objects, static_cast<std::size_t>(m), a, 0, s, 1.0);
  }
  // 1000 motors, both hands on filament 0 (min_loop 0), spread along it.
  auto& motors = scene.effect<Motors>();
  for (std::size_t c = 0; c < 1000; ++c) {
    const double s = 0.5 * static_cast<double>(c) / 1000.0;
    motors.attach(objects, c, 0, 0, s, 5.0);
    motors.attach(objects, c, 1, 0, std::min(0.5, s + 0.01), 5.0);
  }
  const Solver solver = GENERATE(Solver::bicgstab, Solver::conjugate_gradient);
  const auto scheme = stability_support::step_scheme(GENERATE(0, 1, 2));
  CAPTURE(static_cast<int>(solver), scheme.name());
  ImplicitEuler integrate({.dt = 0.004, .solver = solver, .noise = scheme.noise, .solid_motion = scheme.motion});
  for (int s = 0; s < 100; ++s) {
    REQUIRE_FALSE(integrate.step(scene).fell_back);
    check_state(scene, 0.05, 1.0);
  }
  CHECK(ml.counts().by_filaments[1] + ml.counts().by_filaments[0] == 5);  // never more than one filament
}

TEST_CASE("filaments started outside the box and overlapping come in, finite", "[stability][hard]") {
  const Box<3> box(1.0);
  Scene<3, Bending, Confinement<Box<3>>, Brownian, Steric> scene(
      {.medium = {}, .seed = 4}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
      Steric({.push_stiffness = 500, .spheres = false, .fibers = true}));
  for (int f = 0; f < 20; ++f)  // 20 coincident filaments, all 0.4 µm outside the +x face
    scene.objects().add_fiber(FiberParameters{}, Vec3(0.9, -0.25, 0), Vec3::UnitY());
  for (int f = 0; f < 10; ++f)  // 10 crossing at one point, half outside a corner
    scene.objects().add_fiber(FiberParameters{}, Vec3(0.3, 0.3, 0.3) + 0.01 * f * Vec3::UnitZ(), Vec3(1, std::cos(f), std::sin(f)));
  const Solver solver = GENERATE(Solver::bicgstab, Solver::conjugate_gradient);
  const auto scheme = stability_support::step_scheme(GENERATE(0, 1, 2));
  CAPTURE(static_cast<int>(solver), scheme.name());
  ImplicitEuler integrate({.dt = 0.004, .solver = solver, .noise = scheme.noise, .solid_motion = scheme.motion});
  for (int s = 0; s < 250; ++s) REQUIRE_FALSE(integrate.step(scene).fell_back);
  check_state(scene, 0.05, 0.5);
}

TEST_CASE("a tolerance too tight to reach gives a clear error, not a hang", "[stability][hard]") {
  const Box<3> box(1.0);
  Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers> scene(
      {.medium = {}, .seed = 5}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
      Crosslinkers(100, box, {.stiffness = 250}, paper_binder(), paper_binder()));
  place_fibers(scene.objects(), 100, FiberParameters{}, box, 5);
  // Below double precision's reach (the residual cannot fall under ~1e-18 µm).
  ImplicitEuler integrate({.dt = 0.004, .tolerance = 1e-300, .max_iterations = 200});
  CHECK_THROWS_WITH(integrate.step(scene), Contains("did not converge") && Contains("step 0") && Contains("threshold"));
}

}  // namespace stability_hard_cases
