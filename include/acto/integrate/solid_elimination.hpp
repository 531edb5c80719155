#pragma once
// SolidElimination<Dim>: exact elimination of the solids from the implicit step's symmetric
// system (M⁺ − cK) x = M⁺b (integrate/conjugate_gradient.hpp), c = θτ. In rigid coordinates w
// (a solid's points move by J w) the solids' block is
//     A_ss = Ξ − c JᵀK_ss J,   symmetric positive definite,
// 6×6 block-diagonal for solids that no stiffness joins, block-sparse over those in contact
// (the paper's steric contacts: clusters of 2–20 spheres at 20 s, up to 90 at 40 s, when the
// multilinkers condense), and coupled to the other unknowns y (fibers)
// by A_sy = −c JᵀK_sy. Block elimination (the Schur complement; Saad, Iterative Methods, 2nd
// ed., §14.2) leaves
//     S = A_yy − A_ys A_ss⁻¹ A_sy = M_y⁺ − c (K_yy + c K_ys J A_ss⁻¹ JᵀK_sy),
// which conjugate gradients solve preconditioned by the fibers' blocks (body_block_preconditioner.hpp,
// on K_yy alone; M_y where those fail); the solids then follow exactly,
// w = A_ss⁻¹ (h − A_sy y), h their part of M⁺b. Their equations hold exactly, so the residual
// b − (I − cMK)x of the original system is M_y r on the rest and zero on them: CG stops on the
// same ‖·‖∞ as without. A bound multilinker is the stiffest body of the paper's scene (its hands
// give c k/ξ ≈ 85), so taking the solids out of the iteration removes the spectrum's top.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/error.hpp"
#include "acto/integrate/block_sparse_ldlt.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/integrate/solid_contact_factor.hpp"
#include "acto/model/link_spring.hpp"
#include "acto/model/solid_couplings.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// Isotropic springs from a solid's point (end a) to a fiber (end b), the effects' anchored_links
/// (effect/effect.hpp), applied in the solids' rigid coordinates: the eliminated product's
/// Jᵀ K_sy v in one pass over the springs (take_loads), then K_yy v + K_ys J w in another
/// (add_product), without passing over the solids' points (which the loads Jᵀ and motions J would
/// read and write whole: with them, the paper scene's steps took 5–7% more after 1–200 s). The
/// first pass keeps each spring's force k x_b(v), so that the second spreads k (x_b(v) − J w) on
/// end b once: spreading in both passes, the springs' products took 13% more instructions.
/// Moments and motions by cross products: through Objects::arm_jacobian's comma-initialised
/// matrix, built per spring, the steps took 16–20% more instead.
template <int Dim>
class AnchoredLinks {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;
  void clear() { springs_.clear(); }
  void add(const Objects<Dim>& objects, std::span<const LinkSpring> links) {
    for (const LinkSpring& l : links) {
      const BodyRef& body = objects.bodies()[objects.body_index_of(l.a.point)];
      if (body.kind != BodyRef::Kind::solid || l.a.weight != 0 || l.rest_length != 0)
        throw error("anchored_links: the spring from " + objects.describe_point(l.a.point) +
                    " must start on a solid's point (weight 0) and have rest length 0 (it has " + detail::to_text(l.rest_length) + " µm)");
      springs_.push_back({static_cast<std::uint32_t>(l.b.point), static_cast<std::uint32_t>(body.index), 1 - l.b.weight,
                          l.b.weight, l.stiffness, objects.solid_arm(body.index, l.a.point - body.first_point)});
    }
    forces_.resize(Dim * springs_.size());
  }
  /// loads += Jᵀ K_sy v for these springs, v zero on the solids (loads: R per solid); keeps
  /// each spring's force for add_product. A run of springs on one solid sums its load first.
  void take_loads(const Eigen::VectorXd& v, Eigen::VectorXd& loads) {
    // Two passes: the springs' forces f = k x_b(v), then each solid's load from them. In one
    // pass, the compiler packed each f through the stack into vectors for the load's sums and the
    // packing stalled on store forwarding (a third of the loop's time on this processor).
    const double* x = v.data();
    double* f = forces_.data();
    for (std::size_t i = 0; i < springs_.size(); ++i, f += Dim) {
      const Spring& s = springs_[i];
      const double w0 = s.w0, w1 = s.w1, stiffness = s.stiffness;  // read once: see add_product
      const double* b = x + Dim * s.point;
      if (w1 == 0)
        for (int k = 0; k < Dim; ++k) f[k] = stiffness * b[k];
      else
        for (int k = 0; k < Dim; ++k) f[k] = stiffness * (w0 * b[k] + w1 * b[Dim + k]);
    }
    for (std::size_t i = 0; i < springs_.size();) {
      const std::uint32_t solid = springs_[i].solid;
      Vec<Dim> force = Vec<Dim>::Zero();
      Eigen::Matrix<double, Objects<Dim>::rotations, 1> torque;
      torque.setZero();
      for (; i < springs_.size() && springs_[i].solid == solid; ++i) {
        const Eigen::Map<const Vec<Dim>> fi(forces_.data() + Dim * i);
        torque += Objects<Dim>::moment(springs_[i].arm, Vec<Dim>(fi));
        force += fi;
      }
      auto q = loads.template segment<R>(static_cast<Eigen::Index>(R * solid));
      q.template head<Dim>() += force;
      q.template tail<Objects<Dim>::rotations>() += torque;
    }
  }
  /// out's fibers' entries += K_yy v + K_ys J w: the spring's force on end b, −k (x_b(v) − J w),
  /// with v the last take_loads' and w the solids' rigid motions.
  void add_product(const Eigen::VectorXd& w, Eigen::VectorXd& out) const {
    double* o = out.data();
    for (std::size_t i = 0; i < springs_.size(); ++i) {
      const Spring& s = springs_[i];
      const auto ws = w.template segment<R>(static_cast<Eigen::Index>(R * s.solid));
      const Vec<Dim> motion = ws.template head<Dim>() + Objects<Dim>::cross(ws.template tail<Objects<Dim>::rotations>(), s.arm);
      // The fields are read into locals first: stores through o could alias the spring's
      // doubles, and the compiler would read them again after each store.
      const double w0 = s.w0, w1 = s.w1, stiffness = s.stiffness;
      const double* f = forces_.data() + Dim * i;
      double g[Dim];
      for (int k = 0; k < Dim; ++k) g[k] = f[k] - stiffness * motion[k];
      double* p = o + Dim * s.point;  // o −= g on end b's points (1 − w, w), as LinkSpring's add_spread
      for (int k = 0; k < Dim; ++k) p[k] -= w0 * g[k];
      if (w1 == 0) continue;
      for (int k = 0; k < Dim; ++k) p[Dim + k] -= w1 * g[k];
    }
  }

