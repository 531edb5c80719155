#pragma once
// KrylovResult: what a Krylov solve (integrate/bicgstab.hpp, conjugate_gradient.hpp) did.

namespace acto {

struct KrylovResult {
  int iterations = 0;
  double residual = 0;  ///< ‖b − A x‖∞ at exit
  bool converged = false;
  bool breakdown = false;  ///< conjugate gradients: a direction with pᵀÃp ≤ 0 ended the solve
};

}  // namespace acto
