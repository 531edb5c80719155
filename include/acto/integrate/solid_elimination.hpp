#pragma once
// SolidElimination<Dim>: exact elimination of the solids from the implicit step's symmetric
// system (M⁺ − cK) x = M⁺b (integrate/conjugate_gradient.hpp), c = θτ. In rigid coordinates w
// (a solid's points move by J w) the solids' block is
//     A_ss = Ξ − c JᵀK_ss J,   symmetric positive definite,
// 6×6 block-diagonal for solids that no stiffness joins, block-sparse over those in contact
// (the paper's steric contacts: clusters of spheres that grow as the multilinkers condense), and
// coupled to the other unknowns y (fibers) by A_sy = −c JᵀK_sy. Block elimination (the Schur
// complement; Saad, Iterative Methods, 2nd ed., §14.2) leaves
//     S = A_yy − A_ys A_ss⁻¹ A_sy = M_y⁺ − c (K_yy + c K_ys J A_ss⁻¹ JᵀK_sy),
// which conjugate gradients solve preconditioned by the fibers' blocks (body_block_preconditioner.hpp,
// on K_yy alone; M_y where those fail); the solids then follow exactly,
// w = A_ss⁻¹ (h − A_sy y), h their part of M⁺b. Their equations hold exactly, so the residual
// b − (I − cMK)x of the original system is M_y r on the rest and zero on them: CG stops on the
// same ‖·‖∞ as without. A bound multilinker is the stiffest body of the paper's scene (its hands
// give c k/ξ ≈ 85), so taking the solids out of the iteration removes the spectrum's top.
#include <algorithm>
#include <cstddef>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/parallel.hpp"
#include "acto/integrate/block_sparse_ldlt.hpp"
#include "acto/integrate/solid_contact_factor.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/solid_couplings.hpp"
#include "acto/object/objects.hpp"

namespace acto {

template <int Dim>
class SolidElimination {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;
  using RigidVector = typename Objects<Dim>::RigidVector;
  using Square = Eigen::Matrix<double, R, R>;  // symmetric: its storage order does not matter

