#pragma once
// The proximity graph of a snapshot (paper §E.1, docs/graphs.md): one vertex per filament, an
// edge between filaments v and w when the minimum distance between the centres of their segments
// is < d_cut. The pairs of centres closer than d_cut come from the cell list of core/cell_list.hpp
// (cells d_cut wide): cost ~ linear in the number of segments at fixed density, never all pairs,
// and memory linear in the number of segments whatever the volume they span.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "acto/core/cell_list.hpp"
#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"
#include "acto/graph/filament_snapshot.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// Paper's cutoff between segment centres (µm).
inline constexpr double default_proximity_cutoff = 0.2;

namespace detail {
/// Segment centres of every filament (a one-vertex filament contributes its vertex) and owner.
template <int Dim>
struct SegmentCentres {
  std::vector<Vec<Dim>> centre;
  std::vector<std::uint32_t> owner;
};
/// The segment centres of `s`, once `cutoff` and `s` are checked (acto::error otherwise).
template <int Dim>
SegmentCentres<Dim> segment_centres(const FilamentSnapshot<Dim>& s, double cutoff) {
  require_positive("cutoff", cutoff);
  s.validate();
  SegmentCentres<Dim> c;
  for (std::size_t f = 0; f < s.filaments(); ++f) {
    auto p = s.filament(f);
    if (p.size() == 1) {
      c.centre.push_back(p[0]);
      c.owner.push_back(std::uint32_t(f));
    }
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      c.centre.push_back(0.5 * (p[i] + p[i + 1]));
      c.owner.push_back(std::uint32_t(f));
    }
  }
  return c;
}
/// Squared distance summed axis by axis: the all-pairs reference computes it the same way, so
/// both decide a pair at exactly d_cut alike.
template <int Dim>
double centre_distance2(const Vec<Dim>& a, const Vec<Dim>& b) {
  double s2 = 0;
  for (int d = 0; d < Dim; ++d) {
    const double t = a[d] - b[d];
    s2 += t * t;
  }
  return s2;
}
/// The distinct pairs among `found` (lower << 32 | higher, repeats allowed), grouped by the
/// lower filament in a counting sort and kept once each by a stamp: linear in found.size().
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> distinct_pairs(const std::vector<std::uint64_t>& found,
                                                                           std::size_t filaments) {
  std::vector<std::uint32_t> start(filaments + 1, 0), higher(found.size());
  for (const std::uint64_t key : found) ++start[(key >> 32) + 1];
  for (std::size_t f = 0; f < filaments; ++f) start[f + 1] += start[f];
  std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
  for (const std::uint64_t key : found) higher[fill[key >> 32]++] = std::uint32_t(key);
  std::vector<std::uint32_t> stamp(filaments, UINT32_MAX);  // stamp[g] == f: (f, g) already kept
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (std::uint32_t f = 0; f < filaments; ++f)
    for (std::uint32_t e = start[f]; e < start[f + 1]; ++e)
      if (stamp[higher[e]] != f) {
        stamp[higher[e]] = f;
        pairs.emplace_back(f, higher[e]);
      }
  return pairs;
}
}  // namespace detail

/// Proximity graph of `snapshot` with cutoff d_cut (µm) by a cell list.
template <int Dim>
NetworkGraph proximity_graph(const FilamentSnapshot<Dim>& snapshot, double cutoff = default_proximity_cutoff) {
  const detail::SegmentCentres<Dim> segments = detail::segment_centres(snapshot, cutoff);
  const auto& centre = segments.centre;
  const auto& owner = segments.owner;
  // Cells a hair wider than d_cut: the list's own test (distance <= width) then passes every pair
  // the strict test below accepts, whatever the rounding of either.
  CellList<Dim> cells;
  cells.rebuild(centre, std::min(cutoff * (1 + 1e-9), std::numeric_limits<double>::max()));
  const double cut2 = cutoff * cutoff;
  // Filament pairs met, with repeats: a pair of filaments has many pairs of segments in reach, and
  // a table of the pairs met last (by a hash of the pair) drops most repeats before they are kept.
  std::vector<std::uint64_t> found, recent(4096, ~std::uint64_t(0));
  cells.for_each_pair([&](std::size_t i, std::size_t j) {
    const std::uint32_t f = owner[i], g = owner[j];
    if (f == g || !(detail::centre_distance2<Dim>(centre[i], centre[j]) < cut2)) return;
    const std::uint64_t key = f < g ? std::uint64_t(f) << 32 | g : std::uint64_t(g) << 32 | f;
    std::uint64_t& seen = recent[(key * 0x9E3779B97F4A7C15ull) >> 52];
    if (seen != key) found.push_back(seen = key);
  });
  return NetworkGraph(snapshot.filaments(), detail::distinct_pairs(found, snapshot.filaments()));
}

/// The same graph by testing every pair of segment centres: O(segments²), the reference the
/// cell list is tested against.
template <int Dim>
NetworkGraph proximity_graph_all_pairs(const FilamentSnapshot<Dim>& snapshot, double cutoff = default_proximity_cutoff) {
  const detail::SegmentCentres<Dim> segments = detail::segment_centres(snapshot, cutoff);
  const auto& centre = segments.centre;
  const auto& owner = segments.owner;
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_list;
  for (std::size_t i = 0; i < centre.size(); ++i)
    for (std::size_t j = i + 1; j < centre.size(); ++j)
      if (owner[i] != owner[j] && detail::centre_distance2<Dim>(centre[i], centre[j]) < cutoff * cutoff)
        edge_list.emplace_back(owner[i], owner[j]);
  return NetworkGraph(snapshot.filaments(), edge_list);
}

}  // namespace acto
