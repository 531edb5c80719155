#pragma once
// invert_in_place: Gauss–Jordan inversion with partial pivoting of a small row-major n×n matrix
// (Golub & Van Loan, "Matrix Computations", 4th ed., §3.2 and §3.4), for the fibers' ~6-row
// preconditioner blocks, one per fiber per step, without the allocations and dispatch of Eigen's
// dynamic-size LU.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

namespace acto {
namespace detail {
// One Gauss–Jordan step on the pivot (c, c) of value `pivot`: row c scaled, column c cleared from
// the other rows. Column c becomes column c of the inverse as the row operations act on the
// identity. n is N when fixed, so that the loops unroll.
// Row c is scaled by the pivot's reciprocal: one division per step instead of n (divisions were
// most of the small inversions' time).
template <int N = 0>
[[gnu::always_inline]] inline void gauss_jordan_step(double* a, int n, int c, double pivot) {
  if constexpr (N > 0) n = N;
  a[c * n + c] = 1;
  const double scale = 1 / pivot;
  for (int j = 0; j < n; ++j) a[c * n + j] *= scale;
  for (int r = 0; r < n; ++r) {
    if (r == c) continue;
    const double factor = a[r * n + c];
    if (factor == 0) continue;
    a[r * n + c] = 0;
    for (int j = 0; j < n; ++j) a[r * n + j] -= factor * a[c * n + j];
  }
}
}  // namespace detail

/// Replaces a (row-major, n×n) by its inverse; `pivots` is scratch. Returns false, with a in an
/// unspecified state, if a is singular (a zero pivot) or not finite.
inline bool invert_in_place(double* a, int n, std::vector<int>& pivots) {
  pivots.resize(static_cast<std::size_t>(n));
  for (int c = 0; c < n; ++c) {
    int pivot = c;
    for (int r = c + 1; r < n; ++r)
      if (std::abs(a[r * n + c]) > std::abs(a[pivot * n + c])) pivot = r;
    const double value = a[pivot * n + c];
    if (!(std::abs(value) > 0) || !std::isfinite(value)) return false;
    if (pivot != c) std::swap_ranges(a + c * n, a + c * n + n, a + pivot * n);
    pivots[static_cast<std::size_t>(c)] = pivot;
    detail::gauss_jordan_step(a, n, c, value);
  }
  // The row swaps of the factorisation are column swaps of the inverse, undone last first.
  for (int c = n - 1; c >= 0; --c) {
    const int pivot = pivots[static_cast<std::size_t>(c)];
    if (pivot != c)
      for (int r = 0; r < n; ++r) std::swap(a[r * n + c], a[r * n + pivot]);
  }
  return true;
}

/// Replaces a symmetric n×n matrix a (either storage order) by its inverse by Gauss–Jordan
/// without pivoting, which a symmetric positive definite matrix needs no pivots for; returns
/// false if a pivot is not positive (a not positive definite: the k-th pivot is the ratio of
/// the leading principal minors of orders k and k − 1) or not finite. Size is n, or N when fixed.
template <int N = 0>
bool invert_positive_definite_in_place(double* a, int n = N) {
  if constexpr (N > 0) n = N;
  for (int c = 0; c < n; ++c) {
    const double value = a[c * n + c];
    if (!(value > 0) || !std::isfinite(value)) return false;
    detail::gauss_jordan_step<N>(a, n, c, value);
  }
  return true;
}

}  // namespace acto
