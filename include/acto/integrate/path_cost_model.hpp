#pragma once
// PathCostModel: how conjugate gradients' automatic paths (Elimination::automatic) are tried and
// priced (integrate/path_selection.hpp, docs/numerics.md). Every trial_period steps open with
// trial_steps steps of each path; the rest of the period takes the path of least mean modelled
// cost. A step on a path costs its own fixed cost plus its iterations, each weighed by what an
// iteration costs on that path, all in plain iterations (CG over every body): iteration counts
// alone, never timings, so that a seed still gives one trajectory. The weights were fitted on
// states of the paper scene (docs/performance.md).
#include <cstdint>
#include <string>

#include "acto/core/error.hpp"
#include "acto/integrate/solver_state.hpp"

namespace acto {

struct PathCostModel {
  /// Steps between trials: the paper scene's states change over tens of seconds.
  std::uint32_t trial_period = 1000;
  std::uint32_t trial_steps = 4;  ///< trial steps of each path per period
  /// Every body and the body blocks, the dear fallbacks of scenes whose solids cannot be
  /// eliminated, are tried (unless chosen) in one period of this many; the others every period.
  std::uint32_t full_trial_every = 4;
  /// An eliminated iteration: its vectors hold the fibers alone, so it costs less than a plain one.
  double elimination_cost_ratio = 0.8;
  /// And more per block of the solids' factor's fill (SolidElimination::fill).
  double elimination_fill_ratio = 0.08;
  double block_cost_ratio = 1.05;  ///< a body-blocks iteration: one pass over the blocks more
  /// The eliminated step's own cost: factoring the solids, the elimination's products on the rhs.
  double elimination_step_cost = 6;
  double block_step_cost = 11;  ///< building and factoring the body blocks
  /// Per block of fill: the solids' factor's Schur updates grow as the square of a column's blocks.
  double elimination_fill_step_cost = 3;
  /// The coarse path costs the path it completes plus, per step, forming and factoring the
  /// fibers' translations' matrix (integrate/fiber_translations.hpp), and per iteration its
  /// restriction and solve.
  double coarse_step_cost = 1.2;
  double coarse_cost_ratio = 0.04;

  /// The cost of a step on `taken` with `iterations`, in plain iterations: the eliminated path's
  /// grows with its factor's `fill`; the coarse path's is that of the path it completes
  /// (`blocked`: the body blocks, else the eliminated one) plus its own.
  double step_cost(PathTrials::Path taken, int iterations, double fill, bool blocked = false) const {
    switch (taken) {
      case PathTrials::coarse:
        return step_cost(blocked ? PathTrials::body_blocks : PathTrials::eliminated, iterations, fill) + coarse_step_cost +
               coarse_cost_ratio * iterations;
      case PathTrials::eliminated:
        return elimination_step_cost + elimination_fill_step_cost * fill +
               (elimination_cost_ratio + elimination_fill_ratio * fill) * iterations;
      case PathTrials::body_blocks: return block_step_cost + block_cost_ratio * iterations;
      default: return iterations;
    }
  }

  void validate() const {
    if (trial_steps < 1) throw_parameter("cost_model.trial_steps", trial_steps, ">= 1");
    if (full_trial_every < 1) throw_parameter("cost_model.full_trial_every", full_trial_every, ">= 1");
    if (trial_period < PathTrials::count * static_cast<std::uint64_t>(trial_steps))
      throw_parameter("cost_model.trial_period", trial_period,
                      ">= " + std::to_string(PathTrials::count) + " × trial_steps");
    require_positive("cost_model.elimination_cost_ratio", elimination_cost_ratio);
    require_positive("cost_model.block_cost_ratio", block_cost_ratio);
    require_non_negative("cost_model.elimination_fill_ratio", elimination_fill_ratio);
    require_non_negative("cost_model.elimination_step_cost", elimination_step_cost);
    require_non_negative("cost_model.block_step_cost", block_step_cost);
    require_non_negative("cost_model.elimination_fill_step_cost", elimination_fill_step_cost);
    require_non_negative("cost_model.coarse_step_cost", coarse_step_cost);
    require_non_negative("cost_model.coarse_cost_ratio", coarse_cost_ratio);
  }
};

}  // namespace acto
