#pragma once
// SolidContactFactor<Dim>: the solids' block A_ss of integrate/solid_elimination.hpp, factored
// and solved when every term that joins two solids acts at one point of each (the paper's steric
// contacts, between multilinker centres). In a joined solid's coordinates w' = (u, ω), u the
// motion of that contact point (w = T⁻¹w', T⁻¹ = [I  −A; 0  I], A ω = ω × a at the point's arm
// a), a joining term touches u alone: J_a T⁻¹ = [I  0]. Each solid's rotations are then
// eliminated inside its own block (the Schur complement P − Q W⁻¹ Qᵀ of its rotation block W;
// Saad, Iterative Methods, 2nd ed., §14.2), which leaves Dim × Dim blocks on the contact points
// for BlockSparseLDLT<Dim>: a factor block holds Dim² numbers instead of (Dim + rotations)², and
// a Schur update costs Dim³ multiply–adds instead of (Dim + rotations)³. Solids joined to none
// keep the inverse of their whole block.
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/vector.hpp"
#include "acto/integrate/block_sparse_ldlt.hpp"
#include "acto/integrate/small_inverse.hpp"
#include "acto/object/objects.hpp"

namespace acto {

template <int Dim>
class SolidContactFactor {
 public:
  static constexpr int rotations = rotation_dofs<Dim>;
  static constexpr int R = rigid_body_dofs<Dim>;
  using Square = Eigen::Matrix<double, R, R>;  // a solid's block in its rigid coordinates (v, ω)
  using Block = Eigen::Matrix<double, Dim, Dim>;
  using ArmJacobian = Eigen::Matrix<double, Dim, rotations>;  // A of the contact point: ω × a = A ω

  /// Starts the blocks of `solids` solids, all zero and joined to none.
  void reset(std::size_t solids) {
    diagonal_.assign(solids, Square::Zero());
    contact_.assign(solids, unjoined);
    reduced_.clear();
    joined_solid_.clear();
    terms_.clear();
  }
  /// Adds a to solid s's block (rigid coordinates: translation, then rotation).
  void add_diagonal(std::size_t s, const Square& a) { diagonal_[s] += a; }
  /// Solid s's joining terms act at the point whose rigid Jacobian is [I  arm].
  void join(std::size_t s, const ArmJacobian& arm) {
    if (contact_[s] == unjoined) {
      contact_[s] = reduced_.size();
      reduced_.emplace_back().arm = arm;
      joined_solid_.push_back(s);
    }
  }
  /// Adds k to block (i, j) between solids i ≠ j, both joined: the term of their contact points'
  /// motions. The caller supplies (j, i) = kᵀ as well, as BlockSparseLDLT::add says.
  void add_coupling(std::size_t i, std::size_t j, const Block& k) { terms_.push_back({i, j, k}); }

  /// Factors; false when a block is not positive definite (A_ss is not) or not finite.
  /// analyze() then factorize().
  bool factor() {
    analyze();
    return factorize();
  }
  /// The first half of factor: orders and lays out the contact points' factor by the joins and
  /// couplings given so far. The solids' blocks (add_diagonal) may come after it, before
  /// factorize; joins and couplings may not.
  void analyze() {
    contacts_.reset(reduced_.size());
    for (const Term& t : terms_) contacts_.add(contact_[t.i], contact_[t.j], t.k);
    contacts_.analyze();
  }
  /// The second half of factor, after analyze: false as factor says.
  bool factorize() {
    lone_.clear();
    inverses_.clear();
    centred_ = true;
    for (std::size_t s = 0; s < diagonal_.size(); ++s) {
      const Square& d = diagonal_[s];
      if (contact_[s] == unjoined) {
        lone_.push_back(s);
        inverses_.push_back(d);
        if (!invert_positive_definite_in_place<R>(inverses_.back().data())) return false;
        continue;
      }
      // T⁻ᵀ D T⁻¹ = [P  Q; Qᵀ  W]: Q = Q₀ − P A, W = W₀ − Q₀ᵀA − AᵀQ₀ + AᵀP A.
      Reduced& r = reduced_[contact_[s]];
      // An arm below Objects::centre_arm is rounding (a sphere's centre less the drag-weighted
      // centre it defines): taken as zero, in the factor and the solves alike.
      if (r.arm.isZero(Objects<Dim>::centre_arm)) r.arm.setZero();
      else centred_ = false;
      const Block p = d.template topLeftCorner<Dim, Dim>();
      const ArmJacobian q0 = d.template topRightCorner<Dim, rotations>();
      const ArmJacobian q = q0 - p * r.arm;
      Turn w = d.template bottomRightCorner<rotations, rotations>() - q0.transpose() * r.arm - r.arm.transpose() * q;
      if (!invert_positive_definite_in_place<rotations>(w.data())) return false;
      r.turn_inverse = w;
      r.gain = q * w;  // G = Q W⁻¹
      contacts_.add(contact_[s], contact_[s], p - r.gain * q.transpose());
    }
    return contacts_.factorize();
  }
  /// x = A_ss⁻¹ h, both by solid (R entries each); x may not alias h.
  void solve(const Eigen::VectorXd& h, Eigen::VectorXd& x) const {
    x.resize(h.size());
    auto solid = [](auto& v, std::size_t s) { return v.template segment<R>(static_cast<Eigen::Index>(R * s)); };
    // Each kind of solid in a loop of its own, not a branch per solid on its kind.
    for (std::size_t i = 0; i < lone_.size(); ++i) solid(x, lone_[i]).noalias() = inverses_[i] * solid(h, lone_[i]);
    const std::size_t joined = reduced_.size();
    if (joined == 0) return;
    contact_rhs_.resize(static_cast<Eigen::Index>(Dim * joined));
    turn_rhs_.resize(static_cast<Eigen::Index>(rotations * joined));
    // Contact points at the solids' centres (A = 0: every multilinker's) skip the arms' products.
    if (centred_) solve_joined<true>(h, x);
    else solve_joined<false>(h, x);
  }
  /// Off-diagonal blocks of the contact points' factor (fill included), Dim × Dim each.
  std::size_t lower_blocks() const { return contacts_.lower_blocks(); }

