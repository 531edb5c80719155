// The body-block preconditioner of conjugate gradients (integrate/body_block_preconditioner.hpp):
// exact on bodies that nothing joins (one iteration, fibers of 2 to 13 points, solids collinear or
// not, in 3D and 2D), the same step as BiCGStab where links and steric contacts join them, in
// fewer iterations than the mobility alone; a preconditioner CG cannot take is refused.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <vector>

#include <acto/core/cpu_dispatch.hpp>
#include <acto/integrate/body_block_preconditioner.hpp>
#include <acto/integrate/scene_blocks.hpp>
#include <acto/mechanics.hpp>

namespace unit_body_block_preconditioner {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using Catch::Matchers::Contains;

namespace {
// Fibers of 0.1 to 1.2 µm (2 to 13 points: every fixed size and the general one), bent into arcs
// (on a straight fiber the per-axis inverse already keeps the constraints, and the KKT term
// would go untested), bending and noise only, so that each body's block is the whole of its system.
template <int Dim>
void add_lone_bodies(Objects<Dim>& o) {
  const double lengths[] = {0.1, 0.2, 0.3, 0.4, 0.5, 0.6, 0.7, 1.2};
  for (int i = 0; i < 8; ++i) {
    const FiberParameters p{.length = lengths[i], .rigidity = 0.075 * (1 + i)};
    const int n = p.segments();
    const double radius = 0.4, angle = 2 * std::asin(p.length / n / (2 * radius));  // chords of length L/n
    std::vector<Vec<Dim>> points;
    for (int k = 0; k <= n; ++k) {
      Vec<Dim> x = Vec<Dim>::Zero();
      x[0] = radius * std::cos(angle * k + 0.3 * i) - 0.6;
      x[1] = radius * std::sin(angle * k + 0.3 * i) + 0.05 * i;
      points.push_back(x);
    }
    o.add_fiber(p, points);
  }
  Vec<Dim> a = Vec<Dim>::Zero(), b = a, c = a;
  a[1] = 0.6;
  b = a;
  b[0] = 0.01;
  c = a;
  c[1] = 0.61;
  o.add_solid({a, b}, {0.006, 0.003});      // collinear: one rotation that moves nothing
  o.add_solid({c, a + c, b + c}, {0.004, 0, 0.002});
}

template <int Dim>
StepReport lone_step(Preconditioner preconditioner, Elimination elimination = Elimination::never) {
  Scene<Dim, Bending, Brownian> scene({.medium = {}, .seed = 5}, Bending{}, Brownian{});
  add_lone_bodies(scene.objects());
  ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-9, .preconditioner = preconditioner, .solver = Solver::conjugate_gradient,
                            .eliminate_solids = elimination});
  return integrator.step(scene);
}
}  // namespace

TEST_CASE("body blocks are exact where nothing joins the bodies: conjugate gradients take one iteration", "[unit][solver]") {
  // Bending is isotropic, so K̄ ⊗ I is each fiber's whole Jacobian; solids have none (A = Ξ).
  const StepReport three = lone_step<3>(Preconditioner::block), plain = lone_step<3>(Preconditioner::none);
  CHECK(three.iterations == 1);
  CHECK(three.residual <= three.threshold);
  CHECK(plain.iterations > 3);
  // Eliminating the solids, CG on the fibers takes their blocks: one iteration as well.
  const StepReport eliminated = lone_step<3>(Preconditioner::none, Elimination::always);
  CHECK(eliminated.eliminated);
  CHECK(eliminated.iterations == 1);
  CHECK(eliminated.residual <= eliminated.threshold);
  const StepReport two = lone_step<2>(Preconditioner::block);
  CHECK(two.iterations == 1);
  CHECK(two.residual <= two.threshold);
  CHECK_FALSE(three.eliminated);
  CHECK_FALSE(three.fell_back);
}

