#pragma once
// IncompleteLDLT: A ≈ L D Lᵀ on A's own pattern, no fill (IC(0); Meijerink & van der Vorst,
// Math. Comp. 31, 148, 1977; Saad, Iterative Methods, 2nd ed., §10.3), for a sparse symmetric
// matrix with positive diagonal, row by row in the nodes' order. It exists for an M-matrix
// (Meijerink & van der Vorst, Thm 2.3), such as the fibers' translation matrix (drag on the
// diagonal, springs off it). solve() takes `Columns` right-hand sides at once, by node.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

namespace acto {

class IncompleteLDLT {
 public:
  /// Starts an n × n matrix, all zero.
  void reset(std::size_t n) {
    diagonal_.assign(n, 0.0);
    terms_.clear();
  }
  /// A(i, i) += a.
  void add_diagonal(std::size_t i, double a) { diagonal_[i] += a; }
  /// A(i, j) += a and A(j, i) += a, i ≠ j.
  void add(std::size_t i, std::size_t j, double a) {
    terms_.push_back({static_cast<std::uint32_t>(std::max(i, j)), static_cast<std::uint32_t>(std::min(i, j)), a});
  }
  /// False when a pivot is not positive (A is not positive definite, or IC(0) breaks down on it).
  bool factor() {
    const std::size_t n = diagonal_.size();
    // The strictly lower part by row (a counting sort), columns ascending, duplicates summed.
    start_.assign(n + 1, 0);
    for (const Term& t : terms_) ++start_[t.row + 1];
    for (std::size_t i = 0; i < n; ++i) start_[i + 1] += start_[i];
    columns_.resize(terms_.size());
    values_.resize(terms_.size());
    cursor_.assign(start_.begin(), start_.end() - 1);
    for (const Term& t : terms_) {
      const std::size_t at = cursor_[t.row]++;
      columns_[at] = t.column;
      values_[at] = t.value;
    }
    std::size_t kept = 0;
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t begin = start_[i], end = start_[i + 1];
      start_[i] = kept;
      for (std::size_t e = begin; e < end; ++e) {  // insertion sort: a row holds a few terms
        std::size_t at = kept;
        while (at > start_[i] && columns_[at - 1] > columns_[e]) --at;
        if (at > start_[i] && columns_[at - 1] == columns_[e]) {
          values_[at - 1] += values_[e];
          continue;
        }
        const std::uint32_t column = columns_[e];
        const double value = values_[e];
        for (std::size_t m = kept; m > at; --m) {
          columns_[m] = columns_[m - 1];
          values_[m] = values_[m - 1];
        }
        columns_[at] = column;
        values_[at] = value;
        ++kept;
      }
    }
    start_[n] = kept;
    columns_.resize(kept);
    values_.resize(kept);
    pivot_.resize(n);
    inverse_pivot_.resize(n);
    for (std::size_t i = 0; i < n; ++i) {
      double d = diagonal_[i];
      for (std::size_t e = start_[i]; e < start_[i + 1]; ++e) {
        const std::size_t k = columns_[e];
        // L(i, k) D(k) = A(i, k) − Σ_{j<k} L(i, j) D(j) L(k, j), over the j both rows hold.
        double s = values_[e];
        std::size_t p = start_[i], q = start_[k];
        while (p < e && q < start_[k + 1]) {
          if (columns_[p] < columns_[q]) ++p;
          else if (columns_[q] < columns_[p]) ++q;
          else {
            s -= values_[p] * pivot_[columns_[q]] * values_[q];
            ++p;
            ++q;
          }
        }
        values_[e] = s * inverse_pivot_[k];
        d -= values_[e] * values_[e] * pivot_[k];
      }
      if (!(d > 0) || !std::isfinite(d)) return false;
      pivot_[i] = d;
      inverse_pivot_[i] = 1 / d;
    }
    return true;
  }
  /// x = (L D Lᵀ)⁻¹ h for Columns right-hand sides, node i's at h[Columns i + c]; x may be h.
  template <int Columns>
  void solve(const double* h, double* x) const {
    const std::size_t n = pivot_.size();
    if (x != h) std::copy(h, h + Columns * n, x);
    for (std::size_t i = 0; i < n; ++i) {  // L w = h
      double* xi = x + Columns * i;
      for (std::size_t e = start_[i]; e < start_[i + 1]; ++e) {
        const double* xk = x + Columns * columns_[e];
        for (int c = 0; c < Columns; ++c) xi[c] -= values_[e] * xk[c];
      }
    }
    for (std::size_t i = 0; i < n; ++i)
      for (int c = 0; c < Columns; ++c) x[Columns * i + c] *= inverse_pivot_[i];
    for (std::size_t i = n; i-- > 0;) {  // Lᵀ x = D⁻¹ w
      const double* xi = x + Columns * i;
      for (std::size_t e = start_[i]; e < start_[i + 1]; ++e) {
        double* xk = x + Columns * columns_[e];
        for (int c = 0; c < Columns; ++c) xk[c] -= values_[e] * xi[c];
      }
    }
  }
  std::size_t size() const { return pivot_.size(); }
  std::size_t lower_entries() const { return values_.size(); }

 private:
  struct Term {
    std::uint32_t row, column;
    double value;
  };
  std::vector<double> diagonal_;
  std::vector<Term> terms_;
  std::vector<std::size_t> start_, cursor_;  // row i's entries: [start_[i], start_[i + 1])
  std::vector<std::uint32_t> columns_;
  std::vector<double> values_;         // A's, then L's
  std::vector<double> pivot_, inverse_pivot_;
};

}  // namespace acto
