#pragma once
// SegmentGrid<Dim>: a uniform cell grid over the fiber segments of a scene (SPEC §3). Each
// segment is registered in every cell that its bounding box, grown by `reach`, overlaps; a
// point's own cell then lists every segment within `reach` of it (and a few more). Rebuilt in
// O(segments + cells touched) with flat arrays: counting sort, no per-cell allocation, and no
// clearing of cells that were never touched.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <span>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// A (fiber, segment) pair named by a grid cell.
struct SegmentRef {
  std::uint32_t fiber;
  std::uint32_t segment;
  friend bool operator==(const SegmentRef&, const SegmentRef&) = default;
};

/// Closest point of segment [a, b] to p: fraction u in [0, 1] and squared distance.
template <int Dim>
std::pair<double, double> closest_on_segment(const Vec<Dim>& p, const Vec<Dim>& a, const Vec<Dim>& b) {
  const Vec<Dim> ab = b - a;
  const double len2 = ab.squaredNorm();
  double u = len2 > 0 ? (p - a).dot(ab) / len2 : 0.0;
  u = std::clamp(u, 0.0, 1.0);
  return {u, (a + u * ab - p).squaredNorm()};
}

template <int Dim>
class SegmentGrid {
 public:
  /// Registers every fiber segment of `objects` for queries within `reach` (µm).
  void rebuild(const Objects<Dim>& objects, double reach) {
    require_non_negative("segment grid reach (µm)", reach);
    reach_ = reach;
    entries_.clear();
    std::size_t segments = 0;
    double mean_segment = 0;
    Vec<Dim> lo = Vec<Dim>::Constant(1e300), hi = Vec<Dim>::Constant(-1e300);
    for (std::size_t f = 0; f < objects.num_fibers(); ++f) {
      const auto fiber = objects.fiber(f);
      segments += static_cast<std::size_t>(fiber.num_segments());
      mean_segment += fiber.length();
      for (int i = 0; i < fiber.num_points(); ++i) {
        lo = lo.cwiseMin(fiber.point(i));
        hi = hi.cwiseMax(fiber.point(i));
      }
    }
    if (segments == 0) {
      dims_.fill(0);
      start_.assign(1, 0);
      return;
    }
    mean_segment /= static_cast<double>(segments);
    origin_ = lo.array() - reach;
    const Vec<Dim> extent = (hi - lo).array() + 2 * reach;
    // Cells about the segmentation (or the reach, if larger), capped at ~ 8 cells per segment.
    cell_ = std::max({mean_segment, reach, 1e-9});
    for (;;) {
      std::size_t cells = 1;
      for (int d = 0; d < Dim; ++d) cells *= static_cast<std::size_t>(std::floor(extent[d] / cell_)) + 1;
      if (cells <= 8 * segments + 64) break;
      cell_ *= 1.25;
    }
    std::size_t cells = 1;
    for (int d = 0; d < Dim; ++d) {
      dims_[d] = static_cast<std::int64_t>(std::floor(extent[d] / cell_)) + 1;
      cells *= static_cast<std::size_t>(dims_[d]);
    }
    start_.assign(cells + 1, 0);
    // Two passes (count, then fill) over the same cell ranges.
    for (int pass = 0; pass < 2; ++pass) {
      for (std::size_t f = 0; f < objects.num_fibers(); ++f) {
        const auto fiber = objects.fiber(f);
        for (int s = 0; s < fiber.num_segments(); ++s) {
          const Vec<Dim> a = fiber.point(s), b = fiber.point(s + 1);
          std::array<std::int64_t, 3> c0{0, 0, 0}, c1{0, 0, 0};
          for (int d = 0; d < Dim; ++d) {
            c0[d] = clamp_cell(d, (std::min(a[d], b[d]) - reach - origin_[d]) / cell_);
            c1[d] = clamp_cell(d, (std::max(a[d], b[d]) + reach - origin_[d]) / cell_);
          }
          for (std::int64_t z = c0[2]; z <= c1[2]; ++z)
            for (std::int64_t y = c0[1]; y <= c1[1]; ++y)
              for (std::int64_t x = c0[0]; x <= c1[0]; ++x) {
                const std::size_t cell = flat({x, y, z});
                if (pass == 0) ++start_[cell + 1];
                else entries_[cursor_[cell]++] = {static_cast<std::uint32_t>(f), static_cast<std::uint32_t>(s)};
              }
        }
      }
      if (pass == 0) {
        for (std::size_t c = 0; c < cells; ++c) start_[c + 1] += start_[c];
        entries_.resize(start_[cells]);
        cursor_.assign(start_.begin(), start_.end() - 1);
      }
    }
  }
  /// The cell holding p, or outside_grid: its segments (cell_segments) are a superset of those
  /// within `reach` of p, the same for every point of the cell; outside the grid nothing is in
  /// reach.
  static constexpr std::size_t outside_grid = static_cast<std::size_t>(-1);
  std::size_t cell_of(const Vec<Dim>& p) const {
    if (entries_.empty()) return outside_grid;
    std::array<std::int64_t, 3> c{0, 0, 0};
    for (int d = 0; d < Dim; ++d) {
      const double u = (p[d] - origin_[d]) / cell_;
      if (!(u >= 0 && u < static_cast<double>(dims_[d]))) return outside_grid;
      c[d] = static_cast<std::int64_t>(u);
    }
    return flat(c);
  }
  /// The segments registered in a cell (none outside the grid).
  std::span<const SegmentRef> cell_segments(std::size_t cell) const {
    if (cell == outside_grid) return {};
    return {entries_.data() + start_[cell], entries_.data() + start_[cell + 1]};
  }
  double reach() const { return reach_; }
  double cell_size() const { return cell_; }
  std::size_t num_entries() const { return entries_.size(); }

 private:
  // ⌊u⌋ clamped to [0, dims − 1]; truncation is the floor once u > 0, and it avoids a libm call
  // per cell bound (floor is not inlined without SSE4.1). NaN maps to 0.
  std::int64_t clamp_cell(int d, double u) const {
    if (!(u > 0)) return 0;
    const auto last = static_cast<double>(dims_[d] - 1);
    return u >= last ? dims_[d] - 1 : static_cast<std::int64_t>(u);
  }
  std::size_t flat(const std::array<std::int64_t, 3>& c) const {
    std::size_t index = static_cast<std::size_t>(c[Dim - 1]);
    for (int d = Dim - 2; d >= 0; --d) index = index * static_cast<std::size_t>(dims_[d]) + static_cast<std::size_t>(c[d]);
    return index;
  }
  double reach_ = 0, cell_ = 1;
  Vec<Dim> origin_ = Vec<Dim>::Zero();
  std::array<std::int64_t, 3> dims_{0, 0, 0};
  std::vector<std::size_t> start_{0};
  std::vector<std::size_t> cursor_;
  std::vector<SegmentRef> entries_;
};

}  // namespace acto
