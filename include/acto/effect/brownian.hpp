#pragma once
// Brownian: thermal noise on every body, consistent with its drag (fluctuation–dissipation,
// docs/numerics.md). Without it the dynamics is deterministic (relaxation tests).
#include <string_view>

#include "acto/core/vector.hpp"
#include "acto/model/step_context.hpp"
#include "acto/object/objects.hpp"

namespace acto {

struct Brownian {
  static constexpr std::string_view name = "Brownian";

  template <int Dim>
  void add_noise(const Objects<Dim>& objects, const StepContext<Dim>& step, Coordinates& dx) const {
    objects.add_brownian_displacement(step.dt, step.seed, step.step, dx);
  }
};

}  // namespace acto
