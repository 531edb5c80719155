// The step's pieces as the integrator composes them: StepAssembly's system solved by hand takes
// ImplicitEuler's step bit for bit; the paths' cost model and schedule; the default solver.
#include <catch2/catch.hpp>

#include <array>
#include <cstring>
#include <vector>

#include <acto/integrate/path_selection.hpp>
#include <acto/integrate/step_assembly.hpp>
#include <acto/mechanics.hpp>

namespace unit_step_assembly {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using Catch::Matchers::Contains;
using ML = Multilinkers<4>;
using Network = Scene<3, Bending, Confinement<Box<3>>, Brownian, ML>;

namespace {
// Fibers joined by multilinkers bound to one or two of them: links in the stiffness, solids.
Network network() {
  const Box<3> box(0.8);
  Network scene({.medium = {}, .seed = 8}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
                ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}));
  auto& o = scene.objects();
  place_fibers(o, 20, FiberParameters{}, box, 8);
  auto& ml = scene.effect<ML>();
  for (std::size_t m = 0; m < 6; ++m) {
    ml.add(o, o.fiber(m).position(0.2) + Vec3(0, 0.004, 0));
    ml.attach(o, m, 0, m, 0.2, 1.0);
    if (m % 2 == 0) ml.attach(o, m, 1, m + 1, 0.25, 1.0);
  }
  return scene;
}
bool same_bits(const Coordinates& a, const Coordinates& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0;
}
}  // namespace

