#pragma once
// The step's error reports: an acto::error naming the step and the culprit (the point, the
// effect, where the residual is largest), so that a failed run says where its physics broke.
#include <cmath>
#include <cstdint>
#include <string>
#include <type_traits>

#include <Eigen/Core>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/effect.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// Throws naming the first non-finite coordinate's point, `when` in the step.
template <int Dim>
void check_finite_positions(const Objects<Dim>& objects, std::uint64_t step, const char* when) {
  const auto& x = objects.positions();
  if (all_finite(x)) return;
  for (Eigen::Index i = 0; i < x.size(); ++i)
    if (!std::isfinite(x[i]))
      throw error("step " + std::to_string(step) + ": non-finite position " + when + " at " +
                  objects.describe_point(static_cast<std::size_t>(i / Dim)));
}

/// Names the first effect whose force is not finite, and the object it acts on.
template <class Scene>
[[noreturn]] void blame_force(const Scene& scene, std::uint64_t step) {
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

/// A solve whose residual or answer is not finite: most often a dt too large for the stiffest term.
[[noreturn]] inline void throw_non_finite_solve(std::uint64_t step, int iterations, double dt) {
  throw error("step " + std::to_string(step) + ": the linear solve produced a non-finite residual after " +
              std::to_string(iterations) + " iterations (dt = " + detail::to_text(dt) +
              " s may be too large for the stiffest term)");
}

/// A solve that did not converge: names the point where `residual` (b − A x) is largest, since
/// that is where the physics is stiffest. `norm`: the solver's ‖r‖∞ at exit.
template <int Dim>
[[noreturn]] void throw_unconverged(const Objects<Dim>& objects, std::uint64_t step, int iterations, double norm,
                                    const Eigen::VectorXd& residual, double threshold) {
  Eigen::Index worst = 0;
  residual.cwiseAbs().maxCoeff(&worst);
  throw error("step " + std::to_string(step) + ": the linear solve did not converge in " + std::to_string(iterations) +
              " iterations (residual " + detail::to_text(norm) + " µm, largest at " +
              objects.describe_point(static_cast<std::size_t>(worst / Dim)) + ", threshold " + detail::to_text(threshold) +
              " µm; raise max_iterations or tolerance, or lower dt)");
}

}  // namespace acto
