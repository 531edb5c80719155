#pragma once
// FiberTranslations<Dim>: a coarse space for conjugate gradients preconditioned by the bodies'
// blocks (the solids eliminated, or, without solids, every body's), the rigid translations of
// every fiber. The fibers' blocks (body_block_preconditioner.hpp) leave out every
// term that joins two fibers, so the slow modes of the network are fibers moving against one
// another through their couples; the two-level additive preconditioner
//     z = B r + W E⁻¹ Wᵀ r,   E ≈ Wᵀ (M⁺ − cK) W,
// W's columns each fiber's translation along one axis (Nicolaides, SIAM J. Numer. Anal. 24, 355,
// 1987; Toselli & Widlund, Domain Decomposition Methods, 2005, §2.2), corrects them at the cost of
// one sparse solve of one unknown per fiber and axis. E is formed from the springs alone, the
// solids held still: a fiber's drag ξ and the translation stiffness of its own block, −Σᵢⱼ K̄ᵢⱼ
// (every spring to a solid, the confinement; bending gives none), and the springs between two
// fibers, which the effects report (add_fiber_couplings, model/effect.hpp) by the mean of their
// trace, so E = Ẽ ⊗ I: one scalar factor serves every axis. For a negative semi-definite K it is
// Wᵀ(M⁺ − cK_yy)W averaged over the axes, symmetric positive definite, and for springs an
// M-matrix (−ck off the diagonal, dominated by it), where its incomplete factor IC(0) exists
// (incomplete_ldlt.hpp). B + W Ẽ⁻¹ Wᵀ is then a valid CG preconditioner whatever E leaves out
// (the solids' part of the Schur complement, anisotropy, IC(0)'s dropped fill): those cost
// iterations, not correctness. A translation satisfies the fibers' constraints, so u = M⁺z gains
// (ξ/n) W Ẽ⁻¹ Wᵀ r. On the paper scene's late, condensed states it saves about a third of the
// eliminated path's iterations, IC(0) as well as an exact factor at a small part of its cost.
#include <algorithm>
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "acto/model/block_stiffness.hpp"
#include "acto/integrate/incomplete_ldlt.hpp"
#include "acto/model/fiber_couplings.hpp"
#include "acto/model/link_spring.hpp"
#include "acto/object/objects.hpp"

namespace acto {

template <int Dim>
class FiberTranslations {
 public:
  /// Forms and factors E for vectors holding the fibers' coordinates, fiber body b's from
  /// first_coordinate(b): `blocks` the fibers' per-axis blocks (before factor_fibers, which may
  /// reuse them), `couplings` the springs between fibers, c = θτ. False when E is not positive
  /// definite (a stiffness that is not negative semi-definite): the caller does without.
  template <class FirstCoordinate>
  bool factor(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, const FiberCouplings<Dim>& couplings, double c,
              FirstCoordinate&& first_coordinate) {
    const auto& bodies = objects.bodies();
    fibers_.clear();
    body_of_fiber_.assign(objects.num_fibers(), 0);
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (bodies[b].kind != BodyRef::Kind::fiber) continue;
      const auto fiber = objects.fiber(bodies[b].index);
      const auto block = blocks.block(b);
      fibers_.push_back({b, first_coordinate(b), static_cast<std::size_t>(fiber.num_points()),
                         fiber.drag() / fiber.num_points(), fiber.drag() - c * block.sum()});
      body_of_fiber_[bodies[b].index] = fibers_.size() - 1;
    }
    factor_.reset(fibers_.size());
    for (std::size_t f = 0; f < fibers_.size(); ++f) factor_.add_diagonal(f, fibers_[f].diagonal);
    // E(a, b) = −c Σ K̄(a, b)
    for (const auto& t : couplings.terms()) factor_.add(body_of_fiber_[t.fiber_a], body_of_fiber_[t.fiber_b], -c * t.k);
    if (!factor_.factor()) return false;
    loads_.resize(Dim * fibers_.size());
    shift_.resize(Dim * bodies.size());
    return true;
  }
  /// E⁻¹ Wᵀ r, each fiber's translation, Dim values per body at Dim × its body index (the
  /// solids' unset): the shift that BodyBlockPreconditioner::apply adds to the fibers' blocks'
  /// z in its own pass. Valid until the next call.
  const double* translations(const Eigen::VectorXd& r) const {
    for (std::size_t f = 0; f < fibers_.size(); ++f) {
      const Fiber& e = fibers_[f];
      double sum[Dim] = {};
      const double* x = r.data() + e.first;
      for (std::size_t p = 0; p < e.points; ++p)
        for (int d = 0; d < Dim; ++d) sum[d] += x[Dim * p + d];
      for (int d = 0; d < Dim; ++d) loads_[Dim * f + d] = sum[d];
    }
    factor_.solve<Dim>(loads_.data(), loads_.data());
    for (std::size_t f = 0; f < fibers_.size(); ++f)
      for (int d = 0; d < Dim; ++d) shift_[Dim * fibers_[f].body + d] = loads_[Dim * f + d];
    return shift_.data();
  }
  /// z += W E⁻¹ Wᵀ r and u += M⁺ W E⁻¹ Wᵀ r (r, z, u: the fibers' coordinates).
  void add(const Eigen::VectorXd& r, Eigen::VectorXd& z, Eigen::VectorXd& u) const {
    const double* t = translations(r);
    for (const Fiber& e : fibers_) {
      double *zd = z.data() + e.first, *ud = u.data() + e.first;
      for (std::size_t p = 0; p < e.points; ++p)
        for (int d = 0; d < Dim; ++d) {
          zd[Dim * p + d] += t[Dim * e.body + d];
          ud[Dim * p + d] += e.drag_per_point * t[Dim * e.body + d];
        }
    }
  }
  /// Entries of E's factor below the diagonal (IC(0): E's own, no fill): its cost.
  std::size_t factor_size() const { return factor_.lower_entries(); }
  std::size_t size() const { return fibers_.size(); }

 private:
  struct Fiber {
    std::size_t body, first, points;
    double drag_per_point;  // ξ/n: M⁺ on the fiber's translations
    double diagonal;        // E(f, f) = ξ − c Σᵢⱼ K̄ᵢⱼ
  };
  std::vector<Fiber> fibers_;
  std::vector<std::size_t> body_of_fiber_;  // fiber index → position in fibers_
  IncompleteLDLT factor_;
  mutable std::vector<double> loads_;  // Wᵀr by fiber, then E⁻¹Wᵀr
  mutable std::vector<double> shift_;  // E⁻¹Wᵀr by body
};

}  // namespace acto
