#pragma once
// The scene's part of K inside each body: the blocks the body-block preconditioner and the
// solid elimination factor, gathered from every effect that declares add_preconditioner.
#include <cstdint>
#include <type_traits>
#include "acto/model/effect.hpp"
#include "acto/model/block_stiffness.hpp"

namespace acto {

// Adds each effect's blocks at the scene's current linearisation, in the forms `blocks` was reset with.
template <class Scene>
void accumulate_preconditioner_blocks(const Scene& scene, BlockStiffness<Scene::dimension>& blocks) {
  scene.for_each_effect([&](const auto& e, std::uint32_t) {
    if constexpr (has_preconditioner<std::decay_t<decltype(e)>, Scene::dimension>) e.add_preconditioner(scene.objects(), blocks);
  });
}

// A fresh set of the scene's blocks, each body in form(BodyRef): for one-off factoring (tests,
// benchmarks, experiments); the integrator resets and refills its own to keep their storage.
template <class Scene, class Form>
BlockStiffness<Scene::dimension> preconditioner_blocks(const Scene& scene, Form&& form) {
  BlockStiffness<Scene::dimension> blocks;
  blocks.reset(scene.objects(), form);
  accumulate_preconditioner_blocks(scene, blocks);
  return blocks;
}

}  // namespace acto
