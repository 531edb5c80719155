// The conjugate-gradient solve of the implicit step: the kernel against a dense solve (with a
// singular mobility, as fibers' projections make it), its breakdown on an indefinite operator,
// the solids' Gram solve, and the mobility preimage M⁺v it starts from.
#include <catch2/catch.hpp>

#include <random>
#include <string_view>

#include <Eigen/Dense>

#include <acto/integrate/conjugate_gradient.hpp>
#include <acto/mechanics.hpp>

namespace unit_conjugate_gradient {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
Eigen::MatrixXd random_matrix(Eigen::Index rows, Eigen::Index cols, std::mt19937& generator) {
  std::normal_distribution<double> gaussian;
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index i = 0; i < m.size(); ++i) m.data()[i] = gaussian(generator);
  return m;
}

// A dense implicit step (I − cMK)x = b: M symmetric PSD of rank 10 in 14 dimensions (singular, as
// the fibers' projections make it), K symmetric negative definite, b in the range of M.
struct DenseStep {
  static constexpr Eigen::Index n = 14, rank = 10;
  static constexpr double c = 0.05;
  Eigen::MatrixXd basis, mobility, stiffness, pseudo_inverse, op;
  Eigen::VectorXd b, exact;
  explicit DenseStep(std::mt19937& generator)
      : basis(random_matrix(n, rank, generator)), mobility(basis * basis.transpose() / n) {
    const Eigen::MatrixXd a = random_matrix(n, n, generator);
    stiffness = -(a * a.transpose());
    b = mobility * random_matrix(n, 1, generator);
    pseudo_inverse = mobility.completeOrthogonalDecomposition().pseudoInverse();
    op = Eigen::MatrixXd::Identity(n, n) - c * mobility * stiffness;
    exact = op.partialPivLu().solve(b);
  }
  auto apply_k() const {
    return [this](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = stiffness * v; };
  }
  auto apply_m() const {
    return [this](const Eigen::VectorXd& f, Eigen::VectorXd& out) { out = mobility * f; };
  }
};
}  // namespace

TEST_CASE("conjugate gradients solve (I − cMK)x = b with a singular M, and flag an indefinite operator", "[unit][solver]") {
  std::mt19937 generator(11);
  const DenseStep system(generator);
  const Eigen::Index rank = DenseStep::rank;
  const double c = DenseStep::c;
  const Eigen::VectorXd preimage = system.pseudo_inverse * system.b;
  const auto apply_k = system.apply_k();
  const auto apply_m = system.apply_m();
  Eigen::VectorXd x;
  const double threshold = 1e-11 * system.b.lpNorm<Eigen::Infinity>();
  const KrylovResult result = conjugate_gradient(apply_k, apply_m, c, system.b, preimage, x, threshold, 100);
  CHECK_FALSE(result.breakdown);
  REQUIRE(result.converged);
  CAPTURE(result.iterations);
  CHECK(result.iterations <= rank + 4);  // exact in ≤ rank steps, plus roundoff
  CHECK((system.b - system.op * x).lpNorm<Eigen::Infinity>() <= 2 * threshold);  // the reported residual is the true one
  CHECK((x - system.exact).lpNorm<Eigen::Infinity>() < 1e-8 * system.exact.lpNorm<Eigen::Infinity>());
  // Any preimage does: one shifted by a null vector of M gives the same iterates.
  const Eigen::VectorXd null = system.basis.transpose().fullPivLu().kernel().col(0);
  Eigen::VectorXd shifted;
  conjugate_gradient(apply_k, apply_m, c, system.b, Eigen::VectorXd(preimage + null), shifted, threshold, 100);
  CHECK((shifted - x).lpNorm<Eigen::Infinity>() < 1e-10 * x.lpNorm<Eigen::Infinity>());

  // A Jacobian with positive curvature (an unstable force) makes M⁺ − cK indefinite.
  auto unstable = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = -1000 * system.stiffness * v; };
  const KrylovResult failed = conjugate_gradient(unstable, apply_m, c, system.b, preimage, x, threshold, 100);
  CHECK(failed.breakdown);
  CHECK_FALSE(failed.converged);
}

