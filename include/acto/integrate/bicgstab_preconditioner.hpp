#pragma once
// BiCGStabBlockPreconditioner<Dim>: BiCGStab's block preconditioners (Preconditioner block,
// isotropic, solids, schur; integrate/solver_options.hpp): each body's block of the step's
// operator, inverted explicitly, and for schur a block Gauss–Seidel sweep that puts the solids
// after the fibers. Explicit inverses: a small dense mat-vec per body is several times cheaper
// than two triangular solves through Eigen's dynamic-size kernels.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <vector>

#include <Eigen/Dense>

#include "acto/integrate/scene_blocks.hpp"
#include "acto/integrate/small_inverse.hpp"
#include "acto/integrate/solver_options.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/effect.hpp"
#include "acto/object/objects.hpp"

namespace acto {

template <int Dim>
class BiCGStabBlockPreconditioner {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;

  /// Builds and inverts every body's block at the scene's linearisation, c = θτ, in the forms
  /// `mode` asks (a solid's always rigid).
  template <class Scene>
  void factor(const Scene& scene, Preconditioner mode, double c) {
    const auto& objects = scene.objects();
    schur_ = mode == Preconditioner::schur;
    blocks_.reset(objects, [&](const BodyRef& body) {
      if (body.kind == BodyRef::Kind::solid) return BlockForm::rigid;
      switch (mode) {
        case Preconditioner::solids: return BlockForm::none;
        case Preconditioner::block: return BlockForm::dense;
        default: return BlockForm::per_axis;
      }
    });
    accumulate_preconditioner_blocks(scene, blocks_);
    lay_out();
    for (std::size_t b = 0; b < blocks_.size(); ++b) factor_block(objects, b, c);
  }

  /// out = B⁻¹ v: each body's inverse; schur then redoes the solids from the fibers' answer.
  template <class Scene>
  void apply(const Scene& scene, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    const auto& objects = scene.objects();
    out.resize(objects.positions().size());
    for (std::size_t b = 0; b < inverse_offset_.size(); ++b) {
      const auto& body = objects.bodies()[b];
      double* o = out.data() + Dim * body.first_point;
      if (schur_ && body.kind == BodyRef::Kind::solid) std::fill(o, o + Dim * body.num_points, 0.0);
      else apply_block(objects, b, v.data() + Dim * body.first_point, o);
    }
    if (schur_) solids_after_fibers(scene, v, out);
  }

 private:
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Square = Eigen::Map<const Eigen::Matrix<double, R, R, Eigen::RowMajor>>;

