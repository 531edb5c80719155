#pragma once
// Capture: what one step's output needs, copied from the scene, so that the job writing it (on
// the output thread) reads this alone while the scene steps on.
#include <cstddef>
#include <string>
#include <string_view>
#include <type_traits>
#include <utility>
#include <vector>

#include "acto/core/vector.hpp"
#include "acto/observe/snapshot.hpp"

namespace acto::record {

/// An effect whose links the recorder writes: linked_pairs() and the kind they are recorded as.
template <class E>
concept links_filaments = requires(const E& e) {
  { e.linked_pairs() } -> std::convertible_to<FilamentPairs>;
  { E::link_kind } -> std::convertible_to<std::string_view>;
};
/// An effect with points the recorder adds to its VTK frames (the multilinkers' centres).
template <class E, int Dim>
concept has_centres = requires(const E& e, const Objects<Dim>& o) {
  { e.centres(o) } -> std::convertible_to<std::vector<Vec<Dim>>>;
};

template <int Dim>
struct Capture {
  double time = 0;
  std::size_t frame = 0;                   ///< the frame's number, when frame_due
  bool frame_due = false, record_due = false;
  FilamentSnapshot<Dim> snapshot;
  std::vector<std::pair<std::string_view, FilamentPairs>> links;  ///< (kind, pairs), in the scene's effect order
  std::vector<Vec<Dim>> centres;           ///< VTK's extra vertices, when asked
  std::vector<std::string> graphml_names;  ///< of the graphs due now
};

/// The scene's state for a frame and/or a record at its current step.
template <class Scene>
Capture<Scene::dimension> capture(const Scene& scene, bool frame, bool record, bool centres) {
  constexpr int Dim = Scene::dimension;
  Capture<Dim> c;
  c.time = scene.time();
  c.frame_due = frame;
  c.record_due = record;
  c.snapshot = filament_snapshot(scene.objects());
  scene.for_each_effect([&](const auto& e, std::uint32_t) {
    using E = std::decay_t<decltype(e)>;
    if constexpr (links_filaments<E>) c.links.emplace_back(E::link_kind, e.linked_pairs());
    if constexpr (has_centres<E, Dim>)
      if (centres) {
        const auto points = e.centres(scene.objects());
        c.centres.insert(c.centres.end(), points.begin(), points.end());
      }
  });
  return c;
}

}  // namespace acto::record
