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
// solved matrix-free by BiCGStab with one dense block per body (I − τ μP K_body)⁻¹ as
// preconditioner; then segment lengths and solid shapes are restored exactly and the effects'
// kinetics run. The integrator knows effects only through the hooks of effect/effect.hpp.
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/error.hpp"
#include "acto/effect/effect.hpp"
#include "acto/integrate/bicgstab.hpp"
#include "acto/integrate/block_stiffness.hpp"
#include "acto/integrate/step_report.hpp"
#include "acto/object/objects.hpp"

namespace acto {

enum class Preconditioner { none, block };

struct IntegratorParameters {
  double dt = 0.004;              ///< time step τ (s)
  double tolerance = 0.05;        ///< ‖r‖∞ ≤ tolerance × smallest Brownian step (SPEC §2)
  int max_iterations = 1000;      ///< Krylov iteration limit; exceeded → acto::error
  Preconditioner preconditioner = Preconditioner::block;
  double theta = 1.0;             ///< implicitness: 1 backward Euler (Cytosim), ½ trapezoidal
  /// Without noise there is no Brownian scale: the threshold is tolerance × ‖rhs‖∞, floored here.
  double deterministic_floor = 1e-15;

  void validate() const {
    require_positive("dt (s)", dt);
    require_positive("tolerance", tolerance);
    if (max_iterations < 1) throw_parameter("max_iterations", max_iterations, ">= 1");
    if (!(theta >= 0.5 && theta <= 1)) throw_parameter("theta", theta, "[0.5, 1] (unconditionally stable range)");
  }
};

class ImplicitEuler {
 public:
  explicit ImplicitEuler(IntegratorParameters parameters = {}) : p_(parameters) { p_.validate(); }
  const IntegratorParameters& parameters() const { return p_; }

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
    if (!force_.allFinite()) blame_force(scene, step);

    rhs_.resize(n);
    objects.apply_mobility(force_, rhs_);
    rhs_ *= dt;
    scene.for_each_effect([&](const auto& e, std::uint32_t channel) {
      if constexpr (has_noise<std::decay_t<decltype(e)>, Dim>) e.add_noise(objects, scene.context(dt, channel), rhs_);
    });

    double threshold;
    if constexpr (Scene::stochastic) threshold = p_.tolerance * objects.min_brownian_displacement(dt);
    else threshold = std::max(p_.tolerance * (n ? rhs_.template lpNorm<Eigen::Infinity>() : 0.0), p_.deterministic_floor);

    if (p_.preconditioner == Preconditioner::block) factor_blocks(scene);

    auto apply = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
      work_.setZero(n);
      scene.for_each_effect([&](const auto& e, std::uint32_t) {
        if constexpr (has_stiffness<std::decay_t<decltype(e)>, Dim>) e.add_stiffness(objects, v, work_);
      });
      out.resize(n);
      objects.apply_mobility(work_, out);
      out = v - (p_.theta * dt) * out;
    };
    auto precondition = [&](const Eigen::VectorXd& v, Eigen::VectorXd& out) {
      if (p_.preconditioner == Preconditioner::none) {
        out = v;
        return;
      }
      out.resize(n);
      // Explicit inverses: a small dense mat-vec per body is several times cheaper than two
      // triangular solves through Eigen's dynamic-size kernels (profiled on the paper scene).
      for (std::size_t b = 0; b < inverse_offset_.size(); ++b) {
        const auto& body = objects.bodies()[b];
        const std::size_t first = Dim * body.first_point, size = Dim * body.num_points;
        const double* m = inverses_.data() + inverse_offset_[b];
        const double* in = v.data() + first;
        double* o = out.data() + first;
        for (std::size_t r = 0; r < size; ++r) {
          double sum = 0;
          for (std::size_t c = 0; c < size; ++c) sum += m[r * size + c] * in[c];
          o[r] = sum;
        }
      }
    };
    const KrylovResult solve = bicgstab(apply, precondition, rhs_, dx_, threshold, p_.max_iterations);
    if (!solve.converged) {
      if (!std::isfinite(solve.residual) || !dx_.allFinite())
        throw error("step " + std::to_string(step) + ": the linear solve produced a non-finite residual after " +
                    std::to_string(solve.iterations) + " iterations (dt = " + detail::to_text(dt) +
                    " s may be too large for the stiffest term)");
      throw error("step " + std::to_string(step) + ": the linear solve did not converge in " +
                  std::to_string(solve.iterations) + " iterations (residual " + detail::to_text(solve.residual) +
                  " µm, threshold " + detail::to_text(threshold) + " µm; raise max_iterations or tolerance, or lower dt)");
    }

    objects.positions() += dx_;
    check_finite_positions(objects, step, "after the solve");
    objects.restore_constraints(step);

    scene.refresh_grid_reach();
    scene.for_each_effect([&](auto& e, std::uint32_t channel) {
      if constexpr (has_after_step<std::decay_t<decltype(e)>, Dim>) e.after_step(objects, scene.context(dt, channel));
    });
    scene.set_clock(step + 1, scene.time() + dt);
    return {step, scene.time(), solve.iterations, solve.residual, threshold};
  }

 private:
  template <class Scene>
  void factor_blocks(Scene& scene) {
    constexpr int Dim = Scene::dimension;
    auto& objects = scene.objects();
    auto& blocks = std::get<BlockStiffness<Dim>>(blocks_);
    blocks.reset(objects);
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      if constexpr (has_preconditioner<std::decay_t<decltype(e)>, Dim>) e.add_preconditioner(objects, blocks);
    });
    inverse_offset_.resize(blocks.size());
    std::size_t total = 0;
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      inverse_offset_[b] = total;
      total += static_cast<std::size_t>(blocks.block(b).size());
    }
    inverses_.resize(total);
    for (std::size_t b = 0; b < blocks.size(); ++b) {
      Eigen::MatrixXd& k = blocks.block(b);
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
      // Row-major copy of B⁻¹.
      Eigen::Map<Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>>(inverses_.data() + inverse_offset_[b], size, size) =
          lu_.inverse();
    }
  }
  template <int Dim>
  static void check_finite_positions(const Objects<Dim>& objects, std::uint64_t step, const char* when) {
    const auto& x = objects.positions();
    if (x.allFinite()) return;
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
  Eigen::VectorXd force_, rhs_, dx_, work_, column_;
  Eigen::MatrixXd matrix_;
  std::tuple<BlockStiffness<2>, BlockStiffness<3>> blocks_;
  Eigen::PartialPivLU<Eigen::MatrixXd> lu_;
  std::vector<double> inverses_;             // B⁻¹ of every body, row-major, back to back
  std::vector<std::size_t> inverse_offset_;
};

}  // namespace acto
