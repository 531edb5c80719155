// SolidContactFactor (integrate/solid_contact_factor.hpp): A_ss of solids joined at one point
// each, against a dense LDLᵀ of the same matrix in rigid coordinates, in 3D and 2D: contact
// points off the solids' centres (the rotations enter the reduction), solids joined to none, a
// cycle of contacts (fill); reused on a new pattern; a block that is not positive definite is refused;
// the solids' blocks added after analyze give factor's bits.
#include <catch2/catch.hpp>

#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include <acto/integrate/solid_contact_factor.hpp>
#include <acto/object/objects.hpp>

namespace unit_solid_contact_factor {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
using Edges = std::vector<std::pair<std::size_t, std::size_t>>;

// A symmetric positive definite A_ss: each solid a random definite block; each contact (i, j) a
// spring k_e between the two contact points, J = [I  A] at each point's arm, adding
// [J_i  −J_j]ᵀ k_e [J_i  −J_j]: J_iᵀ k_e J_i to the solids' blocks, −J_iᵀ k_e J_j between them
// (the factor gets the coupling −k_e of the points' motions, both ways). With `analyze_first`,
// the factor is analysed before the solids' blocks are added, as the integrator does.
template <int Dim>
Eigen::MatrixXd build(std::size_t solids, const Edges& edges, SolidContactFactor<Dim>& factor, std::mt19937& random,
                      bool analyze_first = false) {
  using F = SolidContactFactor<Dim>;
  constexpr int R = F::R;
  std::normal_distribution<double> gauss;
  std::uniform_real_distribution<double> arm_length(-0.01, 0.01);
  const auto side = static_cast<Eigen::Index>(R * solids);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(side, side);
  std::vector<typename F::Square> blocks(solids);
  for (auto& b : blocks) {
    typename F::Square m;
    for (int r = 0; r < R; ++r)
      for (int c = 0; c < R; ++c) m(r, c) = gauss(random);
    b = m * m.transpose() + F::Square::Identity();
  }
  std::vector<Eigen::Matrix<double, Dim, R>> jacobian(solids);
  std::vector<bool> joined(solids, false);
  for (const auto& [i, j] : edges) joined[i] = joined[j] = true;
  factor.reset(solids);
  for (std::size_t s = 0; s < solids; ++s) {
    Vec<Dim> arm;
    for (int d = 0; d < Dim; ++d) arm[d] = arm_length(random);
    jacobian[s].template leftCols<Dim>().setIdentity();
    jacobian[s].template rightCols<F::rotations>() = Objects<Dim>::arm_jacobian(arm);
    if (joined[s]) factor.join(s, Objects<Dim>::arm_jacobian(arm));
  }
  for (const auto& [i, j] : edges) {
    Eigen::Matrix<double, Dim, Dim> root;
    for (int r = 0; r < Dim; ++r)
      for (int c = 0; c < Dim; ++c) root(r, c) = gauss(random);
    const Eigen::Matrix<double, Dim, Dim> k = 300 * root * root.transpose();  // stiff, as steric contacts are
    const auto ri = R * static_cast<Eigen::Index>(i), rj = R * static_cast<Eigen::Index>(j);
    dense.block<R, R>(ri, rj) -= jacobian[i].transpose() * k * jacobian[j];
    dense.block<R, R>(rj, ri) -= jacobian[j].transpose() * k * jacobian[i];
    blocks[i] += jacobian[i].transpose() * k * jacobian[i];
    blocks[j] += jacobian[j].transpose() * k * jacobian[j];
    factor.add_coupling(i, j, -k);
    factor.add_coupling(j, i, -k);
  }
  if (analyze_first) factor.analyze();
  for (std::size_t s = 0; s < solids; ++s) {
    dense.block<R, R>(R * static_cast<Eigen::Index>(s), R * static_cast<Eigen::Index>(s)) = blocks[s];
    factor.add_diagonal(s, blocks[s]);
  }
  return dense;
}

template <int Dim>
void check_solves(std::size_t solids, const Edges& edges, std::size_t fill_at_least, std::mt19937& random) {
  SolidContactFactor<Dim> factor;
  const Eigen::MatrixXd dense = build<Dim>(solids, edges, factor, random);
  REQUIRE(factor.factor());
  CHECK(factor.lower_blocks() >= edges.size() + fill_at_least);
  Eigen::VectorXd h(dense.rows()), x;
  std::normal_distribution<double> gauss;
  for (Eigen::Index i = 0; i < h.size(); ++i) h[i] = gauss(random);
  factor.solve(h, x);
  const Eigen::VectorXd reference = dense.ldlt().solve(h);
  CHECK((x - reference).lpNorm<Eigen::Infinity>() <= 1e-10 * reference.lpNorm<Eigen::Infinity>());
}
}  // namespace

