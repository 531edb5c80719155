#pragma once
// ImplicitEuler: one step of the constrained overdamped Langevin equation dx = μP f dt + P dB,
// linearised backward Euler (Nedelec & Foethke, New J. Phys. 9, 427, 2007; SPEC §2):
//
//     (I − θ τ μP K) Δx = τ μP f(x₀) + Δx_noise,     K = ∂f/∂x at x₀,
//
// θ = 1 is Cytosim's backward Euler (L-stable; it damps the thermal fluctuations of a mode of
// rate λ by 1/(1 + λτ/2)); θ = ½ is the trapezoidal rule (A-stable; for linear forces it
// samples the exact equilibrium variance at any τ, but stiff modes decay by alternating sign).
//
// solved matrix-free by BiCGStab (optionally preconditioned by per-body blocks) or by conjugate
// gradients in the (μP)⁺ inner product (integrate/conjugate_gradient.hpp), which eliminate
// the solids exactly where trials show it saves time (integrate/solid_elimination.hpp);
// then segment lengths and solid shapes are restored exactly and the effects' kinetics run.
// The integrator knows effects only through the hooks of effect/effect.hpp.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/effect.hpp"
#include "acto/integrate/bicgstab.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/integrate/body_block_preconditioner.hpp"
#include "acto/integrate/conjugate_gradient.hpp"
#include "acto/integrate/fiber_translations.hpp"
#include "acto/integrate/scene_blocks.hpp"
#include "acto/integrate/small_inverse.hpp"
#include "acto/integrate/solid_elimination.hpp"
#include "acto/integrate/solver_state.hpp"
#include "acto/integrate/step_report.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// none: plain BiCGStab (Cytosim's default). block: the exact dense block (I − θτ μP K_body)⁻¹
/// of every body. isotropic: for fibers, the axis-averaged (I − θτ μ K_body)⁻¹ without the
/// projection, an (n+1)² matrix applied to each axis (Dim³ times cheaper to build). solids:
/// fibers left alone. Every mode but none gives each solid its exact block, in its rigid
/// coordinates: J (I − θτ Ξ⁻¹ JᵀK J)⁻¹ (JᵀJ)⁻¹ Jᵀ, a 6×6 matrix where the point block is 21×21
/// for a multilinker of valency 6 (the Krylov vectors of a solid are rigid motions, J w).
/// schur: isotropic, but solids after fibers (block Gauss–Seidel): the solids then see the
/// fibers' correction through their links, and the preconditioned operator is the Schur
/// complement on the fibers (the solids eliminated), at one more stiffness product.
/// Conjugate gradients take none (the mobility alone) or block: each body's exact block of their
/// symmetric system, the fibers' per axis and on their constraints, the solids' rigid
/// (integrate/body_block_preconditioner.hpp); the solids are then not eliminated. (Eliminating
/// them, CG takes the fibers' blocks of the same kind on the reduced system.)
enum class Preconditioner { none, block, isotropic, solids, schur };

/// bicgstab: Cytosim's solver, for any force Jacobian. conjugate_gradient: for a symmetric,
/// negative semi-definite one (every effect of acto), one product per iteration instead of
/// two; a step whose Jacobian turns out otherwise (breakdown or stall) is redone by BiCGStab.
/// Paper scene, 1000 filaments, V = 6, steric, same run, ms/step (iterations): after 1 s, CG
/// 9.23 (28.6, the solids eliminated) against BiCGStab 10.6 (20.6); after 20 s, 15.3 (33.0)
/// against 19.2 (35.1); after 100 s, 19.6 (34.0) against 24.6 (38.3).
enum class Solver { bicgstab, conjugate_gradient };

/// Whether conjugate gradients eliminate the solids (IntegratorParameters::eliminate_solids);
/// automatic chooses among eliminating them (with or without the fibers' translations as coarse
/// space), the mobility alone and the body blocks by trials; coarse takes the coarse space always
/// (on the eliminated path, or the body blocks' where the solids cannot be eliminated).
enum class Elimination { automatic, always, never, coarse };

