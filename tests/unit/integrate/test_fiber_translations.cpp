// The fibers' translations as a coarse space of the eliminated CG (integrate/fiber_translations.hpp)
// and the incomplete factor that solves it (integrate/incomplete_ldlt.hpp): IC(0) exact where the
// pattern makes no fill, equal to A on A's pattern elsewhere; the coarse matrix E equal to the
// Galerkin product Wᵀ(M⁺ − cK)W of the fibers' translations; the coarse path's step the same as
// BiCGStab's in fewer iterations than the eliminated path's (than the body blocks', without
// solids); an effect that joins fibers without
// saying how keeps the step on the eliminated path.
#include <catch2/catch.hpp>

#include <cstdint>
#include <string_view>
#include <vector>

#include <Eigen/Dense>

#include <acto/integrate/incomplete_ldlt.hpp>
#include <acto/mechanics.hpp>

namespace unit_fiber_translations {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
// (LDLᵀ) as a dense matrix, from the factor's solves of the unit vectors (one column each).
Eigen::MatrixXd product_of(const IncompleteLDLT& f) {
  const auto n = static_cast<Eigen::Index>(f.size());
  Eigen::MatrixXd inverse(n, n);
  for (Eigen::Index j = 0; j < n; ++j) {
    Eigen::VectorXd e = Eigen::VectorXd::Unit(n, j), x(n);
    f.solve<1>(e.data(), x.data());
    inverse.col(j) = x;
  }
  return inverse.inverse();
}

using Crosslinkers = Couples<Hand<Binder>>;
using ML = Multilinkers<4>;

// Linearises the scene at its state, as a step's start does.
template <class S>
void prepare(S& scene) {
  scene.objects().prepare();
  scene.for_each_effect([&](auto& e, std::uint32_t channel) {
    if constexpr (has_prepare<std::decay_t<decltype(e)>, 3>) e.prepare(scene.objects(), scene.context(0.004, channel));
  });
}
}  // namespace

TEST_CASE("IncompleteLDLT: exact without fill, equal to A on its pattern with it, refuses an indefinite matrix", "[unit][solver]") {
  // A chain (each row one term left of the diagonal) makes no fill: IC(0) is the exact factor.
  const std::size_t n = 7;
  IncompleteLDLT chain;
  chain.reset(n);
  Eigen::MatrixXd a = Eigen::MatrixXd::Zero(n, n);
  for (std::size_t i = 0; i < n; ++i) {
    chain.add_diagonal(i, 3.0 + 0.1 * static_cast<double>(i));
    a(Eigen::Index(i), Eigen::Index(i)) = 3.0 + 0.1 * static_cast<double>(i);
  }
  for (std::size_t i = 1; i < n; ++i) {
    chain.add(i, i - 1, -0.5);  // in two halves: duplicates are summed
    chain.add(i - 1, i, -0.5);
    a(Eigen::Index(i), Eigen::Index(i - 1)) = a(Eigen::Index(i - 1), Eigen::Index(i)) = -1.0;
  }
  REQUIRE(chain.factor());
  CHECK(chain.lower_entries() == n - 1);
  Eigen::MatrixXd h = Eigen::MatrixXd::Random(3, n);  // three right-hand sides, node by node
  Eigen::MatrixXd x(3, n);
  chain.solve<3>(h.data(), x.data());
  const Eigen::MatrixXd exact = a.ldlt().solve(h.transpose()).transpose();
  CHECK((x - exact).cwiseAbs().maxCoeff() < 1e-13 * exact.cwiseAbs().maxCoeff());
  chain.solve<3>(h.data(), h.data());  // in place
  CHECK(h == x);

  // A cycle does fill in: off A's pattern LDLᵀ differs from A (the dropped fill), on it they agree.
  IncompleteLDLT cycle;
  cycle.reset(n);
  for (std::size_t i = 0; i < n; ++i) cycle.add_diagonal(i, 2.5);
  for (std::size_t i = 0; i < n; ++i) cycle.add(i, (i + 1) % n, -1.0);
  REQUIRE(cycle.factor());
  const Eigen::MatrixXd product = product_of(cycle);
  for (std::size_t i = 0; i < n; ++i) {
    const auto r = Eigen::Index(i);
    CHECK(product(r, r) == Approx(2.5).epsilon(1e-12));
    CHECK(product(r, Eigen::Index((i + 1) % n)) == Approx(-1.0).epsilon(1e-12));
  }
  CHECK(std::abs(product(Eigen::Index(n - 1), 1)) > 1e-3);  // the fill of eliminating node 0, dropped

  IncompleteLDLT indefinite;
  indefinite.reset(2);
  indefinite.add_diagonal(0, 1.0);
  indefinite.add_diagonal(1, 1.0);
  indefinite.add(0, 1, 2.0);
  CHECK_FALSE(indefinite.factor());
}

