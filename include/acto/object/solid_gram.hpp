#pragma once
// SolidGram<Dim>: JᵀJ of a solid's rigid motions and its solve, J the points' rigid Jacobians
// [I  A(rᵢ)] at their arms rᵢ about the solid's centre (docs/numerics.md).
#include <cmath>
#include <cstddef>
#include <span>

#include <Eigen/Dense>

#include "acto/core/vector.hpp"

namespace acto {

/// Solves (JᵀJ) y = q for one solid, JᵀJ = Σᵢ JᵢᵀJᵢ at this step's arms rᵢ = xᵢ − c, through
/// the Schur complement of its translation block n·I: with s = Σ rᵢ, the rotation solves
/// S y_r = q_r − s × q_t / n, S = Σ (|rᵢ|² I − rᵢrᵢᵀ) + [s]×²/n (the inertia of the points
/// about their centroid), then y_t = (q_t + s × y_r)/n. S is singular only for rotations that
/// move no point (about a collinear solid's axis, or any for a single point): adding their
/// projector gives the pseudo-inverse's answer for the loads Jᵀf, which have no such part.
template <int Dim>
class SolidGram {
 public:
  static constexpr int rotations = rotation_dofs<Dim>;
  static constexpr int rigid_dofs = rigid_body_dofs<Dim>;
  using RigidVector = Eigen::Matrix<double, rigid_dofs, 1>;
  using RigidSquare = Eigen::Matrix<double, rigid_dofs, rigid_dofs>;

  SolidGram() = default;
  /// Of a solid's points' arms about its centre (Objects::solid_arms).
  explicit SolidGram(std::span<const Vec<Dim>> arms) {
    n_ = static_cast<double>(arms.size());
    s_.setZero();
    for (const auto& r : arms) s_ += r;
    const Vec<Dim> centroid = s_ / n_;
    // Σ |r|² I − r rᵀ, summed in scalars (the upper triangle, mirrored): summed as Eigen
    // matrices, the compiler packed the entries through the stack, which stalled on store
    // forwarding.
    double sum[Dim][Dim] = {};
    double reach = 0;
    Vec<Dim> far = Vec<Dim>::Zero();
    for (const auto& arm : arms) {
      const Vec<Dim> r = arm - centroid;
      const double squared = r.squaredNorm();
      if constexpr (Dim == 3) {
        for (int i = 0; i < Dim; ++i) {
          sum[i][i] += squared - r[i] * r[i];
          for (int j = i + 1; j < Dim; ++j) sum[i][j] += 0.0 - r[i] * r[j];  // 0 − rᵢrⱼ: as |r|² I − r rᵀ had it
        }
      } else {
        sum[0][0] += squared;
      }
      if (squared > reach) reach = (far = r).squaredNorm();
    }
    Rotation inertia;
    for (int i = 0; i < Rotation::RowsAtCompileTime; ++i)
      for (int j = 0; j < Rotation::RowsAtCompileTime; ++j) inertia(i, j) = i <= j ? sum[i][j] : sum[j][i];
    if (reach == 0) inertia += Rotation::Identity();
    else if constexpr (Dim == 3) {
      const Vec<Dim> axis = far / std::sqrt(reach);
      bool collinear = true;
      for (const auto& arm : arms) collinear = collinear && (arm - centroid).cross(axis).squaredNorm() <= 1e-18 * reach;
      if (collinear) inertia.noalias() += reach * axis * axis.transpose();
    }
    inertia_ = inertia;
    inverse_ = inertia.inverse();
  }
  /// JᵀJ itself, with the same motionless rotations made to count: the matrix solve() inverts.
  RigidSquare matrix() const {
    RigidSquare m = RigidSquare::Zero();
    m.template topLeftCorner<Dim, Dim>().diagonal().setConstant(n_);
    if constexpr (Dim == 3) {
      Eigen::Matrix3d sx;
      sx << 0, -s_[2], s_[1], s_[2], 0, -s_[0], -s_[1], s_[0], 0;
      m.template topRightCorner<3, 3>() = -sx;
      m.template bottomLeftCorner<3, 3>() = sx;
      m.template bottomRightCorner<3, 3>() = inertia_ - sx * sx / n_;
    } else {
      const Vec<2> u(-s_[1], s_[0]);
      m.template topRightCorner<2, 1>() = u;
      m.template bottomLeftCorner<1, 2>() = u.transpose();
      m(2, 2) = inertia_(0, 0) + u.squaredNorm() / n_;
    }
    return m;
  }
  RigidVector solve(const RigidVector& q) const {
    const Vec<Dim> qt = q.template head<Dim>();
    RigidVector y;
    if constexpr (Dim == 3) {
      y.template tail<3>() = inverse_ * (q.template tail<3>() - s_.cross(qt) / n_);
      y.template head<3>() = (qt + s_.cross(Vec<3>(y.template tail<3>()))) / n_;
    } else {
      // 2D: J_i = [I, perp(rᵢ)], perp(r) = (−r_y, r_x); the coupling is perp(s).
      const Vec<2> u(-s_[1], s_[0]);
      y[2] = inverse_(0, 0) * (q[2] - u.dot(qt) / n_);
      y.template head<2>() = (qt - u * y[2]) / n_;
    }
    return y;
  }

 private:
  using Rotation = Eigen::Matrix<double, rotations, rotations>;
  double n_ = 1;
  Vec<Dim> s_ = Vec<Dim>::Zero();
  Rotation inertia_ = Rotation::Identity(), inverse_ = Rotation::Identity();
};

}  // namespace acto