struct IntegratorParameters {
  double dt = 0.004;              ///< time step τ (s)
  double tolerance = 0.05;        ///< ‖r‖∞ ≤ tolerance × smallest Brownian step (SPEC §2)
  int max_iterations = 1000;      ///< Krylov iteration limit; exceeded → acto::error
  /// Measured on the paper scene (1000 filaments, 1:1:1:1, V = 6, steric), ms/step (BiCGStab
  /// iterations), after 1 s / after 20 s (84% of the multilinker hands bound): none 10.8 (20.0)
  /// / 19.4 (35.1); schur 12.8 (13.4) / 17.6 (15.8); isotropic 13.8 (16.5) / 20.0 (22.5); block
  /// 20.7 (16.3) / 26.0 (20.3); solids 61 (94.5) at 20 s. Only schur sees the sphere–fiber
  /// coupling, and it pays once the multilinkers are bound; plain BiCGStab stays the default.
  Preconditioner preconditioner = Preconditioner::none;
  Solver solver = Solver::bicgstab;
  /// Conjugate gradients only (preconditioner none): solve for the solids exactly by block
  /// elimination (integrate/solid_elimination.hpp) and iterate on the fibers. Which path pays
  /// depends on the scene and its state: paper scene, 1000 filaments, ms per step (iterations),
  /// eliminating / over every body / with the body blocks: after 1 s 9.06 (15) / 10.8 (36) / 12.4
  /// (23); after 200 s 15.3 (16) / 23.1 (65) / 15.7 (22); crosslinkers and motors alone after 1 s
  /// – / 4.22 (25) / 4.73 (14), after 20 s – / 7.73 (54) / 6.38 (22) (path_costs, below).
  /// automatic therefore tries them all: every trial_period steps open with trial_steps
  /// steps of each (eliminated, every body, body blocks, coarse; the dear two, unless chosen,
  /// in one period of full_trial_every), and the rest of the period takes the
  /// path of least mean modelled cost (the cost model below: iterations weighed by their cost,
  /// plus each path's cost per step). The choice depends on iteration counts only, never
  /// on timing, so a seed still gives one trajectory; Scene::solver_state() carries it through
  /// checkpoints.
  Elimination eliminate_solids = Elimination::automatic;
  /// Steps between automatic trials (4 s at 4 ms). Every 250 steps, the trials (4 steps each of
  /// the two paths not taken, 2–2.5× dearer) cost 6% of the paper scene's step after 20 s
  /// against the eliminated path forced; its states change over tens of seconds.
  std::uint32_t trial_period = 1000;
  std::uint32_t trial_steps = 4;     ///< trial steps of each path per period
  /// Every body and the body blocks, when not the choice, are tried in one period of this many
  /// (the first of each run of them); the eliminated and coarse paths, and the choice, in every
  /// period. Those two are the fallbacks of scenes whose solids cannot be eliminated, 1.4–2.6×
  /// dearer a step where they can: their trials were ~0.8% of the paper scene's 600 s run, now
  /// ~0.2%; a scene whose state turns to favour one is caught within this many periods.
  std::uint32_t full_trial_every = 4;
  /// The trials' cost model, in plain iterations (CG over every body) of the same scene: a step
  /// on a path costs its step cost plus its iterations, each weighed by its iteration cost.
  /// Measured with benchmarks/experiments/path_costs.cpp (one step from a saved state on each
  /// path at two tolerances, processor time = per step + iterations × per iteration; medians of
  /// 21 interleaved repetitions, 15 in the refit below) in ten states: the paper scene after 1,
  /// 20, 100 and 200 s, in the 1 µm box after 1 and 20 s, with V = 2 after 1 and 20 s, without
  /// multilinkers after 1 and 20 s.
  /// Refitted on 2026-12-20 (AMD EPYC, after the rigid path's kernels got cheaper; least squares
  /// over both tolerances, then checked to pick the fastest measured path in all ten states): an
  /// eliminated iteration costs 0.78–0.97 plain ones (the reduced vectors hold the fibers alone),
  /// a little more as the solids' factor fills (SolidElimination::fill, 0–1.7 there), a blocked
  /// one about 1.05; the eliminated step costs ~6 plain iterations more than a plain step (factoring
  /// the solids, the elimination's products on the right-hand side), the blocked one ~11 (building
  /// and factoring the blocks). The previous values (1.35 + 0.2 per block of fill, 12; 1.5, 9),
  /// fitted when an eliminated iteration cost more than a plain one, took the body blocks after
  /// 200 s of the paper scene: 8.1–8.6 ms per step against 6.8–7.0 eliminating, same run.
  /// After 300 s (fill 4.1: the multilinkers' condensates) the solids' factor itself grows
  /// dear (its Schur updates go as the square of a column's blocks): eliminating took 12.3 ms
  /// per step there against 10.6 with the body blocks, at 30 iterations each, so the eliminated
  /// step also costs elimination_fill_step_cost plain iterations per block of fill (between the
  /// 200 s and 300 s states' crossover).
  /// Since 2026-12-21 the solids' factor works on the steric spheres' centres where it can
  /// (integrate/solid_contact_factor.hpp: 3×3 blocks, a quarter of the storage and an eighth of a
  /// Schur update), and the fill counts whole-block equivalents (a quarter per contact block), so
  /// the weights above price it about as before. The weights were kept: a new trajectory's states
  /// after 200 and 300 s (fill 0.50 and 0.93), path_costs, eliminated 7.8 / 10.4 ms per step (17 /
  /// 32 iterations) against 9.3 / 12.5 with the body blocks (24 / 38), which they choose.
  double elimination_cost_ratio = 0.8;
  double elimination_fill_ratio = 0.08;
  double block_cost_ratio = 1.05;
  double elimination_step_cost = 6;
  double block_step_cost = 11;
  double elimination_fill_step_cost = 3;
  /// The coarse path (PathTrials::coarse) costs the path it completes (eliminated, or body blocks
  /// without solids) plus, per step, forming
  /// and factoring E (integrate/fiber_translations.hpp), and per iteration its restriction and
  /// solve. Measured on 2026-12-22 (AMD EPYC), 250 steps from each of five states of the paper
  /// scene, three interleaved rounds, eliminated against coarse, ms per step (iterations): after
  /// 1 s 4.11–4.22 (15.3) / 4.28–4.33 (15.5); 100 s 5.15–5.20 (15.8) / 5.34–5.43 (15.3); 300 s
  /// 5.93–5.99 (18.4) / 5.87–5.91 (15.8); 450 s 7.24–7.39 (25.0) / 6.25–6.28 (16.5); 600 s
  /// 7.98–8.07 (26.7) / 6.35–6.47 (15.1). Net of the iterations saved, the coarse space costs
  /// 0.13–0.32 ms a step, 1–2 plain iterations (0.14–0.18 ms each there), of which its solve is
  /// ~9 µs an iteration: with these weights the trials take it after 300 s and not before.
  double coarse_step_cost = 1.2;
  double coarse_cost_ratio = 0.04;
  double theta = 1.0;             ///< implicitness: 1 backward Euler (Cytosim), ½ trapezoidal
  /// Without noise there is no Brownian scale: the threshold is tolerance × ‖rhs‖∞, floored here.
  double deterministic_floor = 1e-15;