TEST_CASE("FiberTranslations: E is the Galerkin product of the fibers' translations", "[unit][solver]") {
  // Fibers in a chain of couples (fiber i to fiber i + 1: a pattern without fill, so that the
  // coarse solve is exact), bending, no confinement: Wᵀ(M⁺ − cK)W a is then exactly E a on each axis.
  const Box<3> box(2.0);
  Scene<3, Bending, Crosslinkers> scene({.medium = {}, .seed = 3}, Bending{}, Crosslinkers(9, box, {.stiffness = 250}));
  auto& o = scene.objects();
  place_fibers(o, 10, FiberParameters{}, Box<3>(0.8), 4);
  auto& couples = scene.effect<Crosslinkers>();
  for (std::size_t i = 0; i < 9; ++i) {
    couples.attach(o, i, 0, i, 0.05 + 0.03 * static_cast<double>(i), 1.0);
    couples.attach(o, i, 1, i + 1, 0.45 - 0.03 * static_cast<double>(i), 1.0);
  }
  prepare(scene);
  const double c = 0.004;
  auto blocks = preconditioner_blocks(scene, [](const BodyRef&) { return BlockForm::per_axis; });
  FiberCouplings<3> couplings;
  couplings.reset(o);
  couples.add_fiber_couplings(o, couplings);
  CHECK(couplings.terms().size() == 9);
  const auto first = [&](std::size_t body) { return 3 * o.bodies()[body].first_point; };
  FiberTranslations<3> translations;
  REQUIRE(translations.factor(o, blocks, couplings, c, first));
  CHECK(translations.size() == 10);
  // r = (M⁺ − cK) W a for translations a (a fiber's translation keeps its lengths: M⁺ is ξ/n on it).
  const Eigen::Index n = o.positions().size();
  Eigen::MatrixXd a = Eigen::MatrixXd::Random(3, 10);
  Coordinates wa = Coordinates::Zero(n), r(n), k = Coordinates::Zero(n);
  for (std::size_t f = 0; f < 10; ++f) {
    const auto fiber = o.fiber(f);
    for (int p = 0; p < fiber.num_points(); ++p) wa.segment<3>(3 * Eigen::Index(fiber.first_point() + std::size_t(p))) = a.col(Eigen::Index(f));
  }
  scene.for_each_effect([&](const auto& e, std::uint32_t) { e.add_stiffness(o, wa, k); });
  for (std::size_t f = 0; f < 10; ++f) {
    const auto fiber = o.fiber(f);
    const double m = fiber.drag() / fiber.num_points();
    for (int p = 0; p < 3 * fiber.num_points(); ++p) {
      const auto i = 3 * Eigen::Index(fiber.first_point()) + p;
      r[i] = m * wa[i] - c * k[i];
    }
  }
  Coordinates z = Coordinates::Zero(n), u = Coordinates::Zero(n);
  translations.add(r, z, u);
  CHECK((z - wa).lpNorm<Eigen::Infinity>() < 1e-11 * wa.lpNorm<Eigen::Infinity>());
  for (std::size_t f = 0; f < 10; ++f) {
    const auto fiber = o.fiber(f);
    const auto first_coordinate = 3 * Eigen::Index(fiber.first_point()), size = 3 * Eigen::Index(fiber.num_points());
    CHECK((u.segment(first_coordinate, size) - fiber.drag() / fiber.num_points() * z.segment(first_coordinate, size)).lpNorm<Eigen::Infinity>() <
          1e-12 * u.lpNorm<Eigen::Infinity>());
  }
}

