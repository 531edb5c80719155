#pragma once
// ImplicitEuler: one step of the constrained overdamped Langevin equation dx = μP f dt + P dB by
// the linearised implicit Euler method (Nedelec & Foethke, New J. Phys. 9, 427, 2007;
// docs/numerics.md):
//
//     (I − θτ μP K) Δx = τ μP f(x₀) + Δx_noise,     K = ∂f/∂x at x₀.
//
// θ = 1 is Cytosim's backward Euler (L-stable; it damps the thermal fluctuations of a mode of
// rate λ by 1/(1 + λτ/2)); θ = ½ is the trapezoidal rule (A-stable; for linear forces it
// samples the exact equilibrium variance at any τ, but stiff modes decay by alternating sign).
//
// A step: assemble the system (integrate/step_assembly.hpp); solve it by conjugate gradients on
// the path PathSelection chooses (integrate/conjugate_gradient_step.hpp), or by BiCGStab
// (integrate/bicgstab.hpp, its block preconditioners in bicgstab_preconditioner.hpp), which
// also takes over a CG step that breaks down; move the points, restore segment lengths and solid
// shapes exactly (the points effects hold fixed kept: integrate/fixed_points.hpp), and run the
// effects' kinetics. The integrator knows effects only through the hooks of model/effect.hpp;
// its errors name the step and the culprit (step_errors.hpp).
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>
#include <tuple>
#include <type_traits>
#include <vector>

#include <Eigen/Core>

#include "acto/core/parallel.hpp"
#include "acto/core/vector.hpp"
#include "acto/integrate/bicgstab.hpp"
#include "acto/integrate/bicgstab_preconditioner.hpp"
#include "acto/integrate/conjugate_gradient_step.hpp"
#include "acto/integrate/integrator_parameters.hpp"
#include "acto/integrate/path_selection.hpp"
#include "acto/integrate/solid_motion.hpp"
#include "acto/integrate/solver_state.hpp"
#include "acto/integrate/step_assembly.hpp"
#include "acto/integrate/step_errors.hpp"
#include "acto/integrate/step_report.hpp"
#include "acto/model/effect.hpp"
#include "acto/model/link_spring.hpp"

namespace acto {

class ImplicitEuler {
 public:
  explicit ImplicitEuler(IntegratorParameters parameters = {}) : p_(parameters), selection_(p_) { p_.validate(); }
  const IntegratorParameters& parameters() const { return p_; }
  /// What the integrator learns over the steps (its path trials); checkpointed with the scene.
  SolverState& state() { return state_; }
  const SolverState& state() const { return state_; }

  /// Advances the scene by one step; returns what the solve did. Throws acto::error naming the
  /// step and the culprit on a non-finite state or a solve that does not converge.
  template <class Scene>
  StepReport step(Scene& scene) {
    StepReport report;
    with_threads(std::size_t(p_.threads), [&] { report = step_here(scene); });
    return report;
  }

 private:
  // The step, on the threads with_threads gives it.
  template <class Scene>
  StepReport step_here(Scene& scene) {
    auto& objects = scene.objects();
    const std::uint64_t step = scene.step_count();
    check_finite_positions(objects, step, "at the start of the step");
    assembly_.assemble(scene, p_);
    const Solved s = solve(scene);
    objects.positions() += dx_;
    check_finite_positions(objects, step, "after the solve");
    restore_constraints(scene);
    after_step(scene);
    const bool cg = !s.fell_back;  // what CG did, unless BiCGStab redid the step
    return {step, scene.time(), s.solve.iterations, s.solve.residual, assembly_.threshold(), s.fell_back,
            s.cg.eliminated && cg, s.cg.blocked && cg, s.cg.coarse && cg};
  }
  struct Solved {
    ConjugateGradientOutcome cg{};  // what conjugate gradients did (solver conjugate_gradient)
    KrylovResult solve{};           // the solve that gave dx, its iterations counting a failed CG's
    bool fell_back = false;
  };

