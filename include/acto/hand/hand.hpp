#pragma once
// Hand<Activity, Unbinding>: an actin-binding site. It binds a fiber segment within
// `binding_range` at rate `binding_rate` (docs/model.md, binding.hpp), acts while bound
// (Activity: Binder, Motor, or a user's struct), and unbinds by its Unbinding law. The policies
// are chosen at compile time, replacing Cytosim's `activity` string.
#include <concepts>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"
#include "acto/hand/binder.hpp"
#include "acto/hand/motor.hpp"
#include "acto/hand/unbinding.hpp"
#include "acto/object/fiber.hpp"
#include "acto/object/interpolation.hpp"

namespace acto {

/// What a hand does while bound: `bool act(fiber, abscissa&, force, dt) const` (false = detach)
/// and `void validate(std::string_view who) const`.
template <class A, int Dim>
concept HandActivity = requires(const A& a, const Fiber<Dim>& f, double& s, const Vec<Dim>& force, double dt,
                                std::string_view who) {
  { a.act(f, s, force, dt) } -> std::convertible_to<bool>;
  a.validate(who);
};

/// The defaults are the paper's binder (α-actinin) values; paper_motor() gives its myosin hand.
template <class Activity = Binder, class Unbinding = ConstantUnbinding>
  requires HandActivity<Activity, 3> && UnbindingLaw<Unbinding>
struct Hand {
  using activity_type = Activity;
  using unbinding_type = Unbinding;

  double binding_rate = 5;         ///< kon (1/s); 0 = never binds
  double binding_range = 0.0175;   ///< capture distance to a segment (µm)
  Unbinding unbinding{};           ///< koff law
  Activity activity{};             ///< what it does while bound

  /// Throws acto::error naming the offending parameter, prefixed by `who`.
  void validate(std::string_view who) const {
    require_non_negative(std::string(who) + " binding_rate (1/s)", binding_rate);
    require_positive(std::string(who) + " binding_range (µm)", binding_range);
    unbinding.validate(who);
    activity.validate(who);
  }
};

template <class T>
inline constexpr bool is_hand = false;
template <class A, class U>
inline constexpr bool is_hand<Hand<A, U>> = true;

/// State of one hand: free, or bound to (fiber, abscissa). Plain data (checkpointing).
struct HandState {
  static constexpr std::uint32_t no_fiber = std::numeric_limits<std::uint32_t>::max();
  std::uint32_t fiber = no_fiber;  ///< fiber index, no_fiber when free
  double abscissa = 0;             ///< µm from the minus end
  double counter = 0;              ///< what is left of its Exp(1) unbinding counter
  Interpolation at{};              ///< cache of the fiber's interpolate(abscissa)

  bool bound() const { return fiber != no_fiber; }
};

/// The seed paper's α-actinin hand (its Table S.I; docs/model.md): kon 5 /s, range 17.5 nm,
/// koff 0.1 /s.
inline Hand<Binder> paper_binder() { return {.binding_rate = 5, .binding_range = 0.0175, .unbinding = {.rate = 0.1}}; }
/// The seed paper's myosin hand (its Table S.I; docs/model.md): kon 10 /s, range 50 nm,
/// koff 0.1 /s, v0 0.2 µm/s, stall 6 pN.
inline Hand<Motor> paper_motor() {
  return {.binding_rate = 10, .binding_range = 0.05, .unbinding = {.rate = 0.1},
          .activity = {.unloaded_speed = 0.2, .stall_force = 6}};
}

}  // namespace acto
