#pragma once
// NeighbourGrid<Dim>: all pairs of points closer than a cutoff, through a hashed cell list
// (spatial hashing: Teschner et al., "Optimized spatial hashing for collision detection of
// deformable objects", VMV 2003). Cells are twice the cutoff, so a partner within the cutoff
// lies, on each axis, in the point's own cell or the neighbour on the side of the cell the point
// is nearer to: 2^Dim cells to look in instead of 3^Dim. Cells are hashed into a table of ~2n
// buckets, filled by a counting sort. A rebuild is O(n) whatever the volume: a 2 µm box cut into 12 nm cells would be 4.6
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

  /// Indexes `centres` for pairs closer than `cutoff` (µm): for_each_pair then visits every such
  /// pair (and some farther).
  void rebuild(const std::vector<Vec<Dim>>& centres, double cutoff) {
    require_positive("neighbour grid cutoff (µm)", cutoff);
    const double cell = 2 * cutoff;
    cell_ = cell;
    const std::size_t n = centres.size();
    std::size_t buckets = 16;
    while (buckets < 2 * n) buckets *= 2;
    mask_ = buckets - 1;
    cells_.resize(n);
    side_.resize(n);
    start_.assign(buckets + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      side_[i] = 0;
      for (int d = 0; d < Dim; ++d) {
        const double v = centres[i][d] / cell, u = std::floor(v);
        if (!(std::abs(u) < 4e18)) throw error("neighbour grid: point " + std::to_string(i) + " is not finite or too far");
        cells_[i][static_cast<std::size_t>(d)] = static_cast<std::int64_t>(u);
        if (v - u >= 0.5) side_[i] |= static_cast<std::uint8_t>(1u << d);  // nearer the upper face
      }
      ++start_[hash(cells_[i]) + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
    order_.resize(n);
    cursor_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) order_[cursor_[hash(cells_[i])]++] = static_cast<std::uint32_t>(i);
  }

  /// Calls visit(i, j), i < j, once for every pair closer than the cutoff (and some farther).
  template <class Visit>
  void for_each_pair(Visit&& visit) const {
    for (std::size_t i = 0; i < cells_.size(); ++i) {
      const Cell& home = cells_[i];
      for (unsigned corner = 0; corner < (1u << Dim); ++corner) {
        Cell c = home;
        for (std::size_t d = 0; d < Dim; ++d)
          if (corner & (1u << d)) c[d] += (side_[i] & (1u << d)) ? 1 : -1;
        const std::size_t b = hash(c);
        for (std::size_t k = start_[b]; k < start_[b + 1]; ++k) {
          const std::uint32_t j = order_[k];
          // Other cells may share the bucket: keep only the cell asked for.
          if (j > i && same_cell(cells_[j], c)) visit(i, static_cast<std::size_t>(j));
        }
      }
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
  static bool same_cell(const Cell& a, const Cell& b) {
    bool same = true;
    for (std::size_t d = 0; d < Dim; ++d) same &= a[d] == b[d];
    return same;
  }

  double cell_ = 1;
  std::size_t mask_ = 0;
  std::vector<Cell> cells_;
  std::vector<std::uint8_t> side_;  // bit d: nearer the upper face on axis d
  std::vector<std::size_t> start_{0}, cursor_;
  std::vector<std::uint32_t> order_;
};

}  // namespace acto
