// Hard cases stay finite with exact constraints, or fail with a clear acto::error.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <string>
#include <string_view>

#include <acto/mechanics.hpp>

namespace stability_fiber_stability {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using Catch::Matchers::Contains;

namespace {
template <class Scene>
void run_and_check(Scene& scene, ImplicitEuler& integrator, int steps) {
  for (int s = 0; s < steps; ++s) {
    const StepReport report = integrator.step(scene);
    REQUIRE(report.residual <= report.threshold);
    REQUIRE(scene.objects().positions().allFinite());
    REQUIRE(scene.objects().max_segment_error() < 1e-9);
  }
}
}  // namespace

TEST_CASE("dt = 0.016 s with confinement 1000 pN/µm and rigidity ×100 stays finite, lengths exact", "[stability]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = 3}, Bending{},
                                                          Confinement<Box<3>>(Box<3>(1.0), 1000.0), Brownian{});
  FiberParameters stiff{.length = 0.5, .segmentation = 0.1, .rigidity = 7.5, .radius = 0.0125};
  place_fibers(scene.objects(), 50, stiff, Box<3>(1.0), 3);
  // Half of one fiber outside a face, another across a corner.
  scene.objects().add_fiber(stiff, Vec3(0.3, 0, 0), Vec3::UnitX());
  scene.objects().add_fiber(stiff, Vec3(0.4, 0.4, 0.4), Vec3(1, 1, 1));
  ImplicitEuler integrator({.dt = 0.016, .noise = noise});
  run_and_check(scene, integrator, 100);
  // A point inside at a step's start feels no wall during that step (the linearisation is taken
  // at x₀): it can overshoot by about one Brownian step √(2kTμτ) = 0.034 µm, then is pulled back.
  const double brownian_step = scene.objects().min_brownian_displacement(0.016);
  for (std::size_t i = 0; i < scene.objects().num_points(); ++i)
    CHECK(scene.objects().point(i).cwiseAbs().maxCoeff() < 0.5 + 3 * brownian_step);
}

TEST_CASE("very soft fibers (κ = 1e-6 pN·µm², Lp = 0.24 nm) stay finite with exact lengths", "[stability]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = 4}, Bending{},
                                                          Confinement<Box<3>>(Box<3>(2.0), 100.0), Brownian{});
  place_fibers(scene.objects(), 30, FiberParameters{.length = 1.0, .segmentation = 0.05, .rigidity = 1e-6, .radius = 0.0125},
               Box<3>(2.0), 4);
  ImplicitEuler integrator({.dt = 0.004, .noise = noise});
  run_and_check(scene, integrator, 200);
}

TEST_CASE("one-segment fibers, and a fiber lying exactly on a wall", "[stability]") {
  const NoiseScheme noise = GENERATE(NoiseScheme::cytosim, NoiseScheme::compensated);  // the compensated noise too
  CAPTURE(std::string(name_of(noise)));
  Scene<2, Bending, Confinement<Box<2>>, Brownian> scene({.medium = {}, .seed = 5}, Bending{},
                                                          Confinement<Box<2>>(Box<2>(1.0), 200.0), Brownian{});
  FiberParameters rod{.length = 0.1, .segmentation = 0.3, .rigidity = 0.075, .radius = 0.0125};
  REQUIRE(rod.segments() == 1);
  place_fibers(scene.objects(), 20, rod, Box<2>(1.0), 5);
  scene.objects().add_fiber(FiberParameters{}, Vec2(-0.25, 0.5), Vec2::UnitX());  // on the +y face
  ImplicitEuler integrator({.dt = 0.004, .noise = noise});
  run_and_check(scene, integrator, 200);
}

TEST_CASE("a solve that cannot converge raises acto::error naming the step", "[stability]") {
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = 6}, Bending{},
                                                          Confinement<Box<3>>(Box<3>(0.6), 1e6), Brownian{});
  place_fibers(scene.objects(), 10, FiberParameters{}, Box<3>(0.6), 6);
  scene.objects().add_fiber(FiberParameters{}, Vec3(0.2, 0.2, 0), Vec3(1, 1, 0));
  // An unreachable tolerance within an iteration limit: an error, not a hang or a silent step.
  ImplicitEuler integrator(
      {.dt = 0.016, .tolerance = 1e-300, .max_iterations = 5, .preconditioner = Preconditioner::none, .solver = Solver::bicgstab});
  CHECK_THROWS_WITH(integrator.step(scene), Contains("step 0") && Contains("did not converge") && Contains("5 iterations") && Contains("largest at fiber"));
}

namespace {
// A deliberately broken effect: its force is NaN on the third fiber.
struct PoisonForce {
  static constexpr std::string_view name = "PoisonForce";
  template <int Dim>
  void add_force(const Objects<Dim>& objects, Coordinates& f) const {
    f[static_cast<Eigen::Index>(Dim * objects.fiber(2).first_point())] += std::numeric_limits<double>::quiet_NaN();
  }
};
}  // namespace

TEST_CASE("a non-finite force is reported with the step, the effect and the object", "[stability]") {
  Scene<3, Bending, PoisonForce> scene({.medium = {}, .seed = 7}, Bending{}, PoisonForce{});
  for (int f = 0; f < 4; ++f) scene.objects().add_fiber(FiberParameters{}, Vec3(0, f, 0), Vec3::UnitX());
  ImplicitEuler integrator({.dt = 0.004});
  CHECK_THROWS_WITH(integrator.step(scene), Contains("step 0") && Contains("PoisonForce") && Contains("fiber 2"));
}

TEST_CASE("a non-finite position set by the user is reported before it spreads", "[stability]") {
  Scene<3, Bending> scene({.medium = {}, .seed = 8}, Bending{});
  scene.objects().add_fiber(FiberParameters{}, Vec3::Zero(), Vec3::UnitX());
  scene.objects().add_fiber(FiberParameters{}, Vec3::UnitY(), Vec3::UnitX());
  ImplicitEuler integrator({.dt = 0.004});
  integrator.step(scene);
  scene.objects().positions()[3 * 8 + 1] = std::numeric_limits<double>::infinity();
  CHECK_THROWS_WITH(integrator.step(scene), Contains("step 1") && Contains("non-finite position") && Contains("fiber 1 (point 2)"));
}

TEST_CASE("all_finite: NaN and either infinity anywhere are found, huge finite values are not", "[stability]") {
  constexpr double inf = std::numeric_limits<double>::infinity(), big = std::numeric_limits<double>::max();
  Eigen::VectorXd x = Eigen::VectorXd::Constant(37, big);  // an odd size: the vectorised sum's tail too
  x[5] = -big;
  CHECK(all_finite(x));
  CHECK(all_finite(Eigen::VectorXd()));
  for (const double bad : {inf, -inf, std::numeric_limits<double>::quiet_NaN()})
    for (const Eigen::Index at : {Eigen::Index{0}, Eigen::Index{17}, Eigen::Index{36}}) {
      Eigen::VectorXd y = x;
      y[at] = bad;
      CHECK_FALSE(all_finite(y));
    }
}

}  // namespace stability_fiber_stability