  // Where each body's inverse starts in inverses_, and how it acts.
  void lay_out() {
    constexpr auto rigid = static_cast<std::size_t>(R);
    inverse_offset_.resize(blocks_.size());
    block_form_.resize(blocks_.size());
    std::size_t total = 0;
    for (std::size_t b = 0; b < blocks_.size(); ++b) {
      const std::size_t side = static_cast<std::size_t>(blocks_.block(b).rows());
      inverse_offset_[b] = total;
      block_form_[b] = blocks_.form(b);
      switch (block_form_[b]) {
        case BlockForm::none: break;
        case BlockForm::rigid: total += 2 * rigid * rigid; break;  // C, then its coupling
        default: total += side * side; break;
      }
    }
    inverses_.resize(total);
  }
  void factor_block(const Objects<Dim>& objects, std::size_t b, double c) {
    const auto k = blocks_.block(b);
    const auto& body = objects.bodies()[b];
    double* out = inverses_.data() + inverse_offset_[b];
    switch (block_form_[b]) {
      case BlockForm::none: break;
      case BlockForm::rigid: factor_rigid(objects, body, k, c, out); break;
      case BlockForm::per_axis: {
        // B = I − θτ μ K̄ (symmetric, definite for stable forces); μ = points/ξ of the fiber.
        const auto fiber = objects.fiber(body.index);
        const double scale = c * static_cast<double>(fiber.num_points()) / fiber.drag();
        const auto m = static_cast<Eigen::Index>(body.num_points);
        Eigen::Map<RowMajor> inverse(out, m, m);
        inverse = -scale * k;
        inverse.diagonal().array() += 1;
        if (!invert_in_place(out, static_cast<int>(m), pivots_)) Eigen::Map<RowMajor>(out, m, m).setIdentity();  // left alone
        break;
      }
      case BlockForm::dense: {
        const Eigen::Index size = k.rows();
        matrix_.resize(size, size);
        column_.resize(size);
        // B = I − θτ μP K: μP applied to each column of K.
        for (Eigen::Index j = 0; j < size; ++j) {
          objects.apply_body_mobility(b, k.col(j).data(), column_.data());
          matrix_.col(j) = -c * column_;
          matrix_(j, j) += 1;
        }
        lu_.compute(matrix_);
        Eigen::Map<RowMajor>(out, size, size) = lu_.inverse();
        break;
      }
    }
  }
  // A solid's block in rigid coordinates w (points move by J w): B = I − θτ Ξ⁻¹ JᵀK J (JᵀK J
  // accumulated by BlockStiffness), and the stored C = B⁻¹ (JᵀJ)⁻¹ = (JᵀJ B)⁻¹ maps the load
  // Jᵀr of a rigid motion r to the motion's preconditioned coordinates. A collinear solid's
  // JᵀJ is singular (no rotation about its axis moves a point): that rotation is made to count
  // (GramSolver::matrix), which changes nothing for loads, since they never excite it. Then,
  // for the schur mode, θτ C JᵀJ Ξ⁻¹: it maps the load Jᵀc of a force c to C Jᵀ(θτ Ξ⁻¹Jᵀc).
  static void factor_rigid(const Objects<Dim>& objects, const BodyRef& body, const Eigen::Map<Eigen::MatrixXd>& reduced,
                           double c, double* out) {
    using Matrix = Eigen::Matrix<double, R, R>;
    const Eigen::Matrix<double, R, 1> mobility = objects.solid_drag(body.index).cwiseInverse();
    const Matrix block = Matrix::Identity() - c * mobility.asDiagonal() * reduced;
    Eigen::Map<Eigen::Matrix<double, R, R, Eigen::RowMajor>> inverse(out), coupling(out + R * R);
    // On loads Jᵀr, which have no part along a collinear solid's motionless rotation, the
    // inverse of the Gram matrix with that rotation made to count is the pseudo-inverse.
    const Matrix gram = objects.gram(body.index).matrix();
    inverse = (gram * block).partialPivLu().inverse();
    coupling = c * inverse * gram * mobility.asDiagonal();
  }
  void apply_block(const Objects<Dim>& objects, std::size_t b, const double* in, double* o) const {
    const auto& body = objects.bodies()[b];
    const double* m = inverses_.data() + inverse_offset_[b];
    switch (block_form_[b]) {
      case BlockForm::none: std::copy(in, in + Dim * body.num_points, o); break;
      case BlockForm::rigid: objects.solid_motion(body.index, Square(m) * objects.solid_load(body.index, in), o); break;
      case BlockForm::per_axis: {
        const std::size_t size = body.num_points;
        for (std::size_t r = 0; r < size; ++r) {
          double sum[Dim] = {};
          for (std::size_t c = 0; c < size; ++c)
            for (int d = 0; d < Dim; ++d) sum[d] += m[r * size + c] * in[Dim * c + d];
          for (int d = 0; d < Dim; ++d) o[Dim * r + d] = sum[d];
        }
        break;
      }
      case BlockForm::dense: {
        const std::size_t size = Dim * body.num_points;
        for (std::size_t r = 0; r < size; ++r) {
          double sum = 0;
          for (std::size_t c = 0; c < size; ++c) sum += m[r * size + c] * in[c];
          o[r] = sum;
        }
        break;
      }
    }
  }
  // Block Gauss–Seidel, fibers then solids: z_s = B_s⁻¹ (v_s − A_sf z_f), so that the
  // preconditioned operator is the solids' Schur complement (one stiffness product more).
  // Only the solids' entries of the coupling are read: the fibers' are scratch, not cleared.
  template <class Scene>
  void solids_after_fibers(const Scene& scene, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    const auto& objects = scene.objects();
    const Eigen::Index n = objects.positions().size();
    if (coupling_.size() != n) coupling_.setZero(n);
    for (const auto& body : objects.bodies())
      if (body.kind == BodyRef::Kind::solid) std::fill_n(coupling_.data() + Dim * body.first_point, Dim * body.num_points, 0.0);
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_stiffness<E, Dim> && couples_solids<E>()) e.add_stiffness(objects, out, coupling_);
    });
    for (std::size_t b = 0; b < inverse_offset_.size(); ++b) {
      const auto& body = objects.bodies()[b];
      if (body.kind != BodyRef::Kind::solid) continue;
      const std::size_t first = Dim * body.first_point;
      const double* m = inverses_.data() + inverse_offset_[b];
      objects.solid_motion(body.index, Square(m) * objects.solid_load(body.index, v.data() + first) +
                                           Square(m + R * R) * objects.solid_load(body.index, coupling_.data() + first),
                           out.data() + first);
    }
  }

  BlockStiffness<Dim> blocks_;
  bool schur_ = false;
  std::vector<double> inverses_;  // B⁻¹ of every body, row-major, back to back
  std::vector<std::size_t> inverse_offset_;
  std::vector<BlockForm> block_form_;  // per body: how its inverse acts (none: identity)
  Eigen::MatrixXd matrix_;             // a dense block before its inversion
  Eigen::VectorXd column_, coupling_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<int> pivots_;  // scratch of invert_in_place
};

}  // namespace acto
