#pragma once
// Conjugate gradients for the implicit step (I − c M K) x = b, c = θτ, where the mobility M is
// symmetric positive semi-definite and the force Jacobian K symmetric negative semi-definite
// (the Hessian of the elastic energies; docs/numerics.md). On the range of M this operator is
// self-adjoint and positive in the inner product ⟨u, v⟩ = uᵀM⁺v, so CG applies: it is PCG
// (Hestenes & Stiefel 1952; Saad, Iterative Methods, 2nd ed., Alg. 9.1) on the symmetric
// system (M⁺ − cK) x = M⁺b with M as preconditioner (or the bodies' exact blocks,
// integrate/body_block_preconditioner.hpp: one pass more per iteration). One stiffness product and one mobility
// pass per iteration, where BiCGStab takes two of each; M⁺ is applied once, to b.
//
// The preconditioned residual z = M r̃ is the residual b − A x of the original system, so the
// solve stops on the same ‖b − A x‖∞ ≤ threshold as BiCGStab (docs/numerics.md).
#include <cmath>
#include <cstddef>
#include <limits>
#include <type_traits>

#include <Eigen/Core>

#include "acto/core/parallel.hpp"
#include "acto/core/vector_ops.hpp"
#include "acto/integrate/krylov_result.hpp"

namespace acto {

/// The preconditioner of conjugate_gradient when none is given: the mobility M itself.
struct MobilityPreconditioner {};

/// The vectors of a conjugate-gradient solve. A caller that solves every step keeps one between
/// solves: allocated afresh per solve, vectors over glibc's mmap threshold (128 KiB) are mapped
/// from the system at each call and faulted in page by page.
struct ConjugateGradientWorkspace {
  Eigen::VectorXd r, z, p, u, k, m, v;
};

namespace detail {
// The vector kernels below run on the threads of the enclosing with_threads (core/parallel.hpp),
// their values independent of the thread count (sums in fixed chunks, core/vector_ops.hpp).
inline constexpr std::size_t entries_per_task = 4096;
// pᵀ(u − ck) in one pass over p, u and k (two dot products read p twice); four partial sums
// per chunk (the chunk is a multiple of four long).
inline double curvature(const Eigen::VectorXd& p, const Eigen::VectorXd& u, const Eigen::VectorXd& k, double c) {
  return ordered_sum(std::size_t(p.size()), [&](std::size_t begin, std::size_t end) {
    const double *pd = p.data(), *ud = u.data(), *kd = k.data();
    const double cc = c;
    double sums[4] = {};
    std::size_t i = begin;
    for (; i + 4 <= end; i += 4)
      for (std::size_t l = 0; l < 4; ++l) sums[l] += pd[i + l] * (ud[i + l] - cc * kd[i + l]);
    for (; i < end; ++i) sums[0] += pd[i] * (ud[i] - cc * kd[i]);
    return (sums[0] + sums[1]) + (sums[2] + sums[3]);
  });
}
static_assert(reduction_chunk % 4 == 0);
// x += αp and r −= α(u − ck) in one pass (p read once): the same operations as two.
inline void advance(Eigen::VectorXd& x, Eigen::VectorXd& r, const Eigen::VectorXd& p, const Eigen::VectorXd& u,
                    const Eigen::VectorXd& k, double alpha, double c) {
  parallel_chunks(std::size_t(p.size()), entries_per_task, [&](std::size_t begin, std::size_t end) {
    // Locals: a store through xd could alias what the closure refers to, and the loop would
    // reload α and c after each store instead of running in vector lanes.
    double *xd = x.data(), *rd = r.data();
    const double *pd = p.data(), *ud = u.data(), *kd = k.data();
    const double a = alpha, cc = c;
    for (std::size_t i = begin; i < end; ++i) {
      xd[i] += a * pd[i];
      rd[i] -= a * (ud[i] - cc * kd[i]);
    }
  });
}
// u = a + βu and p = z + βp in one pass.
inline void next_direction(Eigen::VectorXd& u, Eigen::VectorXd& p, const Eigen::VectorXd& a, const Eigen::VectorXd& z,
                           double beta) {
  parallel_chunks(std::size_t(p.size()), entries_per_task, [&](std::size_t begin, std::size_t end) {
    double *ud = u.data(), *pd = p.data();  // locals, as in advance
    const double *ad = a.data(), *zd = z.data();
    const double b = beta;
    for (std::size_t i = begin; i < end; ++i) {
      ud[i] = ad[i] + b * ud[i];
      pd[i] = zd[i] + b * pd[i];
    }
  });
}
// With another preconditioner than M, the stopping test's M r is a pass of its own: taken only
// where ‖M r‖∞ ≈ ρ √(rᵀB r), ρ from the last test, says the threshold is near (within `margin`
// of it), or every `period` iterations, or after a drop of rᵀBr by 10⁸ in one iteration (a block
// exact for most of the residual), where rounding has a share in rᵀBr and ρ √(rᵀB r) no longer
// tracks ‖M r‖∞.
struct ResidualChecks {
  static constexpr double margin = 2.0;
  static constexpr int period = 8;
  // rᵀBr's rounding floor: the residual's components that B does not see (normal to the fibers'
  // constraints, of the order of the first residual) times z's rounding there (a fraction of ε
  // × the first rᵀBr where the blocks are exact).
  double floor = 0;
  double ratio = 0;  // ‖M r‖∞ / √(rᵀB r) at the last test
  int last = 0;      // the iteration of the last test
  bool due(int iteration, double next, double gamma, double threshold) const {
    return !(ratio * std::sqrt(next) > margin * threshold) || iteration - last >= period || next < 1e-8 * gamma;
  }
};
}  // namespace detail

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
  result.residual = parallel_max_abs(b);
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
  double gamma = parallel_dot(r, z);
  [[maybe_unused]] detail::ResidualChecks checks{64 * std::numeric_limits<double>::epsilon() * gamma,
                                                 result.residual / std::sqrt(gamma)};
  // The stopping test on the residual b − A x = v: true when the solve is over (converged, or
  // not finite, which the caller reports).
  auto over = [&](const Eigen::VectorXd& v) {
    result.residual = parallel_max_abs(v);
    result.converged = result.residual <= threshold;
    return result.converged || !std::isfinite(result.residual);
  };
  while (result.iterations < max_iterations) {
    ++result.iterations;
    stiffness(p, k);
    const double curvature = detail::curvature(p, u, k, c);
    if (!(curvature > 0) || !std::isfinite(gamma)) {
      result.breakdown = std::isfinite(curvature) && std::isfinite(gamma);
      if (!result.breakdown) result.residual = curvature + gamma;  // non-finite: reported as such
      return result;
    }
    const double alpha = gamma / curvature;
    detail::advance(x, r, p, u, k, alpha, c);
    double next;
    if constexpr (plain) {
      mobility(r, z);
      if (over(z)) return result;
      next = parallel_dot(r, z);
    } else {
      precondition(r, z, v);
      next = parallel_dot(r, z);
      // At its floor rᵀBr is rounding, which a tolerance near machine precision meets, or a block
      // exact to rounding (one iteration): the solve stops there, converged only if the last check
      // below passes, else the caller takes another path. Beyond it a direction of rounding noise
      // would get a huge step.
      if (!(next > checks.floor)) break;
      if (checks.due(result.iterations, next, gamma, threshold)) {
        checks.last = result.iterations;
        mobility(r, m);
        if (over(m)) return result;
        checks.ratio = result.residual / std::sqrt(next);
      }
    }
    const double beta = next / gamma;
    gamma = next;
    detail::next_direction(u, p, plain ? r : v, z, beta);
  }
  if constexpr (!plain) {
    if (checks.last != result.iterations) {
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