namespace {
// The 40 couples of the first 20 fibers in a web: each fiber to the next two.
template <class S>
void attach_web(S& scene) {
  auto& couples = scene.template effect<Crosslinkers>();
  for (std::size_t i = 0; i < 40; ++i) {
    const std::size_t a = i % 20, b = (a + 1 + i / 20) % 20;
    couples.attach(scene.objects(), i, 0, a, 0.1 + 0.008 * static_cast<double>(i), 1.0);
    couples.attach(scene.objects(), i, 1, b, 0.45 - 0.009 * static_cast<double>(i), 1.0);
  }
}
using CoarseScene = Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, ML, Steric>;
// Twenty fibers joined by couples in a web (each to the next two), multilinkers bound to pairs of them.
CoarseScene coarse_scene() {
  const Box<3> box(0.8);
  CoarseScene scene({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(box, 500.0), Brownian{},
                    Crosslinkers(40, box, {.stiffness = 250}, paper_binder(), paper_binder()),
                    ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}), Steric{});
  auto& o = scene.objects();
  place_fibers(o, 20, FiberParameters{}, box, 9);
  attach_web(scene);
  auto& ml = scene.effect<ML>();
  for (std::size_t m = 0; m < 6; ++m) {
    ml.add(o, o.fiber(m).position(0.3) + Vec3(0, 0.004, 0));
    ml.attach(o, m, 0, m, 0.3, 1.0);
    ml.attach(o, m, 1, m + 7, 0.5, 1.0);
  }
  return scene;
}
// Joins fibers 0 and 1 by a spring between their first points, and, like a user's effect, does
// not say how its stiffness joins them (no add_fiber_couplings).
struct FiberSpring {
  static constexpr std::string_view name = "FiberSpring";
  static constexpr bool stiffness_couples_solids = false;
  double k = 100;
  std::size_t a = 0, b = 0;
  void add_force(const Objects<3>& o, Coordinates& f) const {
    const Vec3 d = Vec3(o.point(b)) - Vec3(o.point(a));
    f.segment<3>(3 * Eigen::Index(a)) += k * d;
    f.segment<3>(3 * Eigen::Index(b)) -= k * d;
  }
  void add_stiffness(const Objects<3>&, const Coordinates& v, Coordinates& out) const {
    const Vec3 d = v.segment<3>(3 * Eigen::Index(b)) - v.segment<3>(3 * Eigen::Index(a));
    out.segment<3>(3 * Eigen::Index(a)) += k * d;
    out.segment<3>(3 * Eigen::Index(b)) -= k * d;
  }
  void add_preconditioner(const Objects<3>&, BlockStiffness<3>& blocks) const {
    blocks.add_isotropic(a, a, -k);
    blocks.add_isotropic(b, b, -k);
  }
};
}  // namespace

TEST_CASE("the coarse path: BiCGStab's step in fewer iterations than the eliminated path's", "[unit][solver]") {
  auto step = [](Solver solver, Elimination elimination) {
    CoarseScene scene = coarse_scene();
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-4, .solver = solver, .eliminate_solids = elimination});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    CHECK_FALSE(report.fell_back);
    return std::pair{scene.objects().positions(), report};
  };
  const auto [reference, bicgstab] = step(Solver::bicgstab, Elimination::never);
  const auto [eliminated_x, eliminated] = step(Solver::conjugate_gradient, Elimination::always);
  const auto [coarse_x, coarse] = step(Solver::conjugate_gradient, Elimination::coarse);
  CHECK(eliminated.eliminated);
  CHECK_FALSE(eliminated.coarse);
  CHECK(coarse.eliminated);
  CHECK(coarse.coarse);
  CAPTURE(eliminated.iterations, coarse.iterations);
  CHECK(coarse.iterations < eliminated.iterations);
  // Both meet the threshold on the same system: their steps differ by a few thresholds at most.
  CHECK((coarse_x - reference).lpNorm<Eigen::Infinity>() < 4 * bicgstab.threshold);
  CHECK((coarse_x - eliminated_x).lpNorm<Eigen::Infinity>() < 4 * bicgstab.threshold);
}

