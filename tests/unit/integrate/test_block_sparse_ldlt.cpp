// BlockSparseLDLT (integrate/block_sparse_ldlt.hpp): against a dense LDLᵀ of the same matrix,
// on a pattern with lone nodes, a chain, a cycle and a clique (fill), with duplicate terms; a
// matrix that is not positive definite is refused; analyze then factorize gives factor's bits,
// the diagonal added in between.
#include <catch2/catch.hpp>

#include <cstddef>
#include <random>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include <acto/core/error.hpp>
#include <acto/integrate/block_sparse_ldlt.hpp>

namespace unit_block_sparse_ldlt {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
constexpr int B = 6;
using Block = BlockSparseLDLT<B>::Block;

// A symmetric positive definite matrix on `edges`: each edge a (negative semi-definite) spring
// term −(e eᵀ) between two nodes, the diagonal made dominant, given to both the sparse factor
// (both orientations, each edge in two halves so that duplicates are summed) and a dense copy.
Eigen::MatrixXd build(std::size_t nodes, const std::vector<std::pair<std::size_t, std::size_t>>& edges,
                      BlockSparseLDLT<B>& factor, std::mt19937& random) {
  std::normal_distribution<double> gauss;
  const auto side = static_cast<Eigen::Index>(B * nodes);
  Eigen::MatrixXd dense = Eigen::MatrixXd::Zero(side, side);
  factor.reset(nodes);
  auto add = [&](std::size_t i, std::size_t j, const Block& a) {
    factor.add(i, j, a);
    dense.block<B, B>(static_cast<Eigen::Index>(B * i), static_cast<Eigen::Index>(B * j)) += a;
  };
  for (const auto& [i, j] : edges) {
    Block coupling;
    for (int r = 0; r < B; ++r)
      for (int c = 0; c < B; ++c) coupling(r, c) = gauss(random);
    for (int half = 0; half < 2; ++half) {
      add(i, j, 0.5 * coupling);
      add(j, i, 0.5 * coupling.transpose());
    }
  }
  for (std::size_t i = 0; i < nodes; ++i) {
    const double row = dense.middleRows(static_cast<Eigen::Index>(B * i), B).cwiseAbs().rowwise().sum().maxCoeff();
    add(i, i, (row + 1.0) * Block::Identity());
  }
  return dense;
}
}  // namespace

TEST_CASE("block-sparse LDLT solves as a dense LDLT does, fill included", "[unit][solver]") {
  std::mt19937 random(7);
  // 0–2 lone; 3–8 a chain; 9–13 a cycle; 14–19 a clique; 20 joins the chain to the clique.
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 3; i < 8; ++i) edges.emplace_back(i + 1, i);
  for (std::size_t i = 9; i < 14; ++i) edges.emplace_back(i, i == 13 ? 9 : i + 1);
  for (std::size_t i = 14; i < 20; ++i)
    for (std::size_t j = 14; j < i; ++j) edges.emplace_back(i, j);
  edges.emplace_back(20, 5);
  edges.emplace_back(17, 20);
  const std::size_t nodes = 21;
  BlockSparseLDLT<B> factor;
  const Eigen::MatrixXd dense = build(nodes, edges, factor, random);
  REQUIRE(factor.factor());
  // Eliminating a 5-cycle fills in at least 2 blocks; the clique and the tree parts need none.
  CHECK(factor.lower_blocks() >= edges.size() + 2);
  CHECK(factor.lower_blocks() <= edges.size() + 4);
  Eigen::VectorXd h(dense.rows()), x;
  std::normal_distribution<double> gauss;
  for (Eigen::Index i = 0; i < h.size(); ++i) h[i] = gauss(random);
  factor.solve(h, x);
  const Eigen::VectorXd reference = dense.ldlt().solve(h);
  CHECK((x - reference).lpNorm<Eigen::Infinity>() <= 1e-12 * reference.lpNorm<Eigen::Infinity>());
  CHECK((dense * x - h).lpNorm<Eigen::Infinity>() <= 1e-12 * h.lpNorm<Eigen::Infinity>() * static_cast<double>(nodes));
}

