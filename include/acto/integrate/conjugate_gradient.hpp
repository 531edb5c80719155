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
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "acto/integrate/bicgstab.hpp"

namespace acto {

/// The preconditioner of conjugate_gradient when none is given: the mobility M itself.
struct MobilityPreconditioner {};

/// The vectors of a conjugate-gradient solve. A caller that solves every step keeps one between
/// solves: allocated afresh per solve, the body blocks' seven vectors of 39,000 entries (the
/// paper scene) were mapped from the system at each call and faulted in page by page, ~435 page
/// faults and ~1.9 ms of kernel time per step (glibc serves blocks over its mmap threshold,
/// 128 KiB, by mmap; whether a freed block raises that threshold depends on the heap's layout).
struct ConjugateGradientWorkspace {
  Eigen::VectorXd r, z, p, u, k, m, v;
};

/// Solves (I − c M K) x = b from x = 0, given preimage with M·preimage = b (b must lie in the
/// range of M). stiffness(v, out): out = K v; mobility(f, out): out = M f; precondition(r, z, u):
/// z = B r with B symmetric positive definite on the range of M and mapping into it, and
/// u = M⁺z (integrate/body_block_preconditioner.hpp), or MobilityPreconditioner{} for B = M (then
/// z is the residual itself and u = r: one pass fewer). Stops when ‖b − A x‖∞ ≤ threshold or after
/// max_iterations. The result's `breakdown` is set when a direction has pᵀÃp ≤ 0 (K not negative
/// semi-definite, or not symmetric): the caller solves otherwise.
template <class Stiffness, class Mobility, class Precondition = MobilityPreconditioner>
KrylovResult conjugate_gradient(ConjugateGradientWorkspace& work, Stiffness&& stiffness, Mobility&& mobility, double c,
                                const Eigen::VectorXd& b, const Eigen::VectorXd& preimage, Eigen::VectorXd& x,
                                double threshold, int max_iterations, Precondition&& precondition = {}) {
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
  Eigen::VectorXd &r = work.r, &z = work.z, &p = work.p, &u = work.u, &k = work.k, &m = work.m, &v = work.v;
  r = preimage;
  k.resize(n);
  if constexpr (plain) {
    z = b;
    u = preimage;
  } else {
    precondition(r, z, u);
    m.resize(n);
  }
  p = z;
  double gamma = r.dot(z);
  // rᵀBr's rounding floor: the residual's components that B does not see (normal to the fibers'
  // constraints, of the order of the first residual) times z's rounding there; measured at
  // 0.3–0.6 ε × the first rᵀBr where the blocks are exact.
  [[maybe_unused]] const double floor = 64 * std::numeric_limits<double>::epsilon() * gamma;
  [[maybe_unused]] double ratio = result.residual / std::sqrt(gamma);  // blocked: ‖M r‖∞ / √(rᵀB r) at the last test
  [[maybe_unused]] int last_check = 0;
  // With another preconditioner than M, the residual's test waits until its estimate is within
  // check_margin × threshold, or for check_period iterations since the last.
  [[maybe_unused]] constexpr double check_margin = 2.0;
  [[maybe_unused]] constexpr int check_period = 8;
  // The stopping test on the residual b − A x = v: true when the solve is over (converged, or
  // not finite, which the caller reports).
  auto over = [&](const Eigen::VectorXd& v) {
    result.residual = v.template lpNorm<Eigen::Infinity>();
    result.converged = result.residual <= threshold;
    return result.converged || !std::isfinite(result.residual);
  };
  while (result.iterations < max_iterations) {
    ++result.iterations;
    stiffness(p, k);
    // pᵀ(u − ck) in one pass over p, u and k (two dot products read p twice).
    double curvature = 0;
    {
      const double *pd = p.data(), *ud = u.data(), *kd = k.data();
      double sums[4] = {};
      Eigen::Index i = 0;
      for (; i + 4 <= n; i += 4)
        for (int l = 0; l < 4; ++l) sums[l] += pd[i + l] * (ud[i + l] - c * kd[i + l]);
      for (; i < n; ++i) sums[0] += pd[i] * (ud[i] - c * kd[i]);
      curvature = (sums[0] + sums[1]) + (sums[2] + sums[3]);
    }
    if (!(curvature > 0) || !std::isfinite(gamma)) {
      result.breakdown = std::isfinite(curvature) && std::isfinite(gamma);
      if (!result.breakdown) result.residual = curvature + gamma;  // non-finite: reported as such
      return result;
    }
    const double alpha = gamma / curvature;
    // x += αp and r −= α(u − ck) in one pass (p read once): the same operations as two.
    {
      double *xd = x.data(), *rd = r.data();
      const double *pd = p.data(), *ud = u.data(), *kd = k.data();
      for (Eigen::Index i = 0; i < n; ++i) {
        xd[i] += alpha * pd[i];
        rd[i] -= alpha * (ud[i] - c * kd[i]);
      }
    }
    double next;
    if constexpr (plain) {
      mobility(r, z);
      if (over(z)) return result;
      next = r.dot(z);
    } else {
      precondition(r, z, v);
      next = r.dot(z);
      // At its floor rᵀBr is rounding, which a tolerance near machine precision meets (tested at
      // 10⁻⁶ × the Brownian step), or a block exact to rounding (one iteration); the solve stops
      // there, converged only if the last check below passes, else the caller takes another path.
      // Beyond it a direction of rounding noise would get a step of 10¹³ (seen with a kernel that
      // rounded otherwise).
      if (!(next > floor)) break;
      // The stopping test's M r is a pass of its own: taken only where ‖M r‖∞ ≈ ρ √(rᵀB r),
      // ρ from the last test, says the threshold is near, or every check_period iterations, or
      // after a drop of rᵀBr by 10⁸ in one iteration (a block exact for most of the residual),
      // where rounding has a share in rᵀBr and ρ √(rᵀB r) no longer tracks ‖M r‖∞.
      const bool due = !(ratio * std::sqrt(next) > check_margin * threshold) ||
                       result.iterations - last_check >= check_period || next < 1e-8 * gamma;
      if (due) {
        last_check = result.iterations;
        mobility(r, m);
        if (over(m)) return result;
        ratio = result.residual / std::sqrt(next);
      }
    }
    const double beta = next / gamma;
    gamma = next;
    // u = (r or v) + βu and p = z + βp in one pass.
    {
      const double* ad = plain ? r.data() : v.data();
      const double* zd = z.data();
      double *ud = u.data(), *pd = p.data();
      for (Eigen::Index i = 0; i < n; ++i) {
        ud[i] = ad[i] + beta * ud[i];
        pd[i] = zd[i] + beta * pd[i];
      }
    }
  }
  if constexpr (!plain) {
    if (last_check != result.iterations) {
      mobility(r, m);
      over(m);  // the residual reported; converged only if this very iterate passes
    }
  }
  return result;
}

/// The same with vectors of its own, for a single solve.
template <class Stiffness, class Mobility, class Precondition = MobilityPreconditioner>
KrylovResult conjugate_gradient(Stiffness&& stiffness, Mobility&& mobility, double c, const Eigen::VectorXd& b,
                                const Eigen::VectorXd& preimage, Eigen::VectorXd& x, double threshold, int max_iterations,
                                Precondition&& precondition = {}) {
  ConjugateGradientWorkspace work;
  return conjugate_gradient(work, stiffness, mobility, c, b, preimage, x, threshold, max_iterations, precondition);
}

}  // namespace acto
