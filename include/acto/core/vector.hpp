#pragma once
// Fixed-size vector types on Eigen, and maps of points inside the flat coordinate storage.
#include <Eigen/Core>

namespace acto {

/// A point or direction in Dim dimensions (µm).
template <int Dim>
using Vec = Eigen::Matrix<double, Dim, 1>;
using Vec2 = Vec<2>;
using Vec3 = Vec<3>;

/// A view of one point inside a scene's flat coordinate vector.
template <int Dim>
using PointMap = Eigen::Map<Vec<Dim>>;
template <int Dim>
using ConstPointMap = Eigen::Map<const Vec<Dim>>;

/// Coordinates of every point of a scene, point after point (x0 y0 z0 x1 y1 z1 ...).
using Coordinates = Eigen::VectorXd;

/// Whether every entry is finite, in one vectorised pass: x·0 is 0 for a finite x and NaN for an
/// infinite or NaN one, and a NaN term makes the sum NaN. (Eigen's allFinite tests entry by entry,
/// unvectorised, and the step checks the whole scene three times.)
inline bool all_finite(const Eigen::VectorXd& x) { return (x.array() * 0.0).sum() == 0.0; }

template <int Dim>
concept valid_dimension = (Dim == 2 || Dim == 3);

/// A rigid body's rotational degrees of freedom in Dim dimensions (3 in 3D, 1 in 2D), and all of
/// its rigid ones (translations then rotations).
template <int Dim>
inline constexpr int rotation_dofs = Dim == 3 ? 3 : 1;
template <int Dim>
inline constexpr int rigid_body_dofs = Dim + rotation_dofs<Dim>;

}  // namespace acto
