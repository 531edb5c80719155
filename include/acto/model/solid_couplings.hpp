#pragma once
// SolidCouplings<Dim>: the stiffness terms between two solids that effects report, so that
// conjugate gradients can eliminate the solids exactly (integrate/solid_elimination.hpp).
#include <cstddef>
#include <vector>

#include <Eigen/Core>

#include "acto/object/objects.hpp"

namespace acto {

/// The terms K(i, j) of the force Jacobian between points of two different solids, as effects
/// report them (add_solid_couplings); terms within one body or on a fiber are ignored.
template <int Dim>
class SolidCouplings {
 public:
  struct Term {
    std::size_t solid_i, point_i, solid_j, point_j;  // points local to their solid
    Eigen::Matrix<double, Dim, Dim> k;
  };
  void reset(const Objects<Dim>& objects) {
    objects_ = &objects;
    terms_.clear();
  }
  void add(std::size_t i, std::size_t j, const Eigen::Matrix<double, Dim, Dim>& k) {
    const BodyRef& a = objects_->bodies()[objects_->body_index_of(i)];
    const BodyRef& b = objects_->bodies()[objects_->body_index_of(j)];
    if (a.kind != BodyRef::Kind::solid || b.kind != BodyRef::Kind::solid || a.index == b.index) return;
    terms_.push_back({a.index, i - a.first_point, b.index, j - b.first_point, k});
  }
  const std::vector<Term>& terms() const { return terms_; }

 private:
  const Objects<Dim>* objects_ = nullptr;
  std::vector<Term> terms_;
};

}  // namespace acto