  /// Eliminating every solid takes three calls: lay_out, analyze, factor. lay_out packs the
  /// fibers' coordinates (reduced_first, reduced_size), which the fibers' own preparations need
  /// while the solids are being factored.
  void lay_out(const Objects<Dim>& objects) {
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
  /// The first half of A_ss's factor, after lay_out: its nodes ordered and its factor laid out
  /// by the terms between solids (`couplings`, c = θτ), which need no solid's own block: it can
  /// run while those are accumulated.
  void analyze(const Objects<Dim>& objects, const SolidCouplings<Dim>& couplings, double c) {
    const std::size_t solids = objects.num_solids();
    solid_body_.resize(solids);
    for (std::size_t b = 0; b < objects.bodies().size(); ++b)
      if (objects.bodies()[b].kind == BodyRef::Kind::solid) solid_body_[objects.bodies()[b].index] = b;
    factored_ = false;  // nothing is eliminated until factor succeeds
    // Where every joining term of a solid acts at one of its points (the steric spheres' centres),
    // the factor works on those points' motions (solid_contact_factor.hpp); otherwise on whole
    // rigid blocks. Block-sparse, minimum-degree order either way: on the paper scene's clusters
    // it beat a dense factor per cluster and Eigen's scalar SimplicialLDLT (docs/performance.md).
    contact_point_.assign(solids, unjoined);
    by_contacts_ = true;
    for (const auto& t : couplings.terms())
      for (const auto& [solid, point] : {std::pair{t.solid_i, t.point_i}, std::pair{t.solid_j, t.point_j}}) {
        if (contact_point_[solid] == unjoined) contact_point_[solid] = point;
        else if (contact_point_[solid] != point) by_contacts_ = false;
      }
    if (by_contacts_) {
      contacts_.reset(solids);
      for (std::size_t s = 0; s < solids; ++s)
        if (contact_point_[s] != unjoined) contacts_.join(s, Objects<Dim>::arm_jacobian(objects.solid_arm(s, contact_point_[s])));
      for (const auto& t : couplings.terms()) contacts_.add_coupling(t.solid_i, t.solid_j, -c * t.k);
      contacts_.analyze();
    } else {
      factor_.reset(solids);
      for (const auto& t : couplings.terms())
        factor_.add(t.solid_i, t.solid_j,
                    -c * objects.solid_jacobian(t.solid_i, t.point_i).transpose() * t.k * objects.solid_jacobian(t.solid_j, t.point_j));
      factor_.analyze();
    }
  }
  /// A_ss factored, after analyze with the same c. `blocks` holds each solid's JᵀK J
  /// (BlockForm::rigid: every term of K inside it), of which only the solids' blocks are read.
  /// False when A_ss is not positive definite (a stiffness that is not negative semi-definite):
  /// then nothing is eliminated.
  bool factor(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, double c) {
    const std::size_t solids = objects.num_solids();
    auto solid_block = [&](std::size_t s) {
      Square a = -c * blocks.block(solid_body_[s]);
      a.diagonal() += objects.solid_drag(s);
      return a;
    };
    if (by_contacts_) {
      for (std::size_t s = 0; s < solids; ++s) contacts_.add_diagonal(s, solid_block(s));
      if (!contacts_.factorize()) return false;
    } else {
      for (std::size_t s = 0; s < solids; ++s) factor_.add(s, s, solid_block(s));
      if (!factor_.factorize()) return false;
    }
    factored_ = true;
    return true;
  }
  /// The factor's off-diagonal blocks per solid (BlockSparseLDLT::lower_blocks), counted in
  /// whole rigid blocks (R × R; the contact points' Dim × Dim blocks weigh (Dim/R)² of one): 0
  /// for solids that touch none, growing as the paper scene's multilinkers condense. It sets a
  /// solve's cost (PathCostModel).
  double fill() const {
    if (!factored_ || solid_body_.empty()) return 0.0;
    constexpr double contact_block = static_cast<double>(Dim * Dim) / static_cast<double>(R * R);
    const double blocks = by_contacts_ ? contact_block * static_cast<double>(contacts_.lower_blocks())
                                       : static_cast<double>(factor_.lower_blocks());
    return blocks / static_cast<double>(solid_body_.size());
  }
  /// Where fiber body b's coordinates start in the reduced vectors.
  std::size_t reduced_first(std::size_t body) const { return compact_[body]; }
  /// The reduced system's size: the fibers' coordinates.
  Eigen::Index reduced_size() const { return static_cast<Eigen::Index>(reduced_size_); }
  /// compact = the fibers' entries of full.
  void gather(const Eigen::VectorXd& full, Eigen::VectorXd& compact) const {
    compact.resize(reduced_size());
    for_pieces([&](std::size_t f, std::size_t c, std::size_t length) { std::copy_n(full.data() + f, length, compact.data() + c); });
  }
  /// The fibers' entries of full = compact (the solids' are left as they are).
  void scatter(const Eigen::VectorXd& compact, Eigen::VectorXd& full) const {
    for_pieces([&](std::size_t f, std::size_t c, std::size_t length) { std::copy_n(compact.data() + c, length, full.data() + f); });
  }
  /// The fibers' entries of full = 0 (the solids' are left as they are).
  void clear_fibers(Eigen::VectorXd& full) const {
    for (const auto& r : runs_) std::fill_n(full.data() + r.full, r.length, 0.0);
  }
  /// out = M f on the fibers, both packed.
  void apply_mobility(const Objects<Dim>& objects, const Eigen::VectorXd& f, Eigen::VectorXd& out) const {
    out.resize(reduced_size());
    const auto& bodies = objects.bodies();
    parallel_chunks(bodies.size(), 32, [&](std::size_t begin, std::size_t end) {
      for (std::size_t b = begin; b < end; ++b)
        if (bodies[b].kind == BodyRef::Kind::fiber) objects.apply_body_mobility(b, f.data() + compact_[b], out.data() + compact_[b]);
    });
  }
  /// motion = A_ss⁻¹ h, both in rigid coordinates (R per solid, by solid).
  void solve_rigid(const Eigen::VectorXd& h, Eigen::VectorXd& motion) const {
    if (by_contacts_) contacts_.solve(h, motion);
    else factor_.solve(h, motion);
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
    h_.resize(static_cast<Eigen::Index>(R * solid_body_.size()));
    // Solid by solid on the threads of the enclosing with_threads; the factor's solve in order.
    parallel_chunks(solid_body_.size(), 64, [&](std::size_t begin, std::size_t end) {
      for (std::size_t s = begin; s < end; ++s) h_.template segment<R>(static_cast<Eigen::Index>(R * s)) = rigid(s);
    });
    solve_rigid(h_, y_);
    parallel_chunks(solid_body_.size(), 64, [&](std::size_t begin, std::size_t end) {
      for (std::size_t s = begin; s < end; ++s)
        objects.solid_motion(s, y_.template segment<R>(static_cast<Eigen::Index>(R * s)), out.data() + offset(s));
    });
  }

 private:
  static constexpr std::size_t unjoined = static_cast<std::size_t>(-1);
  // piece(full, compact, length) over the runs' pieces, by chunks of the packed coordinates on
  // the threads: the chunks of the vector loops (conjugate_gradient.hpp), so that each thread
  // copies the entries it updates there.
  template <class Piece>
  void for_pieces(Piece&& piece) const {
    parallel_chunks(reduced_size_, pieces_per_task, [&](std::size_t begin, std::size_t end) {
      auto run = std::upper_bound(runs_.begin(), runs_.end(), begin, [](std::size_t at, const Run& r) { return at < r.compact; }) - 1;
      for (std::size_t at = begin; at < end; ++run) {
        const std::size_t offset = at - run->compact, length = std::min(end, run->compact + run->length) - at;
        piece(run->full + offset, at, length);
        at += length;
      }
    });
  }
  static constexpr std::size_t pieces_per_task = 4096;
  std::vector<std::size_t> contact_point_;  // per solid: the point its joining terms act at
  bool by_contacts_ = false;                // factored by contact points (contacts_), or whole (factor_)
  SolidContactFactor<Dim> contacts_;        // of A_ss, by contact points
  BlockSparseLDLT<R> factor_;               // of A_ss, by solid
  std::vector<std::size_t> solid_body_;     // per solid: its body (analyze)
  bool factored_ = false;                   // A_ss factored since the last analyze
  struct Run {
    std::size_t full, compact, length;
  };
  std::vector<Run> runs_;                   // contiguous fiber coordinates
  std::vector<std::size_t> compact_;        // per fiber body: its first packed coordinate
  std::size_t reduced_size_ = 0;
  mutable Eigen::VectorXd h_, y_;
};

}  // namespace acto