 private:
  template <bool centred>
  void solve_joined(const Eigen::VectorXd& h, Eigen::VectorXd& x) const {
    auto solid = [](auto& v, std::size_t s) { return v.template segment<R>(static_cast<Eigen::Index>(R * s)); };
    const std::size_t joined = reduced_.size();
    for (std::size_t k = 0; k < joined; ++k) {
      // h' = T⁻ᵀ h, then the rotations' part taken into the contact point's: h_u − G h'_ω.
      const Reduced& r = reduced_[k];
      const auto hs = solid(h, joined_solid_[k]);
      auto turn = turn_rhs_.template segment<rotations>(static_cast<Eigen::Index>(rotations * k));
      if constexpr (centred) turn = hs.template tail<rotations>();
      else turn.noalias() = hs.template tail<rotations>() - r.arm.transpose() * hs.template head<Dim>();
      contact_rhs_.template segment<Dim>(static_cast<Eigen::Index>(Dim * k)).noalias() = hs.template head<Dim>() - r.gain * turn;
    }
    contacts_.solve(contact_rhs_, contact_motion_);
    for (std::size_t k = 0; k < joined; ++k) {
      // ω = W⁻¹ h'_ω − Gᵀ u, then v = u − A ω (w = T⁻¹ w').
      const Reduced& r = reduced_[k];
      const Vec<Dim> u = contact_motion_.template segment<Dim>(static_cast<Eigen::Index>(Dim * k));
      auto xs = solid(x, joined_solid_[k]);
      const Eigen::Matrix<double, rotations, 1> omega =
          r.turn_inverse * turn_rhs_.template segment<rotations>(static_cast<Eigen::Index>(rotations * k)) - r.gain.transpose() * u;
      xs.template tail<rotations>() = omega;
      if constexpr (centred) xs.template head<Dim>() = u;
      else xs.template head<Dim>() = u - r.arm * omega;
    }
  }

  using Turn = Eigen::Matrix<double, rotations, rotations>;
  static constexpr std::size_t unjoined = static_cast<std::size_t>(-1);
  struct Term {
    std::size_t i, j;
    Block k;
  };
  struct Reduced {  // a joined solid's part of the reduction
    ArmJacobian arm;    // A of its contact point (join)
    Turn turn_inverse;  // W⁻¹
    ArmJacobian gain;   // G = Q W⁻¹
  };
  std::vector<Square> diagonal_;       // by solid
  std::vector<std::size_t> contact_;   // by solid: its contact point's node, or unjoined
  std::vector<std::size_t> joined_solid_;  // by node: its solid
  std::vector<Term> terms_;
  std::vector<std::size_t> lone_;      // the solids joined to none
  std::vector<Square> inverses_;       // by lone solid: its block's inverse
  std::vector<Reduced> reduced_;       // by node
  BlockSparseLDLT<Dim> contacts_;      // of the contact points' reduced blocks
  bool centred_ = true;                // every contact point at its solid's centre (A = 0)
  mutable Eigen::VectorXd contact_rhs_, turn_rhs_, contact_motion_;
};

}  // namespace acto
