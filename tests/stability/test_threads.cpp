// Threads inside a step (IntegratorParameters::threads, core/parallel.hpp, docs/threads.md): the
// trajectory is the same bit for bit for 1, 2 and 3 threads. Compared after a few hundred steps:
// the whole checkpoint (every point, every hand of every couple, single and multilinker: the
// links), on the paper scene large enough for several reduction chunks, and on the hard cases.
#include <catch2/catch.hpp>

#include <cmath>
#include <string>

#include <acto/abp.hpp>
#include <acto/io/checkpoint.hpp>
#include <acto/mechanics.hpp>
#include <acto/scenes/paper.hpp>

#include "stiff_scene.hpp"

namespace stability_threads {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
#ifdef ACTO_SANITIZED
constexpr int paper_steps = 100;  // the sanitizers' build runs ~20x slower
#else
constexpr int paper_steps = 300;
#endif
using Crosslinkers = Couples<Hand<Binder>>;
using Motors = Couples<Hand<Motor>>;

// The checkpoint after `steps` steps of the scene make() builds, on `threads` threads.
template <class Make>
std::string bytes_after(Make&& make, IntegratorParameters p, int threads, int steps) {
  auto scene = make();
  p.threads = threads;
  ImplicitEuler integrate(p);
  for (int s = 0; s < steps; ++s) integrate.step(scene);
  return checkpoint_bytes(scene, integrate);
}

template <class Make>
void check_thread_counts(Make&& make, const IntegratorParameters& p, int steps) {
  const AllowThreads allow(3);  // three threads even on a machine of two cores
  const std::string one = bytes_after(make, p, 1, steps);
  CHECK(bytes_after(make, p, 2, steps) == one);
  CHECK(bytes_after(make, p, 3, steps) == one);
}
}  // namespace

TEST_CASE("the paper scene at 250 filaments: 1, 2 and 3 threads give the same checkpoint", "[stability][threads]") {
  PaperParameters p;
  p.filaments = p.motors = p.crosslinkers = p.multilinkers = 250;
  p.box = 1.26;  // the paper's concentration
  p.seed = 7;
  const Solver solver = GENERATE(Solver::conjugate_gradient, Solver::bicgstab);
  CAPTURE(static_cast<int>(solver));
  IntegratorParameters integrator;
  integrator.solver = solver;
  // The fibers' coordinates alone (the eliminated path's vectors) span two chunks of every sum
  // (core/parallel.hpp reduction_chunk), all coordinates three.
  auto make = [&] { return make_paper_scene<6, Steric>(p); };
  REQUIRE(3 * 6 * p.filaments > reduction_chunk);
  check_thread_counts(make, integrator, paper_steps);
  // The links were exercised: the multilinkers and couples bound in those steps.
  ImplicitEuler integrate(integrator);
  auto scene = make();
  for (int s = 0; s < paper_steps; ++s) integrate.step(scene);
  CHECK(scene.effect<Multilinkers<6>>().counts().bound_hands > 0);
}

TEST_CASE("the paper scene with the compensated noise and held solids: 1, 2 and 3 threads give the same checkpoint",
          "[stability][threads]") {
  PaperParameters p;
  p.filaments = p.motors = p.crosslinkers = p.multilinkers = 250;
  p.box = 1.26;
  p.seed = 8;
  // The compensated noise adds every effect's random force and its mobility; the held motion
  // weighs each solid's points by the anchored links' stiffness: both must keep their bits.
  IntegratorParameters integrator;
  integrator.noise = NoiseScheme::compensated;
  integrator.solid_motion = SolidMotion::held;
  auto make = [&] { return make_paper_scene<6, Steric>(p); };
  check_thread_counts(make, integrator, paper_steps);
  // It is another trajectory than the default's: the settings were taken.
  IntegratorParameters cytosim;
  CHECK(bytes_after(make, integrator, 1, 20) != bytes_after(make, cytosim, 1, 20));
}

TEST_CASE("the stiff hard case at dt = 0.016 s: 1, 2 and 3 threads give the same checkpoint", "[stability][threads]") {
  auto make = [] { return stability_support::make_stiff_scene(); };
  IntegratorParameters integrator;
  integrator.dt = 0.016;
  check_thread_counts(make, integrator, 60);
}

TEST_CASE("1000 motors on one filament: 1, 2 and 3 threads give the same checkpoint", "[stability][threads]") {
  const Box<3> box(2.0);
  auto make = [&] {
    Scene<3, Bending, Confinement<Box<3>>, Brownian, Motors> scene(
        {.medium = {}, .seed = 3}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
        Motors(1000, box, {.stiffness = 250, .fast_diffusion = true, .min_loop = 0}, paper_motor(), paper_motor()));
    auto& objects = scene.objects();
    for (int f = 0; f < 40; ++f) objects.add_fiber(FiberParameters{}, Vec3(-0.25, 0.02 * f, 0), Vec3::UnitX());
    auto& motors = scene.effect<Motors>();
    for (std::size_t c = 0; c < 1000; ++c) {
      const double s = 0.5 * static_cast<double>(c) / 1000.0;
      motors.attach(objects, c, 0, 0, s, 5.0);
      motors.attach(objects, c, 1, 0, std::min(0.5, s + 0.01), 5.0);
    }
    return scene;
  };
  check_thread_counts(make, IntegratorParameters{}, 100);
}

TEST_CASE("filaments started outside the box and overlapping: 1, 2 and 3 threads give the same checkpoint",
          "[stability][threads]") {
  const Box<3> box(1.0);
  auto make = [&] {
    Scene<3, Bending, Confinement<Box<3>>, Brownian, Steric> scene({.medium = {}, .seed = 4}, Bending{}, Confinement<Box<3>>(box, 100.0),
                                                                   Brownian{}, Steric({.push_stiffness = 500, .spheres = false, .fibers = true}));
    for (int f = 0; f < 20; ++f) scene.objects().add_fiber(FiberParameters{}, Vec3(0.9, -0.25, 0), Vec3::UnitY());
    for (int f = 0; f < 10; ++f)
      scene.objects().add_fiber(FiberParameters{}, Vec3(0.3, 0.3, 0.3) + 0.01 * f * Vec3::UnitZ(), Vec3(1, std::cos(f), std::sin(f)));
    return scene;
  };
  check_thread_counts(make, IntegratorParameters{}, 250);
}

TEST_CASE("threads outside 1 to 1024 are refused, naming the parameter", "[stability][threads]") {
  IntegratorParameters p;
  p.threads = 0;
  CHECK_THROWS_WITH(p.validate(), Catch::Matchers::Contains("threads") && Catch::Matchers::Contains("[1, 1024]"));
  p.threads = 1025;
  CHECK_THROWS_WITH(p.validate(), Catch::Matchers::Contains("threads"));
}

}  // namespace stability_threads
