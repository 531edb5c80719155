#pragma once
// Finite-difference checks of an effect (MEDYAN's habit): its force is minus the gradient of
// its energy, and its stiffness product is the derivative of its force, along a displacement u.
#include <cmath>

#include <acto/model/effect.hpp>
#include <acto/model/step_context.hpp>
#include <acto/object/objects.hpp>

namespace acto::testing {

struct GradientCheck {
  double force_error = 0;      ///< |(−dE/dh) − f·u| / max(|f·u|, tiny)
  double stiffness_error = 0;  ///< |df/dh − K u| / max(|K u|, tiny)
  double force_along = 0;      ///< f·u, so a test can insist the check is not trivially zero
};

/// Central differences with step h along u at the current positions of `objects`.
template <class E, int Dim>
GradientCheck check_gradient(E& effect, Objects<Dim>& objects, const Coordinates& u, double h) {
  detail::GridCache<Dim> grid;
  const StepContext<Dim> context(0.001, 0, 0, 1, channel::effect_base, &objects, &grid);
  const Coordinates x0 = objects.positions();
  auto force_at = [&](const Coordinates& x) {
    objects.positions() = x;
    Coordinates f = Coordinates::Zero(x.size());
    effect.add_force(objects, f);
    return f;
  };
  auto energy_at = [&](const Coordinates& x) {
    objects.positions() = x;
    return effect.energy(objects);
  };
  GradientCheck out;
  const Coordinates f0 = force_at(x0);
  out.force_along = f0.dot(u);
  const double dE = (energy_at(x0 + h * u) - energy_at(x0 - h * u)) / (2 * h);
  out.force_error = std::abs(-dE - out.force_along) / std::max(std::abs(out.force_along), 1e-300);
  const Coordinates df = (force_at(x0 + h * u) - force_at(x0 - h * u)) / (2 * h);
  objects.positions() = x0;
  if constexpr (has_prepare<E, Dim>) effect.prepare(objects, context);
  Coordinates ku = Coordinates::Zero(x0.size());
  if constexpr (has_stiffness<E, Dim>) effect.add_stiffness(objects, u, ku);
  out.stiffness_error = (df - ku).norm() / std::max(ku.norm(), 1e-300);
  return out;
}

}  // namespace acto::testing