 private:
  // A spring packed for the two passes of each iteration (56 bytes where the LinkSpring, its
  // solid and arm took 80): end b's first point and weights, the solid, its anchor's arm.
  struct Spring {
    std::uint32_t point;
    std::uint32_t solid;
    double w0, w1;  // 1 − w and w of end b
    double stiffness;
    Vec<Dim> arm;  // of end a, at the step's start
  };
  std::vector<Spring> springs_;
  std::vector<double> forces_;  // per spring, Dim each: k x_b(v) of the last take_loads
};

template <int Dim>
class SolidElimination {
 public:
  static constexpr int R = Objects<Dim>::rigid_dofs;
  using RigidVector = typename Objects<Dim>::RigidVector;
  using Square = Eigen::Matrix<double, R, R>;  // symmetric: its storage order does not matter

  /// Eliminates every solid. `blocks` holds each solid's JᵀK J (BlockForm::rigid: every term of
  /// K inside it), `couplings` the terms between solids; c = θτ. False when A_ss is not positive
  /// definite (a stiffness that is not negative semi-definite): then nothing is eliminated.
  bool prepare(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks, const SolidCouplings<Dim>& couplings, double c) {
    const std::size_t solids = objects.num_solids();
    std::vector<std::size_t> body_of(solids);
    for (std::size_t b = 0; b < objects.bodies().size(); ++b)
      if (objects.bodies()[b].kind == BodyRef::Kind::solid) body_of[objects.bodies()[b].index] = b;
    // Where every joining term of a solid acts at one of its points (the steric spheres' centres),
    // the factor works on those points' motions (solid_contact_factor.hpp); otherwise on whole
    // rigid blocks. Block-sparse, minimum-degree order either way. Paper scene, ms per step at
    // 40 s (clusters of 74–86 spheres), same run, whole blocks: 18.3; a dense factor per cluster
    // 56.5 (426 at 100 s); Eigen's scalar SimplicialLDLT 20.4.
    contact_point_.assign(solids, unjoined);
    by_contacts_ = true;
    for (const auto& t : couplings.terms())
      for (const auto& [solid, point] : {std::pair{t.solid_i, t.point_i}, std::pair{t.solid_j, t.point_j}}) {
        if (contact_point_[solid] == unjoined) contact_point_[solid] = point;
        else if (contact_point_[solid] != point) by_contacts_ = false;
      }
    auto solid_block = [&](std::size_t s) {
      Square a = -c * blocks.block(body_of[s]);
      a.diagonal() += objects.solid_drag(s);
      return a;
    };
    if (by_contacts_) {
      contacts_.reset(solids);
      for (std::size_t s = 0; s < solids; ++s) {
        contacts_.add_diagonal(s, solid_block(s));
        if (contact_point_[s] != unjoined) contacts_.join(s, Objects<Dim>::arm_jacobian(objects.solid_arm(s, contact_point_[s])));
      }
      for (const auto& t : couplings.terms()) contacts_.add_coupling(t.solid_i, t.solid_j, -c * t.k);
      if (!contacts_.factor()) return false;
    } else {
      factor_.reset(solids);
      for (std::size_t s = 0; s < solids; ++s) factor_.add(s, s, solid_block(s));
      for (const auto& t : couplings.terms())
        factor_.add(t.solid_i, t.solid_j,
                    -c * objects.solid_jacobian(t.solid_i, t.point_i).transpose() * t.k * objects.solid_jacobian(t.solid_j, t.point_j));
      if (!factor_.factor()) return false;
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
    return true;
  }
  /// The factor's off-diagonal blocks per solid (BlockSparseLDLT::lower_blocks), counted in
  /// whole rigid blocks (R × R; the contact points' Dim × Dim blocks weigh (Dim/R)² of one): 0
  /// for solids that touch none; in the paper scene (by contact points) 0.04 after 20 s, 0.26
  /// after 100 s, 0.50 after 200 s, 0.93 after 300 s, 2.33 after 450 s (one condensate). It
  /// sets a solve's cost.
  double fill() const {
    if (solid_body_.empty()) return 0.0;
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
    for (const auto& r : runs_) std::copy_n(full.data() + r.full, r.length, compact.data() + r.compact);
  }
  /// The fibers' entries of full = compact (the solids' are left as they are).
  void scatter(const Eigen::VectorXd& compact, Eigen::VectorXd& full) const {
    for (const auto& r : runs_) std::copy_n(compact.data() + r.compact, r.length, full.data() + r.full);
  }
  /// The fibers' entries of full = 0 (the solids' are left as they are).
  void clear_fibers(Eigen::VectorXd& full) const {
    for (const auto& r : runs_) std::fill_n(full.data() + r.full, r.length, 0.0);
  }
  /// out = M f on the fibers, both packed.
  void apply_mobility(const Objects<Dim>& objects, const Eigen::VectorXd& f, Eigen::VectorXd& out) const {
    out.resize(reduced_size());
    const auto& bodies = objects.bodies();
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (bodies[b].kind == BodyRef::Kind::fiber) objects.apply_body_mobility(b, f.data() + compact_[b], out.data() + compact_[b]);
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
    for (std::size_t s = 0; s < solid_body_.size(); ++s) h_.template segment<R>(static_cast<Eigen::Index>(R * s)) = rigid(s);
    solve_rigid(h_, y_);
    for (std::size_t s = 0; s < solid_body_.size(); ++s)
      objects.solid_motion(s, y_.template segment<R>(static_cast<Eigen::Index>(R * s)), out.data() + offset(s));
  }

 private:
  static constexpr std::size_t unjoined = static_cast<std::size_t>(-1);
  std::vector<std::size_t> contact_point_;  // per solid: the point its joining terms act at
  bool by_contacts_ = false;                // factored by contact points (contacts_), or whole (factor_)
  SolidContactFactor<Dim> contacts_;        // of A_ss, by contact points
  BlockSparseLDLT<R> factor_;               // of A_ss, by solid
  std::vector<std::size_t> solid_body_;     // per solid: its body
  struct Run {
    std::size_t full, compact, length;
  };
  std::vector<Run> runs_;                   // contiguous fiber coordinates
  std::vector<std::size_t> compact_;        // per fiber body: its first packed coordinate
  std::size_t reduced_size_ = 0;
  mutable Eigen::VectorXd h_, y_;
};

}  // namespace acto