TEST_CASE("solids joined at one point each: the contact points' factor solves as a dense LDLT does", "[unit][solver]") {
  std::mt19937 random(13);
  // 0–1 joined to none; 2–6 a cycle (fill); 7–9 a chain; 10 joined to the cycle and the chain.
  Edges edges{{3, 2}, {4, 3}, {5, 4}, {6, 5}, {2, 6}, {8, 7}, {9, 8}, {10, 4}, {10, 9}};
  SECTION("3D") { check_solves<3>(11, edges, 2, random); }
  SECTION("2D") { check_solves<2>(11, edges, 2, random); }
  SECTION("none joined") { check_solves<3>(4, {}, 0, random); }
}

TEST_CASE("the contact points' factor reused on a new pattern solves it alone", "[unit][solver]") {
  std::mt19937 random(17);
  SolidContactFactor<3> factor;
  for (const Edges& edges : {Edges{{1, 0}, {2, 1}, {4, 3}}, Edges{{5, 0}, {5, 3}}}) {
    const Eigen::MatrixXd dense = build<3>(6, edges, factor, random);
    REQUIRE(factor.factor());
    CHECK(factor.lower_blocks() == edges.size());  // trees: no fill
    Eigen::VectorXd h = Eigen::VectorXd::LinSpaced(dense.rows(), -1.0, 2.0), x;
    factor.solve(h, x);
    CHECK((dense * x - h).lpNorm<Eigen::Infinity>() <= 1e-10 * h.lpNorm<Eigen::Infinity>() * dense.lpNorm<Eigen::Infinity>());
  }
}

TEST_CASE("the contact points' factor refuses a matrix that is not positive definite", "[unit][solver]") {
  std::mt19937 random(19);
  SolidContactFactor<3> factor;
  const Eigen::MatrixXd dense = build<3>(3, {{1, 0}, {2, 1}}, factor, random);
  REQUIRE(factor.factor());
  // An indefinite block on a joined solid (its rotation block or its contact point's pivot fails),
  // then on one joined to none.
  factor.add_diagonal(1, -10 * dense.block<6, 6>(6, 6));
  CHECK_FALSE(factor.factor());
  SolidContactFactor<3> lone;
  build<3>(2, {}, lone, random);
  lone.add_diagonal(0, -10 * SolidContactFactor<3>::Square::Identity());
  CHECK_FALSE(lone.factor());
}

TEST_CASE("the contact points' factor analysed before the solids' blocks factors to the same bits", "[unit][solver]") {
  const Edges edges{{3, 2}, {4, 3}, {2, 4}, {6, 5}, {1, 6}};
  SolidContactFactor<3> whole, split;
  std::mt19937 first(23), second(23);
  const Eigen::MatrixXd dense = build<3>(8, edges, whole, first);
  build<3>(8, edges, split, second, true);
  REQUIRE(whole.factor());
  REQUIRE(split.factorize());
  const Eigen::VectorXd h = Eigen::VectorXd::LinSpaced(dense.rows(), -1.0, 2.0);
  Eigen::VectorXd x, y;
  whole.solve(h, x);
  split.solve(h, y);
  CHECK(x == y);
  CHECK((dense * y - h).lpNorm<Eigen::Infinity>() <= 1e-10 * h.lpNorm<Eigen::Infinity>() * dense.lpNorm<Eigen::Infinity>());
}

}  // namespace unit_solid_contact_factor
