#pragma once
// FiberCouplings<Dim>: the translation stiffness between two fibers that effects report, for the
// fibers' coarse space (integrate/fiber_translations.hpp).
#include <cstddef>
#include <vector>

#include "acto/model/link_spring.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// The translation stiffness between two different fibers, as effects report it
/// (add_fiber_couplings): Σ K̄(i, j) over point i on one fiber and point j on the other, K̄ the
/// mean of the Jacobian's trace (the per-axis form); terms within a body or on a solid are ignored.
template <int Dim>
class FiberCouplings {
 public:
  struct Term {
    std::size_t fiber_a, fiber_b;
    double k;  ///< Σ K̄(i, j): +k for a spring of stiffness k (its ends' weights sum to −1 and 1)
  };
  void reset(const Objects<Dim>& objects) {
    objects_ = &objects;
    terms_.clear();
  }
  /// K̄(i, j) += k for points i and j.
  void add(std::size_t i, std::size_t j, double k) {
    const BodyRef& a = objects_->bodies()[objects_->body_index_of(i)];
    const BodyRef& b = objects_->bodies()[objects_->body_index_of(j)];
    if (a.kind != BodyRef::Kind::fiber || b.kind != BodyRef::Kind::fiber || a.index == b.index) return;
    terms_.push_back({a.index, b.index, k});
  }
  /// A spring between two fibers of mean stiffness `k` (k for an isotropic one, tr G / Dim else):
  /// its ends' coefficients sum to −1 on end a and 1 on end b, so Σ K̄(a, b) = −(−1)(1) k.
  void add_link(const LinkSpring& link, double k) { add(link.a.point, link.b.point, k); }
  const std::vector<Term>& terms() const { return terms_; }

 private:
  const Objects<Dim>* objects_ = nullptr;
  std::vector<Term> terms_;
};

}  // namespace acto
