#pragma once
// StepAssembly: the linear system of one step of the linearised implicit Euler method
// (docs/numerics.md),
//
//     (I − θτ μP K) Δx = τ μP f(x₀) + Δx_noise,     K = ∂f/∂x at x₀,
//
// formed from the effects' hooks (model/effect.hpp) exactly as ImplicitEuler::step forms it:
// whoever needs the step's system (a benchmark, a test, an experiment on a solver) calls this
// instead of re-coding it, and gets the integrator's numbers bit for bit.
//
// With points held fixed (integrate/fixed_points.hpp) the mobility is the constrained one,
// M_W = R M, in the right-hand side, the operator and mobility(): a scene whose type can fix no
// point compiles none of it, and one that fixes none at a step takes the unconstrained arithmetic.
//
// With NoiseScheme::compensated the right-hand side also takes τ√(2θ − 1) M g, g the effects'
// random forces of covariance kT(−K) (add_thermal_force; integrate/noise_scheme.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <tuple>
#include <type_traits>

#include <Eigen/Core>

#include "acto/core/vector.hpp"
#include "acto/integrate/fixed_points.hpp"
#include "acto/integrate/integrator_parameters.hpp"
#include "acto/integrate/step_errors.hpp"
#include "acto/model/effect.hpp"

namespace acto {

namespace detail {
// Whether a scene's type can hold points fixed (Scene::fixes_points; false for a type without it).
template <class Scene>
constexpr bool fixes_points() {
  if constexpr (requires { Scene::fixes_points; }) return Scene::fixes_points;
  else return false;
}
}  // namespace detail

class StepAssembly {
 public:
  /// Linearises the objects and every effect at x₀ (prepare), sums the forces f(x₀) (an
  /// acto::error naming the effect if one is not finite), and forms the right-hand side
  /// τ μP f + noise and the threshold the solve's ‖r‖∞ must reach.
  template <class Scene>
  void assemble(Scene& scene, const IntegratorParameters& p) {
    prepare(scene, p.dt);
    if constexpr (detail::fixes_points<Scene>()) fixed_points<Scene::dimension>().prepare(scene);
    add_forces(scene);
    form_rhs(scene, p.dt);
    if (p.noise == NoiseScheme::compensated) add_compensating_noise(scene, p);
    threshold_ = threshold(scene, p);
  }
  const Eigen::VectorXd& force() const { return force_; }
  const Eigen::VectorXd& rhs() const { return rhs_; }
  double threshold() const { return threshold_; }
  /// The points held fixed at this step (empty unless an effect fixes some).
  template <int Dim>
  const FixedPoints<Dim>& fixed() const { return std::get<FixedPoints<Dim>>(fixed_); }
  /// Whether the scene holds points fixed at this step: the solve then takes the paths that know
  /// only the operator and mobility() (conjugate gradients with the mobility, plain BiCGStab).
  template <class Scene>
  bool holds_fixed(const Scene&) const {
    if constexpr (detail::fixes_points<Scene>()) return !fixed<Scene::dimension>().empty();
    else return false;
  }
  /// out = M f, M the step's mobility (constrained by the fixed points, if any).
  template <class Scene>
  void mobility(const Scene& scene, const Eigen::VectorXd& f, Eigen::VectorXd& out) const {
    scene.objects().apply_mobility(f, out);
    if constexpr (detail::fixes_points<Scene>()) fixed<Scene::dimension>().project(out);
  }

