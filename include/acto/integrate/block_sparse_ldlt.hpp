#pragma once
// BlockSparseLDLT<B>: A = L D Lᵀ for a symmetric positive definite matrix of B×B blocks on a
// sparse pattern of nodes, L unit lower-triangular by blocks, D block-diagonal (right-looking
// block Cholesky, George & Liu, "Computer Solution of Large Sparse Positive Definite Systems",
// 1981, §5; nodes in minimum-degree order, Amestoy, Davis & Duff, SIAM J. Matrix Anal. Appl. 17,
// 886, 1996). For the solids' elimination (integrate/solid_elimination.hpp): rigid 6×6 blocks
// joined by steric contacts, where the fill is nearly nil and fixed-size block kernels solve
// about 5× faster than a scalar sparse LDLᵀ of the same matrix.
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include "acto/integrate/small_inverse.hpp"

namespace acto {

template <int B>
class BlockSparseLDLT {
 public:
  using Block = Eigen::Matrix<double, B, B>;
  using Segment = Eigen::Matrix<double, B, 1>;

  /// Starts a matrix of `nodes` × `nodes` blocks, all zero.
  void reset(std::size_t nodes) {
    diagonal_.assign(nodes, Block::Zero());
    lower_.clear();
  }
  /// Adds a term to block (i, j). The matrix is symmetric: the caller supplies (j, i) = (i, j)ᵀ
  /// as well, and only the terms with i ≥ j are read.
  void add(std::size_t i, std::size_t j, const Block& a) {
    if (i == j) diagonal_[i] += a;
    else if (i > j) lower_.push_back({i, j, a});
  }
  /// Factors (the terms are kept: more may be added and the matrix factored again); false when a
  /// pivot block is not positive definite (A is not) or not finite.
  bool factor() {
    const std::size_t n = diagonal_.size();
    order_nodes();
    schur_ = diagonal_;
    columns_.resize(n);
    for (auto& column : columns_) column.clear();  // capacities kept: no allocation per step
    for (const auto& t : lower_) {
      const std::size_t i = rank_[t.row], j = rank_[t.column];
      if (i > j) add_to(columns_[j], i, t.block);
      else add_to(columns_[i], j, t.block.transpose());
    }
    pivots_.resize(n);
    slot_.assign(n, unmarked);
    lower_start_.assign(1, 0);
    lower_rows_.clear();
    lower_values_.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t node = order_[k];
      // Gauss–Jordan without pivots: a pivot ≤ 0 says the block is not positive definite (with
      // Eigen's LDLT and a solve per column, the solids' factor took 2.4× longer on the paper scene).
      pivots_[k] = schur_[node];
      if (!invert_positive_definite_in_place<B>(pivots_[k].data())) return false;
      // Column k of L, L_ik = A_ik D_k⁻¹, straight into the flat storage that the solves stream
      // through (through a scratch column and copies, block copies were 17% of the factor's time
      // after 200 s of the paper scene).
      const auto& column = columns_[k];
      const std::size_t first = lower_rows_.size();
      for (const Entry& e : column) {
        lower_rows_.push_back(e.row);
        lower_values_.emplace_back().noalias() = e.block * pivots_[k];
      }
      lower_start_.push_back(lower_rows_.size());
      // Schur update of the trailing blocks: A_ij −= L_ik A_jkᵀ for i ≥ j below k. Each target
      // column's rows are marked in slot_ first, so that finding a block costs one read (a
      // linear search per update made the updates go as the cube of a column's length).
      for (std::size_t b = 0; b < column.size(); ++b) {
        const std::size_t j = column[b].row;
        auto& target = columns_[j];
        for (std::size_t e = 0; e < target.size(); ++e) slot_[target[e].row] = e;
        for (std::size_t a = 0; a < column.size(); ++a) {
          const std::size_t i = column[a].row;
          const Block& l = lower_values_[first + a];
          if (i == j) schur_[order_[i]].noalias() -= l * column[b].block.transpose();
          else if (i > j) {
            if (slot_[i] == unmarked) {
              slot_[i] = target.size();
              Entry& fill = target.emplace_back();
              fill.row = i;
              fill.block.noalias() = -l * column[b].block.transpose();
            } else {
              target[slot_[i]].block.noalias() -= l * column[b].block.transpose();
            }
          }
        }
        for (const Entry& e : target) slot_[e.row] = unmarked;
      }
    }
    return true;
  }
  /// x = A⁻¹ h, both by node (B entries each); x may not alias h.
  void solve(const Eigen::VectorXd& h, Eigen::VectorXd& x) const {
    const std::size_t n = order_.size();
    auto node = [](auto& v, std::size_t i) { return v.template segment<B>(static_cast<Eigen::Index>(B * i)); };
    x.resize(h.size());
    // The isolated nodes (first in the order: no term of L touches them) at once: x = D⁻¹ h.
    for (std::size_t k = 0; k < isolated_; ++k) node(x, order_[k]) = pivots_[k] * node(h, order_[k]);
    if (isolated_ == n) return;
    work_.resize(h.size());
    auto at = [&](std::size_t k) { return node(work_, k); };
    for (std::size_t k = isolated_; k < n; ++k) at(k) = node(h, order_[k]);
    // L's blocks are read from one array in column order, forward and back: with a vector per
    // column the solve waited on memory at each column's first block (18% of its time at 100 s).
    for (std::size_t k = isolated_; k < n; ++k) {  // L w = h
      const Segment wk = at(k);
      for (std::size_t e = lower_start_[k]; e < lower_start_[k + 1]; ++e) at(lower_rows_[e]).noalias() -= lower_values_[e] * wk;
    }
    for (std::size_t k = n; k-- > isolated_;) {  // Lᵀ x = D⁻¹ w
      Segment xk = pivots_[k] * at(k);
      for (std::size_t e = lower_start_[k]; e < lower_start_[k + 1]; ++e) xk.noalias() -= lower_values_[e].transpose() * at(lower_rows_[e]);
      at(k) = xk;
    }
    for (std::size_t k = isolated_; k < n; ++k) node(x, order_[k]) = at(k);
  }
  /// Off-diagonal blocks of L (fill included): the factor's size.
  std::size_t lower_blocks() const { return lower_rows_.size(); }

