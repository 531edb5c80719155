#pragma once
// The stiff hard case of the paper's scene (every stiffness ×4, 1 µm box: dense, binding within
// a second), shared by the hard-case and thread tests.
#include <acto/abp.hpp>
#include <acto/mechanics.hpp>

namespace stability_support {

using StiffScene = acto::Scene<3, acto::Bending, acto::Confinement<acto::Box<3>>, acto::Brownian, acto::Couples<acto::Hand<acto::Binder>>,
                               acto::Couples<acto::Hand<acto::Motor>>, acto::Multilinkers<6>, acto::Steric>;

inline StiffScene make_stiff_scene() {
  using namespace acto;
  using Crosslinkers = Couples<Hand<Binder>>;
  using Motors = Couples<Hand<Motor>>;
  using ML = Multilinkers<6>;
  const Box<3> box(1.0);
  StiffScene scene({.medium = {}, .seed = 2}, Bending{}, Confinement<Box<3>>(box, 400.0), Brownian{},
                   Crosslinkers(150, box, {.stiffness = 1000}, paper_binder(), paper_binder()),
                   Motors(150, box, {.stiffness = 1000}, paper_motor(), paper_motor()), ML({.stiffness = 800}),
                   Steric({.push_stiffness = 2000}));
  place_fibers(scene.objects(), 150, FiberParameters{.length = 0.5, .segmentation = 0.1, .rigidity = 0.3, .radius = 0.0125}, box, 2);
  scene.effect<ML>().place(scene.objects(), 150, box, 2);
  return scene;
}

}  // namespace stability_support
