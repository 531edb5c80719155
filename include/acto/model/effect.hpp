#pragma once
// The effect interface. An effect is a small struct holding its parameters (and, for kinetics,
// its population); it opts into any of the hooks below by declaring the member function. The
// scene folds over its effects at compile time: a hook an effect does not declare costs nothing.
//
//   static constexpr std::string_view name          for reports and error messages (required)
//   void prepare(Objects<Dim>&, const StepContext<Dim>&)     linearise at the step's start x₀
//   void add_force(const Objects<Dim>&, Coordinates& f) const          f += f(x₀)
//   void add_stiffness(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const
//                                                                      out += (∂f/∂x) v
//                                          (Solver::conjugate_gradient wants ∂f/∂x symmetric,
//                                          negative semi-definite, as the Hessian of an energy
//                                          is; otherwise its steps fall back to BiCGStab)
//   void add_preconditioner(const Objects<Dim>&, BlockStiffness<Dim>&) const
//                                          the part of ∂f/∂x inside each body, for the
//                                          block preconditioner (optional but recommended)
//   void add_noise(const Objects<Dim>&, const StepContext<Dim>&, Coordinates& dx) const
//                                          random displacement of the step (Brownian)
//   double binding_reach() const           range its kinetics search; asks for the segment grid
//   void after_step(Objects<Dim>&, const StepContext<Dim>&)  kinetics after the mechanical step
//   double energy(const Objects<Dim>&) const   its energy, so tests check f = −∇E
//   static constexpr bool stiffness_couples_solids = false   declares that its stiffness
//                                          couples no solid point to another body (the schur
//                                          preconditioner then skips it); absent: it may
//   void add_stiffness_on_fibers(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const
//                                          out's fibers' entries += those of (∂f/∂x) v, for v zero
//                                          on the fibers (the eliminated solids' motion); its
//                                          solids' entries unspecified. Optional: add_stiffness
//                                          serves without it, at a full product's cost
//   void add_solid_couplings(const Objects<Dim>&, SolidCouplings<Dim>&) const
//                                          the terms of ∂f/∂x between points of two different
//                                          solids: with them, conjugate gradients eliminate
//                                          the solids exactly (integrate/solid_elimination.hpp).
//                                          An effect whose stiffness may couple solids and that
//                                          lacks it, or any stiffness without add_preconditioner
//                                          (the solids' own blocks must be whole), keeps the
//                                          solids in the iteration
//   void add_fiber_couplings(const Objects<Dim>&, FiberCouplings<Dim>&) const
//                                          the translation stiffness of its terms between two
//                                          different fibers, for the fibers' coarse space
//                                          (integrate/fiber_translations.hpp)
//   static constexpr bool stiffness_joins_fibers = false   declares that its stiffness joins no
//                                          two fibers. An effect with a stiffness that has
//                                          neither keeps conjugate gradients from the coarse
//                                          space
//   std::span<const LinkSpring> anchored_links() const
//                                          when its whole stiffness is isotropic springs from
//                                          a solid's point (end a) to a fiber (end b): the
//                                          eliminated solve then applies them in the solids'
//                                          rigid coordinates (AnchoredLinks) instead of calling
//                                          add_stiffness and add_stiffness_on_fibers, which the
//                                          effect still needs for the other paths
//   bool stiffness_on_solids_only() const  true when, at this step, its stiffness has terms on
//                                          solids' points alone (no fiber's point; Steric
//                                          without steric fibers): the eliminated solve then
//                                          keeps the solids in rigid coordinates and its
//                                          product on the fibers skips the effect, whose terms
//                                          are in the solids' factor. Absent: it may touch fibers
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

template <class E, int Dim>
concept Effect = requires { { E::name } -> std::convertible_to<std::string_view>; };

template <class E, int Dim>
concept has_prepare = requires(E& e, Objects<Dim>& o, const StepContext<Dim>& c) { e.prepare(o, c); };
template <class E, int Dim>
concept has_force = requires(const E& e, const Objects<Dim>& o, Coordinates& f) { e.add_force(o, f); };
template <class E, int Dim>
concept has_stiffness = requires(const E& e, const Objects<Dim>& o, const Coordinates& v, Coordinates& out) {
  e.add_stiffness(o, v, out);
};
template <class E, int Dim>
concept has_preconditioner = requires(const E& e, const Objects<Dim>& o, BlockStiffness<Dim>& b) {
  e.add_preconditioner(o, b);
};
template <class E, int Dim>
concept has_noise = requires(const E& e, const Objects<Dim>& o, const StepContext<Dim>& c, Coordinates& dx) {
  e.add_noise(o, c, dx);
};
template <class E>
concept has_binding_reach = requires(const E& e) { { e.binding_reach() } -> std::convertible_to<double>; };
template <class E, int Dim>
concept has_after_step = requires(E& e, Objects<Dim>& o, const StepContext<Dim>& c) { e.after_step(o, c); };
/// Whether an effect's stiffness may couple a solid to another body (unless it declares not).
template <class E>
constexpr bool couples_solids() {
  if constexpr (requires { E::stiffness_couples_solids; }) return E::stiffness_couples_solids;
  else return true;
}
template <class E, int Dim>
concept has_solid_couplings = requires(const E& e, const Objects<Dim>& o, SolidCouplings<Dim>& c) {
  e.add_solid_couplings(o, c);
};
template <class E, int Dim>
concept has_stiffness_on_fibers = requires(const E& e, const Objects<Dim>& o, const Coordinates& v, Coordinates& out) {
  e.add_stiffness_on_fibers(o, v, out);
};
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
template <class E, int Dim>
concept has_energy = requires(const E& e, const Objects<Dim>& o) { { e.energy(o) } -> std::convertible_to<double>; };

}  // namespace acto