TEST_CASE("a workspace kept between solves gives every solve's own answer, bit for bit, whatever came before", "[unit][solver]") {
  std::mt19937 generator(23);
  const DenseStep a(generator), b(generator);
  const double c = DenseStep::c;
  const Eigen::VectorXd preimage_a = a.pseudo_inverse * a.b, preimage_b = b.pseudo_inverse * b.b;
  const double threshold = 1e-11 * a.b.lpNorm<Eigen::Infinity>();
  Eigen::VectorXd fresh_a, fresh_b;
  const KrylovResult alone = conjugate_gradient(a.apply_k(), a.apply_m(), c, a.b, preimage_a, fresh_a, threshold, 100);
  conjugate_gradient(b.apply_k(), b.apply_m(), c, b.b, preimage_b, fresh_b, threshold, 100);
  REQUIRE(alone.converged);
  // A small system between (the vectors resized), and a solve that breaks down (left half done).
  const Eigen::VectorXd small_b = Eigen::VectorXd::LinSpaced(5, 1.0, 2.0);
  auto identity = [](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = v; };
  auto softening = [](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = -v; };  // K = −I
  auto unstable = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = -1000 * a.stiffness * v; };
  ConjugateGradientWorkspace work;
  Eigen::VectorXd x, small_x;
  for (int round = 0; round < 2; ++round) {
    const KrylovResult again = conjugate_gradient(work, a.apply_k(), a.apply_m(), c, a.b, preimage_a, x, threshold, 100);
    CHECK(again.iterations == alone.iterations);
    CHECK(x == fresh_a);
    conjugate_gradient(work, b.apply_k(), b.apply_m(), c, b.b, preimage_b, x, threshold, 100);
    CHECK(x == fresh_b);
    REQUIRE(conjugate_gradient(work, softening, identity, c, small_b, small_b, small_x, 1e-14, 10).converged);
    CHECK((small_x - small_b / (1 + c)).lpNorm<Eigen::Infinity>() < 1e-14);  // (I + cI) x = b
    CHECK(conjugate_gradient(work, unstable, a.apply_m(), c, a.b, preimage_a, x, threshold, 100).breakdown);
  }
  // BiCGStab likewise.
  auto op_a = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = a.op * v; };
  Eigen::VectorXd bicg_fresh, bicg_x;
  const KrylovResult bicg_alone = bicgstab(op_a, IdentityPreconditioner{}, a.b, bicg_fresh, threshold, 100);
  REQUIRE(bicg_alone.converged);
  BiCGStabWorkspace bicg_work;
  for (int round = 0; round < 2; ++round) {
    auto scaled = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { out = (1 + c) * v; };
    REQUIRE(bicgstab(bicg_work, scaled, IdentityPreconditioner{}, small_b, small_x, 1e-14, 10).converged);
    CHECK((small_x - small_b / (1 + c)).lpNorm<Eigen::Infinity>() < 1e-14);
    CHECK(bicgstab(bicg_work, op_a, IdentityPreconditioner{}, a.b, bicg_x, threshold, 100).iterations == bicg_alone.iterations);
    CHECK(bicg_x == bicg_fresh);
  }
}

TEST_CASE("a block preconditioner exact to rounding: CG stops at rᵀBr's floor instead of stepping along rounding noise", "[unit][solver]") {
  // B inverts the system exactly on the range of M (as the fibers' KKT blocks do on the motions
  // their constraints allow), plus rounding ε‖z‖ normal to it; the preimage has a part in M's
  // null space (as forces have along the constraints). One iteration solves the system; its
  // rᵀBr is then rounding, and the next direction is noise: without the guard 5 of the first 10
  // systems and 4 of the second 10 end 7·10⁹–5·10¹¹ × the threshold off, unconverged, and the
  // caller would fall back; the floor alone mends the first 5, the others need the check after
  // a drop of rᵀBr.
  for (const double null_part : {0.0, 100.0}) {
    for (unsigned seed = 1; seed <= 10; ++seed) {
      CAPTURE(null_part, seed);
      std::mt19937 generator(seed);
      const DenseStep system(generator);
      const Eigen::Index n = DenseStep::n, rank = DenseStep::rank;
      const double c = DenseStep::c;
      const Eigen::MatrixXd range = system.basis.householderQr().householderQ() * Eigen::MatrixXd::Identity(n, rank);
      const Eigen::MatrixXd null = Eigen::MatrixXd(system.basis.transpose().fullPivLu().kernel()).householderQr().householderQ() *
                                   Eigen::MatrixXd::Identity(n, n - rank);
      const Eigen::MatrixXd symmetric = system.pseudo_inverse - c * system.stiffness;
      const Eigen::MatrixXd block = range * (range.transpose() * symmetric * range).inverse() * range.transpose();
      const Eigen::VectorXd preimage =
          system.pseudo_inverse * system.b + null_part * system.b.norm() * (null * random_matrix(n - rank, 1, generator));
      auto precondition = [&](const Eigen::VectorXd& r, Eigen::VectorXd& z, Eigen::VectorXd& u) {
        z = block * r;
        z += 1e-16 * z.norm() * (null * random_matrix(n - rank, 1, generator));
        u = system.pseudo_inverse * z;
      };
      // The null-space part's rounding (100 ε ‖b‖) bounds what its residual can reach.
      const double threshold = (null_part > 0 ? 1e-9 : 1e-12) * system.b.lpNorm<Eigen::Infinity>();
      Eigen::VectorXd x;
      const KrylovResult result =
          conjugate_gradient(system.apply_k(), system.apply_m(), c, system.b, preimage, x, threshold, 100, precondition);
      CHECK_FALSE(result.breakdown);
      CHECK(result.converged);
      CHECK(result.iterations == 1);
      CHECK((system.b - system.op * x).lpNorm<Eigen::Infinity>() <= 2 * threshold);
      CHECK((x - system.exact).lpNorm<Eigen::Infinity>() < 1e-9 * system.exact.lpNorm<Eigen::Infinity>());
    }
  }
}

