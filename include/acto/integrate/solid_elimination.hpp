#pragma once
// SolidElimination<Dim>: exact elimination of the solids from the implicit step's symmetric
// system (M⁺ − cK) x = M⁺b (integrate/conjugate_gradient.hpp), c = θτ. In rigid coordinates w
// (a solid's points move by J w) the solids' block is
//     A_ss = Ξ − c JᵀK_ss J,   symmetric positive definite,
// block-diagonal over clusters of solids that some stiffness joins (the paper's steric
// contacts: clusters of at most about 20 spheres), and coupled to the other unknowns y (fibers)
// by A_sy = −c JᵀK_sy. Block elimination (the Schur complement; Saad, Iterative Methods, 2nd
// ed., §14.2) leaves
//     S = A_yy − A_ys A_ss⁻¹ A_sy = M_y⁺ − c (K_yy + c K_ys J A_ss⁻¹ JᵀK_sy),
// which conjugate gradients solve with M_y as preconditioner; the solids then follow exactly,
// w = A_ss⁻¹ (h − A_sy y), h their part of M⁺b. Their equations hold exactly, so the residual
// b − (I − cMK)x of the original system is M_y r on the rest and zero on them: CG stops on the
// same ‖·‖∞ as without. A bound multilinker is the stiffest body of the paper's scene (its hands
// give c k/ξ ≈ 85), so taking the solids out of the iteration removes the spectrum's top.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <numeric>
#include <vector>

#include <Eigen/Dense>

#include "acto/integrate/block_stiffness.hpp"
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

template <int Dim>
class SolidElimination {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;
  using RigidVector = typename Objects<Dim>::RigidVector;
  using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
  using Square = Eigen::Matrix<double, R, R>;  // symmetric: its storage order does not matter