  // dx: conjugate gradients on their path, then BiCGStab where they failed (or were not asked).
  template <class Scene>
  Solved solve(Scene& scene) {
    constexpr int Dim = Scene::dimension;
    const double c = p_.theta * p_.dt, threshold = assembly_.threshold();
    // With points held fixed BiCGStab goes without blocks: they know only the unconstrained mobility.
    const bool blocks = p_.preconditioner != Preconditioner::none && p_.solver == Solver::bicgstab && !assembly_.holds_fixed(scene);
    auto& preconditioner = std::get<BiCGStabBlockPreconditioner<Dim>>(bicgstab_blocks_);
    if (blocks) preconditioner.factor(scene, p_.preconditioner, c);
    Solved s;
    bool solved = false;
    if (p_.solver == Solver::conjugate_gradient) {
      solve_cg(scene, c, s);
      // A breakdown or a stall (a Jacobian that is not symmetric negative semi-definite):
      // BiCGStab takes the step over; a non-finite residual is reported below.
      solved = s.solve.converged || !std::isfinite(s.solve.residual);
    }
    s.fell_back = p_.solver == Solver::conjugate_gradient && !solved;
    if (!solved) {
      const int spent = s.solve.iterations;
      auto apply = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { assembly_.apply(scene, c, v, out); };
      auto precondition = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) { preconditioner.apply(scene, v, out); };
      s.solve = blocks ? bicgstab(bicgstab_work_, apply, precondition, assembly_.rhs(), dx_, threshold, p_.max_iterations)
                       : bicgstab(bicgstab_work_, apply, IdentityPreconditioner{}, assembly_.rhs(), dx_, threshold, p_.max_iterations);
      s.solve.iterations += spent;
    }
    if (!s.solve.converged) report_failure(scene, s.solve, c);
    return s;
  }
  // Conjugate gradients on the path of this step, the trials counting it.
  template <class Scene>
  void solve_cg(const Scene& scene, double c, Solved& s) {
    constexpr int Dim = Scene::dimension;
    const std::uint64_t step = scene.step_count();
    auto& cg = std::get<ConjugateGradientStep<Dim>>(cg_);
    if (assembly_.holds_fixed(scene)) {  // one path only: the trials neither run nor count
      s.cg = cg.solve(scene, assembly_, PathTrials::every_body, c, p_.max_iterations, dx_);
      s.solve = s.cg.solve;
      return;
    }
    const PathTrials::Path path = selection_.path(state_.paths, step);
    s.cg = cg.solve(scene, assembly_, path, c, p_.max_iterations, dx_);
    if (selection_.in_trial(step))
      selection_.record(state_.paths, step, s.cg.taken(), s.cg.solve.converged, s.cg.solve.iterations, s.cg.blocked, cg.fill());
    s.solve = s.cg.solve;
  }
  // A solve that did not converge: its residual's size and where it is largest.
  template <class Scene>
  [[noreturn]] void report_failure(const Scene& scene, const KrylovResult& solve, double c) {
    const std::uint64_t step = scene.step_count();
    if (!std::isfinite(solve.residual) || !all_finite(dx_)) throw_non_finite_solve(step, solve.iterations, p_.dt);
    Eigen::VectorXd residual(scene.objects().positions().size());
    assembly_.apply(scene, c, dx_, residual);
    residual = assembly_.rhs() - residual;
    throw_unconverged(scene.objects(), step, solve.iterations, solve.residual, residual, assembly_.threshold());
  }
  // Segment lengths and solid shapes, exact again; the fixed points, if any, kept as they were.
  template <class Scene>
  void restore_constraints(Scene& scene) {
    auto& objects = scene.objects();
    const std::uint64_t step = scene.step_count();
    const std::span<const double> hold = solid_hold(scene);
    if constexpr (detail::fixes_points<Scene>()) {
      const auto& fixed = assembly_.fixed<Scene::dimension>();
      if (!fixed.empty()) {
        fixed.restore_fibers(objects, step);
        objects.restore_constraints(step, hold);
        fixed.put_back(objects);
        return;
      }
    }
    objects.restore_constraints(step, hold);
  }
  // SolidMotion::held: per point, θτ × the stiffness of the springs anchored on it (the effects'
  // anchored_links); empty for the best fit, or a scene without solids.
  template <class Scene>
  std::span<const double> solid_hold(const Scene& scene) {
    const auto& objects = scene.objects();
    if (p_.solid_motion != SolidMotion::held || objects.num_solids() == 0) return {};
    hold_.assign(objects.num_points(), 0.0);
    const double c = p_.theta * p_.dt;
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      if constexpr (has_anchored_links<std::decay_t<decltype(e)>>)
        for (const LinkSpring& l : e.anchored_links()) hold_[l.a.point] += c * l.stiffness;
    });
    return hold_;
  }
  // After the move: the binding grid's reach, the effects' kinetics, the clock.
  template <class Scene>
  void after_step(Scene& scene) {
    constexpr int Dim = Scene::dimension;
    scene.refresh_grid_reach();
    scene.for_each_effect([&](auto& e, std::uint32_t channel) {
      if constexpr (has_after_step<std::decay_t<decltype(e)>, Dim>) e.after_step(scene.objects(), scene.context(p_.dt, channel));
    });
    scene.set_clock(scene.step_count() + 1, scene.time() + p_.dt);
  }

  IntegratorParameters p_;
  PathSelection selection_;  // CG's path at each step, from p_
  SolverState state_{};
  StepAssembly assembly_;
  Eigen::VectorXd dx_;
  std::vector<double> hold_;  // SolidMotion::held's weights, per point
  std::tuple<ConjugateGradientStep<2>, ConjugateGradientStep<3>> cg_;
  std::tuple<BiCGStabBlockPreconditioner<2>, BiCGStabBlockPreconditioner<3>> bicgstab_blocks_;
  BiCGStabWorkspace bicgstab_work_;  // the Krylov vectors, kept from step to step
};

}  // namespace acto
