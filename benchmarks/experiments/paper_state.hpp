#pragma once
// What the solver experiments share: the paper scene as acto_paper_scene builds it (1000
// filaments, 1:1:1:1, valency V, steric optional), restored from one of its checkpoints, and one
// step's linear system at that state as ImplicitEuler::step forms it (prepare, forces, noise).
#include <acto/abp.hpp>
#include <acto/io/checkpoint.hpp>
#include <acto/mechanics.hpp>

#include <string>

namespace experiments {
using namespace acto;
using Crosslinkers = Couples<Hand<Binder>>;
using Motors = Couples<Hand<Motor>>;
template <int V, class... Extra>
using PaperScene = Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, Motors, Multilinkers<V>, Extra...>;

/// The scene of acto_paper_scene (seed 1) in a box of `side` µm, at the state of `checkpoint`.
template <int V, class... Extra>
PaperScene<V, Extra...> paper_scene(const std::string& checkpoint, std::size_t multilinkers = 1000, double side = 2.0) {
  const Box<3> box(side);
  PaperScene<V, Extra...> scene({.medium = {}, .seed = 1}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
                                Crosslinkers(1000, box, CouplesParameters{.stiffness = 250}, paper_binder(), paper_binder()),
                                Motors(1000, box, CouplesParameters{.stiffness = 250}, paper_motor(), paper_motor()),
                                Multilinkers<V>{}, Extra{}...);
  place_fibers(scene.objects(), 1000, FiberParameters{}, box, 1);
  scene.template effect<Multilinkers<V>>().place(scene.objects(), multilinkers, box, 1);
  load_checkpoint(scene, checkpoint);
  return scene;
}

/// One step's system (I − τ M K) x = rhs at the scene's state, its M⁺rhs and acto's threshold.
struct StepSystem {
  Eigen::VectorXd rhs, preimage;
  double threshold = 0;
};
template <class S>
StepSystem step_system(S& scene, double dt, double tolerance = 0.05) {
  auto& objects = scene.objects();
  const Eigen::Index n = objects.positions().size();
  objects.prepare();
  scene.for_each_effect([&](auto& e, std::uint32_t ch) {
    if constexpr (has_prepare<std::decay_t<decltype(e)>, 3>) e.prepare(objects, scene.context(dt, ch));
  });
  Eigen::VectorXd force = Eigen::VectorXd::Zero(n);
  scene.for_each_effect([&](const auto& e, std::uint32_t) {
    if constexpr (has_force<std::decay_t<decltype(e)>, 3>) e.add_force(objects, force);
  });
  StepSystem s;
  s.rhs.resize(n);
  objects.apply_mobility(force, s.rhs);
  s.rhs *= dt;
  scene.for_each_effect([&](const auto& e, std::uint32_t ch) {
    if constexpr (has_noise<std::decay_t<decltype(e)>, 3>) e.add_noise(objects, scene.context(dt, ch), s.rhs);
  });
  s.threshold = tolerance * objects.min_brownian_displacement(dt);
  objects.apply_mobility_preimage(s.rhs, s.preimage);
  return s;
}

/// out = K v, every effect's stiffness.
template <class S>
void stiffness(const S& scene, const Eigen::VectorXd& v, Eigen::VectorXd& out) {
  out.setZero(v.size());
  scene.for_each_effect([&](const auto& e, std::uint32_t) {
    if constexpr (has_stiffness<std::decay_t<decltype(e)>, 3>) e.add_stiffness(scene.objects(), v, out);
  });
}
}  // namespace experiments