  /// Eliminates every solid. `blocks` holds each solid's JᵀK J (BlockForm::rigid: every term of
  /// K inside it), `couplings` the terms between solids; c = θτ.
  void prepare(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, const SolidCouplings<Dim>& couplings, double c) {
    const std::size_t solids = objects.num_solids();
    // Clusters: the connected components of the coupling terms (union–find).
    std::vector<std::size_t> root(solids);
    std::iota(root.begin(), root.end(), std::size_t{0});
    auto find = [&](std::size_t s) {
      while (root[s] != s) s = root[s] = root[root[s]];
      return s;
    };
    for (const auto& t : couplings.terms()) root[find(t.solid_i)] = find(t.solid_j);
    std::vector<std::size_t> cluster_of(solids, solids);
    cluster_start_.assign(1, 0);
    members_.clear();
    std::vector<std::size_t> count;
    for (std::size_t s = 0; s < solids; ++s) {
      const std::size_t r = find(s);
      if (cluster_of[r] == solids) {
        cluster_of[r] = count.size();
        count.push_back(0);
      }
      cluster_of[s] = cluster_of[r];
      ++count[cluster_of[s]];
    }
    for (std::size_t k = 0; k < count.size(); ++k) cluster_start_.push_back(cluster_start_.back() + count[k]);
    members_.resize(solids);
    slot_.resize(solids);
    std::vector<std::size_t> fill(cluster_start_.begin(), cluster_start_.end() - 1);
    for (std::size_t s = 0; s < solids; ++s) {
      slot_[s] = fill[cluster_of[s]] - cluster_start_[cluster_of[s]];
      members_[fill[cluster_of[s]]++] = s;
    }
    // A = Ξ − c JᵀKJ per cluster, inverted (dense; clusters are small).
    std::vector<std::size_t> body_of(solids);
    for (std::size_t b = 0; b < objects.bodies().size(); ++b)
      if (objects.bodies()[b].kind == BodyRef::Kind::solid) body_of[objects.bodies()[b].index] = b;
    inverse_start_.assign(1, 0);
    for (std::size_t k = 0; k + 1 < cluster_start_.size(); ++k) {
      const std::size_t side = R * (cluster_start_[k + 1] - cluster_start_[k]);
      inverse_start_.push_back(inverse_start_.back() + side * side);
    }
    inverses_.resize(inverse_start_.back());
    // Lone solids (most of them) by fixed-size kernels: dynamic ones cost several times more.
    std::vector<RowMajor> matrices(count.size());
    for (std::size_t k = 0; k < count.size(); ++k)
      if (count[k] > 1) matrices[k].setZero(R * count[k], R * count[k]);
    for (std::size_t s = 0; s < solids; ++s) {
      Square a = -c * blocks.block(body_of[s]);
      a.diagonal() += objects.solid_drag(s);
      const std::size_t k = cluster_of[s];
      if (count[k] == 1) {
        Eigen::Map<Square> lone(inverses_.data() + inverse_start_[k]);
        lone = a.ldlt().solve(Square::Identity());
      } else {
        const auto at = static_cast<Eigen::Index>(R * slot_[s]);
        matrices[k].template block<R, R>(at, at) = a;
      }
    }
    for (const auto& t : couplings.terms()) {
      const auto i = static_cast<Eigen::Index>(R * slot_[t.solid_i]), j = static_cast<Eigen::Index>(R * slot_[t.solid_j]);
      matrices[cluster_of[t.solid_i]].template block<R, R>(i, j) -=
          c * objects.solid_jacobian(t.solid_i, t.point_i).transpose() * t.k * objects.solid_jacobian(t.solid_j, t.point_j);
    }
    for (std::size_t k = 0; k < count.size(); ++k) {
      if (count[k] == 1) continue;
      const auto side = static_cast<Eigen::Index>(R * count[k]);
      Eigen::Map<RowMajor> cluster(inverses_.data() + inverse_start_[k], side, side);
      cluster = matrices[k].ldlt().solve(RowMajor::Identity(side, side));
    }
    solid_body_ = std::move(body_of);
    // The fibers' coordinates, packed: the reduced system's vectors.
    runs_.clear();
    compact_.assign(objects.bodies().size(), 0);
    reduced_size_ = 0;
    for (std::size_t b = 0; b < objects.bodies().size(); ++b) {
      const BodyRef& body = objects.bodies()[b];
      if (body.kind == BodyRef::Kind::solid) continue;
      const std::size_t first = Dim * body.first_point, length = Dim * body.num_points;
      compact_[b] = reduced_size_;
      if (!runs_.empty() && runs_.back().full + runs_.back().length == first) runs_.back().length += length;
      else runs_.push_back({first, reduced_size_, length});
      reduced_size_ += length;
    }
  }
  /// The reduced system's size: the fibers' coordinates.
  Eigen::Index reduced_size() const { return static_cast<Eigen::Index>(reduced_size_); }
  /// compact = the fibers' entries of full.
  void gather(const Eigen::VectorXd& full, Eigen::VectorXd& compact) const {
    compact.resize(reduced_size());
    for (const auto& r : runs_) std::copy_n(full.data() + r.full, r.length, compact.data() + r.compact);
  }
  /// The fibers' entries of full = compact (the solids' are left as they are).
  void scatter(const Eigen::VectorXd& compact, Eigen::VectorXd& full) const {
    for (const auto& r : runs_) std::copy_n(compact.data() + r.compact, r.length, full.data() + r.full);
  }
  bool empty() const { return members_.empty(); }