TEST_CASE("a solid's Gram solve agrees with the pseudo-inverse, collinear and single-point solids too", "[unit][solver]") {
  Objects<3> objects;
  objects.add_solid({Vec3(0.1, 0, 0), Vec3(0.106, 0.001, 0), Vec3(0.1, 0.007, 0.002), Vec3(0.1, 0.001, 0.006)}, {0.006, 0.001, 0, 0});
  objects.add_solid({Vec3(0, 0, 0), Vec3(0.003, 0.004, 0), Vec3(-0.006, -0.008, 0)}, {0.006, 0, 0});  // collinear
  objects.add_solid({Vec3(0.2, 0.1, 0)}, {0.01});                                                    // one point
  objects.prepare();
  std::mt19937 generator(5);
  for (std::size_t s = 0; s < objects.num_solids(); ++s) {
    CAPTURE(s);
    Eigen::Matrix<double, 6, 6> gram = Eigen::Matrix<double, 6, 6>::Zero();
    const std::size_t points = objects.solid(s).num_points();
    for (std::size_t i = 0; i < points; ++i) gram += objects.solid_jacobian(s, i).transpose() * objects.solid_jacobian(s, i);
    const Eigen::VectorXd f = random_matrix(static_cast<Eigen::Index>(3 * points), 1, generator);
    const auto load = objects.solid_load(s, f.data());  // Jᵀf: no part along a motionless rotation
    const Eigen::Matrix<double, 6, 1> expected = gram.completeOrthogonalDecomposition().pseudoInverse() * load;
    const Objects<3>::GramSolver solver(objects.solid_arms(s));
    const Eigen::Matrix<double, 6, 1> y = solver.solve(load);
    CHECK((gram * y - load).norm() < 1e-10 * load.norm());
    // matrix() is what solve() inverts: JᵀJ, plus the motionless rotations' projector if any.
    const Eigen::Matrix<double, 6, 6> counted = solver.matrix();
    CHECK((counted * y - load).norm() < 1e-10 * load.norm());
    if (s == 0) CHECK((counted - gram).norm() < 1e-12 * gram.norm());
    else CHECK((counted - gram).norm() > 1e-6 * gram.norm());  // the regulariser is there
    // The motion J y of the points is the pseudo-inverse's (y itself may differ by a motionless rotation).
    Eigen::VectorXd motion(3 * points), expected_motion(3 * points);
    objects.solid_motion(s, y, motion.data());
    objects.solid_motion(s, expected, expected_motion.data());
    CHECK((motion - expected_motion).norm() < 1e-10 * expected_motion.norm());
  }
}