TEST_CASE("block-sparse LDLT of nodes that no term joins solves each alone", "[unit][solver]") {
  // Every solid apart, as in most steps' clusters: the solve's shortcut for lone nodes only.
  std::mt19937 random(5);
  BlockSparseLDLT<B> factor;
  const Eigen::MatrixXd dense = build(4, {}, factor, random);
  REQUIRE(factor.factor());
  CHECK(factor.lower_blocks() == 0);
  const Eigen::VectorXd h = Eigen::VectorXd::LinSpaced(dense.rows(), -1.0, 2.0);
  Eigen::VectorXd x;
  factor.solve(h, x);
  REQUIRE(x.size() == h.size());
  CHECK((dense * x - h).lpNorm<Eigen::Infinity>() <= 1e-12 * h.lpNorm<Eigen::Infinity>() * 4);
}

TEST_CASE("block-sparse LDLT refuses a matrix that is not positive definite", "[unit][solver]") {
  std::mt19937 random(3);
  BlockSparseLDLT<B> factor;
  const std::vector<std::pair<std::size_t, std::size_t>> edges{{1, 0}, {2, 1}};
  Eigen::MatrixXd dense = build(3, edges, factor, random);
  REQUIRE(factor.factor());
  // An indefinite diagonal block on the middle node: its pivot, or a later one, is not positive.
  factor.add(1, 1, -10 * dense.block<B, B>(B, B));
  CHECK_FALSE(factor.factor());
}

TEST_CASE("block-sparse LDLT reused on a new pattern solves it alone (nothing left from the last)", "[unit][solver]") {
  // As the solids' factor is each step: one object, reset, another pattern (the lone nodes move
  // ahead of the joined ones in the order, so the two factors' orders differ).
  std::mt19937 random(11);
  BlockSparseLDLT<B> factor;
  const std::vector<std::pair<std::size_t, std::size_t>> first{{1, 0}, {2, 1}, {3, 2}, {5, 4}}, second{{6, 3}, {6, 0}};
  for (const auto* edges : {&first, &second}) {
    const Eigen::MatrixXd dense = build(7, *edges, factor, random);
    REQUIRE(factor.factor());
    CHECK(factor.lower_blocks() == edges->size());  // trees: no fill
    Eigen::VectorXd h = Eigen::VectorXd::LinSpaced(dense.rows(), -1.0, 2.0), x;
    factor.solve(h, x);
    CHECK((dense * x - h).lpNorm<Eigen::Infinity>() <= 1e-12 * h.lpNorm<Eigen::Infinity>() * 7);
  }
}

TEST_CASE("block-sparse LDLT analysed before its diagonal is added factors to the same bits", "[unit][solver]") {
  // The solids' factor orders and lays out L from the terms between solids while their own blocks
  // are accumulated: the diagonal comes after analyze, and nothing may change.
  std::mt19937 random(13);
  const std::vector<std::pair<std::size_t, std::size_t>> edges{{1, 0}, {2, 1}, {3, 2}, {3, 0}, {5, 4}, {6, 2}};
  BlockSparseLDLT<B> whole, split;
  const Eigen::MatrixXd dense = build(8, edges, whole, random);
  REQUIRE(whole.factor());
  split.reset(8);
  for (std::size_t i = 0; i < 8; ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const Block a = dense.block<B, B>(static_cast<Eigen::Index>(B * i), static_cast<Eigen::Index>(B * j));
      if (!a.isZero(0.0)) split.add(i, j, a);
    }
  split.analyze();
  for (std::size_t i = 0; i < 8; ++i) split.add(i, i, dense.block<B, B>(static_cast<Eigen::Index>(B * i), static_cast<Eigen::Index>(B * i)));
  REQUIRE(split.factorize());
  CHECK(split.lower_blocks() == whole.lower_blocks());
  const Eigen::VectorXd h = Eigen::VectorXd::LinSpaced(dense.rows(), -1.0, 2.0);
  Eigen::VectorXd x, y;
  whole.solve(h, x);
  split.solve(h, y);
  CHECK(x == y);  // bit for bit: the two halves sum every block's terms in factor's order
  CHECK((dense * y - h).lpNorm<Eigen::Infinity>() <= 1e-12 * h.lpNorm<Eigen::Infinity>() * 8);
  // Refused: a term below the diagonal after analyze, and factorize without analyze.
  split.analyze();
  split.add(7, 0, Block::Identity());
  CHECK_THROWS_AS(split.factorize(), acto::error);
  split.reset(2);
  CHECK_THROWS_AS(split.factorize(), acto::error);
}

}  // namespace unit_block_sparse_ldlt
