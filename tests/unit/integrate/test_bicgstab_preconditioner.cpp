// The block preconditioners: the small inverse they use, their blocks as reductions of the dense
// per-body block, and every mode (and the conjugate-gradient solver) solving the same step to
// the solver's tolerance.
#include <catch2/catch.hpp>

#include <limits>
#include <random>
#include <vector>

#include <acto/abp.hpp>
#include <acto/integrate/small_inverse.hpp>
#include <acto/mechanics.hpp>

namespace unit_preconditioners {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

TEST_CASE("invert_in_place matches Eigen's LU and rejects singular matrices", "[unit][solver]") {
  std::mt19937 generator(3);
  std::normal_distribution<double> gaussian;
  std::vector<int> pivots;
  for (int n = 1; n <= 12; ++n) {
    RowMajor a(n, n);
    for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = gaussian(generator);
    RowMajor inverse = a;
    REQUIRE(invert_in_place(inverse.data(), n, pivots));
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
    const double condition = svd.singularValues()(0) / svd.singularValues()(n - 1);
    CAPTURE(n, condition);
    // Backward-stable elimination: error ≈ condition × machine epsilon.
    CHECK((a * inverse - RowMajor::Identity(n, n)).norm() < 1e-13 * condition * n);
  }
  RowMajor swap(2, 2);
  swap << 0, 2, 4, 0;  // needs the pivoting: a zero first pivot
  REQUIRE(invert_in_place(swap.data(), 2, pivots));
  CHECK(swap(0, 1) == 0.25);
  CHECK(swap(1, 0) == 0.5);
  CHECK(swap(0, 0) == 0);
  RowMajor singular(3, 3);
  singular << 1, 2, 3, 2, 4, 6, 0, 1, 1;  // row 2 = 2 × row 1
  CHECK_FALSE(invert_in_place(singular.data(), 3, pivots));
  RowMajor not_finite(1, 1);
  not_finite << std::numeric_limits<double>::quiet_NaN();
  CHECK_FALSE(invert_in_place(not_finite.data(), 1, pivots));
}

TEST_CASE("invert_positive_definite_in_place inverts SPD matrices and rejects indefinite ones", "[unit][solver]") {
  std::mt19937 generator(5);
  std::normal_distribution<double> gaussian;
  for (int n = 1; n <= 12; ++n) {
    RowMajor g(n, n);
    for (Eigen::Index i = 0; i < g.size(); ++i) g.data()[i] = gaussian(generator);
    const RowMajor a = g * g.transpose() + 0.1 * RowMajor::Identity(n, n);
    RowMajor inverse = a, fixed = a;
    REQUIRE(invert_positive_definite_in_place(inverse.data(), n));
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(a);
    const double condition = svd.singularValues()(0) / svd.singularValues()(n - 1);
    CAPTURE(n, condition);
    CHECK((a * inverse - RowMajor::Identity(n, n)).norm() < 1e-13 * condition * n);
    if (n == 6) {
      REQUIRE(invert_positive_definite_in_place<6>(fixed.data()));
      CHECK(fixed == inverse);  // the fixed size runs the same arithmetic
    }
  }
  RowMajor indefinite(2, 2);
  indefinite << 1, 2, 2, 1;  // eigenvalues 3 and −1: the second pivot is 1 − 4 < 0
  CHECK_FALSE(invert_positive_definite_in_place(indefinite.data(), 2));
  RowMajor zero_pivot(2, 2);
  zero_pivot << 0, 1, 1, 0;
  CHECK_FALSE(invert_positive_definite_in_place(zero_pivot.data(), 2));
  RowMajor not_finite(1, 1);
  not_finite << std::numeric_limits<double>::infinity();
  CHECK_FALSE(invert_positive_definite_in_place(not_finite.data(), 1));
}

namespace {
// Two fibers and a 4-point solid, linked: fiber–fiber, fiber–anchor (rest length > 0, so the
// tangent is anisotropic), and a general symmetric term inside the solid.
struct Fixture {
  Objects<3> objects;
  std::vector<LinkSpring> links;
  std::vector<double> tangents;
  Eigen::Matrix3d inside;
  Fixture() {
    objects.add_fiber(FiberParameters{}, Vec3(-0.25, 0, 0), Vec3::UnitX());
    objects.add_fiber(FiberParameters{}, Vec3(-0.2, 0.02, 0.01), Vec3(1, 0.2, 0));
    objects.add_solid({Vec3(0.05, 0.03, 0), Vec3(0.056, 0.03, 0), Vec3(0.05, 0.036, 0), Vec3(0.05, 0.03, 0.006)},
                      {0.006, 0, 0, 0});
    objects.prepare();
    const std::size_t anchor = objects.solid(0).first_point() + 2;
    links = {{objects.fiber(0).interpolate(0.13), objects.fiber(1).interpolate(0.31), 250, 0.0},
             {objects.fiber(1).interpolate(0.27), Interpolation{anchor, 0}, 200, 0.004},
             {objects.fiber(0).interpolate(0.3), Interpolation{anchor + 1, 0}, 200, 0.0}};
    tangents.resize(9 * links.size());
    for (std::size_t i = 0; i < links.size(); ++i) links[i].tangent<3>(objects.positions(), tangents.data() + 9 * i);
    inside << -30, 4, 1, 4, -20, 2, 1, 2, -10;
  }
  void fill(BlockStiffness<3>& blocks) const {
    Bending{}.add_preconditioner(objects, blocks);
    for (std::size_t i = 0; i < links.size(); ++i) links[i].add_preconditioner<3>(tangents.data() + 9 * i, blocks);
    const std::size_t first = objects.solid(0).first_point();
    blocks.add(first + 1, first + 3, inside);
    blocks.add(first + 3, first + 1, inside.transpose());
    // Isotropic terms inside the solid (its rigid closed form), across two points (alone: its
    // transpose would hide which arm goes where) and on one.
    blocks.add_isotropic(first + 1, first + 2, -40);
    blocks.add_isotropic(first + 3, first + 3, -25);
  }
};
}  // namespace

TEST_CASE("per-axis and rigid blocks are the reductions of the dense block", "[unit][solver]") {
  using Form = BlockStiffness<3>::Form;
  const Fixture f;
  BlockStiffness<3> dense, reduced;
  dense.reset(f.objects);
  reduced.reset(f.objects, [](const BodyRef& b) { return b.kind == BodyRef::Kind::solid ? Form::rigid : Form::per_axis; });
  f.fill(dense);
  f.fill(reduced);
  for (std::size_t b = 0; b < f.objects.bodies().size(); ++b) {
    const auto& body = f.objects.bodies()[b];
    const Eigen::MatrixXd k = dense.block(b);
    Eigen::MatrixXd expected;
    if (body.kind == BodyRef::Kind::fiber) {
      // K̄ᵢⱼ = tr(K_ij)/3.
      const auto n = static_cast<Eigen::Index>(body.num_points);
      expected.setZero(n, n);
      for (Eigen::Index i = 0; i < n; ++i)
        for (Eigen::Index j = 0; j < n; ++j) expected(i, j) = k.block<3, 3>(3 * i, 3 * j).trace() / 3;
    } else {
      // JᵀK J with J stacked over the solid's points.
      Eigen::MatrixXd j(3 * body.num_points, 6);
      for (std::size_t i = 0; i < body.num_points; ++i) j.block<3, 6>(3 * static_cast<Eigen::Index>(i), 0) = f.objects.solid_jacobian(body.index, i);
      expected = j.transpose() * k * j;
      CHECK(expected.norm() > 100);  // the anchors' and the inside terms are there
    }
    CAPTURE(b);
    CHECK((Eigen::MatrixXd(reduced.block(b)) - expected).norm() < 1e-12 * (1 + expected.norm()));
  }
  // A fiber has no rigid form.
  BlockStiffness<3> wrong;
  CHECK_THROWS_AS(wrong.reset(f.objects, [](const BodyRef&) { return Form::rigid; }), acto::error);
}

TEST_CASE("every preconditioner solves the same step to the solver's tolerance", "[unit][solver]") {
  using ML = Multilinkers<4>;
  auto one_step = [](Preconditioner mode, Solver solver = Solver::bicgstab) {
    Scene<3, Bending, Confinement<Box<3>>, Brownian, ML> scene(
        {.medium = {}, .seed = 9}, Bending{}, Confinement<Box<3>>(Box<3>(0.8), 500.0), Brownian{},
        ML({}, {.binding_rate = 0, .binding_range = 0.006, .unbinding = {.rate = 0}}));
    auto& o = scene.objects();
    place_fibers(o, 20, FiberParameters{}, Box<3>(0.8), 9);
    o.add_fiber(FiberParameters{}, Vec3(0.3, 0, 0), Vec3::UnitX());  // half outside
    // Multilinkers held by two to four hands on two or three fibers: the stiff sphere modes.
    auto& ml = scene.effect<ML>();
    for (std::size_t m = 0; m < 6; ++m) {
      const auto fiber = o.fiber(m);
      ml.add(o, fiber.position(0.2) + Vec3(0, 0.004, 0));
      ml.attach(o, m, 0, m, 0.2, 1.0);
      ml.attach(o, m, 1, m, 0.21, 1.0);
      if (m % 2 == 0) ml.attach(o, m, 2, m + 1, 0.25, 1.0);
      if (m % 3 == 0) ml.attach(o, m, 3, m + 2, 0.3, 1.0);
    }
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .preconditioner = mode, .solver = solver});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    return std::tuple{scene.objects().positions(), report.threshold, report.iterations};
  };
  const auto [none, threshold, none_iterations] = one_step(Preconditioner::none);
  for (Preconditioner mode : {Preconditioner::block, Preconditioner::isotropic, Preconditioner::solids, Preconditioner::schur}) {
    const auto [x, t, iterations] = one_step(mode);
    CAPTURE(static_cast<int>(mode), iterations, none_iterations);
    // Each solution is within ~threshold of the exact one (residual bound, well-conditioned system).
    CHECK((none - x).lpNorm<Eigen::Infinity>() < 20 * threshold);
    CHECK((none - x).lpNorm<Eigen::Infinity>() > 0);  // the paths differ: the check is not trivial
  }
  // The sphere–fiber coupling lies across bodies: only schur's Gauss–Seidel pass sees it.
  const int schur = std::get<2>(one_step(Preconditioner::schur)), isotropic = std::get<2>(one_step(Preconditioner::isotropic));
  INFO("iterations: none " << none_iterations << ", isotropic " << isotropic << ", schur " << schur);
  CHECK(schur < isotropic);
  CHECK(schur < none_iterations);
  // Conjugate gradients: the same solution, at one operator product per iteration where
  // BiCGStab takes two (its symmetric form sees the stiff spheres as well).
  const auto [cg, cg_threshold, cg_iterations] = one_step(Preconditioner::none, Solver::conjugate_gradient);
  INFO("products: BiCGStab " << 2 * none_iterations << ", CG " << cg_iterations);
  CHECK((none - cg).lpNorm<Eigen::Infinity>() < 20 * threshold);
  CHECK((none - cg).lpNorm<Eigen::Infinity>() > 0);
  CHECK(cg_iterations < 2 * none_iterations);
  // CG takes no block preconditioner (they are not symmetric in its inner product).
  CHECK_THROWS_AS(ImplicitEuler({.preconditioner = Preconditioner::schur, .solver = Solver::conjugate_gradient}), acto::error);
}

