#pragma once
// PathSelection: which path conjugate gradients take at a step (eliminated, every body, body
// blocks, coarse), and what the automatic choice learns from its trials, kept in PathTrials
// (integrate/solver_state.hpp) so that a checkpoint carries it. The schedule and the prices:
// PathCostModel (integrate/path_cost_model.hpp).
#include <cstdint>

#include "acto/integrate/integrator_parameters.hpp"
#include "acto/integrate/path_cost_model.hpp"
#include "acto/integrate/solver_options.hpp"
#include "acto/integrate/solver_state.hpp"

namespace acto {

class PathSelection {
 public:
  explicit PathSelection(const IntegratorParameters& p)
      : preconditioner_(p.preconditioner), elimination_(p.eliminate_solids), model_(p.cost_model) {}

  /// Whether the paths are chosen by trials (Elimination::automatic, no preconditioner forced).
  bool automatic() const { return elimination_ == Elimination::automatic && preconditioner_ == Preconditioner::none; }

  /// The path at `step`: the one forced, or (automatic) the trial scheduled, then the verdict.
  /// A period's first step clears the trials.
  PathTrials::Path path(PathTrials& trials, std::uint64_t step) const {
    if (preconditioner_ == Preconditioner::block) return PathTrials::body_blocks;
    if (!automatic()) {
      switch (elimination_) {
        case Elimination::always: return PathTrials::eliminated;
        case Elimination::coarse: return PathTrials::coarse;
        default: return PathTrials::every_body;
      }
    }
    const std::uint64_t phase = step % model_.trial_period, trial = model_.trial_steps;
    if (phase == 0) trials.clear();
    if (phase < PathTrials::count * trial) {
      const auto scheduled = static_cast<PathTrials::Path>(phase / trial);
      const bool dear = scheduled == PathTrials::every_body || scheduled == PathTrials::body_blocks;
      const bool full = (step / model_.trial_period) % model_.full_trial_every == 0;
      // A trial not held this period: its steps take the choice, uncounted (record).
      if (!dear || full || scheduled == trials.choice) return scheduled;
    }
    return trials.choice;
  }

  /// Whether `step` is one of the automatic paths' trial steps.
  bool in_trial(std::uint64_t step) const {
    return automatic() && step % model_.trial_period < PathTrials::count * static_cast<std::uint64_t>(model_.trial_steps);
  }

  /// On a trial step (in_trial): counts it on its path at its modelled cost; after the last,
  /// chooses the path of least mean cost. A path whose trials all failed (a fallback, solids that
  /// could not be eliminated, blocks not positive definite) is not chosen; every body if none
  /// succeeded. `blocked`: the coarse path completed the body blocks; `fill`: the solids' factor's.
  void record(PathTrials& trials, std::uint64_t step, PathTrials::Path taken, bool converged, int iterations, bool blocked,
              double fill) const {
    const std::uint64_t phase = step % model_.trial_period, trial = model_.trial_steps;
    if (converged && taken == static_cast<PathTrials::Path>(phase / trial)) {
      ++trials.steps[taken];
      trials.cost[taken] += model_.step_cost(taken, iterations, fill, blocked);
    }
    if (phase + 1 < PathTrials::count * trial) return;
    trials.choice = PathTrials::every_body;
    double best = 0;
    bool found = false;
    for (int path = 0; path < PathTrials::count; ++path) {
      if (trials.steps[path] == 0) continue;
      const double cost = trials.cost[path] / trials.steps[path];
      if (!found || cost < best) {
        found = true;
        best = cost;
        trials.choice = static_cast<PathTrials::Path>(path);
      }
    }
  }

 private:
  Preconditioner preconditioner_;
  Elimination elimination_;
  PathCostModel model_;
};

}  // namespace acto