  /// out = K v, K = ∂f/∂x at x₀: every effect's stiffness, in the scene's order.
  template <class Scene>
  static void stiffness(const Scene& scene, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    constexpr int Dim = Scene::dimension;
    out.setZero(scene.objects().positions().size());
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      if constexpr (has_stiffness<std::decay_t<decltype(e)>, Dim>) e.add_stiffness(scene.objects(), v, out);
    });
  }
  /// out = (I − c μP K) v, the step's operator at c = θτ (its stiffness product kept in scratch).
  template <class Scene>
  void apply(const Scene& scene, double c, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
    stiffness(scene, v, work_);
    out.resize(scene.objects().positions().size());
    if constexpr (detail::fixes_points<Scene>()) {
      if (holds_fixed(scene)) {
        moved_.resize(out.size());
        mobility(scene, work_, moved_);
        out = v - c * moved_;
        return;
      }
    }
    scene.objects().apply_mobility_update(work_, v, -c, out);
  }

 private:
  template <class Scene>
  static void prepare(Scene& scene, double dt) {
    constexpr int Dim = Scene::dimension;
    scene.objects().prepare();
    scene.for_each_effect([&](auto& e, std::uint32_t channel) {
      if constexpr (has_prepare<std::decay_t<decltype(e)>, Dim>) e.prepare(scene.objects(), scene.context(dt, channel));
    });
  }
  template <class Scene>
  void add_forces(const Scene& scene) {
    constexpr int Dim = Scene::dimension;
    force_.setZero(scene.objects().positions().size());
    scene.for_each_effect([&](const auto& e, std::uint32_t) {
      if constexpr (has_force<std::decay_t<decltype(e)>, Dim>) e.add_force(scene.objects(), force_);
    });
    if (!all_finite(force_)) blame_force(scene, scene.step_count());
  }
  // rhs = τ μP f, then each effect's random displacement.
  template <class Scene>
  void form_rhs(Scene& scene, double dt) {
    constexpr int Dim = Scene::dimension;
    auto& objects = scene.objects();
    rhs_.resize(objects.positions().size());
    objects.apply_mobility(force_, rhs_);
    rhs_ *= dt;
    scene.for_each_effect([&](const auto& e, std::uint32_t channel) {
      if constexpr (has_noise<std::decay_t<decltype(e)>, Dim>) e.add_noise(objects, scene.context(dt, channel), rhs_);
    });
    if constexpr (detail::fixes_points<Scene>()) fixed<Dim>().project(rhs_);
  }
  // rhs += τ√(2θ − 1) M g, g = Σ the effects' random forces of covariance kT(−K): the
  // stationary covariance of the step is then kT(−K)⁻¹ for linear forces (docs/numerics.md).
  // An effect with a stiffness but no such force would leave its modes damped: an error.
  template <class Scene>
  void add_compensating_noise(Scene& scene, const IntegratorParameters& p) {
    constexpr int Dim = Scene::dimension;
    if constexpr (Scene::stochastic) {
      const auto& objects = scene.objects();
      thermal_.setZero(objects.positions().size());
      scene.for_each_effect([&](const auto& e, std::uint32_t channel) {
        using E = std::decay_t<decltype(e)>;
        if constexpr (has_thermal_force<E, Dim>) e.add_thermal_force(objects, scene.context(p.dt, channel), thermal_);
        else if constexpr (has_stiffness<E, Dim>)
          throw error("noise = compensated: effect " + std::string(E::name) +
                      " has a stiffness but no add_thermal_force (its random force of covariance kT(-K)); "
                      "use NoiseScheme::cytosim or give it the hook (model/effect.hpp)");
      });
      moved_.resize(thermal_.size());
      mobility(scene, thermal_, moved_);
      rhs_ += (std::sqrt(2 * p.theta - 1) * p.dt) * moved_;
    }
  }
  // A fraction of the smallest Brownian step; without noise, of ‖rhs‖∞ (floored).
  template <class Scene>
  double threshold(const Scene& scene, const IntegratorParameters& p) const {
    if constexpr (Scene::stochastic) {
      return p.tolerance * scene.objects().min_brownian_displacement(p.dt);
    } else {
      const Eigen::Index n = rhs_.size();
      return std::max(p.tolerance * (n ? rhs_.template lpNorm<Eigen::Infinity>() : 0.0), p.deterministic_floor);
    }
  }

  template <int Dim>
  FixedPoints<Dim>& fixed_points() { return std::get<FixedPoints<Dim>>(fixed_); }

  Eigen::VectorXd force_, rhs_, work_, moved_, thermal_;
  double threshold_ = 0;
  std::tuple<FixedPoints<2>, FixedPoints<3>> fixed_;
};

}  // namespace acto