TEST_CASE("without solids the coarse path completes the body blocks: BiCGStab's step in fewer iterations", "[unit][solver]") {
  using Network = Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers>;
  auto step = [](Solver solver, Elimination elimination, Preconditioner preconditioner = Preconditioner::none) {
    const Box<3> box(0.8);
    Network scene({.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(box, 500.0), Brownian{},
                  Crosslinkers(40, box, {.stiffness = 250}, paper_binder(), paper_binder()));
    auto& o = scene.objects();
    place_fibers(o, 20, FiberParameters{}, box, 9);
    attach_web(scene);
    ImplicitEuler integrator(
        {.dt = 0.004, .tolerance = 1e-4, .preconditioner = preconditioner, .solver = solver, .eliminate_solids = elimination});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    CHECK_FALSE(report.fell_back);
    return std::pair{scene.objects().positions(), report};
  };
  const auto [reference, bicgstab] = step(Solver::bicgstab, Elimination::never);
  const auto [blocks_x, blocks] = step(Solver::conjugate_gradient, Elimination::never, Preconditioner::block);
  const auto [coarse_x, coarse] = step(Solver::conjugate_gradient, Elimination::coarse);
  CHECK(blocks.body_blocks);
  CHECK_FALSE(blocks.coarse);
  CHECK(coarse.body_blocks);
  CHECK(coarse.coarse);
  CHECK_FALSE(coarse.eliminated);
  CAPTURE(blocks.iterations, coarse.iterations);
  CHECK(coarse.iterations < blocks.iterations);
  CHECK((coarse_x - reference).lpNorm<Eigen::Infinity>() < 4 * bicgstab.threshold);
}

TEST_CASE("automatic paths choose the coarse one where it saves more than it costs", "[unit][solver]") {
  // Periods of 12 steps open with 2 trial steps of each path (eliminated, every body, body
  // blocks, coarse); the coarse path's step cost decides between it and the eliminated one.
  auto run = [](double coarse_step_cost) {
    CoarseScene scene = coarse_scene();
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-4, .solver = Solver::conjugate_gradient,
                              .cost_model = {.trial_period = 12, .trial_steps = 2, .block_cost_ratio = 10,
                                             .coarse_step_cost = coarse_step_cost, .coarse_cost_ratio = 0}});
    std::vector<StepReport> reports;
    for (int i = 0; i < 12; ++i) reports.push_back(integrator.step(scene));
    return reports;
  };
  const auto free = run(0);
  CHECK(free[6].coarse);
  CHECK(free[7].coarse);
  const double eliminated = 0.5 * (free[0].iterations + free[1].iterations), coarse = 0.5 * (free[6].iterations + free[7].iterations);
  const double every_body = 0.5 * (free[2].iterations + free[3].iterations);
  CAPTURE(eliminated, coarse, every_body);
  REQUIRE(coarse + 2 < eliminated);
  REQUIRE(eliminated + 6 + 2 < every_body);  // the eliminated step's own cost, elimination_step_cost = 6
  for (int i = 8; i < 12; ++i) CHECK(free[i].coarse);
  // The eliminated path's iterations weigh elimination_cost_ratio = 0.8 on both paths.
  const auto dear = run(0.8 * (eliminated - coarse) + 1);
  for (int i = 8; i < 12; ++i) {
    CHECK(dear[i].eliminated);
    CHECK_FALSE(dear[i].coarse);
  }
}

TEST_CASE("an effect that joins fibers without add_fiber_couplings keeps the step on the eliminated path", "[unit][solver]") {
  const Box<3> box(0.8);
  Scene<3, Bending, Brownian, ML, FiberSpring> scene({.medium = {}, .seed = 9}, Bending{}, Brownian{},
                                                      ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}),
                                                      FiberSpring{});
  auto& o = scene.objects();
  place_fibers(o, 4, FiberParameters{}, box, 2);
  scene.effect<FiberSpring>().b = o.fiber(1).first_point();
  auto& ml = scene.effect<ML>();
  ml.add(o, o.fiber(2).position(0.3) + Vec3(0, 0.004, 0));
  ml.attach(o, 0, 0, 2, 0.3, 1.0);
  ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .solver = Solver::conjugate_gradient, .eliminate_solids = Elimination::coarse});
  const StepReport report = integrator.step(scene);
  CHECK(report.eliminated);
  CHECK_FALSE(report.coarse);
  CHECK(report.residual <= report.threshold);
}

}  // namespace unit_fiber_translations
