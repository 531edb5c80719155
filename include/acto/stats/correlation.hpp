#pragma once
// Pearson correlation matrix of variables observed together (Pearson 1895, Proc. R. Soc. 58, 240):
//   r_ij = C_ij / (√C_ii √C_jj),   C = (X − X̄)ᵀ (X − X̄) / (n − 1),
// X the n × m matrix of n observations (rows) of m variables (columns), as
// numpy.corrcoef(X, rowvar=False): results clipped to [−1, 1]; a constant column has C_ii = 0, so
// its whole row and column, diagonal included, are NaN (NumPy's 0/0).
#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "acto/core/error.hpp"

namespace acto {

/// Pearson correlation matrix (m × m) of the columns of `data` (rows = observations, ≥ 2).
inline Eigen::MatrixXd correlation_matrix(const Eigen::Ref<const Eigen::MatrixXd>& data) {
  const Eigen::Index n = data.rows(), m = data.cols();
  if (n < 2) throw_parameter("observations (rows)", n, ">= 2");
  if (m < 1) throw_parameter("variables (columns)", m, ">= 1");
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < n; ++i)
      if (!std::isfinite(data(i, j)))
        throw_parameter("data(" + detail::to_text(i) + ", " + detail::to_text(j) + ")", data(i, j),
                        "a finite value");
  const Eigen::MatrixXd centered = data.rowwise() - data.colwise().mean();
  Eigen::MatrixXd c = (centered.transpose() * centered) / static_cast<double>(n - 1);
  const Eigen::VectorXd sd = c.diagonal().cwiseSqrt();
  for (Eigen::Index j = 0; j < m; ++j)
    for (Eigen::Index i = 0; i < m; ++i) {
      const double r = c(i, j) / sd(i) / sd(j);
      c(i, j) = std::isnan(r) ? r : std::clamp(r, -1.0, 1.0);
    }
  return c;
}

/// Pearson correlation matrix of equally long columns (variables), each ≥ 2 observations.
inline Eigen::MatrixXd correlation_matrix(std::span<const std::vector<double>> columns) {
  if (columns.empty()) throw_parameter("variables (columns)", 0, ">= 1");
  const std::size_t n = columns.front().size();
  Eigen::MatrixXd data(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(columns.size()));
  for (std::size_t j = 0; j < columns.size(); ++j) {
    if (columns[j].size() != n)
      throw_parameter("columns[" + detail::to_text(j) + "] size", columns[j].size(),
                      "the size of columns[0], " + detail::to_text(n));
    for (std::size_t i = 0; i < n; ++i)
      data(static_cast<Eigen::Index>(i), static_cast<Eigen::Index>(j)) = columns[j][i];
  }
  return correlation_matrix(data);
}

/// Pearson correlation r of two equally long samples (≥ 2 values); NaN if either is constant.
inline double pearson_correlation(std::span<const double> x, std::span<const double> y) {
  if (y.size() != x.size())
    throw_parameter("y size", y.size(), "the size of x, " + detail::to_text(x.size()));
  Eigen::MatrixXd data(static_cast<Eigen::Index>(x.size()), 2);
  for (std::size_t i = 0; i < x.size(); ++i) {
    data(static_cast<Eigen::Index>(i), 0) = x[i];
    data(static_cast<Eigen::Index>(i), 1) = y[i];
  }
  return correlation_matrix(data)(0, 1);
}

}  // namespace acto
