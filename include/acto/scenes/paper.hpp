#pragma once
// The seed paper's scene as a library factory (Eliaz et al., "Insights from Graph Theory on the
// Morphologies of Actomyosin Networks with Multilinkers"; docs/model.md): semiflexible filaments,
// myosin-like motors, α-actinin-like crosslinkers and CaMKII-like multilinkers of valency V in a
// confining cube, with or without steric repulsion. The valency and steric are compile-time parts
// of the scene's type; with_paper_scene turns the runtime choice into that type in one place.
#include <cstddef>
#include <cstdint>
#include <type_traits>
#include <utility>

#include "acto/core/error.hpp"
#include "acto/effect/bending.hpp"
#include "acto/effect/brownian.hpp"
#include "acto/effect/confinement.hpp"
#include "acto/effect/couples.hpp"
#include "acto/effect/multilinkers.hpp"
#include "acto/effect/steric.hpp"
#include "acto/hand/hand.hpp"
#include "acto/object/placement.hpp"
#include "acto/scene.hpp"
#include "acto/space/box.hpp"

namespace acto {

/// The paper's composition; the defaults are its high-motor condition 1:1:1:1 in a 2 µm cube.
struct PaperParameters {
  std::size_t filaments = 1000, motors = 1000, crosslinkers = 1000, multilinkers = 1000;
  int valency = 6;           ///< hands per multilinker, 2 to 7 (Tammes placements)
  double box = 2.0;          ///< side of the confining cube (µm)
  bool steric = true;        ///< steric repulsion between the multilinkers (the filaments are phantom)
  std::uint64_t seed = 1;    ///< placement and every random draw of the run
  FiberParameters fibers{};  ///< the paper's filaments: 0.5 µm in 0.1 µm segments, rigidity 0.075 pN·µm²

  static constexpr int min_valency = 2, max_valency = 7;
  void validate() const {
    if (valency < min_valency || valency > max_valency) throw_parameter("valency", valency, "an integer in [2, 7]");
    require_positive("box (µm)", box);
    if (filaments == 0) throw_parameter("filaments", filaments, ">= 1");
    fibers.validate();
  }
};

/// The paper scene's type for valency V; Extra is Steric or nothing.
template <int V, class... Extra>
using PaperScene = Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, Motors, Multilinkers<V>, Extra...>;

/// The valency of a paper scene's type, and its multilinkers' effect type.
template <class Scene>
struct paper_valency;
template <int V, class... Extra>
struct paper_valency<PaperScene<V, Extra...>> : std::integral_constant<int, V> {};
template <class Scene>
using PaperMultilinkers = Multilinkers<paper_valency<Scene>::value>;

/// Builds the paper's scene of valency V (p.valency is not read): fibers and multilinkers placed
/// at random in the cube from p.seed, every couple free.
template <int V, class... Extra>
PaperScene<V, Extra...> make_paper_scene(const PaperParameters& p) {
  p.validate();
  const Box<3> box(p.box);
  PaperScene<V, Extra...> scene({.medium = {}, .seed = p.seed}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
                                Crosslinkers(p.crosslinkers, box, CouplesParameters{.stiffness = 250}, paper_binder(), paper_binder()),
                                Motors(p.motors, box, CouplesParameters{.stiffness = 250}, paper_motor(), paper_motor()),
                                Multilinkers<V>{}, Extra{}...);
  place_fibers(scene.objects(), p.filaments, p.fibers, box, p.seed);
  scene.template effect<Multilinkers<V>>().place(scene.objects(), p.multilinkers, box, p.seed);
  return scene;
}

namespace detail {
template <int V, class Visit>
decltype(auto) visit_paper_scene(const PaperParameters& p, Visit&& visit) {
  if (p.steric) {
    auto scene = make_paper_scene<V, Steric>(p);
    return std::forward<Visit>(visit)(scene);
  }
  auto scene = make_paper_scene<V>(p);
  return std::forward<Visit>(visit)(scene);
}
}  // namespace detail

/// Builds the paper scene that `p` describes and calls visit(scene) with it: visit is a generic
/// callable, instantiated once per valency and steric setting (twelve scene types). Returns what
/// visit returns (the same type for every scene). An out-of-range valency is an acto::error.
template <class Visit>
decltype(auto) with_paper_scene(const PaperParameters& p, Visit&& visit) {
  p.validate();
  switch (p.valency) {
    case 2: return detail::visit_paper_scene<2>(p, std::forward<Visit>(visit));
    case 3: return detail::visit_paper_scene<3>(p, std::forward<Visit>(visit));
    case 4: return detail::visit_paper_scene<4>(p, std::forward<Visit>(visit));
    case 5: return detail::visit_paper_scene<5>(p, std::forward<Visit>(visit));
    case 6: return detail::visit_paper_scene<6>(p, std::forward<Visit>(visit));
    default: return detail::visit_paper_scene<7>(p, std::forward<Visit>(visit));  // validate() allows no other
  }
}

}  // namespace acto
