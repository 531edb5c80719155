#pragma once
// Binder: the passive hand activity (Cytosim's default `activity = bind`): once bound it stays
// at its abscissa until it unbinds.
#include <string_view>

#include "acto/core/vector.hpp"
#include "acto/object/fiber.hpp"

namespace acto {

struct Binder {
  static constexpr std::string_view name = "binder";

  void validate(std::string_view /*who*/) const {}
  /// A bound hand's action in one step, given the force its link exerts on it (pN); returns
  /// false when the hand must detach. A binder does nothing.
  template <int Dim>
  bool act(const Fiber<Dim>& /*fiber*/, double& /*abscissa*/, const Vec<Dim>& /*force*/, double /*dt*/) const {
    return true;
  }
};

}  // namespace acto
