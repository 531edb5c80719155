#pragma once
// Pieces of the random forces of the compensated noise (integrate/noise_scheme.hpp,
// docs/numerics.md): a force g of covariance kT(−K) is Σ_l √kT S_l η_l over the stiffness
// terms, S_l S_lᵀ = −K_l, η_l standard normal. Here: the Dim × Dim root S of a term's −K.
#include <algorithm>
#include <cmath>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "acto/core/random.hpp"
#include "acto/core/vector.hpp"

namespace acto {

/// The symmetric square root of a symmetric positive semi-definite Dim × Dim matrix (a term's
/// −K); negative eigenvalues (rounding) count as zero.
template <int Dim>
Eigen::Matrix<double, Dim, Dim> stiffness_root(const Eigen::Matrix<double, Dim, Dim>& minus_k) {
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix<double, Dim, Dim>> eigen;
  eigen.computeDirect(minus_k);
  Vec<Dim> root = eigen.eigenvalues();
  for (int i = 0; i < Dim; ++i) root[i] = std::sqrt(std::max(0.0, root[i]));
  return eigen.eigenvectors() * root.asDiagonal() * eigen.eigenvectors().transpose();
}

/// √(kT k) [n nᵀ + √t (I − n nᵀ)] η: the root of a spring's tangent k [n nᵀ + t (I − n nᵀ)]
/// (t ≥ 0 its transverse fraction, n a unit direction) times √kT, applied to η.
template <int Dim>
Vec<Dim> spring_root_times(const Vec<Dim>& n, double transverse, double k_kT, const Vec<Dim>& eta) {
  const double along = n.dot(eta);
  return std::sqrt(k_kT) * (along * n + std::sqrt(std::max(0.0, transverse)) * (eta - along * n));
}

/// Dim standard normal deviates.
template <int Dim>
Vec<Dim> gaussian_vector(RandomStream& random) {
  Vec<Dim> eta;
  for (int k = 0; k < Dim; ++k) eta[k] = random.gaussian();
  return eta;
}

}  // namespace acto
