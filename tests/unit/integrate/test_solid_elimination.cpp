// Conjugate gradients with the solids eliminated (integrate/solid_elimination.hpp): the same step
// as BiCGStab's, steric clusters of spheres included (a pair, a chain, a packed lattice whose
// cycles make the factor fill in), in fewer iterations than CG over every body; an effect that does not say what its stiffness couples keeps the solids in the
// iteration, and the answer stays right; spheres off their solids' centres, one or two a solid;
// the multilinkers' springs taken in rigid coordinates give the product through the solids'
// points to rounding.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdlib>
#include <string_view>
#include <tuple>
#include <vector>

#include <acto/mechanics.hpp>

namespace unit_solid_elimination {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
using ML = Multilinkers<4>;
using StericScene = Scene<3, Bending, Confinement<Box<3>>, Brownian, ML, Steric>;

// Twenty fibers; multilinkers bound to two or three of them, and spheres overlapping in a pair
// and in a chain of three (contact at 12 nm, 500 pN/µm: cτk/ξ ≈ 35), some of them bound too.
template <class AnyStericScene>
void populate(AnyStericScene& scene) {
  auto& o = scene.objects();
  place_fibers(o, 20, FiberParameters{}, Box<3>(0.8), 9);
  auto& ml = scene.template effect<ML>();
  for (std::size_t m = 0; m < 6; ++m) {
    ml.add(o, o.fiber(m).position(0.2) + Vec3(0, 0.004, 0));
    ml.attach(o, m, 0, m, 0.2, 1.0);
    ml.attach(o, m, 1, m, 0.21, 1.0);
    if (m % 2 == 0) ml.attach(o, m, 2, m + 1, 0.25, 1.0);
  }
  const Vec3 pair = o.fiber(10).position(0.1) + Vec3(0, 0.005, 0);
  ml.add(o, pair);
  ml.add(o, pair + Vec3(0.009, 0, 0));
  ml.attach(o, 6, 0, 10, 0.1, 1.0);
  const Vec3 chain(-0.2, 0.3, 0.1);
  for (int i = 0; i < 3; ++i) ml.add(o, chain + Vec3(0.01 * i, 0.002 * i, 0));
}

struct Outcome {
  Coordinates x;
  StepReport report;
};
Outcome one_step(Solver solver, Elimination eliminate, StericParameters steric = {}) {
  StericScene scene({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{},
                    ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}), Steric(steric));
  populate(scene);
  ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .solver = solver, .eliminate_solids = eliminate});
  const StepReport report = integrator.step(scene);
  CHECK(report.residual <= report.threshold);
  CHECK_FALSE(report.fell_back);
  CHECK(scene.objects().max_shape_error() < 1e-9);
  return {scene.objects().positions(), report};
}

// A spring between the centres of solids 0 and 1 that, like a user's effect, does not report
// its terms between solids (no add_solid_couplings).
struct CentreSpring {
  static constexpr std::string_view name = "CentreSpring";
  double k = 300;
  std::size_t a = 0, b = 0;  // points
  void add_force(const Objects<3>& o, Coordinates& f) const {
    const Vec3 d = Vec3(o.point(b)) - Vec3(o.point(a));
    f.segment<3>(3 * static_cast<Eigen::Index>(a)) += k * d;
    f.segment<3>(3 * static_cast<Eigen::Index>(b)) -= k * d;
  }
  void add_stiffness(const Objects<3>&, const Coordinates& v, Coordinates& out) const {
    const Vec3 d = v.segment<3>(3 * static_cast<Eigen::Index>(b)) - v.segment<3>(3 * static_cast<Eigen::Index>(a));
    out.segment<3>(3 * static_cast<Eigen::Index>(a)) += k * d;
    out.segment<3>(3 * static_cast<Eigen::Index>(b)) -= k * d;
  }
  void add_preconditioner(const Objects<3>&, BlockStiffness<3>& blocks) const {
    blocks.add_isotropic(a, a, -k);
    blocks.add_isotropic(b, b, -k);
  }
};
}  // namespace