  /// Whether a solid is the stiffest body: the largest Gershgorin bound of the eigenvalues of
  /// c M^½ (−K) M^½ over each body's own block (fibers' per-axis blocks, mobility μ; solids' rigid
  /// blocks, mobility Ξ⁻¹) is a solid's. Eliminating the solids then lowers the top of the
  /// spectrum that CG's iterations depend on (Saad, Iterative Methods, §6.11.3).
  static bool solids_stiffest(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, double c) {
    double fibers = 0, solids = 0;
    for (std::size_t b = 0; b < objects.bodies().size(); ++b) {
      const BodyRef& body = objects.bodies()[b];
      const auto k = blocks.block(b);
      if (body.kind == BodyRef::Kind::fiber) {
        if (blocks.form(b) != BlockForm::per_axis) continue;
        const auto fiber = objects.fiber(body.index);
        const double mu = static_cast<double>(fiber.num_points()) / fiber.drag();
        fibers = std::max(fibers, c * mu * k.cwiseAbs().rowwise().sum().maxCoeff());
      } else {
        const RigidVector root = objects.solid_drag(body.index).cwiseSqrt().cwiseInverse();  // Ξ^−½
        const Square scaled = root.asDiagonal() * Square(k) * root.asDiagonal();
        solids = std::max(solids, c * scaled.cwiseAbs().rowwise().sum().maxCoeff());
      }
    }
    return solids > fibers;
  }

  /// out = M f on the fibers, both packed.
  void apply_mobility(const Objects<Dim>& objects, const Eigen::VectorXd& f, Eigen::VectorXd& out) const {
    out.resize(reduced_size());
    const auto& bodies = objects.bodies();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].kind == BodyRef::Kind::fiber) objects.apply_body_mobility(b, f.data() + compact_[b], out.data() + compact_[b]);
  }
  /// Writes, on the solids' entries only, their motion J A_ss⁻¹ (h + c Jᵀ load): h = Jᵀ preimage
  /// their part of M⁺b in rigid coordinates, load a force vector (either null: 0).
  void solve_solids(const Objects<Dim>& objects, const Eigen::VectorXd* preimage, const Eigen::VectorXd* load, double c,
                    Eigen::VectorXd& out) const {
    // A solid's rigid right-hand side, and where its coordinates start.
    auto offset = [&](std::size_t s) { return Dim * objects.bodies()[solid_body_[s]].first_point; };
    auto rigid = [&](std::size_t s) {
      RigidVector q = RigidVector::Zero();
      if (load) q = c * objects.solid_load(s, load->data() + offset(s));
      if (preimage) q += objects.solid_load(s, preimage->data() + offset(s));
      return q;
    };
    for (std::size_t k = 0; k + 1 < cluster_start_.size(); ++k) {
      const std::size_t first = cluster_start_[k], size = cluster_start_[k + 1] - first;
      const double* inverse = inverses_.data() + inverse_start_[k];
      if (size == 1) {
        const std::size_t s = members_[first];
        objects.solid_motion(s, Eigen::Map<const Square>(inverse) * rigid(s), out.data() + offset(s));
        continue;
      }
      const auto side = static_cast<Eigen::Index>(R * size);
      h_.resize(side);
      for (std::size_t m = 0; m < size; ++m) h_.template segment<R>(static_cast<Eigen::Index>(R * m)) = rigid(members_[first + m]);
      y_.noalias() = Eigen::Map<const RowMajor>(inverse, side, side) * h_;
      for (std::size_t m = 0; m < size; ++m) {
        const std::size_t s = members_[first + m];
        objects.solid_motion(s, y_.template segment<R>(static_cast<Eigen::Index>(R * m)), out.data() + offset(s));
      }
    }
  }

 private:
  std::vector<std::size_t> cluster_start_;  // members_ of cluster k: [start k, start k+1)
  std::vector<std::size_t> members_;        // solids, cluster by cluster
  std::vector<std::size_t> slot_;           // per solid: its place in its cluster
  std::vector<std::size_t> solid_body_;     // per solid: its body
  struct Run {
    std::size_t full, compact, length;
  };
  std::vector<Run> runs_;                   // contiguous fiber coordinates
  std::vector<std::size_t> compact_;        // per fiber body: its first packed coordinate
  std::size_t reduced_size_ = 0;
  std::vector<std::size_t> inverse_start_;
  std::vector<double> inverses_;            // A⁻¹ of each cluster, row-major
  mutable Eigen::VectorXd h_, y_;
};

}  // namespace acto
