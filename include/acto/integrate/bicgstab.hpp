#pragma once
// Right-preconditioned BiCGStab (van der Vorst, SIAM J. Sci. Stat. Comput. 13, 631, 1992),
// matrix-free, stopping on the infinity norm of the true residual as Cytosim does (SPEC §2).
#include <cmath>

#include <Eigen/Core>

namespace acto {

struct KrylovResult {
  int iterations = 0;
  double residual = 0;  ///< ‖b − A x‖∞ at exit
  bool converged = false;
};

/// Solves A x = b from x = 0; apply(v, out): out = A v; precondition(v, out): out ≈ A⁻¹ v.
/// Stops when ‖r‖∞ ≤ threshold or after max_iterations (converged = false), or when the
/// residual stops being finite.
template <class Apply, class Precondition>
KrylovResult bicgstab(Apply&& apply, Precondition&& precondition, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                      double threshold, int max_iterations) {
  const Eigen::Index n = b.size();
  x.setZero(n);
  KrylovResult result;
  Eigen::VectorXd r = b;
  result.residual = n ? r.lpNorm<Eigen::Infinity>() : 0.0;
  if (!(result.residual > threshold)) {
    result.converged = std::isfinite(result.residual);
    return result;
  }
  Eigen::VectorXd r0 = r, p = Eigen::VectorXd::Zero(n), v = Eigen::VectorXd::Zero(n), ph(n), s(n), sh(n), t(n);
  double rho = 1, alpha = 1, omega = 1;
  while (result.iterations < max_iterations) {
    ++result.iterations;
    const double rho_next = r0.dot(r);
    if (rho_next == 0 || !std::isfinite(rho_next)) {
      // Breakdown: restart the shadow residual from the current residual.
      r0 = r;
      p.setZero();
      v.setZero();
      rho = alpha = omega = 1;
      if (!std::isfinite(rho_next)) break;
      continue;
    }
    const double beta = (rho_next / rho) * (alpha / omega);
    rho = rho_next;
    p = r + beta * (p - omega * v);
    precondition(p, ph);
    apply(ph, v);
    const double r0v = r0.dot(v);
    if (r0v == 0 || !std::isfinite(r0v)) break;
    alpha = rho / r0v;
    s = r - alpha * v;
    const double s_norm = s.lpNorm<Eigen::Infinity>();
    if (s_norm <= threshold) {
      x += alpha * ph;
      r = s;
      result.residual = s_norm;
      result.converged = true;
      return result;
    }
    precondition(s, sh);
    apply(sh, t);
    const double tt = t.squaredNorm();
    omega = tt > 0 ? t.dot(s) / tt : 0.0;
    x += alpha * ph + omega * sh;
    r = s - omega * t;
    result.residual = r.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(result.residual)) break;
    if (result.residual <= threshold) {
      result.converged = true;
      return result;
    }
    if (omega == 0) {
      r0 = r;
      p.setZero();
      v.setZero();
      rho = alpha = omega = 1;
    }
  }
  return result;
}

}  // namespace acto
