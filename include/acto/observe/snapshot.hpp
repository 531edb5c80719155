#pragma once
// From a scene's objects to the analysis inputs: the filament snapshot, and the filament pairs
// linked by any number of populations (couples, multilinkers).
#include <algorithm>
#include <cstdint>
#include <initializer_list>
#include <type_traits>
#include <utility>
#include <vector>

#include "acto/graph/filament_snapshot.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// Every fiber of `objects` as a polyline, in fiber order.
template <int Dim>
FilamentSnapshot<Dim> filament_snapshot(const Objects<Dim>& objects) {
  FilamentSnapshot<Dim> s;
  s.points.reserve(objects.num_points());
  for (std::size_t f = 0; f < objects.num_fibers(); ++f) {
    const auto fiber = objects.fiber(f);
    for (int i = 0; i < fiber.num_points(); ++i) s.points.push_back(fiber.point(i));
    s.offsets.push_back(s.points.size());
  }
  return s;
}

using FilamentPairs = std::vector<std::pair<std::uint32_t, std::uint32_t>>;

/// The union of several lists of linked filament pairs, sorted and unique: `lists` is any range
/// of FilamentPairs, or of (name, FilamentPairs) pairs.
template <class Lists>
FilamentPairs merge_pairs(const Lists& lists) {
  FilamentPairs all;
  for (const auto& item : lists) {
    const FilamentPairs* l = nullptr;
    if constexpr (std::is_same_v<std::decay_t<decltype(item)>, FilamentPairs>) l = &item;
    else l = &item.second;
    all.insert(all.end(), l->begin(), l->end());
  }
  std::sort(all.begin(), all.end());
  all.erase(std::unique(all.begin(), all.end()), all.end());
  return all;
}
inline FilamentPairs merge_pairs(std::initializer_list<FilamentPairs> lists) { return merge_pairs<std::initializer_list<FilamentPairs>>(lists); }

}  // namespace acto