TEST_CASE("in 2D too, every preconditioner solves the same step (solids in 3 rigid coordinates)", "[unit][solver]") {
  auto one_step = [](Preconditioner mode, Solver solver = Solver::bicgstab) {
    Scene<2, Bending, Confinement<Box<2>>, Brownian> scene({.medium = {}, .seed = 4}, Bending{},
                                                            Confinement<Box<2>>(Box<2>(0.8), 500.0), Brownian{});
    auto& o = scene.objects();
    place_fibers(o, 10, FiberParameters{}, Box<2>(0.8), 4);
    // Triangles straddling the wall: confinement on their drag-carrying corners gives each a
    // stiff block in (v, ω), and a collinear pair takes the pseudo-inverse path.
    for (int i = 0; i < 4; ++i) {
      const Vec2 c(0.38 + 0.01 * i, -0.3 + 0.2 * i);
      o.add_solid({c, c + Vec2(0.02, 0.005), c + Vec2(-0.004, 0.015)}, {0.01, 0.01, 0});
    }
    o.add_solid({Vec2(0.39, 0.35), Vec2(0.42, 0.35)}, {0.01, 0.01});
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .preconditioner = mode, .solver = solver});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    CHECK(o.max_shape_error() < 1e-9);
    return std::pair{o.positions(), report.threshold};
  };
  const auto [none, threshold] = one_step(Preconditioner::none);
  for (Preconditioner mode : {Preconditioner::block, Preconditioner::isotropic, Preconditioner::solids, Preconditioner::schur}) {
    CAPTURE(static_cast<int>(mode));
    const Coordinates x = one_step(mode).first;
    CHECK((none - x).lpNorm<Eigen::Infinity>() < 20 * threshold);
    CHECK((none - x).lpNorm<Eigen::Infinity>() > 0);
  }
  const Coordinates cg = one_step(Preconditioner::none, Solver::conjugate_gradient).first;
  CHECK((none - cg).lpNorm<Eigen::Infinity>() < 20 * threshold);
  CHECK((none - cg).lpNorm<Eigen::Infinity>() > 0);
}

}  // namespace unit_preconditioners
