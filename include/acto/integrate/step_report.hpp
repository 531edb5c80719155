#pragma once
// StepReport: what one integration step did.
#include <cstdint>

namespace acto {

struct StepReport {
  std::uint64_t step = 0;     ///< index of the step just taken
  double time = 0;            ///< simulated time after it (s)
  int iterations = 0;         ///< Krylov iterations of the linear solve
  double residual = 0;        ///< ‖r‖∞ of the solve at exit (µm)
  double threshold = 0;       ///< the ‖r‖∞ it had to reach (µm)
  /// Conjugate gradients gave up (a Jacobian not symmetric negative semi-definite: breakdown or
  /// stall) and BiCGStab took the step; `iterations` counts both.
  bool fell_back = false;
  /// Conjugate gradients solved for the solids by block elimination (eliminate_solids).
  bool eliminated = false;
  /// Conjugate gradients were preconditioned by each body's block (Preconditioner::block, or
  /// the automatic choice).
  bool body_blocks = false;
  /// The solve had the fibers' translations as a coarse space (PathTrials::coarse), with the
  /// solids eliminated (`eliminated`) or the body blocks (`body_blocks`).
  bool coarse = false;
};

}  // namespace acto
