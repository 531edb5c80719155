#pragma once
// BlockStiffness<Dim>: the part of the force Jacobian ∂f/∂x that couples points of the same
// body, as one dense block per body. The block preconditioner inverts I − dt μP K_body for
// each body (Nedelec & Foethke 2007, §3: per-fiber blocks).
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "acto/object/objects.hpp"

namespace acto {

template <int Dim>
class BlockStiffness {
 public:
  /// Resizes and zeroes one block per body of `objects`; bodies that `wanted(body)` declines
  /// get an empty block, and terms on them are dropped (no work for unpreconditioned bodies).
  template <class Wanted>
  void reset(const Objects<Dim>& objects, Wanted&& wanted) {
    objects_ = &objects;
    blocks_.resize(objects.bodies().size());
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const auto n = static_cast<Eigen::Index>(wanted(objects.bodies()[b]) ? Dim * objects.bodies()[b].num_points : 0);
      blocks_[b].setZero(n, n);
    }
  }
  void reset(const Objects<Dim>& objects) {
    reset(objects, [](const BodyRef&) { return true; });
  }
  /// K(i, j) += k·I (isotropic coupling of points i and j); ignored across bodies and on declined bodies.
  void add_isotropic(std::size_t i, std::size_t j, double k) {
    const std::size_t b = objects_->body_index_of(i);
    if (objects_->body_index_of(j) != b || blocks_[b].size() == 0) return;
    const auto first = objects_->bodies()[b].first_point;
    for (int d = 0; d < Dim; ++d)
      blocks_[b](static_cast<Eigen::Index>(Dim * (i - first) + d), static_cast<Eigen::Index>(Dim * (j - first) + d)) += k;
  }
  /// K(i, j) += m; ignored across bodies and on declined bodies.
  void add(std::size_t i, std::size_t j, const Eigen::Matrix<double, Dim, Dim>& m) {
    const std::size_t b = objects_->body_index_of(i);
    if (objects_->body_index_of(j) != b || blocks_[b].size() == 0) return;
    const auto first = objects_->bodies()[b].first_point;
    blocks_[b].template block<Dim, Dim>(static_cast<Eigen::Index>(Dim * (i - first)),
                                        static_cast<Eigen::Index>(Dim * (j - first))) += m;
  }
  Eigen::MatrixXd& block(std::size_t body) { return blocks_[body]; }
  std::size_t size() const { return blocks_.size(); }

 private:
  const Objects<Dim>* objects_ = nullptr;
  std::vector<Eigen::MatrixXd> blocks_;
};

}  // namespace acto