  void validate() const {
    require_positive("dt (s)", dt);
    require_positive("tolerance", tolerance);
    if (max_iterations < 1) throw_parameter("max_iterations", max_iterations, ">= 1");
    if (!(theta >= 0.5 && theta <= 1)) throw_parameter("theta", theta, "[0.5, 1] (unconditionally stable range)");
    if (trial_steps < 1) throw_parameter("trial_steps", trial_steps, ">= 1");
    if (full_trial_every < 1) throw_parameter("full_trial_every", full_trial_every, ">= 1");
    if (trial_period < PathTrials::count * static_cast<std::uint64_t>(trial_steps))
      throw_parameter("trial_period", trial_period, ">= " + std::to_string(PathTrials::count) + " × trial_steps");
    require_positive("elimination_cost_ratio", elimination_cost_ratio);
    require_positive("block_cost_ratio", block_cost_ratio);
    require_non_negative("elimination_fill_ratio", elimination_fill_ratio);
    require_non_negative("elimination_step_cost", elimination_step_cost);
    require_non_negative("block_step_cost", block_step_cost);
    require_non_negative("elimination_fill_step_cost", elimination_fill_step_cost);
    require_non_negative("coarse_step_cost", coarse_step_cost);
    require_non_negative("coarse_cost_ratio", coarse_cost_ratio);
    if (solver == Solver::conjugate_gradient && preconditioner != Preconditioner::none && preconditioner != Preconditioner::block)
      throw_parameter("preconditioner with the conjugate-gradient solver", static_cast<int>(preconditioner), "none (0) or block (1)");
  }
};

class ImplicitEuler {
 public:
  explicit ImplicitEuler(IntegratorParameters parameters = {}) : p_(parameters) { p_.validate(); }
  const IntegratorParameters& parameters() const { return p_; }
  /// What the integrator learns over the steps (its path trials); checkpointed with the scene.
  SolverState& state() { return state_; }
  const SolverState& state() const { return state_; }

