#pragma once
// Right-preconditioned BiCGStab (van der Vorst, SIAM J. Sci. Stat. Comput. 13, 631, 1992),
// matrix-free, stopping on the infinity norm of the true residual as Cytosim does
// (docs/numerics.md).
#include <algorithm>
#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "acto/integrate/krylov_result.hpp"

namespace acto {

/// Marks an unpreconditioned solve: the iteration then skips the copies M⁻¹v = v.
struct IdentityPreconditioner {};

/// The vectors of a BiCGStab solve, kept between solves by a caller that solves every step
/// (as ConjugateGradientWorkspace, integrate/conjugate_gradient.hpp).
struct BiCGStabWorkspace {
  Eigen::VectorXd r, r0, p, v, s, t, ph, sh;
};

namespace detail {
// The vectors of a solve from r = b: r₀ = r, p = v = 0, and s, t (and their preconditioned
// images, `preconditioned`) sized.
inline void start_bicgstab(BiCGStabWorkspace& work, bool preconditioned) {
  const Eigen::Index n = work.r.size();
  work.r0 = work.r;
  work.p.setZero(n);
  work.v.setZero(n);
  work.s.resize(n);
  work.t.resize(n);
  if (preconditioned) {
    work.ph.resize(n);
    work.sh.resize(n);
  }
}
}  // namespace detail

/// Solves A x = b from x = 0; apply(v, out): out = A v; precondition(v, out): out ≈ A⁻¹ v (or
/// IdentityPreconditioner{}). Stops when ‖r‖∞ ≤ threshold or after max_iterations (converged =
/// false), or when the residual stops being finite.
template <class Apply, class Precondition>
KrylovResult bicgstab(BiCGStabWorkspace& work, Apply&& apply, Precondition&& precondition, const Eigen::VectorXd& b,
                      Eigen::VectorXd& x, double threshold, int max_iterations) {
  constexpr bool identity = std::is_same_v<std::decay_t<Precondition>, IdentityPreconditioner>;
  const Eigen::Index n = b.size();
  x.setZero(n);
  KrylovResult result;
  Eigen::VectorXd &r = work.r, &r0 = work.r0, &p = work.p, &v = work.v, &s = work.s, &t = work.t, &ph = work.ph, &sh = work.sh;
  r = b;
  result.residual = n ? r.lpNorm<Eigen::Infinity>() : 0.0;
  if (!(result.residual > threshold)) {
    result.converged = std::isfinite(result.residual);
    return result;
  }
  detail::start_bicgstab(work, !identity);
  double rho = 1, alpha = 1, omega = 1;
  double rho_next = r0.dot(r);
  auto restart = [&] {
    r0 = r;
    p.setZero();
    v.setZero();
    rho = alpha = omega = 1;
    rho_next = r0.dot(r);
  };
  bool restarted = false;
  while (result.iterations < max_iterations) {
    ++result.iterations;
    if (rho_next == 0 || !std::isfinite(rho_next)) {
      if (!std::isfinite(rho_next)) break;
      restart();  // breakdown: a new shadow residual from the current residual
      continue;
    }
    const double beta = (rho_next / rho) * (alpha / omega);
    rho = rho_next;
    p = r + beta * (p - omega * v);
    const Eigen::VectorXd* pp = &p;
    if constexpr (!identity) {
      precondition(p, ph);
      pp = &ph;
    }
    apply(*pp, v);
    const double r0v = r0.dot(v);
    if (!std::isfinite(r0v)) break;
    if (r0v == 0) {
      // Breakdown (r₀ ⊥ A p, met near the roundoff floor): restart once from the current
      // residual; a second breakdown in a row ends the solve.
      if (restarted) break;
      restart();
      restarted = true;
      continue;
    }
    restarted = false;
    alpha = rho / r0v;
    s = r - alpha * v;
    const double s_norm = s.lpNorm<Eigen::Infinity>();
    if (s_norm <= threshold) {
      x += alpha * *pp;
      r = s;
      result.residual = s_norm;
      result.converged = true;
      return result;
    }
    const Eigen::VectorXd* ss = &s;
    if constexpr (!identity) {
      precondition(s, sh);
      ss = &sh;
    }
    apply(*ss, t);
    const double tt = t.squaredNorm();
    omega = tt > 0 ? t.dot(s) / tt : 0.0;
    x += alpha * *pp + omega * *ss;
    r = s - omega * t;
    rho_next = r0.dot(r);
    result.residual = r.lpNorm<Eigen::Infinity>();
    if (!std::isfinite(result.residual)) break;
    if (result.residual <= threshold) {
      result.converged = true;
      return result;
    }
    if (omega == 0) restart();
  }
  return result;
}

/// The same with vectors of its own, for a single solve.
template <class Apply, class Precondition>
KrylovResult bicgstab(Apply&& apply, Precondition&& precondition, const Eigen::VectorXd& b, Eigen::VectorXd& x,
                      double threshold, int max_iterations) {
  BiCGStabWorkspace work;
  return bicgstab(work, apply, precondition, b, x, threshold, max_iterations);
}

}  // namespace acto