TEST_CASE("the mobility preimage: μP(M⁺v) = v on fibers and on solids, in 3D and 2D", "[unit][solver]") {
  auto check = [](auto& objects) {
    objects.prepare();
    std::mt19937 generator(8);
    const Eigen::VectorXd f = random_matrix(objects.positions().size(), 1, generator);
    Eigen::VectorXd v(f.size()), preimage, again(f.size());
    objects.apply_mobility(f, v);
    objects.apply_mobility_preimage(v, preimage);
    objects.apply_mobility(preimage, again);
    CHECK((again - v).lpNorm<Eigen::Infinity>() < 1e-10 * v.lpNorm<Eigen::Infinity>());
    // And it is M⁺v itself, the least-norm preimage: against the pseudo-inverse of the dense M.
    const Eigen::Index n = f.size();
    Eigen::MatrixXd dense(n, n);
    Eigen::VectorXd unit = Eigen::VectorXd::Zero(n), column(n);
    for (Eigen::Index i = 0; i < n; ++i) {
      unit[i] = 1;
      objects.apply_mobility(unit, column);
      dense.col(i) = column;
      unit[i] = 0;
    }
    Eigen::CompleteOrthogonalDecomposition<Eigen::MatrixXd> decomposition(dense);
    decomposition.setThreshold(1e-10);
    const Eigen::VectorXd expected = decomposition.pseudoInverse() * v;
    CHECK((preimage - expected).lpNorm<Eigen::Infinity>() < 1e-8 * expected.lpNorm<Eigen::Infinity>());
  };
  Objects<3> three;
  three.add_fiber(FiberParameters{}, Vec3(-0.25, 0, 0), Vec3(1, 0.3, 0.1));
  three.add_solid({Vec3(0.05, 0.03, 0), Vec3(0.056, 0.03, 0), Vec3(0.05, 0.036, 0), Vec3(0.05, 0.03, 0.006)}, {0.006, 0, 0, 0});
  three.add_solid({Vec3(0, 0, 0), Vec3(0.006, 0, 0), Vec3(-0.006, 0, 0)}, {0.006, 0, 0});  // a V = 2 multilinker
  check(three);
  Objects<2> two;
  two.add_fiber(FiberParameters{}, Vec2(-0.25, 0), Vec2(1, 0.3));
  two.add_solid({Vec2(0.05, 0.03), Vec2(0.056, 0.03), Vec2(0.05, 0.036)}, {0.006, 0, 0});
  two.add_solid({Vec2(0.1, 0.1)}, {0.006});
  check(two);
}

namespace {
// Stiffness without an energy behind it, to make CG give up: +k (unstable, indefinite M⁺ − cK),
// or a swirl k (v_y, −v_x) per point (not symmetric).
struct OddStiffness {
  static constexpr std::string_view name = "odd stiffness";
  double k = 0;
  bool swirl = false;
  template <int Dim>
  void add_stiffness(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const {
    if (!swirl) {
      out += k * v;
      return;
    }
    for (Eigen::Index i = 0; i + 1 < v.size(); i += Dim) {
      out[i] += k * v[i + 1];
      out[i + 1] -= k * v[i];
    }
  }
};
}  // namespace

TEST_CASE("a Jacobian CG cannot take makes the step fall back to BiCGStab, to the same solution", "[unit][solver]") {
  auto one_step = [](Solver solver, OddStiffness odd) {
    Scene<3, Bending, Brownian, OddStiffness> scene({.medium = {}, .seed = 6}, Bending{}, Brownian{}, odd);
    place_fibers(scene.objects(), 8, FiberParameters{}, Box<3>(0.8), 6);
    ImplicitEuler integrator({.dt = 0.004, .tolerance = 1e-6, .max_iterations = 300, .solver = solver});
    const StepReport report = integrator.step(scene);
    CHECK(report.residual <= report.threshold);
    return std::pair{scene.objects().positions(), report};
  };
  for (const OddStiffness odd : {OddStiffness{.k = 100}, OddStiffness{.k = 20, .swirl = true}}) {
    CAPTURE(odd.k, odd.swirl);
    const auto [reference, plain] = one_step(Solver::bicgstab, odd);
    const auto [x, report] = one_step(Solver::conjugate_gradient, odd);
    CHECK_FALSE(plain.fell_back);
    if (!odd.swirl) CHECK(report.fell_back);  // unstable: pᵀÃp < 0 shows at once
    CHECK((reference - x).lpNorm<Eigen::Infinity>() < 20 * report.threshold);
  }
  // An energy's Hessian (the default effects): CG keeps the step.
  CHECK_FALSE(one_step(Solver::conjugate_gradient, OddStiffness{}).second.fell_back);
}

}  // namespace unit_conjugate_gradient
