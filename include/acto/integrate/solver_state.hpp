#pragma once
// SolverState: what the integrator learns over steps and a restart must not forget.
// ImplicitEuler::state() holds it and checkpoints carry it, so that a run restarted anywhere
// continues bit for bit.
#include <array>
#include <cstdint>

namespace acto {

/// The automatic choice of conjugate gradients among its paths (Elimination::automatic,
/// integrate/path_selection.hpp): each period opens with trial steps of every path (the dear
/// ones, unless chosen, every PathCostModel::full_trial_every periods); their mean modelled cost
/// (PathCostModel::step_cost) decides the rest of the period.
struct PathTrials {
  /// eliminated: the solids solved exactly, CG on the fibers; every_body: the mobility alone as
  /// preconditioner; body_blocks: each body's exact block (integrate/body_block_preconditioner.hpp);
  /// coarse: eliminated (or, where the solids cannot be, with the body blocks), with the fibers'
  /// translations as a coarse space (fiber_translations.hpp).
  enum Path : std::uint8_t { eliminated = 0, every_body = 1, body_blocks = 2, coarse = 3 };
  static constexpr int count = 4;
  Path choice = eliminated;                       ///< for the period's remaining steps
  std::array<std::uint32_t, count> steps{};       ///< trial steps solved, by Path
  std::array<double, count> cost{};               ///< their summed modelled cost, by Path

  void clear() {
    steps = {};
    cost = {};
  }
  friend bool operator==(const PathTrials&, const PathTrials&) = default;
};

struct SolverState {
  PathTrials paths{};
  friend bool operator==(const SolverState&, const SolverState&) = default;
};

}  // namespace acto
