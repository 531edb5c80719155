#pragma once
// The proximity graph of a snapshot (paper §E.1, SPEC §4): one vertex per filament, an edge between
// filaments v and w when the minimum distance between the centres of their segments is < d_cut.
// Built with a cell list of segment centres (cells >= d_cut wide, so only adjacent cells can hold
// a partner): cost ~ linear in the number of segments at fixed density, never all pairs.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/graph/filament_snapshot.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// Paper's cutoff between segment centres (µm).
inline constexpr double default_proximity_cutoff = 0.2;

namespace detail {
/// Segment centres of every filament (a one-vertex filament contributes its vertex) and owner.
template <int Dim>
void segment_centres(const FilamentSnapshot<Dim>& s, std::vector<Vec<Dim>>& centre, std::vector<std::uint32_t>& owner) {
  centre.clear();
  owner.clear();
  for (std::size_t f = 0; f < s.filaments(); ++f) {
    auto p = s.filament(f);
    if (p.size() == 1) {
      centre.push_back(p[0]);
      owner.push_back(std::uint32_t(f));
    }
    for (std::size_t i = 0; i + 1 < p.size(); ++i) {
      centre.push_back(0.5 * (p[i] + p[i + 1]));
      owner.push_back(std::uint32_t(f));
    }
  }
}
inline void check_cutoff(double cutoff) { require_positive("cutoff", cutoff); }
}  // namespace detail

/// Proximity graph of `snapshot` with cutoff d_cut (µm) by a cell list.
template <int Dim>
NetworkGraph proximity_graph(const FilamentSnapshot<Dim>& snapshot, double cutoff = default_proximity_cutoff) {
  detail::check_cutoff(cutoff);
  snapshot.validate();
  const std::size_t nf = snapshot.filaments();
  std::vector<Vec<Dim>> centre;
  std::vector<std::uint32_t> owner;
  detail::segment_centres(snapshot, centre, owner);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_list;
  if (centre.empty()) return NetworkGraph(nf, edge_list);

  Vec<Dim> lo = centre[0], hi = centre[0];
  for (const auto& c : centre) {
    lo = lo.cwiseMin(c);
    hi = hi.cwiseMax(c);
  }
  // Cells at least d_cut wide; widen them if a sparse, spread-out snapshot would need more cells
  // than a few per centre (memory stays O(segments)).
  double width = cutoff;
  std::array<std::size_t, 3> dims{1, 1, 1};
  for (;;) {
    std::size_t cells = 1;
    for (int d = 0; d < Dim; ++d) {
      dims[d] = std::max<std::size_t>(1, std::size_t(std::floor((hi[d] - lo[d]) / width)));
      cells *= dims[d];
    }
    if (cells <= 4 * centre.size() + 64) break;
    width *= 1.5;
  }
  auto cell_coord = [&](const Vec<Dim>& c, int d) {
    const double extent = hi[d] - lo[d];
    if (extent <= 0) return std::size_t(0);
    return std::min(dims[d] - 1, std::size_t((c[d] - lo[d]) / extent * double(dims[d])));
  };
  auto cell_of = [&](const std::array<std::size_t, 3>& x) { return (x[2] * dims[1] + x[1]) * dims[0] + x[0]; };
  const std::size_t cells = dims[0] * dims[1] * dims[2];
  std::vector<std::uint32_t> start(cells + 1, 0), cell(centre.size());
  for (std::size_t i = 0; i < centre.size(); ++i) {
    std::array<std::size_t, 3> x{0, 0, 0};
    for (int d = 0; d < Dim; ++d) x[d] = cell_coord(centre[i], d);
    cell[i] = std::uint32_t(cell_of(x));
    ++start[cell[i] + 1];
  }
  for (std::size_t c = 0; c < cells; ++c) start[c + 1] += start[c];
  // Centres sorted by cell, coordinates stored per axis: the inner loop over one cell is a
  // contiguous, branch-free distance computation.
  std::array<std::vector<double>, Dim> xs;
  for (auto& a : xs) a.resize(centre.size());
  std::vector<std::uint32_t> sorted_owner(centre.size());
  {
    std::vector<std::uint32_t> fill(start.begin(), start.end() - 1);
    for (std::size_t i = 0; i < centre.size(); ++i) {
      const auto k = fill[cell[i]]++;
      for (int d = 0; d < Dim; ++d) xs[d][k] = centre[i][d];
      sorted_owner[k] = owner[i];
    }
  }
  const double cut2 = cutoff * cutoff;
  std::vector<std::uint32_t> stamp(nf, UINT32_MAX);  // stamp[g] == f: edge (f, g) already found
  std::vector<std::uint32_t> hits;
  std::size_t i = 0;
  for (std::size_t f = 0; f < nf; ++f) {
    for (; i < centre.size() && owner[i] == f; ++i) {
      std::array<std::size_t, 3> lo_c{0, 0, 0}, hi_c{0, 0, 0};
      {
        const std::size_t c = cell[i];
        const std::array<std::size_t, 3> x{c % dims[0], (c / dims[0]) % dims[1], c / (dims[0] * dims[1])};
        for (int d = 0; d < Dim; ++d) {
          lo_c[d] = x[d] > 0 ? x[d] - 1 : 0;
          hi_c[d] = std::min(dims[d] - 1, x[d] + 1);
        }
      }
      for (std::size_t cz = lo_c[2]; cz <= hi_c[2]; ++cz)
        for (std::size_t cy = lo_c[1]; cy <= hi_c[1]; ++cy) {
          // cells cx = lo..hi of one row are consecutive in memory: one range
          const std::uint32_t first = start[cell_of({lo_c[0], cy, cz})], last = start[cell_of({hi_c[0], cy, cz}) + 1];
          // branch-free compaction of the hits (they are ~15% and unpredictable)
          hits.resize(last - first + 1);
          std::size_t count = 0;
          for (std::uint32_t k = first; k < last; ++k) {
            double s2 = 0;
            for (int d = 0; d < Dim; ++d) {
              const double t = xs[d][k] - centre[i][d];
              s2 += t * t;
            }
            hits[count] = k;
            count += s2 < cut2;
          }
          for (std::size_t h = 0; h < count; ++h) {
            const auto g = sorted_owner[hits[h]];
            if (g <= f || stamp[g] == f) continue;
            stamp[g] = std::uint32_t(f);
            edge_list.emplace_back(std::uint32_t(f), g);
          }
        }
    }
  }
  return NetworkGraph(nf, edge_list);
}

/// The same graph by testing every pair of segment centres: O(segments²), the reference the
/// cell list is tested against.
template <int Dim>
NetworkGraph proximity_graph_all_pairs(const FilamentSnapshot<Dim>& snapshot, double cutoff = default_proximity_cutoff) {
  detail::check_cutoff(cutoff);
  snapshot.validate();
  std::vector<Vec<Dim>> centre;
  std::vector<std::uint32_t> owner;
  detail::segment_centres(snapshot, centre, owner);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edge_list;
  for (std::size_t i = 0; i < centre.size(); ++i)
    for (std::size_t j = i + 1; j < centre.size(); ++j)
      if (owner[i] != owner[j] && (centre[i] - centre[j]).squaredNorm() < cutoff * cutoff)
        edge_list.emplace_back(owner[i], owner[j]);
  return NetworkGraph(snapshot.filaments(), edge_list);
}

}  // namespace acto
