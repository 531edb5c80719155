#pragma once
// FilamentSnapshot: the positions of every filament's vertices at one instant, the input of the
// proximity graph and of the polymer order parameters (from acto or any other simulator).
#include <cstddef>
#include <span>
#include <string>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"

namespace acto {

/// Filament polylines, minus end first: filament f owns points [offsets[f], offsets[f+1]) (µm).
template <int Dim>
  requires valid_dimension<Dim>
struct FilamentSnapshot {
  std::vector<Vec<Dim>> points;           ///< all vertices, filament after filament (µm)
  std::vector<std::size_t> offsets{0};    ///< size filaments()+1, offsets[0] = 0

  /// Number of filaments.
  std::size_t filaments() const { return offsets.size() - 1; }
  /// Vertices of filament f.
  std::span<const Vec<Dim>> filament(std::size_t f) const {
    return {points.data() + offsets[f], points.data() + offsets[f + 1]};
  }
  /// Appends a filament given by its vertices.
  void add_filament(std::span<const Vec<Dim>> vertices) {
    points.insert(points.end(), vertices.begin(), vertices.end());
    offsets.push_back(points.size());
  }
  /// Throws acto::error unless offsets are non-decreasing from 0 to points.size() and every
  /// coordinate is finite.
  void validate() const {
    if (offsets.empty() || offsets.front() != 0) throw_parameter("offsets[0]", offsets.empty() ? -1 : long(offsets.front()), "0");
    for (std::size_t f = 0; f + 1 < offsets.size(); ++f)
      if (offsets[f + 1] < offsets[f])
        throw_parameter("offsets[" + std::to_string(f + 1) + "]", offsets[f + 1], ">= offsets[" + std::to_string(f) + "]");
    if (offsets.back() != points.size()) throw_parameter("offsets.back()", offsets.back(), "points.size() = " + std::to_string(points.size()));
    for (std::size_t i = 0; i < points.size(); ++i)
      if (!points[i].allFinite()) throw_parameter("points[" + std::to_string(i) + "]", points[i].transpose(), "finite coordinates");
  }
};

}  // namespace acto