 private:
  struct Term {
    std::size_t row, column;
    Block block;
  };
  struct Entry {
    std::size_t row;  // in elimination order
    Block block;
  };
  static void add_to(std::vector<Entry>& column, std::size_t row, const Block& a) {
    for (auto& e : column)
      if (e.row == row) {
        e.block += a;
        return;
      }
    column.push_back({row, a});
  }
  // Minimum-degree order of the nodes' graph: order_[k] is the k-th node eliminated. Nodes
  // without an off-diagonal term make no fill wherever they go: they come first, in index order,
  // and the minimum-degree ordering runs on the others alone (most solids of the paper scene
  // touch none: ordering all 1000 each step cost more than factoring them).
  void order_nodes() {
    const std::size_t n = diagonal_.size();
    constexpr std::size_t isolated = static_cast<std::size_t>(-1);
    compact_.assign(n, isolated);
    for (const auto& t : lower_) compact_[t.row] = compact_[t.column] = 0;
    order_.clear();
    joined_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (compact_[i] == isolated) order_.push_back(i);
      else {
        compact_[i] = joined_.size();
        joined_.push_back(i);
      }
    }
    if (!joined_.empty()) {
      const auto m = static_cast<Eigen::Index>(joined_.size());
      pattern_.clear();
      for (Eigen::Index i = 0; i < m; ++i) pattern_.emplace_back(i, i, 1.0);
      for (const auto& t : lower_) {
        const auto i = static_cast<Eigen::Index>(compact_[t.row]), j = static_cast<Eigen::Index>(compact_[t.column]);
        pattern_.emplace_back(i, j, 1.0);
        pattern_.emplace_back(j, i, 1.0);
      }
      Eigen::SparseMatrix<double> graph(m, m);
      graph.setFromTriplets(pattern_.begin(), pattern_.end());
      Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation;
      Eigen::AMDOrdering<int>()(graph, permutation);
      for (Eigen::Index k = 0; k < m; ++k) order_.push_back(joined_[static_cast<std::size_t>(permutation.indices()[k])]);
    }
    isolated_ = n - joined_.size();
    rank_.resize(n);
    for (std::size_t k = 0; k < n; ++k) rank_[order_[k]] = k;
  }

  std::vector<Block> diagonal_;              // by node: A_kk
  std::vector<Block> schur_;                 // by node: A_kk updated by the eliminated nodes, D_k
  std::vector<Term> lower_;                  // the terms below the diagonal, by node
  std::vector<std::size_t> order_, rank_;    // elimination order and its inverse
  std::size_t isolated_ = 0;                 // the first nodes of order_, which no term joins
  std::vector<std::vector<Entry>> columns_;  // by position: A_ik (i > k) and fill, while factoring
  std::vector<std::size_t> lower_start_;     // by position, and one past: where column k of L starts
  std::vector<std::size_t> lower_rows_;      // L's blocks below the diagonal in column order: row i
  std::vector<Block> lower_values_;          // and L_ik
  std::vector<Block> pivots_;                // by position: D_k⁻¹
  static constexpr std::size_t unmarked = static_cast<std::size_t>(-1);
  std::vector<std::size_t> slot_;            // by position, while factoring: a row's entry in the column updated
  std::vector<std::size_t> compact_, joined_;  // scratch of order_nodes: the nodes with terms
  std::vector<Eigen::Triplet<double>> pattern_;
  mutable Eigen::VectorXd work_;
};

}  // namespace acto
