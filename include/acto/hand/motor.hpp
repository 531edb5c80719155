#pragma once
// Motor: a hand that walks towards the plus end with the linear force–velocity law
// (docs/model.md; Cytosim's `activity = move`): per step it moves by τ v0 (1 + f·t / f_stall),
// clamped to [0, 2 τ v0], f the force of its link on it, t the fiber direction (f·t < 0
// opposes motion).
// Continuous abscissa, no lattice.
#include <algorithm>
#include <cstdint>
#include <string>
#include <string_view>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"
#include "acto/object/fiber.hpp"

namespace acto {

/// What a motor does when it reaches the plus end.
enum class PlusEnd : std::uint8_t {
  detach,  ///< unbinds there (Cytosim's default for `move`: hold_growing_end = 0)
  stay     ///< stays bound at the end, not moving
};

struct Motor {
  static constexpr std::string_view name = "motor";

  double unloaded_speed = 0.2;        ///< v0 (µm/s), towards the plus end
  double stall_force = 6;             ///< f_stall (pN)
  PlusEnd at_plus_end = PlusEnd::detach;  ///< behaviour at the plus end

  void validate(std::string_view who) const {
    require_positive(std::string(who) + " unloaded_speed (µm/s)", unloaded_speed);
    require_positive(std::string(who) + " stall_force (pN)", stall_force);
    if (at_plus_end != PlusEnd::detach && at_plus_end != PlusEnd::stay)
      throw_parameter(std::string(who) + " at_plus_end", static_cast<int>(at_plus_end), "detach or stay");
  }
  /// Displacement along the fiber (µm) in one step of `dt` under the load `along` = f·t (pN).
  double step_length(double along, double dt) const {
    const double free_step = dt * unloaded_speed;
    return std::clamp(free_step * (1 + along / stall_force), 0.0, 2 * free_step);
  }
  /// Moves the hand; returns false when it must detach (reached the plus end, `detach`).
  template <int Dim>
  bool act(const Fiber<Dim>& fiber, double& abscissa, const Vec<Dim>& force, double dt) const {
    const double along = force.dot(fiber.direction(abscissa));
    const double next = abscissa + step_length(along, dt);
    if (next >= fiber.length()) {
      abscissa = fiber.length();
      return at_plus_end == PlusEnd::stay;
    }
    abscissa = next;
    return true;
  }
};

}  // namespace acto
