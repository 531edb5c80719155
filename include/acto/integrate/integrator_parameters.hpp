#pragma once
// IntegratorParameters: what a user sets on ImplicitEuler (integrate/implicit_euler.hpp). The
// method and the stopping test: docs/numerics.md.
#include <cstdint>

#include "acto/core/error.hpp"
#include "acto/integrate/noise_scheme.hpp"
#include "acto/integrate/path_cost_model.hpp"
#include "acto/integrate/solid_motion.hpp"
#include "acto/integrate/solver_options.hpp"

namespace acto {

struct IntegratorParameters {
  double dt = 0.004;          ///< time step τ (s)
  double tolerance = 0.05;    ///< ‖r‖∞ ≤ tolerance × the smallest Brownian step of the scene
  int max_iterations = 1000;  ///< Krylov iteration limit; exceeded → acto::error
  Preconditioner preconditioner = Preconditioner::none;
  /// Conjugate gradients: one stiffness product per iteration instead of BiCGStab's two, and
  /// the solids eliminated where trials show it pays; a step whose Jacobian is not symmetric
  /// negative semi-definite falls back to BiCGStab by itself (solver_options.hpp).
  Solver solver = Solver::conjugate_gradient;
  /// Conjugate gradients' paths (preconditioner none); automatic tries them by cost_model.
  Elimination eliminate_solids = Elimination::automatic;
  PathCostModel cost_model{};     ///< how the automatic paths are tried and priced
  double theta = 1.0;             ///< implicitness: 1 backward Euler (Cytosim), ½ trapezoidal
  /// Threads inside each step (oneTBB, core/parallel.hpp): the trajectory is the same bit for
  /// bit for any number (docs/threads.md). 1 keeps a campaign at one trajectory per core.
  int threads = 1;
  static constexpr int max_threads = 1024;
  /// The noise's covariance: Cytosim's, or compensated for θ's damping of the linear modes
  /// (integrate/noise_scheme.hpp); every effect with a stiffness then needs add_thermal_force.
  NoiseScheme noise = NoiseScheme::cytosim;
  /// How solids are made rigid again after the step: Cytosim's best fit, or a turn by the step's
  /// exact angle that keeps what holds them in place (integrate/solid_motion.hpp).
  SolidMotion solid_motion = SolidMotion::best_fit;
  /// Without noise there is no Brownian scale: the threshold is tolerance × ‖rhs‖∞, floored here.
  double deterministic_floor = 1e-15;

  void validate() const {
    require_positive("dt (s)", dt);
    require_positive("tolerance", tolerance);
    if (max_iterations < 1) throw_parameter("max_iterations", max_iterations, ">= 1");
    if (threads < 1 || threads > max_threads) throw_parameter("threads", threads, "[1, 1024]");
    if (!(theta >= 0.5 && theta <= 1)) throw_parameter("theta", theta, "[0.5, 1] (unconditionally stable range)");
    cost_model.validate();
    if (noise != NoiseScheme::cytosim && noise != NoiseScheme::compensated)
      throw_parameter("noise", static_cast<int>(noise), "NoiseScheme::cytosim (0) or NoiseScheme::compensated (1)");
    if (solid_motion != SolidMotion::best_fit && solid_motion != SolidMotion::held)
      throw_parameter("solid_motion", static_cast<int>(solid_motion), "SolidMotion::best_fit (0) or SolidMotion::held (1)");
    if (solver == Solver::conjugate_gradient && preconditioner != Preconditioner::none && preconditioner != Preconditioner::block)
      throw_parameter("preconditioner with the conjugate-gradient solver (the default)", static_cast<int>(preconditioner),
                      "none (0) or block (1); isotropic, solids and schur need solver = Solver::bicgstab");
  }
};

}  // namespace acto