TEST_CASE("StepAssembly's system, solved by hand, takes ImplicitEuler's step bit for bit", "[unit][solver]") {
  const IntegratorParameters p{.dt = 0.004, .tolerance = 0.01, .solver = Solver::bicgstab};
  Network a = network(), b = network();
  ImplicitEuler first(p), second(p);
  for (int i = 0; i < 5; ++i) {
    first.step(a);
    second.step(b);
  }
  REQUIRE(same_bits(a.objects().positions(), b.objects().positions()));

  StepAssembly assembly;
  assembly.assemble(b, p);
  const double c = p.theta * p.dt;
  Eigen::VectorXd dx;
  const KrylovResult solve = bicgstab([&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { assembly.apply(b, c, v, out); },
                                      IdentityPreconditioner{}, assembly.rhs(), dx, assembly.threshold(), p.max_iterations);
  const StepReport report = first.step(a);
  REQUIRE(solve.converged);
  CHECK(report.iterations == solve.iterations);
  CHECK(report.threshold == assembly.threshold());
  CHECK(assembly.threshold() == p.tolerance * b.objects().min_brownian_displacement(p.dt));
  b.objects().positions() += dx;
  b.objects().restore_constraints(b.step_count());
  CHECK(same_bits(a.objects().positions(), b.objects().positions()));

  // The operator is v − c μP K v, its parts applied one by one.
  Eigen::VectorXd v = Eigen::VectorXd::LinSpaced(dx.size(), -1.0, 1.0), kv, mkv, out;
  StepAssembly::stiffness(b, v, kv);
  mkv.resize(v.size());
  b.objects().apply_mobility(kv, mkv);
  assembly.apply(b, c, v, out);
  CHECK((out - (v - c * mkv)).lpNorm<Eigen::Infinity>() <= 1e-12 * mkv.lpNorm<Eigen::Infinity>() * c + 1e-15);
  CHECK(kv.lpNorm<Eigen::Infinity>() > 0);
}

TEST_CASE("StepAssembly without noise: the threshold is a fraction of the right-hand side, floored", "[unit][solver]") {
  Scene<3, Bending> scene({.medium = {}, .seed = 1}, Bending{});
  scene.objects().add_fiber(FiberParameters{}, Vec3(0, 0, 0), Vec3(1, 0, 0));
  auto& x = scene.objects().positions();
  x[4] += 0.02;  // bend it at its second point
  scene.objects().restore_constraints(0);
  IntegratorParameters p{.dt = 0.004, .tolerance = 0.05};
  StepAssembly assembly;
  assembly.assemble(scene, p);
  // rhs = τ μP f, f the bending force.
  Eigen::VectorXd mf(x.size());
  scene.objects().apply_mobility(assembly.force(), mf);
  CHECK(assembly.force().lpNorm<Eigen::Infinity>() > 0);
  CHECK((assembly.rhs() - p.dt * mf).lpNorm<Eigen::Infinity>() == 0);
  CHECK(assembly.threshold() == p.tolerance * assembly.rhs().lpNorm<Eigen::Infinity>());
  p.deterministic_floor = 1.0;  // above it: the floor
  assembly.assemble(scene, p);
  CHECK(assembly.threshold() == 1.0);
}

TEST_CASE("PathCostModel prices a step per path in plain iterations", "[unit][solver]") {
  const PathCostModel m{};
  const int iterations = 20;
  const double fill = 0.5;
  CHECK(m.step_cost(PathTrials::every_body, iterations, fill) == iterations);
  CHECK(m.step_cost(PathTrials::body_blocks, iterations, fill) == Approx(11 + 1.05 * 20));
  const double eliminated = 6 + 3 * 0.5 + (0.8 + 0.08 * 0.5) * 20;  // 24.3
  CHECK(m.step_cost(PathTrials::eliminated, iterations, fill) == Approx(eliminated));
  CHECK(m.step_cost(PathTrials::coarse, iterations, fill) == Approx(eliminated + 1.2 + 0.04 * 20));
  CHECK(m.step_cost(PathTrials::coarse, iterations, fill, true) == Approx(11 + 1.05 * 20 + 1.2 + 0.04 * 20));
  CHECK_NOTHROW(m.validate());
  CHECK_THROWS_WITH((PathCostModel{.trial_steps = 0}.validate()), Contains("cost_model.trial_steps = 0"));
}

TEST_CASE("PathSelection: trials open each period, the dear ones every full_trial_every, then the cheapest", "[unit][solver]") {
  const IntegratorParameters p{.cost_model = {.trial_period = 10, .trial_steps = 2, .full_trial_every = 2}};
  const PathSelection selection(p);
  REQUIRE(selection.automatic());
  PathTrials trials;
  std::vector<PathTrials::Path> taken;
  // Iterations by path: eliminated 30, every body 20, body blocks 10, coarse 40; the body blocks
  // cost 11 + 1.05 × 10 = 21.5 against every body's 20: every body wins.
  const int iterations[4] = {30, 20, 10, 40};
  for (std::uint64_t step = 0; step < 20; ++step) {
    const PathTrials::Path path = selection.path(trials, step);
    taken.push_back(path);
    CHECK(selection.in_trial(step) == (step % 10 < 8));
    if (selection.in_trial(step)) selection.record(trials, step, path, true, iterations[path], false, 0.0);
  }
  using P = PathTrials::Path;
  const P e = PathTrials::eliminated, w = PathTrials::every_body, k = PathTrials::body_blocks, c = PathTrials::coarse;
  // Period 0 (full): every path twice, then the verdict. Period 1: every body is the choice and
  // tried; the body blocks are not (their steps take the choice, uncounted).
  CHECK(taken == std::vector<P>{e, e, w, w, k, k, c, c, w, w, e, e, w, w, w, w, c, c, w, w});
  CHECK(trials.choice == PathTrials::every_body);
  CHECK(trials.steps == std::array<std::uint32_t, 4>{2, 2, 0, 2});
  // A forced path, no trials.
  const PathSelection forced(IntegratorParameters{.eliminate_solids = Elimination::coarse});
  CHECK_FALSE(forced.automatic());
  CHECK(forced.path(trials, 3) == PathTrials::coarse);
  CHECK_FALSE(forced.in_trial(0));
  CHECK(PathSelection(IntegratorParameters{.preconditioner = Preconditioner::block}).path(trials, 0) == PathTrials::body_blocks);
}

TEST_CASE("conjugate gradients are the default solver, and say what the other preconditioners need", "[unit][solver]") {
  CHECK(IntegratorParameters{}.solver == Solver::conjugate_gradient);
  CHECK(IntegratorParameters{}.eliminate_solids == Elimination::automatic);
  CHECK_THROWS_WITH(ImplicitEuler({.preconditioner = Preconditioner::schur}), Contains("solver = Solver::bicgstab"));
  CHECK_NOTHROW(ImplicitEuler({.preconditioner = Preconditioner::schur, .solver = Solver::bicgstab}));
  Network scene = network();
  ImplicitEuler integrator;
  int iterations = 0;
  for (int i = 0; i < 10; ++i) {
    const StepReport r = integrator.step(scene);
    CHECK_FALSE(r.fell_back);
    CHECK(r.residual <= r.threshold);
    iterations += r.iterations;
  }
  CHECK(iterations > 0);
}

}  // namespace unit_step_assembly
