#pragma once
// BlockSparseLDLT<B>: A = L D Lᵀ for a symmetric positive definite matrix of B×B blocks on a
// sparse pattern of nodes, L unit lower-triangular by blocks, D block-diagonal: right-looking
// block Cholesky (George & Liu, "Computer Solution of Large Sparse Positive Definite Systems",
// 1981, §5) on L's pattern, found first from the elimination tree, nodes in minimum-degree order
// (Amestoy, Davis & Duff, SIAM J. Matrix Anal. Appl. 17, 886, 1996). For the solids' elimination
// (integrate/solid_elimination.hpp, solid_contact_factor.hpp): solids joined by steric contacts,
// where fixed-size block kernels solve several times faster than a scalar sparse LDLᵀ of the
// same matrix.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>
#include <Eigen/OrderingMethods>
#include <Eigen/SparseCore>

#include "acto/core/error.hpp"
#include "acto/integrate/small_inverse.hpp"

namespace acto {

template <int B>
class BlockSparseLDLT {
 public:
  using Block = Eigen::Matrix<double, B, B>;
  using Segment = Eigen::Matrix<double, B, 1>;

  /// Starts a matrix of `nodes` × `nodes` blocks, all zero.
  void reset(std::size_t nodes) {
    if (nodes > std::numeric_limits<std::uint32_t>::max())
      throw error("block-sparse LDLT: " + std::to_string(nodes) + " nodes (at most 2^32 - 1)");
    diagonal_.assign(nodes, Block::Zero());
    lower_.clear();
    analyzed_terms_ = none_analyzed;
  }
  /// Adds a term to block (i, j). The matrix is symmetric: the caller supplies (j, i) = (i, j)ᵀ
  /// as well, and only the terms with i ≥ j are read.
  void add(std::size_t i, std::size_t j, const Block& a) {
    if (i == j) diagonal_[i] += a;
    else if (i > j) lower_.push_back({i, j, a});
  }
  /// Factors (the terms are kept: more may be added and the matrix factored again); false when a
  /// pivot block is not positive definite (A is not) or not finite. analyze() then factorize().
  bool factor() {
    analyze();
    return factorize();
  }
  /// The first half of factor: orders the nodes and lays out L by the terms below the diagonal
  /// added so far, which it places. It needs no diagonal block: those may be added after it,
  /// before factorize (a caller computes them meanwhile), but no more terms below the diagonal.
  void analyze() {
    order_nodes();
    find_structure();
    // A's terms into L's places (its blocks below the diagonal, fill zero).
    lower_values_.assign(lower_rows_.size(), Block::Zero());
    for (const auto& t : lower_) {
      const std::size_t i = rank_[t.row], j = rank_[t.column];
      if (i > j) lower_values_[position(j, i)] += t.block;
      else lower_values_[position(i, j)] += t.block.transpose();
    }
    analyzed_terms_ = lower_.size();
  }
  /// The second half of factor, after analyze: false as factor says.
  bool factorize() {
    if (analyzed_terms_ == none_analyzed) throw error("block-sparse LDLT: factorize without analyze since the last factor or reset");
    if (analyzed_terms_ != lower_.size())
      throw error("block-sparse LDLT: " + std::to_string(lower_.size() - analyzed_terms_) +
                  " terms below the diagonal added after analyze (accepted: diagonal terms only)");
    analyzed_terms_ = none_analyzed;  // L's places hold the factor from here on
    const std::size_t n = diagonal_.size();
    schur_ = diagonal_;
    pivots_.resize(n);
    for (std::size_t k = 0; k < n; ++k) {
      // Gauss–Jordan without pivots: a pivot ≤ 0 says the block is not positive definite (and it
      // is cheaper than Eigen's LDLT with a solve per column).
      pivots_[k] = schur_[order_[k]];
      if (!invert_positive_definite_in_place<B>(pivots_[k].data())) return false;
      // Column k of L in place, L_ik = A_ik D_k⁻¹, its A_ik kept for the updates.
      const std::size_t first = lower_start_[k], count = lower_start_[k + 1] - first;
      column_.assign(lower_values_.begin() + static_cast<std::ptrdiff_t>(first),
                     lower_values_.begin() + static_cast<std::ptrdiff_t>(first + count));
      for (std::size_t a = 0; a < count; ++a) lower_values_[first + a] = column_[a] * pivots_[k];
      // Schur update of the trailing blocks, A_ij −= L_ik A_jkᵀ for i ≥ j below k. Rows are in
      // order in every column and column j's hold column k's below j (the elimination tree's
      // structure), so each target is found by walking column j once, not searched for in
      // unsorted columns through a row marker (twice as long).
      for (std::size_t b = 0; b < count; ++b) {
        const std::size_t j = lower_rows_[first + b];
        const Block& ajk = column_[b];
        schur_[order_[j]].noalias() -= lower_values_[first + b] * ajk.transpose();
        std::size_t at = lower_start_[j];
        for (std::size_t a = b + 1; a < count; ++a) {
          const std::size_t i = lower_rows_[first + a];
          while (lower_rows_[at] != i) ++at;
          lower_values_[at].noalias() -= lower_values_[first + a] * ajk.transpose();
        }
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
    // column the solve waited on memory at each column's first block.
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
  // L's pattern in elimination order (the rows of column k are those of A's column k below k
  // and those of its children in the elimination tree, less k: J. W. H. Liu, SIAM J. Matrix
  // Anal. Appl. 11, 134, 1990, §3), into
  // lower_start_ and lower_rows_, each column's rows in ascending order.
  void find_structure() {
    const std::size_t n = diagonal_.size();
    constexpr std::size_t none = static_cast<std::size_t>(-1);
    // A's pattern by column (the lower position of each term), by a counting sort.
    term_start_.assign(n + 1, 0);
    for (const auto& t : lower_) ++term_start_[std::min(rank_[t.row], rank_[t.column]) + 1];
    for (std::size_t k = 0; k < n; ++k) term_start_[k + 1] += term_start_[k];
    term_rows_.resize(lower_.size());
    cursor_.assign(term_start_.begin(), term_start_.end() - 1);
    for (const auto& t : lower_) {
      const std::size_t i = rank_[t.row], j = rank_[t.column];
      term_rows_[cursor_[std::min(i, j)]++] = std::max(i, j);
    }
    first_child_.assign(n, none);
    next_sibling_.resize(n);
    slot_.assign(n, none);  // slot_[r] == k: row r already in column k
    lower_start_.assign(1, 0);
    lower_rows_.clear();
    for (std::size_t k = 0; k < n; ++k) {
      const std::size_t first = lower_rows_.size();
      auto take = [&](std::size_t r) {
        if (r != k && slot_[r] != k) {
          slot_[r] = k;
          lower_rows_.push_back(static_cast<std::uint32_t>(r));
        }
      };
      for (std::size_t e = term_start_[k]; e < term_start_[k + 1]; ++e) take(term_rows_[e]);
      for (std::size_t c = first_child_[k]; c != none; c = next_sibling_[c])
        for (std::size_t e = lower_start_[c]; e < lower_start_[c + 1]; ++e) take(lower_rows_[e]);
      std::sort(lower_rows_.begin() + static_cast<std::ptrdiff_t>(first), lower_rows_.end());
      lower_start_.push_back(lower_rows_.size());
      if (lower_rows_.size() > first) {  // the parent: the first row below the diagonal
        const std::size_t parent = lower_rows_[first];
        next_sibling_[k] = first_child_[parent];
        first_child_[parent] = k;
      }
    }
  }
  // Where row i of column k (i > k, in the pattern) is stored.
  std::size_t position(std::size_t k, std::size_t i) const {
    const auto begin = lower_rows_.begin() + static_cast<std::ptrdiff_t>(lower_start_[k]);
    const auto end = lower_rows_.begin() + static_cast<std::ptrdiff_t>(lower_start_[k + 1]);
    return static_cast<std::size_t>(std::lower_bound(begin, end, i) - lower_rows_.begin());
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
      // The graph's pattern, diagonal included, straight into compressed columns, each column's
      // rows sorted and unique: what AMDOrdering makes of it by triplets and Aᵀ + A (the same
      // order), without their two sorts and copies.
      const std::size_t m = joined_.size();
      column_start_.assign(m + 1, 0);
      for (std::size_t i = 0; i < m; ++i) ++column_start_[i + 1];  // the diagonal
      for (const auto& t : lower_) {
        ++column_start_[compact_[t.row] + 1];
        ++column_start_[compact_[t.column] + 1];
      }
      for (std::size_t k = 0; k < m; ++k) column_start_[k + 1] += column_start_[k];
      column_rows_.resize(column_start_[m]);
      cursor_.assign(column_start_.begin(), column_start_.end() - 1);
      for (std::size_t i = 0; i < m; ++i) column_rows_[cursor_[i]++] = static_cast<int>(i);
      for (const auto& t : lower_) {
        const std::size_t i = compact_[t.row], j = compact_[t.column];
        column_rows_[cursor_[j]++] = static_cast<int>(i);
        column_rows_[cursor_[i]++] = static_cast<int>(j);
      }
      std::size_t kept = 0;
      for (std::size_t k = 0; k < m; ++k) {
        const auto begin = column_rows_.begin() + static_cast<std::ptrdiff_t>(column_start_[k]);
        const auto end = column_rows_.begin() + static_cast<std::ptrdiff_t>(column_start_[k + 1]);
        std::sort(begin, end);
        const auto last = std::unique(begin, end);
        column_start_[k] = kept;
        for (auto row = begin; row != last; ++row) column_rows_[kept++] = *row;  // down over what was read
      }
      column_start_[m] = kept;
      const auto size = static_cast<Eigen::Index>(m);
      graph_.resize(size, size);
      graph_.resizeNonZeros(static_cast<Eigen::Index>(kept));
      for (std::size_t k = 0; k <= m; ++k) graph_.outerIndexPtr()[k] = static_cast<int>(column_start_[k]);
      std::copy_n(column_rows_.begin(), kept, graph_.innerIndexPtr());
      std::fill_n(graph_.valuePtr(), kept, 1.0);
      Eigen::PermutationMatrix<Eigen::Dynamic, Eigen::Dynamic, int> permutation;
      Eigen::internal::minimum_degree_ordering(graph_, permutation);  // AMDOrdering's own call
      for (std::size_t k = 0; k < m; ++k) order_.push_back(joined_[static_cast<std::size_t>(permutation.indices()[static_cast<Eigen::Index>(k)])]);
    }
    isolated_ = n - joined_.size();
    rank_.resize(n);
    for (std::size_t k = 0; k < n; ++k) rank_[order_[k]] = k;
  }

  std::vector<Block> diagonal_;              // by node: A_kk
  std::vector<Block> schur_;                 // by node: A_kk updated by the eliminated nodes, D_k
  std::vector<Term> lower_;                  // the terms below the diagonal, by node
  // How many of lower_ analyze placed into L's places, until factorize overwrites them.
  static constexpr std::size_t none_analyzed = static_cast<std::size_t>(-1);
  std::size_t analyzed_terms_ = none_analyzed;
  std::vector<std::size_t> order_, rank_;    // elimination order and its inverse
  std::size_t isolated_ = 0;                 // the first nodes of order_, which no term joins
  std::vector<std::size_t> lower_start_;     // by position, and one past: where column k of L starts
  // L's blocks below the diagonal in column order: row i (32 bits: the solve streams them with
  // the blocks, 76 bytes a block instead of 80).
  std::vector<std::uint32_t> lower_rows_;
  std::vector<Block> lower_values_;          // and L_ik
  std::vector<Block> pivots_;                // by position: D_k⁻¹
  std::vector<Block> column_;                // scratch of factor: A_ik of the column being eliminated
  // Scratch of find_structure: A's pattern by column, the elimination tree, the rows taken.
  std::vector<std::size_t> term_start_, term_rows_, cursor_, first_child_, next_sibling_, slot_;
  std::vector<std::size_t> compact_, joined_;  // scratch of order_nodes: the nodes with terms
  std::vector<std::size_t> column_start_;     // scratch of order_nodes: the nodes' graph by column
  std::vector<int> column_rows_;
  Eigen::SparseMatrix<double> graph_;          // and as the minimum-degree ordering takes it
  mutable Eigen::VectorXd work_;
};

}  // namespace acto