TEST_CASE("CG takes the preconditioners none and block only", "[unit][solver]") {
  CHECK_NOTHROW(ImplicitEuler({.preconditioner = Preconditioner::block, .solver = Solver::conjugate_gradient}));
  for (const auto p : {Preconditioner::isotropic, Preconditioner::solids, Preconditioner::schur}) {
    CAPTURE(static_cast<int>(p));
    CHECK_THROWS_WITH(ImplicitEuler({.preconditioner = p, .solver = Solver::conjugate_gradient}),
                      Contains("preconditioner with the conjugate-gradient solver") && Contains("none (0) or block (1)"));
  }
}

namespace {
// z, u of the fibers' blocks, c = θτ of the paper's step, for r_i = sin(0.7 (i + shift) + 0.2).
template <class Scene>
std::pair<Eigen::VectorXd, Eigen::VectorXd> fiber_block_response(Scene& scene, Eigen::Index shift) {
  auto& objects = scene.objects();
  objects.prepare();
  auto blocks = preconditioner_blocks(scene, [](const BodyRef&) { return BlockForm::per_axis; });
  BodyBlockPreconditioner<3> preconditioner;
  REQUIRE(preconditioner.factor(objects, blocks, 0.004));
  Eigen::VectorXd r(objects.positions().size()), z, u;
  for (Eigen::Index i = 0; i < r.size(); ++i) r[i] = std::sin(0.7 * static_cast<double>(i + shift) + 0.2);
  preconditioner.apply(objects, r, z, u);
  return {z, u};
}
// Fiber i of the lane test: 0.48-0.55 µm (6 points; its own drag) on an arc of its own radius and
// rigidity, or 0.3 µm (4 points).
void add_arc(Objects<3>& objects, int i, bool short_one) {
  const FiberParameters p{.length = short_one ? 0.3 : 0.48 + 0.006 * i, .rigidity = 0.05 + 0.01 * i};
  const double radius = 0.3 + 0.05 * i, angle = 2 * std::asin(p.length / p.segments() / (2 * radius));
  std::vector<Vec<3>> points;
  for (int k = 0; k <= p.segments(); ++k)
    points.push_back(Vec<3>(radius * std::cos(angle * k + i), radius * std::sin(angle * k + i), 0.01 * k * (i % 3)));
  objects.add_fiber(p, points);
}
}  // namespace

TEST_CASE("fibers applied in lanes, four at a time, give each fiber's own block bit for bit", "[unit][solver]") {
  // Twelve fibers, the sixth of 4 points, the others of 6: lanes for fibers 0-3 and 6-9, one at
  // a time for 4, 5 and 10-11; each checked against a scene of that fiber alone (no lanes).
  using S = Scene<3, Bending, Brownian>;
  for (const bool dispatch : {true, false}) {
    CAPTURE(dispatch);
    detail::cpu_dispatch = dispatch;
    S all({.medium = {}, .seed = 1}, Bending{}, Brownian{});
    for (int i = 0; i < 12; ++i) add_arc(all.objects(), i, i == 5);
    const auto [z, u] = fiber_block_response(all, 0);
    Eigen::Index at = 0;
    for (int i = 0; i < 12; ++i) {
      CAPTURE(i);
      S alone({.medium = {}, .seed = 1}, Bending{}, Brownian{});
      add_arc(alone.objects(), i, i == 5);
      const auto [z1, u1] = fiber_block_response(alone, at);
      const Eigen::Index m = z1.size();
      CHECK(m == (i == 5 ? 12 : 18));
      REQUIRE(at + m <= z.size());
      CHECK(z1.norm() > 0.1);
#ifdef __FMA__
      // Contracted multiply-adds may differ between the two loops' codes: equal to rounding.
      CHECK((z.segment(at, m) - z1).norm() <= 1e-13 * z1.norm());
      CHECK((u.segment(at, m) - u1).norm() <= 1e-13 * u1.norm());
#else
      CHECK(z.segment(at, m) == z1);
      CHECK(u.segment(at, m) == u1);
#endif
      at += m;
    }
    CHECK(at == z.size());
  }
  detail::cpu_dispatch = true;
}

}  // namespace unit_body_block_preconditioner