  /// Advances the scene by one step; returns what the solve did. Throws acto::error naming the
  /// step and the culprit on a non-finite state or a solve that does not converge.
  template <class Scene>
  StepReport step(Scene& scene) {
    constexpr int Dim = Scene::dimension;
    auto& objects = scene.objects();
    const std::uint64_t step = scene.step_count();
    const double dt = p_.dt;
    const Eigen::Index n = objects.positions().size();
    check_finite_positions(objects, step, "at the start of the step");

    objects.prepare();
    scene.for_each_effect([&](auto& e, std::uint32_t channel) {
      if constexpr (has_prepare<std::decay_t<decltype(e)>, Dim>) e.prepare(objects, scene.context(dt, channel));
    });

    force_.setZero(n);
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      if constexpr (has_force<std::decay_t<decltype(e)>, Dim>) e.add_force(objects, force_);
    });
    if (!all_finite(force_)) blame_force(scene, step);

    rhs_.resize(n);
    objects.apply_mobility(force_, rhs_);
    rhs_ *= dt;
    scene.for_each_effect([&](const auto& e, std::uint32_t channel) {
      if constexpr (has_noise<std::decay_t<decltype(e)>, Dim>) e.add_noise(objects, scene.context(dt, channel), rhs_);
    });

    double threshold;
    if constexpr (Scene::stochastic) threshold = p_.tolerance * objects.min_brownian_displacement(dt);
    else threshold = std::max(p_.tolerance * (n ? rhs_.template lpNorm<Eigen::Infinity>() : 0.0), p_.deterministic_floor);

    if (p_.preconditioner != Preconditioner::none && p_.solver == Solver::bicgstab) factor_blocks(scene);

    // out = K v, K = ∂f/∂x at x₀.
    auto stiffness = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
      out.setZero(n);
      scene.for_each_effect([&](const auto& e, std::uint32_t) {
        if constexpr (has_stiffness<std::decay_t<decltype(e)>, Dim>) e.add_stiffness(objects, v, out);
      });
    };
    auto apply = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
      stiffness(v, work_);
      out.resize(n);
      objects.apply_mobility_update(work_, v, -(p_.theta * dt), out);
    };
    // Explicit inverses: a small dense mat-vec per body is several times cheaper than two
    // triangular solves through Eigen's dynamic-size kernels (profiled on the paper scene).
    auto apply_block = [&](std::size_t b, const double* in, double* o) {
      const auto& body = objects.bodies()[b];
      const double* m = inverses_.data() + inverse_offset_[b];
      switch (block_form_[b]) {
        case BlockForm::none: std::copy(in, in + Dim * body.num_points, o); break;
        case BlockForm::rigid: {
          constexpr int R = Objects<Dim>::rigid_dofs;
          const Eigen::Map<const Eigen::Matrix<double, R, R, Eigen::RowMajor>> c(m);
          objects.solid_motion(body.index, c * objects.solid_load(body.index, in), o);
          break;
        }
        case BlockForm::per_axis: {
          const std::size_t size = body.num_points;
          for (std::size_t r = 0; r < size; ++r) {
            double sum[Dim] = {};
            for (std::size_t c = 0; c < size; ++c)
              for (int d = 0; d < Dim; ++d) sum[d] += m[r * size + c] * in[Dim * c + d];
            for (int d = 0; d < Dim; ++d) o[Dim * r + d] = sum[d];
          }
          break;
        }
        case BlockForm::dense: {
          const std::size_t size = Dim * body.num_points;
          for (std::size_t r = 0; r < size; ++r) {
            double sum = 0;
            for (std::size_t c = 0; c < size; ++c) sum += m[r * size + c] * in[c];
            o[r] = sum;
          }
          break;
        }
      }
    };
    const bool coupled = p_.preconditioner == Preconditioner::schur;
    auto precondition = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
      out.resize(n);
      for (std::size_t b = 0; b < inverse_offset_.size(); ++b) {
        const auto& body = objects.bodies()[b];
        double* o = out.data() + Dim * body.first_point;
        if (coupled && body.kind == BodyRef::Kind::solid) std::fill(o, o + Dim * body.num_points, 0.0);
        else apply_block(b, v.data() + Dim * body.first_point, o);
      }
      if (!coupled) return;
      // Block Gauss–Seidel, fibers then solids: z_s = B_s⁻¹ (v_s − A_sf z_f), so that the
      // preconditioned operator is the solids' Schur complement (one stiffness product more).
      // Only the solids' entries are read: the fibers' are scratch, so only the former are cleared.
      if (coupling_.size() != n) coupling_.setZero(n);
      for (const auto& body : objects.bodies())
        if (body.kind == BodyRef::Kind::solid)
          std::fill_n(coupling_.data() + Dim * body.first_point, Dim * body.num_points, 0.0);
      scene.for_each_effect([&](const auto& e, std::uint32_t) {
        using E = std::decay_t<decltype(e)>;
        if constexpr (has_stiffness<E, Dim> && couples_solids<E>()) e.add_stiffness(objects, out, coupling_);
      });
      constexpr int R = Objects<Dim>::rigid_dofs;
      using Square = Eigen::Map<const Eigen::Matrix<double, R, R, Eigen::RowMajor>>;
      for (std::size_t b = 0; b < inverse_offset_.size(); ++b) {
        const auto& body = objects.bodies()[b];
        if (body.kind != BodyRef::Kind::solid) continue;
        const std::size_t first = Dim * body.first_point;
        const double* m = inverses_.data() + inverse_offset_[b];
        objects.solid_motion(body.index, Square(m) * objects.solid_load(body.index, v.data() + first) +
                                             Square(m + R * R) * objects.solid_load(body.index, coupling_.data() + first),
                             out.data() + first);
      }
    };
    KrylovResult solve;
    bool solved = false, eliminated = false, blocked = false;
    if (p_.solver == Solver::conjugate_gradient) {
      auto mobility = [&](const Eigen::VectorXd& f, Eigen::VectorXd& out) { objects.apply_mobility(f, out); };
      objects.apply_mobility_preimage(rhs_, preimage_);
      PathTrials& trials = state_.paths;
      const PathTrials::Path path = cg_path(trials, step);
      coarse_ = false;
      // The coarse path eliminates the solids where it can, else (no solids: a network of
      // filaments and couples alone) completes the body blocks with the coarse space.
      const bool coarse = path == PathTrials::coarse;
      blocked = path == PathTrials::body_blocks && factor_body_blocks(scene, false);
      if (!blocked) {
        eliminated = (path == PathTrials::eliminated || coarse) && prepare_elimination(scene, coarse);
        blocked = coarse && !eliminated && factor_body_blocks(scene, true);
      }
      if (blocked) {
        const auto& blocks = std::get<BodyBlockPreconditioner<Dim>>(body_blocks_);
        const auto& translations = std::get<FiberTranslations<Dim>>(translations_);
        solve = conjugate_gradient(cg_work_, stiffness, mobility, p_.theta * dt, rhs_, preimage_, dx_, threshold, p_.max_iterations,
                                   [&](const Eigen::VectorXd& r, Eigen::VectorXd& z, Eigen::VectorXd& u) {
                                     blocks.apply(objects, r, z, u, coarse_ ? translations.translations(r) : nullptr);
                                   });
      } else if (eliminated) {
        solve = eliminated_solve(scene, stiffness, threshold);
      } else {
        solve = conjugate_gradient(cg_work_, stiffness, mobility, p_.theta * dt, rhs_, preimage_, dx_, threshold, p_.max_iterations);
      }
      // The blocks weigh the residual otherwise than the stopping test's M r: near rounding
      // (a tolerance of 10⁻⁶ on a steric cluster) the recurrence can drift from the true
      // residual, so it is checked once; a step that fails it goes to BiCGStab.
      if (solve.converged && (blocked || (eliminated && fiber_blocks_))) {
        apply(dx_, work_);
        const double residual = (rhs_ - work_).template lpNorm<Eigen::Infinity>();
        if (!(residual <= threshold)) solve.converged = false;
        solve.residual = residual;
      }
      if (in_trial(step))
        record_trial(trials, step,
                     coarse_ ? PathTrials::coarse : blocked ? PathTrials::body_blocks : eliminated ? PathTrials::eliminated : PathTrials::every_body,
                     solve, blocked, std::get<SolidElimination<Dim>>(elimination_).fill());
      // A breakdown or a stall (a Jacobian that is not symmetric negative semi-definite): BiCGStab
      // takes the step over; a non-finite residual is reported below.
      solved = solve.converged || !std::isfinite(solve.residual);
    }
    const bool fell_back = p_.solver == Solver::conjugate_gradient && !solved;
    if (!solved) {
      const int spent = solve.iterations;
      solve = p_.preconditioner == Preconditioner::none || p_.solver == Solver::conjugate_gradient
                  ? bicgstab(bicgstab_work_, apply, IdentityPreconditioner{}, rhs_, dx_, threshold, p_.max_iterations)
                  : bicgstab(bicgstab_work_, apply, precondition, rhs_, dx_, threshold, p_.max_iterations);
      solve.iterations += spent;
    }
    if (!solve.converged) {
      if (!std::isfinite(solve.residual) || !all_finite(dx_))
        throw error("step " + std::to_string(step) + ": the linear solve produced a non-finite residual after " +
                    std::to_string(solve.iterations) + " iterations (dt = " + detail::to_text(dt) +
                    " s may be too large for the stiffest term)");
      // Name the object where the residual is largest: that is where the physics is stiffest.
      Eigen::VectorXd residual(n);
      apply(dx_, residual);
      residual = rhs_ - residual;
      Eigen::Index worst = 0;
      residual.cwiseAbs().maxCoeff(&worst);
      throw error("step " + std::to_string(step) + ": the linear solve did not converge in " +
                  std::to_string(solve.iterations) + " iterations (residual " + detail::to_text(solve.residual) +
                  " µm, largest at " + objects.describe_point(static_cast<std::size_t>(worst / Dim)) + ", threshold " +
                  detail::to_text(threshold) + " µm; raise max_iterations or tolerance, or lower dt)");
    }

    objects.positions() += dx_;
    check_finite_positions(objects, step, "after the solve");
    objects.restore_constraints(step);

    scene.refresh_grid_reach();
    scene.for_each_effect([&](auto& e, std::uint32_t channel) {
      if constexpr (has_after_step<std::decay_t<decltype(e)>, Dim>) e.after_step(objects, scene.context(dt, channel));
    });
    scene.set_clock(step + 1, scene.time() + dt);
    return {step, scene.time(), solve.iterations, solve.residual, threshold, fell_back, eliminated && !fell_back,
            blocked && !fell_back, coarse_ && !fell_back};
  }

 private:
  bool automatic_paths() const {
    return p_.eliminate_solids == Elimination::automatic && p_.preconditioner == Preconditioner::none;
  }
  // The path CG takes at `step` (automatic: the trials, then their verdict).
  PathTrials::Path cg_path(PathTrials& trials, std::uint64_t step) const {
    if (p_.preconditioner == Preconditioner::block) return PathTrials::body_blocks;
    if (!automatic_paths()) {
      switch (p_.eliminate_solids) {
        case Elimination::always: return PathTrials::eliminated;
        case Elimination::coarse: return PathTrials::coarse;
        default: return PathTrials::every_body;
      }
    }
    const std::uint64_t phase = step % p_.trial_period, trial = p_.trial_steps;
    if (phase == 0) trials.clear();
    if (phase < PathTrials::count * trial) {
      const auto scheduled = static_cast<PathTrials::Path>(phase / trial);
      const bool dear = scheduled == PathTrials::every_body || scheduled == PathTrials::body_blocks;
      const bool full = (step / p_.trial_period) % p_.full_trial_every == 0;
      // A trial not held this period: its steps take the choice, uncounted (record_trial).
      if (!dear || full || scheduled == trials.choice) return scheduled;
    }
    return trials.choice;
  }
  // The cost of a step on `taken` with `iterations`, in plain iterations (the cost model above):
  // the eliminated path's step and iterations grow dearer with its factor's fill (SolidElimination::fill);
  // the coarse path's are those of the path it completes (`blocked`: the body blocks) and its own.
  double step_cost(PathTrials::Path taken, int iterations, double fill, bool blocked = false) const {
    switch (taken) {
      case PathTrials::coarse:
        return step_cost(blocked ? PathTrials::body_blocks : PathTrials::eliminated, iterations, fill) + p_.coarse_step_cost +
               p_.coarse_cost_ratio * iterations;
      case PathTrials::eliminated:
        return p_.elimination_step_cost + p_.elimination_fill_step_cost * fill +
               (p_.elimination_cost_ratio + p_.elimination_fill_ratio * fill) * iterations;
      case PathTrials::body_blocks: return p_.block_step_cost + p_.block_cost_ratio * iterations;
      default: return iterations;
    }
  }
  // Whether `step` is one of the automatic paths' trial steps.
  bool in_trial(std::uint64_t step) const {
    return automatic_paths() && step % p_.trial_period < PathTrials::count * static_cast<std::uint64_t>(p_.trial_steps);
  }
  // On a trial step (in_trial): counts it on its path at its modelled cost (step_cost); after the
  // last, chooses the path of least mean cost. A path whose trials all failed (a fallback,
  // solids that could not be eliminated, blocks not positive definite) is not chosen; every body
  // if none succeeded. `fill`: the solids' factor's, at this step.
  void record_trial(PathTrials& trials, std::uint64_t step, PathTrials::Path taken, const KrylovResult& solve, bool blocked,
                    double fill) const {
    const std::uint64_t phase = step % p_.trial_period, trial = p_.trial_steps;
    if (solve.converged && taken == static_cast<PathTrials::Path>(phase / trial)) {
      ++trials.steps[taken];
      trials.cost[taken] += step_cost(taken, solve.iterations, fill, blocked);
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
  // Each body's block for conjugate gradients (fibers per axis, solids rigid), factored; false when
  // one is not positive definite (the step then goes without). With `coarse`, also the fibers'
  // translations as coarse space over every body's coordinates (coarse_: whether it is there).
  template <class Scene>
  bool factor_body_blocks(Scene& scene, bool coarse) {
    constexpr int Dim = Scene::dimension;
    const auto& objects = scene.objects();
    auto& blocks = std::get<BlockStiffness<Dim>>(blocks_);
    blocks.reset(objects, [&](const BodyRef& body) {
      return body.kind == BodyRef::Kind::solid ? BlockForm::rigid : BlockForm::per_axis;
    });
    accumulate_preconditioner_blocks(scene, blocks);
    if (coarse) coarse_ = factor_translations(scene, blocks, [&](std::size_t body) { return Dim * objects.bodies()[body].first_point; });
    const bool factored = std::get<BodyBlockPreconditioner<Dim>>(body_blocks_).factor(objects, blocks, p_.theta * p_.dt);
    coarse_ = coarse_ && factored;
    return factored;
  }
  // Every solid's block A_ss = Ξ − θτ JᵀKJ, factored; false when the solids cannot be eliminated
  // (none, an effect that does not say what its stiffness couples, A_ss not positive definite).
  template <class Scene>
  bool prepare_elimination(Scene& scene, bool coarse) {
    constexpr int Dim = Scene::dimension;
    const auto& objects = scene.objects();
    coarse_ = false;
    if (objects.num_solids() == 0) return false;
    auto& couplings = std::get<SolidCouplings<Dim>>(couplings_);
    couplings.reset(objects);
    bool known = true;
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_stiffness<E, Dim>) {
        if constexpr (!has_preconditioner<E, Dim>) known = false;
        else if constexpr (couples_solids<E>()) {
          if constexpr (has_solid_couplings<E, Dim>) e.add_solid_couplings(objects, couplings);
          else known = false;
        }
      }
    });
    if (!known) return false;
    auto& blocks = std::get<BlockStiffness<Dim>>(blocks_);
    blocks.reset(objects, [&](const BodyRef& body) { return body.kind == BodyRef::Kind::solid ? BlockForm::rigid : BlockForm::per_axis; });
    accumulate_preconditioner_blocks(scene, blocks);
    auto& elimination = std::get<SolidElimination<Dim>>(elimination_);
    if (!elimination.prepare(objects, blocks, couplings, p_.theta * p_.dt)) return false;
    const auto first = [&](std::size_t body) { return elimination.reduced_first(body); };
    if (coarse) coarse_ = factor_translations(scene, blocks, first);
    // The fibers' blocks precondition the reduced system (without them if one is not definite).
    fiber_blocks_ = std::get<BodyBlockPreconditioner<Dim>>(body_blocks_).factor_fibers(objects, blocks, p_.theta * p_.dt, first);
    coarse_ = coarse_ && fiber_blocks_;
    return true;
  }
  // The fibers' translations as coarse space (fiber_translations.hpp), from `blocks` before the
  // fibers' blocks are factored; false when an effect whose stiffness may join two fibers does
  // not report how (add_fiber_couplings), or E is not positive definite.
  template <class Scene, class FirstCoordinate>
  bool factor_translations(Scene& scene, BlockStiffness<Scene::dimension>& blocks, FirstCoordinate&& first) {
    constexpr int Dim = Scene::dimension;
    const auto& objects = scene.objects();
    auto& couplings = std::get<FiberCouplings<Dim>>(fiber_couplings_);
    couplings.reset(objects);
    bool known = true;
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_fiber_couplings<E, Dim>) e.add_fiber_couplings(objects, couplings);
      else if constexpr (has_stiffness<E, Dim> && joins_fibers<E>()) known = known && stiffness_on_solids_only(e);
    });
    return known && std::get<FiberTranslations<Dim>>(translations_).factor(objects, blocks, couplings, p_.theta * p_.dt, first);
  }
  // Conjugate gradients on the Schur complement of the solids (solid_elimination.hpp), over the
  // fibers' coordinates packed: reduced right-hand side, iteration, then the solids' exact motion.
  template <class Scene, class Stiffness>
  KrylovResult eliminated_solve(Scene& scene, Stiffness& stiffness, double threshold) {
    constexpr int Dim = Scene::dimension;
    const auto& objects = scene.objects();
    const auto& elimination = std::get<SolidElimination<Dim>>(elimination_);
    const Eigen::Index n = rhs_.size();
    const double c = p_.theta * p_.dt;
    // out += K_c v, K_c the effects whose stiffness may couple a solid to another body.
    auto add_coupling = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
      scene.for_each_effect([&](const auto& e, std::uint32_t) {
        using E = std::decay_t<decltype(e)>;
        if constexpr (has_stiffness<E, Dim> && couples_solids<E>()) e.add_stiffness(objects, v, out);
      });
    };
    // out's fibers' entries += K_yc v, v zero on the fibers: the same effects, through their
    // cheaper product onto the fibers where they have one.
    auto add_coupling_to_fibers = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
      scene.for_each_effect([&](const auto& e, std::uint32_t) {
        using E = std::decay_t<decltype(e)>;
        if constexpr (has_stiffness_on_fibers<E, Dim> && couples_solids<E>()) e.add_stiffness_on_fibers(objects, v, out);
        else if constexpr (has_stiffness<E, Dim> && couples_solids<E>()) e.add_stiffness(objects, v, out);
      });
    };
    // Vectors on the point layout that are zero on the solids (fibers_only_) or on the fibers
    // (solids_only_): the fibers' part of an iterate, the solids' response to it.
    fibers_only_.setZero(n);
    solids_only_.setZero(n);
    // g = (M⁺b)_y + c K_ys J A_ss⁻¹ h, and M_y g.
    elimination.solve_solids(objects, &preimage_, nullptr, c, solids_only_);
    work_.setZero(n);
    add_coupling_to_fibers(solids_only_, work_);
    work_ = preimage_ + c * work_;
    elimination.gather(work_, reduced_preimage_);
    elimination.apply_mobility(objects, reduced_preimage_, reduced_rhs_);
    // S p = M_y⁺p − c K_eff p, K_eff p = K_yy p + K_ys J y with y = c A_ss⁻¹ Jᵀ K_sy p: one full
    // product on the fibers' part (its solids' entries are K_sy p), one of the coupling effects
    // on the solids' response.
    // When every effect that joins solids to fibers gives its springs (anchored_links), the
    // solids' loads and motions are taken in rigid coordinates, spring by spring, without a
    // pass over the solids' points (AnchoredLinks): the same product.
    auto& anchored = std::get<AnchoredLinks<Dim>>(anchored_);
    anchored.clear();
    bool rigid = true;
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_anchored_links<E>) anchored.add(objects, e.anchored_links());
      else if constexpr (has_stiffness<E, Dim>) rigid = rigid && !couples_solids_to_fibers(e);
    });
    constexpr int R = Objects<Dim>::rigid_dofs;
    const auto loads_size = static_cast<Eigen::Index>(R * objects.num_solids());
    // On the rigid path the effects that remain join no solid to a fiber and see zero on the
    // solids, so they leave work_'s solids' entries at zero: only the fibers' are cleared. Those
    // whose terms are on solids alone (the paper's steric spheres) would add only zeros: skipped.
    if (rigid) work_.setZero(n);
    auto schur = [&](const Eigen::VectorXd& p, Eigen::VectorXd& out) {
      elimination.scatter(p, fibers_only_);
      if (rigid) {
        elimination.clear_fibers(work_);
        scene.for_each_effect([&](const auto& e, std::uint32_t) {
          using E = std::decay_t<decltype(e)>;
          if constexpr (has_stiffness<E, Dim> && !has_anchored_links<E>)
            if (!stiffness_on_solids_only(e)) e.add_stiffness(objects, fibers_only_, work_);
        });
        loads_.setZero(loads_size);
        anchored.take_loads(fibers_only_, loads_);
        loads_ *= c;
        elimination.solve_rigid(loads_, motions_);
        anchored.add_product(motions_, work_);
      } else {
        stiffness(fibers_only_, work_);
        elimination.solve_solids(objects, nullptr, &work_, c, solids_only_);
        add_coupling_to_fibers(solids_only_, work_);
      }
      elimination.gather(work_, out);
    };
    auto mobility = [&](const Eigen::VectorXd& f, Eigen::VectorXd& out) { elimination.apply_mobility(objects, f, out); };
    const auto& fiber_blocks = std::get<BodyBlockPreconditioner<Dim>>(body_blocks_);
    KrylovResult solve;
    int spent = 0;
    if (fiber_blocks_) {
      const auto& translations = std::get<FiberTranslations<Dim>>(translations_);
      solve = conjugate_gradient(cg_work_, schur, mobility, c, reduced_rhs_, reduced_preimage_, reduced_x_, threshold, p_.max_iterations,
                                 [&](const Eigen::VectorXd& r, Eigen::VectorXd& z, Eigen::VectorXd& u) {
                                   fiber_blocks.apply(objects, r, z, u, coarse_ ? translations.translations(r) : nullptr);
                                 });
      // Unconverged but finite (a tolerance at the rounding floor of rᵀBr): the mobility instead.
      if (!solve.converged && !solve.breakdown && std::isfinite(solve.residual)) {
        fiber_blocks_ = coarse_ = false;
        spent = solve.iterations;
      }
    }
    if (!fiber_blocks_) {
      solve = conjugate_gradient(cg_work_, schur, mobility, c, reduced_rhs_, reduced_preimage_, reduced_x_, threshold, p_.max_iterations);
      solve.iterations += spent;
    }
    if (solve.converged) {
      dx_.setZero(n);
      elimination.scatter(reduced_x_, dx_);
      work_.setZero(n);
      add_coupling(dx_, work_);  // K_sy x: only the solids' entries are read
      elimination.solve_solids(objects, &preimage_, &work_, c, dx_);
    }
    return solve;
  }
  template <class Scene>
  void factor_blocks(Scene& scene) {
    constexpr int Dim = Scene::dimension;
    using Form = BlockForm;
    auto& objects = scene.objects();
    auto& blocks = std::get<BlockStiffness<Dim>>(blocks_);
    blocks.reset(objects, [&](const BodyRef& body) {
      if (body.kind == BodyRef::Kind::solid) return Form::rigid;
      switch (p_.preconditioner) {
        case Preconditioner::solids: return Form::none;
        case Preconditioner::block: return Form::dense;
        default: return Form::per_axis;
      }
    });
    accumulate_preconditioner_blocks(scene, blocks);
    constexpr auto rigid = static_cast<std::size_t>(Objects<Dim>::rigid_dofs);
    inverse_offset_.resize(blocks.size());
    block_form_.resize(blocks.size());
    std::size_t total = 0;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const std::size_t side = static_cast<std::size_t>(blocks.block(b).rows());
      inverse_offset_[b] = total;
      block_form_[b] = blocks.form(b);
      switch (block_form_[b]) {
        case BlockForm::none: break;
        case BlockForm::rigid: total += 2 * rigid * rigid; break;  // C, then its coupling
        default: total += side * side; break;
      }
    }
    inverses_.resize(total);
    using RowMajor = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      const auto k = blocks.block(b);
      const auto& body = objects.bodies()[b];
      double* out = inverses_.data() + inverse_offset_[b];
      switch (block_form_[b]) {
        case BlockForm::none: break;
        case BlockForm::rigid: factor_rigid(objects, body, k, out); break;
        case BlockForm::per_axis: {
          // B = I − θτ μ K̄ (symmetric, definite for stable forces); μ = points/ξ of the fiber.
          const auto fiber = objects.fiber(body.index);
          const double scale = p_.theta * p_.dt * static_cast<double>(fiber.num_points()) / fiber.drag();
          const auto m = static_cast<Eigen::Index>(body.num_points);
          Eigen::Map<RowMajor> inverse(out, m, m);
          inverse = -scale * k;
          inverse.diagonal().array() += 1;
          if (!invert_in_place(out, static_cast<int>(m), pivots_)) Eigen::Map<RowMajor>(out, m, m).setIdentity();  // left alone
          break;
        }
        case BlockForm::dense: {
          const Eigen::Index size = k.rows();
          matrix_.resize(size, size);
          column_.resize(size);
          // B = I − θτ μP K: μP applied to each column of K.
          for (Eigen::Index c = 0; c < size; ++c) {
            objects.apply_body_mobility(b, k.col(c).data(), column_.data());
            matrix_.col(c) = -(p_.theta * p_.dt) * column_;
            matrix_(c, c) += 1;
          }
          lu_.compute(matrix_);
          Eigen::Map<RowMajor>(out, size, size) = lu_.inverse();
          break;
        }
      }
    }
  }
  // A solid's block in rigid coordinates w (points move by J w): B = I − θτ Ξ⁻¹ JᵀK J (JᵀK J
  // accumulated by BlockStiffness), and the stored C = B⁻¹ (JᵀJ)⁻¹ = (JᵀJ B)⁻¹ maps the load
  // Jᵀr of a rigid motion r to the motion's preconditioned coordinates. A collinear solid's
  // JᵀJ is singular (no rotation about its axis moves a point): that rotation is made to count
  // (GramSolver::matrix), which changes nothing for loads, since they never excite it. Then,
  // for the schur mode, θτ C JᵀJ Ξ⁻¹: it maps the load Jᵀc of a force c to C Jᵀ(θτ Ξ⁻¹Jᵀc).
  template <int Dim>
  void factor_rigid(const Objects<Dim>& objects, const BodyRef& body, const Eigen::Map<Eigen::MatrixXd>& reduced, double* out) {
    constexpr int R = Objects<Dim>::rigid_dofs;
    using Square = Eigen::Matrix<double, R, R>;
    const Eigen::Matrix<double, R, 1> mobility = objects.solid_drag(body.index).cwiseInverse();
    const Square block = Square::Identity() - (p_.theta * p_.dt) * mobility.asDiagonal() * reduced;
    Eigen::Map<Eigen::Matrix<double, R, R, Eigen::RowMajor>> c(out), coupling(out + R * R);
    // JᵀJ with a collinear solid's motionless rotation made to count: on loads Jᵀr, which have
    // no part along it, its inverse is the pseudo-inverse.
    const Square gram = objects.gram(body.index).matrix();
    c = (gram * block).partialPivLu().inverse();
    coupling = (p_.theta * p_.dt) * c * gram * mobility.asDiagonal();
  }
  template <int Dim>
  static void check_finite_positions(const Objects<Dim>& objects, std::uint64_t step, const char* when) {
    const auto& x = objects.positions();
    if (all_finite(x)) return;
    for (Eigen::Index i = 0; i < x.size(); ++i)
      if (!std::isfinite(x[i]))
        throw error("step " + std::to_string(step) + ": non-finite position " + when + " at " +
                    objects.describe_point(static_cast<std::size_t>(i / Dim)));
  }
  // Names the first effect whose force is not finite, and the object it acts on.
  template <class Scene>
  [[noreturn]] void blame_force(Scene& scene, std::uint64_t step) {
    constexpr int Dim = Scene::dimension;
    const auto& objects = scene.objects();
    std::string culprit = "an effect";
    bool found = false;
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      using E = std::decay_t<decltype(e)>;
      if constexpr (has_force<E, Dim>) {
        if (found) return;
        Eigen::VectorXd f = Eigen::VectorXd::Zero(objects.positions().size());
        e.add_force(objects, f);
        for (Eigen::Index i = 0; i < f.size(); ++i)
          if (!std::isfinite(f[i])) {
            culprit = std::string(E::name) + " on " + objects.describe_point(static_cast<std::size_t>(i / Dim));
            found = true;
            break;
          }
      }
    });
    throw error("step " + std::to_string(step) + ": non-finite force from " + culprit);
  }

  IntegratorParameters p_;
  SolverState state_{};
  Eigen::VectorXd force_, rhs_, dx_, work_, column_, coupling_, preimage_;
  Eigen::MatrixXd matrix_;
  ConjugateGradientWorkspace cg_work_;       // the Krylov solvers' vectors, kept from step to step
  BiCGStabWorkspace bicgstab_work_;
  std::tuple<BlockStiffness<2>, BlockStiffness<3>> blocks_;
  std::tuple<SolidElimination<2>, SolidElimination<3>> elimination_;
  std::tuple<BodyBlockPreconditioner<2>, BodyBlockPreconditioner<3>> body_blocks_;
  std::tuple<SolidCouplings<2>, SolidCouplings<3>> couplings_;
  bool fiber_blocks_ = false;                // the eliminated path has the fibers' blocks
  bool coarse_ = false;                      // and the fibers' translations as coarse space
  std::tuple<FiberCouplings<2>, FiberCouplings<3>> fiber_couplings_;
  std::tuple<FiberTranslations<2>, FiberTranslations<3>> translations_;
  Eigen::VectorXd fibers_only_, solids_only_, reduced_preimage_, reduced_rhs_, reduced_x_;
  std::tuple<AnchoredLinks<2>, AnchoredLinks<3>> anchored_;  // the eliminated product's springs to solids
  Eigen::VectorXd loads_, motions_;          // the solids' rigid loads and motions in that product
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<int> pivots_;                  // scratch of invert_in_place
  std::vector<double> inverses_;             // B⁻¹ of every body, row-major, back to back
  std::vector<std::size_t> inverse_offset_;
  std::vector<BlockForm> block_form_;        // per body: how its inverse acts (none: identity)
};

}  // namespace acto