TEST_CASE("eliminating the solids solves the same step, steric clusters of spheres included", "[unit][solver]") {
  {
    // The scene has contacts between spheres: the clusters are not a formality.
    StericScene scene({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{},
                      ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}), Steric{});
    populate(scene);
    scene.objects().prepare();
    scene.effect<Steric>().prepare(scene.objects(), scene.context(0.004, 0));
    REQUIRE(scene.effect<Steric>().contacts<3>().size() == 3);
  }
  const auto reference = one_step(Solver::bicgstab, Elimination::never);
  const auto whole = one_step(Solver::conjugate_gradient, Elimination::never);
  const auto eliminated = one_step(Solver::conjugate_gradient, Elimination::always);
  const double threshold = reference.report.threshold;
  INFO("iterations: BiCGStab " << reference.report.iterations << " (two products each), CG " << whole.report.iterations
                               << ", CG with the solids eliminated " << eliminated.report.iterations);
  // Within the residual bound of the exact step (a well-conditioned system); a Schur complement
  // without the spheres' contacts would miss it by ~10⁻³ µm.
  CHECK((reference.x - eliminated.x).lpNorm<Eigen::Infinity>() < 20 * threshold);
  CHECK((whole.x - eliminated.x).lpNorm<Eigen::Infinity>() < 20 * threshold);
  CHECK((whole.x - eliminated.x).lpNorm<Eigen::Infinity>() > 0);  // another path: not trivial
  // The stiff spheres are out of the iteration.
  CHECK(eliminated.report.iterations < whole.report.iterations);
}

TEST_CASE("eliminating the solids with steric fibers: contacts between fibers and spheres couple them back", "[unit][solver]") {
  // Steric's product onto the fibers is then the whole product (not the spheres' nothing).
  const StericParameters steric{.fibers = true};
  const auto reference = one_step(Solver::bicgstab, Elimination::never, steric);
  const auto eliminated = one_step(Solver::conjugate_gradient, Elimination::always, steric);
  CHECK(eliminated.report.eliminated);
  CHECK((reference.x - eliminated.x).lpNorm<Eigen::Infinity>() < 20 * reference.report.threshold);
}

namespace {
// An effect that may join solids to fibers (it does not say otherwise) and adds nothing: with it
// the eliminated product carries the multilinkers' springs through the solids' points.
struct SilentCoupling {
  static constexpr std::string_view name = "SilentCoupling";
  void add_stiffness(const Objects<3>&, const Coordinates&, Coordinates&) const {}
  void add_preconditioner(const Objects<3>&, BlockStiffness<3>&) const {}
  void add_solid_couplings(const Objects<3>&, SolidCouplings<3>&) const {}
};
}  // namespace

