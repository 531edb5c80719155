#pragma once
// NeighbourGrid<Dim>: all pairs of points closer than a cutoff, through a hashed cell list
// (spatial hashing: Teschner et al., "Optimized spatial hashing for collision detection of
// deformable objects", VMV 2003). Cells have the size of the cutoff, so a pair within it lies in
// the same or adjacent cells; cells are hashed into a table of ~2n buckets, filled by a counting
// sort. A rebuild is O(n) whatever the volume: a 2 µm box cut into 12 nm cells would be 4.6
// million cells, of which 1000 spheres occupy 1000, and nothing is cleared beyond the table.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"

namespace acto {

template <int Dim>
  requires valid_dimension<Dim>
class NeighbourGrid {
 public:
  using Cell = std::array<std::int64_t, Dim>;

  /// Indexes `centres` in cells of size `cell` (µm): for_each_pair then visits every pair closer
  /// than `cell` (and some farther).
  void rebuild(const std::vector<Vec<Dim>>& centres, double cell) {
    require_positive("neighbour grid cell size (µm)", cell);
    cell_ = cell;
    const std::size_t n = centres.size();
    std::size_t buckets = 16;
    while (buckets < 2 * n) buckets *= 2;
    mask_ = buckets - 1;
    cells_.resize(n);
    start_.assign(buckets + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < Dim; ++d) {
        const double u = std::floor(centres[i][d] / cell);
        if (!(std::abs(u) < 4e18)) throw error("neighbour grid: point " + std::to_string(i) + " is not finite or too far");
        cells_[i][static_cast<std::size_t>(d)] = static_cast<std::int64_t>(u);
      }
      ++start_[hash(cells_[i]) + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
    order_.resize(n);
    cursor_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[cursor_[hash(cells_[i])]++] = static_cast<std::uint32_t>(i);
  }

  /// Calls visit(i, j), i < j, once for every pair of points in the same or adjacent cells.
  template <class Visit>
  void for_each_pair(Visit&& visit) const {
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const Cell& home = cells_[i];
      for_each_offset([&](const Cell& offset) {
        Cell c;
        for (std::size_t d = 0; d < Dim; ++d) c[d] = home[d] + offset[d];
        const std::size_t b = hash(c);
        for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
          const std::uint32_t j = order_[k];
          // Other cells may share the bucket: keep only the cell asked for.
          if (j > i && cells_[j] == c) visit(i, static_cast<std::size_t>(j));
        }
      });
    }
  }

  double cell_size() const { return cell_; }
  std::size_t size() const { return cells_.size(); }

 private:
  std::size_t hash(const Cell& c) const {
    constexpr std::uint64_t prime[3] = {73856093u, 19349663u, 83492791u};
    std::uint64_t h = 0;
    for (std::size_t d = 0; d < Dim; ++d) h ^= static_cast<std::uint64_t>(c[d]) * prime[d];
    h ^= h >> 29;  // mix the high bits into the masked ones
    return static_cast<std::size_t>(h * 0x9E3779B97F4A7C15ull >> 20) & mask_;
  }
  template <class F>
  static void for_each_offset(F&& f) {
    Cell o;
    if constexpr (Dim == 2) {
      for (o[0] = -1; o[0] <= 1; ++o[0])
        for (o[1] = -1; o[1] <= 1; ++o[1]) f(o);
    } else {
      for (o[0] = -1; o[0] <= 1; ++o[0])
        for (o[1] = -1; o[1] <= 1; ++o[1])
          for (o[2] = -1; o[2] <= 1; ++o[2]) f(o);
    }
  }

  double cell_ = 1;
  std::size_t mask_ = 0;
  std::vector<Cell> cells_;
  std::vector<std::size_t> start_{0}, cursor_;
  std::vector<std::uint32_t> order_;
};

}  // namespace acto
