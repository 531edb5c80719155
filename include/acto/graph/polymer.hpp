#pragma once
// Polymer order parameters (paper appendix A.1, Eqs. A.1–A.4) over all filament vertices: the
// gyration tensor T_ab = (1/2N²) Σ_ij (r_ia − r_ja)(r_ib − r_jb) = the population covariance of
// the positions, with eigenvalues λ_i and λ̄ = tr T / 3:
//   R_g = sqrt(tr T), asphericity Δ = (3/2) Σ (λ_i − λ̄)² / (tr T)², shape S = Π (λ_i − λ̄) / λ̄³.
#include <cmath>
#include <cstddef>
#include <limits>
#include <span>

#include <Eigen/Core>
#include <Eigen/Eigenvalues>

#include "acto/core/vector.hpp"
#include "acto/graph/filament_snapshot.hpp"

namespace acto {

/// Size and shape of a set of points (µm, dimensionless).
struct PolymerShape {
  double rg = 0;           ///< radius of gyration (µm); NaN without points
  double asphericity = 0;  ///< Δ in [0, 1]; NaN when tr T = 0
  double shape = 0;        ///< S in [-1/4, 2]; NaN when tr T = 0
};

/// Polymer order parameters of 3D points.
inline PolymerShape polymer_shape(std::span<const Vec3> points) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (points.empty()) return {nan, nan, nan};
  Vec3 mean = Vec3::Zero();
  for (const auto& p : points) mean += p;
  mean /= double(points.size());
  Eigen::Matrix3d T = Eigen::Matrix3d::Zero();
  for (const auto& p : points) T += (p - mean) * (p - mean).transpose();
  T /= double(points.size());
  PolymerShape r;
  const double tr = T.trace();
  r.rg = std::sqrt(tr);
  if (!(tr > 0)) {
    r.asphericity = r.shape = nan;
    return r;
  }
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.compute(T, Eigen::EigenvaluesOnly);
  const Vec3 dev = eig.eigenvalues().array() - tr / 3;
  r.asphericity = 1.5 * dev.squaredNorm() / (tr * tr);
  r.shape = dev.prod() / std::pow(tr / 3, 3);
  return r;
}

/// Polymer order parameters of every vertex of a 3D snapshot.
inline PolymerShape polymer_shape(const FilamentSnapshot<3>& snapshot) {
  return polymer_shape(std::span<const Vec3>(snapshot.points));
}

}  // namespace acto