TEST_CASE("the multilinkers' springs in rigid coordinates give the product through the solids' points, to rounding", "[unit][solver]") {
  const IntegratorParameters parameters{.dt = 0.004, .tolerance = 1e-6, .solver = Solver::conjugate_gradient,
                                             .eliminate_solids = Elimination::always};
  const ML multilinkers({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}});
  StericScene rigid({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{}, multilinkers,
                    Steric{});
  Scene<3, Bending, Confinement<Box<3>>, Brownian, ML, Steric, SilentCoupling> points(
      {.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{}, multilinkers, Steric{},
      SilentCoupling{});
  populate(rigid);
  populate(points);
  for (int step = 0; step < 3; ++step) {
    const StepReport a = ImplicitEuler(parameters).step(rigid), b = ImplicitEuler(parameters).step(points);
    CHECK(a.eliminated);
    CHECK(b.eliminated);
    // The same iterations, or one more where the last residual sits at the threshold to rounding.
    CHECK(std::abs(a.iterations - b.iterations) <= 1);
    // The rigid path spreads each spring's pull once, k (x_b − J w), where the points' path adds
    // k x_b and −k J w apart: the same step but for rounding (positions ~1 µm, threshold ~10⁻⁸).
    const double apart = (rigid.objects().positions() - points.objects().positions()).lpNorm<Eigen::Infinity>();
    CHECK(apart < 1e-13);
    CHECK(apart < 1e-5 * a.threshold);
  }
}

TEST_CASE("block-preconditioned CG solves the same step as BiCGStab, in fewer iterations than the mobility alone", "[unit][solver]") {
  // At a tolerance of 10⁻⁴ (the paper's is 0.05); at 10⁻⁶ the blocks' recurrence drifts near
  // rounding, which the true residual's check sends to BiCGStab (below).
  auto step = [](Solver solver, Preconditioner preconditioner, double tolerance = 1e-4, Elimination eliminate = Elimination::always) {
    StericScene scene({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{},
                      ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}), Steric{});
    populate(scene);
    ImplicitEuler integrator({.dt = 0.004, .tolerance = tolerance, .preconditioner = preconditioner, .solver = solver,
                              .eliminate_solids = eliminate});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    CHECK(scene.objects().max_shape_error() < 1e-9);
    return std::pair{scene.objects().positions(), report};
  };
  const auto [reference, bicgstab] = step(Solver::bicgstab, Preconditioner::none);
  const auto [eliminated, eliminated_report] = step(Solver::conjugate_gradient, Preconditioner::none);
  const auto [blocks, block_report] = step(Solver::conjugate_gradient, Preconditioner::block);
  const auto [plain, plain_report] = step(Solver::conjugate_gradient, Preconditioner::none, 1e-4, Elimination::never);
  CHECK(eliminated_report.eliminated);
  CHECK_FALSE(block_report.eliminated);  // the blocks take the solids' stiffness instead
  CHECK((blocks - reference).lpNorm<Eigen::Infinity>() < 20 * bicgstab.threshold);
  // Here (strong hands, few fibers) eliminating the solids does better still: 27 against 38.
  CAPTURE(block_report.iterations, eliminated_report.iterations, plain_report.iterations);
  CHECK(block_report.iterations < plain_report.iterations);
  CHECK_FALSE(block_report.fell_back);
  // Asked for 10⁻⁶, the step is still right: BiCGStab takes it over if the blocks cannot.
  const auto [strict_reference, strict_bicgstab] = step(Solver::bicgstab, Preconditioner::none, 1e-6);
  const auto [strict, strict_report] = step(Solver::conjugate_gradient, Preconditioner::block, 1e-6);
  CHECK((strict - strict_reference).lpNorm<Eigen::Infinity>() < 20 * strict_bicgstab.threshold);
}

TEST_CASE("a packed cluster of 27 spheres, whose contacts close cycles, is eliminated exactly", "[unit][solver]") {
  // A 3×3×3 lattice at 10 nm (contact at 12 nm; the diagonals, 14 nm, are not in contact): 54
  // contacts whose cycles make the factor fill in, as in the condensed multilinkers of the paper
  // scene; two corners bound to fibers, so that the cluster is coupled to the iteration.
  auto step = [](Solver solver, Elimination mode) {
    StericScene scene({.medium = {}, .seed = 4}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{},
                      ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}), Steric{});
    auto& o = scene.objects();
    place_fibers(o, 12, FiberParameters{}, Box<3>(0.8), 4);
    auto& ml = scene.effect<ML>();
    const Vec3 corner = o.fiber(0).position(0.1) + Vec3(0, 0.004, 0);
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) ml.add(o, corner + 0.010 * Vec3(i, j, k));
    ml.attach(o, 0, 0, 0, 0.1, 1.0);
    ml.attach(o, 26, 0, 1, 0.3, 1.0);
    o.prepare();
    scene.effect<Steric>().prepare(o, scene.context(0.004, 0));
    REQUIRE(scene.effect<Steric>().contacts<3>().size() == 54);
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .solver = solver, .eliminate_solids = mode});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    CHECK_FALSE(report.fell_back);
    CHECK(o.max_shape_error() < 1e-9);
    return std::pair{Coordinates(o.positions()), report};
  };
  const auto [reference, report] = step(Solver::bicgstab, Elimination::never);
  const auto [whole, whole_report] = step(Solver::conjugate_gradient, Elimination::never);
  const auto [eliminated, eliminated_report] = step(Solver::conjugate_gradient, Elimination::always);
  INFO("iterations: CG " << whole_report.iterations << ", eliminated " << eliminated_report.iterations);
  CHECK((reference - eliminated).lpNorm<Eigen::Infinity>() < 20 * report.threshold);
  CHECK((whole - eliminated).lpNorm<Eigen::Infinity>() < 20 * report.threshold);
  CHECK(eliminated_report.iterations < whole_report.iterations);
}

