#pragma once
// CellList<Dim>: points binned into cubic cells `width` wide, for every pair closer than the
// width: steric's contact candidates and the proximity graph's pairs of segment centres.
// Cells are hashed into a table of ~2n buckets (spatial hashing: Teschner et al., "Optimized
// spatial hashing for collision detection of deformable objects", VMV 2003), filled by a stable
// counting sort, the points' positions copied in bucket order so that a bucket's scan reads them
// in a row. A rebuild is O(n) whatever the volume the points span: nothing is allocated per empty
// cell, so a few spheres in a large box cost what they would in a small one.
// Pairs use the half shell of molecular dynamics' cell lists (Allen & Tildesley, "Computer
// Simulation of Liquids", 2nd ed., 2017, §5.3): each point pairs with the later points of its own
// cell and with every point of the neighbour cells after its own, so each pair is met once.
// The order in which pairs are visited is fixed by the positions alone; steric forces are summed
// in this order, so changing it changes trajectories (docs/numerics.md, reproducibility).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/vector.hpp"

namespace acto {

template <int Dim>
  requires valid_dimension<Dim>
class CellList {
 public:
  using Cell = std::array<std::int64_t, Dim>;

  /// Bins `points` into cells `width` (µm) wide: for_each_pair then visits every pair closer
  /// than `width`.
  void rebuild(const std::vector<Vec<Dim>>& points, double width) {
    require_positive("cell list width (µm)", width);
    cell_ = width;
    width2_ = width * width;
    const std::size_t n = points.size();
    std::size_t buckets = 16;
    while (buckets < 2 * n) buckets *= 2;
    mask_ = buckets - 1;
    cells_.resize(n);
    bucket_.resize(n);
    start_.assign(buckets + 1, 0);
    for (std::size_t i = 0; i < n; ++i) {
      for (int d = 0; d < Dim; ++d) {
        const double u = std::floor(points[i][d] / cell_);
        if (!(std::abs(u) < 4e18)) throw_unplaceable(i);  // the cell's number must fit an int64_t
        cells_[i][static_cast<std::size_t>(d)] = static_cast<std::int64_t>(u);
      }
      bucket_[i] = hash(cells_[i]);
      ++start_[bucket_[i] + 1];
    }
    for (std::size_t b = 0; b < buckets; ++b) start_[b + 1] += start_[b];
    // One entry past the last: a point at infinity in no cell's place, which for_each_pair
    // reads where a bucket is empty and rejects by its distance.
    order_.assign(n + 1, 0);
    sorted_.resize(n + 1);
    sorted_cells_.resize(n + 1);
    sorted_[n].setConstant(std::numeric_limits<double>::infinity());
    cursor_.assign(start_.begin(), start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t k = cursor_[bucket_[i]]++;
      order_[k] = static_cast<std::uint32_t>(i);
      sorted_[k] = points[i];
      sorted_cells_[k] = cells_[i];
    }
    // Crowded if, among the first points in bucket order (buckets in hash order: a sample from
    // all over the set), at least half share the cell of the point before them.
    const std::size_t sample = std::min<std::size_t>(n, 512);
    std::size_t repeats = 0;
    for (std::size_t k = 1; k < sample; ++k) repeats += same_cell(sorted_cells_[k], sorted_cells_[k - 1]);
    crowded_ = sample > 1 && 2 * repeats >= sample - 1;
  }

  /// Calls visit(i, j), i < j, once for every pair of points closer than the width (distance
  /// ≤ width, and none farther), in an order fixed by the positions.
  template <class Visit>
  void for_each_pair(Visit&& visit) const {
    for_each_pair_in(0, size(), visit);
  }
  /// The part of for_each_pair's visits that starts from the points at places [begin, end) of
  /// its order (0 ≤ begin ≤ end ≤ size()): consecutive ranges visited in turn make exactly its
  /// sequence, so ranges searched apart (on threads) and joined in order keep it.
  template <class Visit>
  void for_each_pair_in(std::size_t begin, std::size_t end, Visit&& visit) const {
    end = std::min(end, size());
    // Both ways give the same pairs in the same order. Among crowded points (the proximity
    // graph's segment centres) a loop that branched on each test would be mispredicted on about
    // one test in six; scattered ones (steric spheres, one a cell at most) are faster with it.
    if (crowded_) crowded_pairs(begin, end, visit);
    else scattered_pairs(begin, end, visit);
  }

  double cell_size() const { return cell_; }
  std::size_t size() const { return cells_.size(); }

