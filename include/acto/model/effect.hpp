#pragma once
// The effect interface: an effect is a struct with a `name` that declares any of the hooks
// below; the scene folds over its effects at compile time, so an undeclared hook costs nothing.
// Each concept here detects one hook. What each hook means, and how to write an effect:
// docs/writing-an-effect.md.
#include <cstddef>
#include <span>
#include <string_view>

#include "acto/core/vector.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/fiber_couplings.hpp"
#include "acto/model/solid_couplings.hpp"
#include "acto/model/step_context.hpp"
#include "acto/model/link_spring.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// An effect: any type with a `name` (reports, errors, checkpoint sections).
template <class E, int Dim>
concept Effect = requires { { E::name } -> std::convertible_to<std::string_view>; };

/// prepare(objects, context): linearise at the step's start x₀.
template <class E, int Dim>
concept has_prepare = requires(E& e, Objects<Dim>& o, const StepContext<Dim>& c) { e.prepare(o, c); };
/// add_force(objects, f): f += f(x₀).
template <class E, int Dim>
concept has_force = requires(const E& e, const Objects<Dim>& o, Coordinates& f) { e.add_force(o, f); };
/// add_stiffness(objects, v, out): out += (∂f/∂x) v (CG: symmetric negative semi-definite).
template <class E, int Dim>
concept has_stiffness = requires(const E& e, const Objects<Dim>& o, const Coordinates& v, Coordinates& out) {
  e.add_stiffness(o, v, out);
};
/// add_preconditioner(objects, blocks): the part of ∂f/∂x inside each body.
template <class E, int Dim>
concept has_preconditioner = requires(const E& e, const Objects<Dim>& o, BlockStiffness<Dim>& b) {
  e.add_preconditioner(o, b);
};
/// add_noise(objects, context, dx): the step's random displacement.
template <class E, int Dim>
concept has_noise = requires(const E& e, const Objects<Dim>& o, const StepContext<Dim>& c, Coordinates& dx) {
  e.add_noise(o, c, dx);
};
/// add_thermal_force(objects, context, g): g += a random force of covariance kT(−K), K its
/// stiffness at x₀, drawn from context.thermal_random(): the compensated noise
/// (integrate/noise_scheme.hpp). Every effect with add_stiffness needs it for that scheme.
template <class E, int Dim>
concept has_thermal_force = requires(const E& e, const Objects<Dim>& o, const StepContext<Dim>& c, Coordinates& g) {
  e.add_thermal_force(o, c, g);
};
/// binding_reach(): the range its kinetics search (asks for the segment grid).
template <class E>
concept has_binding_reach = requires(const E& e) { { e.binding_reach() } -> std::convertible_to<double>; };
/// after_step(objects, context): kinetics after the mechanical step.
template <class E, int Dim>
concept has_after_step = requires(E& e, Objects<Dim>& o, const StepContext<Dim>& c) { e.after_step(o, c); };
/// Whether an effect's stiffness may couple a solid to another body (unless it declares not).
template <class E>
constexpr bool couples_solids() {
  if constexpr (requires { E::stiffness_couples_solids; }) return E::stiffness_couples_solids;
  else return true;
}
/// add_solid_couplings(objects, couplings): ∂f/∂x between two solids, to eliminate the solids.
template <class E, int Dim>
concept has_solid_couplings = requires(const E& e, const Objects<Dim>& o, SolidCouplings<Dim>& c) {
  e.add_solid_couplings(o, c);
};
/// add_stiffness_on_fibers(objects, v, out): fibers' entries of (∂f/∂x) v, v zero on fibers.
template <class E, int Dim>
concept has_stiffness_on_fibers = requires(const E& e, const Objects<Dim>& o, const Coordinates& v, Coordinates& out) {
  e.add_stiffness_on_fibers(o, v, out);
};
/// add_fiber_couplings(objects, couplings): translation stiffness between fibers (coarse space).
template <class E, int Dim>
concept has_fiber_couplings = requires(const E& e, const Objects<Dim>& o, FiberCouplings<Dim>& c) {
  e.add_fiber_couplings(o, c);
};
/// Whether an effect's stiffness may join two fibers (unless it declares not).
template <class E>
constexpr bool joins_fibers() {
  if constexpr (requires { E::stiffness_joins_fibers; }) return E::stiffness_joins_fibers;
  else return true;
}
/// anchored_links(): its whole stiffness as springs from solids' points to fibers.
template <class E>
concept has_anchored_links = requires(const E& e) { { e.anchored_links() } -> std::convertible_to<std::span<const LinkSpring>>; };
/// Whether an effect's stiffness has, at this step, terms on solids' points alone (if it says so).
template <class E>
bool stiffness_on_solids_only(const E& e) {
  if constexpr (requires { { e.stiffness_on_solids_only() } -> std::convertible_to<bool>; }) return e.stiffness_on_solids_only();
  else return false;
}
/// Whether an effect's stiffness may, at this step, join a solid to a fiber: not if it couples no
/// solid (stiffness_couples_solids = false) or has terms on solids alone.
template <class E>
bool couples_solids_to_fibers(const E& e) {
  return couples_solids<E>() && !stiffness_on_solids_only(e);
}
/// fixed_points(): the points (flat indices, whole points: every axis) it holds exactly fixed at
/// this step. The integrator removes them from the solve, the rest of their bodies moving under
/// that constraint (integrate/fixed_points.hpp), and they keep their value bit for bit.
template <class E>
concept has_fixed_points = requires(const E& e) {
  { e.fixed_points() } -> std::convertible_to<std::span<const std::size_t>>;
};
/// energy(objects): its energy, so that tests check f = −∇E.
template <class E, int Dim>
concept has_energy = requires(const E& e, const Objects<Dim>& o) { { e.energy(o) } -> std::convertible_to<double>; };

}  // namespace acto