TEST_CASE("solids whose spheres sit off their centres, one or two a solid, are eliminated exactly", "[unit][solver]") {
  // A chain of four L-shaped solids touching at their corners' spheres, each with a smaller
  // sphere on one arm that touches nothing, so that the drag-weighted centre is off the contact
  // point: the factor by contact points, the rotations in its reduction. Then the second solid's
  // arm sphere grows and touches a fifth solid's: whole rigid blocks (solid_elimination.hpp).
  auto step = [](Solver solver, Elimination mode, bool two_spheres) {
    Scene<3, Bending, Confinement<Box<3>>, Brownian, Steric> scene({.medium = {}, .seed = 6}, Bending{},
                                                                   Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{}, Steric{});
    auto& o = scene.objects();
    place_fibers(o, 8, FiberParameters{}, Box<3>(0.8), 6);
    for (int i = 0; i < 4; ++i) {
      const Vec3 corner(0.3 + 0.010 * i, -0.2, 0.1);
      o.add_solid({corner, corner + Vec3(0, 0, 0.02), corner + Vec3(0, 0.02, 0)}, {0.006, two_spheres && i == 1 ? 0.006 : 0.003, 0});
    }
    if (two_spheres) {
      const Vec3 corner(0.31, -0.19, 0.12);  // 10 nm from the second solid's arm sphere
      o.add_solid({corner, corner + Vec3(0.02, 0, 0), corner + Vec3(0, 0.02, 0)}, {0.006, 0, 0});
    }
    o.prepare();
    scene.effect<Steric>().prepare(o, scene.context(0.004, 0));
    REQUIRE(scene.effect<Steric>().contacts<3>().size() == (two_spheres ? 4u : 3u));
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .solver = solver, .eliminate_solids = mode});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    CHECK_FALSE(report.fell_back);
    CHECK(report.eliminated == (mode == Elimination::always));
    CHECK(o.max_shape_error() < 1e-9);
    return std::pair{Coordinates(o.positions()), report.threshold};
  };
  for (const bool two_spheres : {false, true}) {
    INFO((two_spheres ? "a solid touching at two spheres" : "each solid touching at one sphere"));
    const auto [reference, threshold] = step(Solver::bicgstab, Elimination::never, two_spheres);
    const auto eliminated = step(Solver::conjugate_gradient, Elimination::always, two_spheres).first;
    // (With the arms left out of the reduction its factor is not positive definite here and the
    // step is not eliminated: the check on report.eliminated above catches it.)
    CHECK((reference - eliminated).lpNorm<Eigen::Infinity>() < 20 * threshold);
  }
}

TEST_CASE("a stiffness between solids that is not reported keeps them in the iteration, and right", "[unit][solver]") {
  auto step = [](Solver solver) {
    Scene<3, Bending, Brownian, CentreSpring> scene({.medium = {}, .seed = 5}, Bending{}, Brownian{}, CentreSpring{});
    auto& o = scene.objects();
    place_fibers(o, 6, FiberParameters{}, Box<3>(0.8), 5);
    o.add_solid({Vec3(0, 0, 0), Vec3(0.006, 0, 0), Vec3(0, 0.006, 0)}, {0.006, 0, 0});
    o.add_solid({Vec3(0.03, 0, 0), Vec3(0.036, 0, 0), Vec3(0.03, 0, 0.006)}, {0.006, 0, 0});
    scene.effect<CentreSpring>().a = o.solid(0).first_point();
    scene.effect<CentreSpring>().b = o.solid(1).first_point();
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .solver = solver});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    return std::pair{o.positions(), report.threshold};
  };
  const auto [reference, threshold] = step(Solver::bicgstab);
  const auto cg = step(Solver::conjugate_gradient).first;
  // Eliminated with their blocks alone, the two solids would not feel the spring (cτk/ξ ≈ 21).
  CHECK((reference - cg).lpNorm<Eigen::Infinity>() < 20 * threshold);
}