 private:
  // Scattered points: the half shell's buckets looked up afresh for each point.
  template <class Visit>
  void scattered_pairs(std::size_t from, std::size_t to, Visit& visit) const {
    for (std::size_t k = from; k < to; ++k) {
      const std::uint32_t i = order_[k];
      const Cell& home = sorted_cells_[k];
      const Vec<Dim>& x = sorted_[k];
      // The cells after home in lexicographic order of their offsets (last axis first), and
      // home itself, where only the points after i in the bucket's order are taken.
      for (const Offset& offset : half_shell()) {
        Cell c = home;
        bool own = true;
        for (std::size_t d = 0; d < Dim; ++d) {
          c[d] += offset[d];
          own &= offset[d] == 0;
        }
        const std::size_t b = hash(c);
        const std::size_t first = own ? k + 1 : start_[b], end = start_[b + 1];
        // Other cells may share the bucket: only the cell asked for is kept. The bucket's first
        // point is tested without a branch on whether the bucket has one: most hold none or one
        // among scattered spheres, and a loop's exit would be mispredicted on every other bucket.
        const bool in_bucket = first < end, in_cell = same_cell(sorted_cells_[first], c);
        const bool near = in_bucket & in_cell & ((sorted_[first] - x).squaredNorm() <= width2_);
        if (near) visit(std::min(i, order_[first]), std::max(i, order_[first]));
        for (std::size_t e = first + 1; e < end; ++e) {
          if (!((sorted_[e] - x).squaredNorm() <= width2_) || !same_cell(sorted_cells_[e], c)) continue;
          const std::uint32_t j = order_[e];
          visit(std::min(i, j), std::max(i, j));
        }
      }
    }
  }
  // Crowded points, the same pairs in the same order: the points of the cells after home are
  // gathered once for the run of points of one cell (the bucket order keeps a cell's points
  // together unless another cell shares its bucket), and each point's tests are compacted
  // without a branch, then visited in their order.
  template <class Visit>
  void crowded_pairs(std::size_t from, std::size_t to, Visit& visit) const {
    const std::vector<Offset>& shell = half_shell();  // shell[0] is home itself
    std::vector<std::uint32_t> hits, near_index;
    std::vector<Vec<Dim>> near_position;
    Cell gathered{};
    std::size_t own_end = 0;
    for (std::size_t k = from; k < to; ++k) {
      const std::uint32_t i = order_[k];
      const Cell& home = sorted_cells_[k];
      const Vec<Dim>& x = sorted_[k];
      if (k == from || !same_cell(home, gathered)) {
        gathered = home;
        own_end = start_[hash(home) + 1];
        near_index.clear();
        near_position.clear();
        for (std::size_t o = 1; o < shell.size(); ++o) {
          Cell c = home;
          for (std::size_t d = 0; d < Dim; ++d) c[d] += shell[o][d];
          const std::size_t b = hash(c);
          for (std::size_t e = start_[b]; e < start_[b + 1]; ++e)
            if (same_cell(sorted_cells_[e], c)) {
              near_index.push_back(order_[e]);
              near_position.push_back(sorted_[e]);
            }
        }
        hits.resize(std::max({hits.size(), near_index.size(), own_end - k}));
      }
      std::size_t count = 0;
      for (std::size_t e = k + 1; e < own_end; ++e) {
        const bool near = (sorted_[e] - x).squaredNorm() <= width2_, in_cell = same_cell(sorted_cells_[e], home);
        hits[count] = order_[e];
        count += static_cast<std::size_t>(near & in_cell);
      }
      for (std::size_t h = 0; h < count; ++h) visit(std::min(i, hits[h]), std::max(i, hits[h]));
      count = 0;
      for (std::size_t m = 0; m < near_index.size(); ++m) {
        hits[count] = near_index[m];
        count += static_cast<std::size_t>((near_position[m] - x).squaredNorm() <= width2_);
      }
      for (std::size_t h = 0; h < count; ++h) visit(std::min(i, hits[h]), std::max(i, hits[h]));
    }
  }
  using Offset = std::array<int, Dim>;
  // Home (all zero) and the (3^Dim − 1) / 2 neighbour offsets after it.
  static const std::vector<Offset>& half_shell() {
    static const std::vector<Offset> offsets = [] {
      std::vector<Offset> out;
      Offset o{};
      const int total = Dim == 2 ? 9 : 27;
      for (int code = 0; code < total; ++code) {
        int rest = code;
        for (std::size_t d = 0; d < Dim; ++d, rest /= 3) o[d] = rest % 3 - 1;
        // After home: the last nonzero offset, read from the last axis, is positive.
        int sign = 0;
        for (std::size_t d = Dim; d-- > 0;)
          if (o[d] != 0) {
            sign = o[d];
            break;
          }
        if (sign >= 0) out.push_back(o);
      }
      return out;
    }();
    return offsets;
  }
  [[noreturn]] void throw_unplaceable(std::size_t i) const {
    throw error("cell list: point " + std::to_string(i) + " is not finite or more than 4e18 cells of " +
                detail::to_text(cell_) + " µm from the origin");
  }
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

  double cell_ = 1, width2_ = 1;
  std::size_t mask_ = 0;
  bool crowded_ = false;  // for_each_pair's way (see there)
  std::vector<Cell> cells_;                 // by point
  std::vector<std::size_t> start_{0, 0}, cursor_;  // by bucket (one, empty, before a rebuild)
  std::vector<std::size_t> bucket_;         // by point: its cell's bucket
  std::vector<std::uint32_t> order_;        // the points in bucket order (and one past: 0)
  std::vector<Vec<Dim>> sorted_;            // their positions (and one at infinity)
  std::vector<Cell> sorted_cells_;          // their cells (and one, read with the point at infinity)
};

}  // namespace acto
