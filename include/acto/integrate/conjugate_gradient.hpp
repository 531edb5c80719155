#pragma once
// Conjugate gradients for the implicit step (I − c M K) x = b, c = θτ, where the mobility M is
// symmetric positive semi-definite and the force Jacobian K symmetric negative semi-definite
// (the Hessian of the elastic energies, SPEC §2). On the range of M this operator is
// self-adjoint and positive in the inner product ⟨u, v⟩ = uᵀM⁺v, so CG applies: it is PCG
// (Hestenes & Stiefel 1952; Saad, Iterative Methods, 2nd ed., Alg. 9.1) on the symmetric
// system (M⁺ − cK) x = M⁺b with M as preconditioner (or the bodies' exact blocks,
// integrate/body_block_preconditioner.hpp: one pass more per iteration). One stiffness product and one mobility
// pass per iteration, where BiCGStab takes two of each; M⁺ is applied once, to b.
//
// The preconditioned residual z = M r̃ is the residual b − A x of the original system, so the
// solve stops on the same ‖b − A x‖∞ ≤ threshold as BiCGStab (SPEC §2).
#include <cmath>
#include <type_traits>

#include <Eigen/Core>

#include "acto/integrate/bicgstab.hpp"

namespace acto {

/// The preconditioner of conjugate_gradient when none is given: the mobility M itself.
struct MobilityPreconditioner {};

/// Solves (I − c M K) x = b from x = 0, given preimage with M·preimage = b (b must lie in the
/// range of M). stiffness(v, out): out = K v; mobility(f, out): out = M f; precondition(r, z, u):
/// z = B r with B symmetric positive definite on the range of M and mapping into it, and
/// u = M⁺z (integrate/body_block_preconditioner.hpp), or MobilityPreconditioner{} for B = M (then
/// z is the residual itself and u = r: one pass fewer). Stops when ‖b − A x‖∞ ≤ threshold or after
/// max_iterations. The result's `breakdown` is set when a direction has pᵀÃp ≤ 0 (K not negative
/// semi-definite, or not symmetric): the caller solves otherwise.
template <class Stiffness, class Mobility, class Precondition = MobilityPreconditioner>
KrylovResult conjugate_gradient(Stiffness&& stiffness, Mobility&& mobility, double c, const Eigen::VectorXd& b,
                                const Eigen::VectorXd& preimage, Eigen::VectorXd& x, double threshold, int max_iterations,
                                Precondition&& precondition = {}) {
  constexpr bool plain = std::is_same_v<std::decay_t<Precondition>, MobilityPreconditioner>;
  const Eigen::Index n = b.size();
  x.setZero(n);
  KrylovResult result;
  result.residual = n ? b.lpNorm<Eigen::Infinity>() : 0.0;
  if (!(result.residual > threshold)) {
    result.converged = std::isfinite(result.residual);
    return result;
  }
  // r: residual of the symmetric system; z = B r; u = M⁺p, carried along (M⁺z = r up to
  // components outside the range of M when B = M, and only u's products with vectors in that
  // range are used, so those components do no harm); m = M r, the residual b − A x.
  Eigen::VectorXd r = preimage, z, p, u, k(n), m, v;
  if constexpr (plain) {
    z = b;
    u = preimage;
  } else {
    precondition(r, z, u);
    m.resize(n);
  }
  p = z;
  double gamma = r.dot(z);
  while (result.iterations < max_iterations) {
    ++result.iterations;
    stiffness(p, k);
    const double curvature = p.dot(u) - c * p.dot(k);
    if (!(curvature > 0) || !std::isfinite(gamma)) {
      result.breakdown = std::isfinite(curvature) && std::isfinite(gamma);
      if (!result.breakdown) result.residual = curvature + gamma;  // non-finite: reported as such
      return result;
    }
    const double alpha = gamma / curvature;
    x += alpha * p;
    r -= alpha * (u - c * k);
    Eigen::VectorXd& residual = plain ? z : m;
    mobility(r, residual);
    result.residual = residual.template lpNorm<Eigen::Infinity>();
    if (!std::isfinite(result.residual)) return result;
    if (result.residual <= threshold) {
      result.converged = true;
      return result;
    }
    if constexpr (!plain) precondition(r, z, v);
    const double next = r.dot(z);
    const double beta = next / gamma;
    gamma = next;
    if constexpr (plain) u = r + beta * u;
    else u = v + beta * u;
    p = z + beta * p;
  }
  return result;
}

}  // namespace acto