TEST_CASE("automatic paths: trials of the four open each period, their weighed iterations decide the rest", "[unit][solver]") {
  // Periods of 12 steps: 2 eliminated, 2 over every body, 2 with the body blocks, 2 eliminated
  // with the fibers' coarse space, then the verdict for 4 steps; 16 steps reach the next period's trials.
  using Path = PathTrials::Path;
  auto path_of = [](const StepReport& r) {
    return r.coarse ? PathTrials::coarse : r.eliminated ? PathTrials::eliminated : r.body_blocks ? PathTrials::body_blocks : PathTrials::every_body;
  };
  // The coarse path is priced out (coarse_step_cost) unless a case says otherwise.
  auto run = [](double elimination_ratio, double block_ratio, Elimination mode = Elimination::automatic, double fill_ratio = 0,
                double step_cost = 0, double fill_step_cost = 0, double coarse_step_cost = 1e6) {
    StericScene scene({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{},
                      ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}), Steric{});
    populate(scene);
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-4, .solver = Solver::conjugate_gradient, .eliminate_solids = mode,
                              .cost_model = {.trial_period = 12, .trial_steps = 2, .elimination_cost_ratio = elimination_ratio,
                                             .elimination_fill_ratio = fill_ratio, .block_cost_ratio = block_ratio,
                                             .elimination_step_cost = step_cost, .block_step_cost = step_cost,
                                             .elimination_fill_step_cost = fill_step_cost, .coarse_step_cost = coarse_step_cost,
                                             .coarse_cost_ratio = 0}});
    std::vector<StepReport> reports;
    std::vector<Coordinates> states;
    for (int i = 0; i < 16; ++i) {
      reports.push_back(integrator.step(scene));
      CHECK_FALSE(reports.back().fell_back);
      states.push_back(scene.objects().positions());
    }
    return std::pair{reports, states};
  };
  const auto [eliminated, eliminated_states] = run(1.6, 2.0, Elimination::always);
  for (const auto& r : eliminated) CHECK(r.eliminated);
  // Iterations here: eliminated 27, blocks 38, every body 45; each weighting picks another path.
  std::vector<Path> verdicts;
  for (const auto& [elimination_ratio, block_ratio] : {std::pair{1.0, 10.0}, std::pair{10.0, 10.0}, std::pair{10.0, 1.0}}) {
    CAPTURE(elimination_ratio, block_ratio);
    const auto [reports, states] = run(elimination_ratio, block_ratio);
    const double ratio[3] = {elimination_ratio, 1.0, block_ratio};
    double cost[3];
    for (int path = 0; path < 3; ++path) cost[path] = ratio[path] * 0.5 * (reports[2 * path].iterations + reports[2 * path + 1].iterations);
    const auto verdict = static_cast<Path>(std::min_element(cost, cost + 3) - cost);
    for (int i = 8; i < 12; ++i) CHECK(path_of(reports[i]) == verdict);
    // The second period is not a full one (full_trial_every = 4): every body and the body
    // blocks are tried there only as the choice; the steps of a trial not held take the choice.
    for (int i = 0; i < 16; ++i) {
      CAPTURE(i);
      const int phase = i % 12;
      if (phase >= 8) continue;
      const auto scheduled = static_cast<Path>(phase / 2);
      const bool held = i < 12 || scheduled == PathTrials::eliminated || scheduled == PathTrials::coarse || scheduled == verdict;
      CHECK(path_of(reports[i]) == (held ? scheduled : verdict));
    }
    verdicts.push_back(verdict);
    // The first two steps are the eliminated path's, bit for bit.
    CHECK(states[0] == eliminated_states[0]);
    CHECK(states[1] == eliminated_states[1]);
  }
  CHECK(verdicts == std::vector<Path>{PathTrials::eliminated, PathTrials::every_body, PathTrials::body_blocks});
  // The eliminated iterations also weigh by the factor's fill: these spheres touch, so a large
  // enough price per fill block turns the first verdict away from elimination.
  {
    const auto [reports, states] = run(1.0, 10.0, Elimination::automatic, 1e6);
    for (int i = 8; i < 12; ++i) CHECK(path_of(reports[i]) == PathTrials::every_body);
  }
  // And so does the eliminated step's own cost per block of fill (the factor's work).
  {
    const auto [reports, states] = run(1.0, 10.0, Elimination::automatic, 0, 0, 1e6);
    for (int i = 8; i < 12; ++i) CHECK(path_of(reports[i]) == PathTrials::every_body);
  }
  // A cost per step on the eliminated and blocked paths: with equal iteration costs the fewest
  // iterations win (the eliminated path), until a step's own cost outweighs the iterations it
  // saves over every body (45 − 27 here; the trials' iterations do not depend on the costs).
  {
    const auto [reports, states] = run(1.0, 1.0);
    const double saved = 0.5 * (reports[2].iterations + reports[3].iterations - reports[0].iterations - reports[1].iterations);
    REQUIRE(saved > 4);
    for (int i = 8; i < 12; ++i) CHECK(path_of(reports[i]) == PathTrials::eliminated);
    const auto [cheap, cheap_states] = run(1.0, 1.0, Elimination::automatic, 0, saved - 2);
    for (int i = 8; i < 12; ++i) CHECK(path_of(cheap[i]) == PathTrials::eliminated);
    const auto [dear, dear_states] = run(1.0, 1.0, Elimination::automatic, 0, saved + 2);
    for (int i = 8; i < 12; ++i) CHECK(path_of(dear[i]) == PathTrials::every_body);
  }
  // Even at no extra cost the coarse path loses where it saves no iterations: here the fibers are
  // joined through the multilinkers' spheres alone, which its matrix holds still (14 iterations
  // against 13). Where it pays: test_fiber_translations.cpp.
  {
    const auto [reports, states] = run(1.0, 10.0, Elimination::automatic, 0, 0, 0, 0);
    CHECK(reports[6].coarse);
    CHECK(reports[7].coarse);
    REQUIRE(reports[6].iterations + reports[7].iterations >= reports[0].iterations + reports[1].iterations);
    for (int i = 8; i < 12; ++i) CHECK(path_of(reports[i]) == PathTrials::eliminated);
  }
  using Catch::Matchers::Contains;
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.trial_period = 7, .trial_steps = 2}}),
                    Contains("cost_model.trial_period = 7") && Contains(">= 4 × trial_steps"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.full_trial_every = 0}}), Contains("cost_model.full_trial_every") && Contains(">= 1"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.elimination_cost_ratio = 0}}), Contains("cost_model.elimination_cost_ratio"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.block_cost_ratio = -1}}), Contains("cost_model.block_cost_ratio"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.elimination_fill_ratio = -1}}), Contains("cost_model.elimination_fill_ratio"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.elimination_step_cost = -1}}), Contains("cost_model.elimination_step_cost"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.block_step_cost = -2}}), Contains("cost_model.block_step_cost = -2"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.elimination_fill_step_cost = -1}}),
                    Contains("cost_model.elimination_fill_step_cost"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.coarse_step_cost = -1}}), Contains("cost_model.coarse_step_cost"));
  CHECK_THROWS_WITH(ImplicitEuler({.cost_model = {.coarse_cost_ratio = -1}}), Contains("cost_model.coarse_cost_ratio"));
}

TEST_CASE("solids without fibers: the eliminated system is empty and the solids' step exact", "[unit][solver]") {
  // Two spheres overlapping against a wall: steric and confinement, nothing left to iterate on.
  auto step = [](Elimination mode) {
    Scene<3, Confinement<Box<3>>, Brownian, Steric> scene({.medium = {}, .seed = 3}, Confinement<Box<3>>(Box<3>(0.2), 500.0),
                                                          Brownian{}, Steric{});
    auto& o = scene.objects();
    o.add_solid({Vec3(0.098, 0, 0), Vec3(0.104, 0, 0)}, {0.006, 0});
    o.add_solid({Vec3(0.098, 0.01, 0), Vec3(0.098, 0.016, 0)}, {0.006, 0});
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .solver = Solver::conjugate_gradient, .eliminate_solids = mode});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    return std::pair{o.positions(), report};
  };
  const auto [never, plain] = step(Elimination::never);
  const auto [always, eliminated] = step(Elimination::always);
  CHECK(plain.iterations > 0);
  CHECK(eliminated.iterations == 0);  // no fiber: the solve is the clusters' factorisation
  CHECK((never - always).lpNorm<Eigen::Infinity>() < 20 * plain.threshold);
}

}  // namespace unit_solid_elimination
