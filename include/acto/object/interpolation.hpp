#pragma once
// A point of the scene given as a linear interpolation between two consecutive stored points.
#include <cstddef>

#include "acto/core/vector.hpp"

namespace acto {

/// Position (1 − weight)·x[point] + weight·x[point + 1]; weight = 0 names a stored point itself
/// (a solid's anchor, a fiber vertex). Hands on fibers and link springs are written with it.
struct Interpolation {
  std::size_t point = 0;  ///< index of the first stored point
  double weight = 0;      ///< in [0, 1]

  /// The interpolated position on raw coordinates x (out: Dim values), for inner loops.
  template <int Dim>
  void position(const double* x, double* out) const {
    const double* a = x + Dim * point;
    for (int k = 0; k < Dim; ++k) out[k] = weight == 0 ? a[k] : (1 - weight) * a[k] + weight * a[Dim + k];
  }
  /// The same position in the flat coordinate vector x.
  template <int Dim>
  Vec<Dim> position(const Eigen::VectorXd& x) const {
    Vec<Dim> out;
    position<Dim>(x.data(), out.data());
    return out;
  }
};

}  // namespace acto
