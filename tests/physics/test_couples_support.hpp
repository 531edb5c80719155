#pragma once
// Helpers shared by the couples' tests: kinetics without mechanics, and straight test fibers.
#include <cstdint>
#include <type_traits>

#include <acto/mechanics.hpp>

#include "../support/statistics.hpp"

namespace acto::testing {

/// Statistical runs are this many times shorter under the sanitizers (tolerances follow).
inline constexpr int scale = sanitizer_scale(5);

/// Runs only the effects' kinetics (after_step) of one step: fibers stay where they are, so
/// rates and speeds are measured on a fixed geometry.
template <class Scene>
void kinetics_step(Scene& scene, double dt) {
  constexpr int Dim = Scene::dimension;
  scene.refresh_grid_reach();
  scene.for_each_effect([&](auto& e, std::uint32_t channel) {
    if constexpr (has_after_step<std::decay_t<decltype(e)>, Dim>) e.after_step(scene.objects(), scene.context(dt, channel));
  });
  scene.set_clock(scene.step_count() + 1, scene.time() + dt);
}

/// A straight fiber of the paper (0.5 µm, 5 segments) from `minus_end` along axis `axis`
/// (sign gives the direction).
template <int Dim>
std::size_t add_straight_fiber(Objects<Dim>& objects, const Vec<Dim>& minus_end, int axis, double sign = 1,
                               FiberParameters p = {}) {
  Vec<Dim> dir = Vec<Dim>::Zero();
  dir[axis] = sign;
  return objects.add_fiber(p, minus_end, dir);
}

inline Vec3 v3(double x, double y, double z) { return Vec3(x, y, z); }

}  // namespace acto::testing
