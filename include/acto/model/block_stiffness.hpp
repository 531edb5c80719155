#pragma once
// BlockStiffness<Dim>: the part of the force Jacobian ∂f/∂x that couples points of the same
// body, one block per body, for the block preconditioners (Nedelec & Foethke 2007, §3: per-fiber
// blocks). Each body's block takes the form its preconditioner needs, accumulated as the
// effects add their terms, so that nothing larger is ever stored or cleared:
//   dense     the (Dim·n)² block K_body;
//   per_axis  the n² matrix K̄ᵢⱼ = tr(K_ij)/Dim (isotropic fibers);
//   rigid     the R² matrix JᵀK J in the solid's rigid coordinates (R = 6 in 3D, 3 in 2D);
//   none      nothing (terms on the body are dropped).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/error.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// The form of one body's block (see the top of this file).
enum class BlockForm : std::uint8_t { none, dense, per_axis, rigid };

template <int Dim>
class BlockStiffness {
 public:
  using Form = BlockForm;
  using Block = Eigen::Map<Eigen::MatrixXd>;

  /// Zeroes one block per body of `objects`, of the form `form_of(body)` (a rigid block only
  /// for a solid), at the arms of the last objects.prepare().
  template <class FormOf>
  void reset(const Objects<Dim>& objects, FormOf&& form_of) {
    objects_ = &objects;
    const auto& bodies = objects.bodies();
    forms_.resize(bodies.size());
    offsets_.resize(bodies.size() + 1);
    std::size_t total = 0;
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      forms_[b] = form_of(bodies[b]);
      if (forms_[b] == Form::rigid && bodies[b].kind != BodyRef::Kind::solid)
        throw_parameter("preconditioner block form of a fiber", std::string("rigid"), "dense, per_axis or none");
      offsets_[b] = total;
      const auto side = static_cast<std::size_t>(this->side(b));
      total += side * side;
    }
    offsets_.back() = total;
    values_.assign(total, 0.0);
  }
  /// Every block dense.
  void reset(const Objects<Dim>& objects) {
    reset(objects, [](const BodyRef&) { return Form::dense; });
  }

  /// K(i, j) += k·I (isotropic coupling of points i and j); ignored across bodies.
  void add_isotropic(std::size_t i, std::size_t j, double k) {
    const std::size_t b = body_of(i);
    if (body_of(j) == b) add_isotropic_in(b, i, j, k);
  }
  /// K(i, j) += m; ignored across bodies.
  void add(std::size_t i, std::size_t j, const Eigen::Matrix<double, Dim, Dim>& k) {
    const std::size_t b = body_of(i);
    if (body_of(j) == b) add_in(b, i, j, k);
  }
  /// add_isotropic for points i and j of body b, which the caller knows (no look-up: the
  /// effects' inner loops, a fiber's bending terms or a link's flanking points).
  void add_isotropic_in(std::size_t b, std::size_t i, std::size_t j, double k) {
    add_term(
        b, i, j, k, [k](auto block) { block.diagonal().array() += k; },
        [&](std::size_t solid, std::size_t li, std::size_t lj, double* values) { add_rigid_isotropic(solid, li, lj, k, values); });
  }
  /// add for points i and j of body b.
  void add_in(std::size_t b, std::size_t i, std::size_t j, const Eigen::Matrix<double, Dim, Dim>& k) {
    add_term(
        b, i, j, k.trace() / Dim, [&k](auto block) { block += k; },
        [&](std::size_t solid, std::size_t li, std::size_t lj, double* values) { add_rigid(solid, li, lj, k, values); });
  }
  /// K(first + m, first + n) += c_m c_n k·I for m, n < count, points of body b, skipping a zero
  /// c_m (a point that may not exist): a link's end or a fiber's bending stencil, in one call.
  void add_isotropic_outer(std::size_t b, std::size_t first, const double* c, int count, double k) {
    // A per-axis block (every fiber) takes the terms straight; the other forms through add_term.
    const bool per_axis = forms_[b] == Form::per_axis;
    const BodyRef& body = objects_->bodies()[b];
    double* values = per_axis ? values_.data() + offsets_[b] + (first - body.first_point) * (body.num_points + 1) : nullptr;
    for (int m = 0; m < count; ++m)
      for (int n = 0; n < count; ++n) {
        if (c[m] == 0 || c[n] == 0) continue;
        const double term = c[m] * c[n] * k;
        if (per_axis) values[static_cast<std::size_t>(n) * body.num_points + static_cast<std::size_t>(m)] += term;
        else add_isotropic_in(b, first + m, first + n, term);
      }
  }
  /// The body that holds point i.
  std::size_t body_of(std::size_t i) const { return objects_->body_index_of(i); }
  /// The block of a body, in its form (empty for none).
  Block block(std::size_t body) {
    const Eigen::Index n = side(body);
    return Block(values_.data() + offsets_[body], n, n);
  }
  Form form(std::size_t body) const { return forms_[body]; }
  std::size_t size() const { return forms_.size(); }

 private:
  static Eigen::Index index(std::size_t local_point) { return static_cast<Eigen::Index>(Dim * local_point); }
  // The term K(i, j) in the form of body b, which holds both points: dense(its Dim × Dim block),
  // per_axis += mean of its diagonal, rigid(solid, local i, local j, the block's values).
  template <class DenseTerm, class RigidTerm>
  void add_term(std::size_t b, std::size_t i, std::size_t j, double per_axis, DenseTerm&& dense, RigidTerm&& rigid) {
    if (forms_[b] == Form::none) return;
    const BodyRef& body = objects_->bodies()[b];
    const std::size_t li = i - body.first_point, lj = j - body.first_point;
    double* values = values_.data() + offsets_[b];  // column-major, as block() maps it
    switch (forms_[b]) {
      case Form::none: break;  // returned above
      case Form::dense: dense(block(b).template block<Dim, Dim>(index(li), index(lj))); break;
      case Form::per_axis: values[lj * body.num_points + li] += per_axis; break;
      case Form::rigid: rigid(body.index, li, lj, values); break;
    }
  }
  static constexpr int R = Objects<Dim>::rigid_dofs;
  using Rigid = Eigen::Map<Eigen::Matrix<double, R, R>>;  // fixed-size kernels: 6×6
  // Jᵢ = [I  Aᵢ] (Objects::arm_jacobian): Jᵢᵀ K Jⱼ = [K, K Aⱼ; Aᵢᵀ K, Aᵢᵀ K Aⱼ], blockwise.
  static auto arm_block(const Vec<Dim>& r) { return Objects<Dim>::arm_jacobian(r); }
  void add_rigid(std::size_t solid, std::size_t i, std::size_t j, const Eigen::Matrix<double, Dim, Dim>& k, double* values) const {
    const Vec<Dim>& ri = objects_->solid_arm(solid, i);
    const Vec<Dim>& rj = objects_->solid_arm(solid, j);
    Rigid m(values);
    m.template topLeftCorner<Dim, Dim>() += k;
    // Points at their solid's centre (Objects::centre_arm, as SolidContactFactor takes them) add
    // to the translations alone: the steric contacts' terms, many once the multilinkers condense,
    // skip the arm products.
    const double centre = Objects<Dim>::centre_arm;
    if (ri.isZero(centre) && rj.isZero(centre)) return;
    const auto ai = arm_block(ri), aj = arm_block(rj);
    const Eigen::Matrix<double, Dim, R - Dim> kaj = k * aj;
    m.template topRightCorner<Dim, R - Dim>() += kaj;
    m.template bottomLeftCorner<R - Dim, Dim>().noalias() += ai.transpose() * k;
    m.template bottomRightCorner<R - Dim, R - Dim>().noalias() += ai.transpose() * kaj;
  }
  // k Jᵢᵀ Jⱼ: AᵢᵀAⱼ = (rᵢ·rⱼ) I − rⱼ rᵢᵀ in 3D ([a]×[b]× = b aᵀ − (a·b) I), rᵢ·rⱼ in 2D.
  void add_rigid_isotropic(std::size_t solid, std::size_t i, std::size_t j, double k, double* values) const {
    const Vec<Dim>& ri = objects_->solid_arm(solid, i);
    const Vec<Dim>& rj = objects_->solid_arm(solid, j);
    Rigid m(values);
    m.template topLeftCorner<Dim, Dim>().diagonal().array() += k;
    m.template topRightCorner<Dim, R - Dim>() += k * arm_block(rj);
    m.template bottomLeftCorner<R - Dim, Dim>() += k * arm_block(ri).transpose();
    if constexpr (Dim == 3) {
      m.template bottomRightCorner<3, 3>().diagonal().array() += k * ri.dot(rj);
      m.template bottomRightCorner<3, 3>().noalias() -= k * rj * ri.transpose();
    } else {
      m(2, 2) += k * ri.dot(rj);
    }
  }
  Eigen::Index side(std::size_t b) const {
    const auto n = static_cast<Eigen::Index>(objects_->bodies()[b].num_points);
    switch (forms_[b]) {
      case Form::dense: return Dim * n;
      case Form::per_axis: return n;
      case Form::rigid: return Objects<Dim>::rigid_dofs;
      default: return 0;
    }
  }

  const Objects<Dim>* objects_ = nullptr;
  std::vector<Form> forms_;
  std::vector<std::size_t> offsets_;
  std::vector<double> values_;
};

}  // namespace acto
