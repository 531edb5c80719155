#pragma once
// Mean shortest-path length on the largest connected component (paper §E.2; NetworkX's
// average_shortest_path_length, which raises on a disconnected graph: we restrict to the largest
// component, the lowest-numbered one among equals).
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <utility>
#include <vector>

#include "acto/core/parallel.hpp"
#include "acto/graph/components.hpp"
#include "acto/graph/detail/bit_matrix.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

namespace detail {
/// Σ d(s, t) over the ordered pairs of vertices joined by a path: in all, and within the
/// component `which`.
struct DistanceTotals {
  std::uint64_t all = 0, within = 0;
};

/// One thread's multi-source BFS (as in Then et al., "The more the merrier: efficient
/// multi-source graph traversal", PVLDB 8, 449 (2014)): 64 L sources advance together, one bit
/// each in L words per vertex, so one pass over the arcs moves them all by one level. Each vertex
/// gathers its neighbours' frontiers (reads only, no branch to mispredict) until every source
/// has reached it. L words amortise the pass over the arcs, which dominates on large graphs.
template <std::size_t L>
class MultiSourceBfs {
 public:
  static constexpr std::size_t batch = 64 * L;
  explicit MultiSourceBfs(std::size_t n) : seen_(n * L, 0), frontier_(n * L, 0), next_(n * L, 0) {}
  /// The totals from sources[0, count), count <= batch, in increasing components of `order`:
  /// only those components' vertices are visited.
  DistanceTotals operator()(const NetworkGraph& g, const ComponentOrder& order, const std::uint32_t* sources, std::size_t count,
                            std::uint32_t which) {
    using word = std::uint64_t;
    const std::uint32_t* begin = order.members.data() + order.first[order.label(sources[0])];
    const std::uint32_t* end = order.members.data() + order.first[order.label(sources[count - 1]) + 1];
    for (auto v = begin; v != end; ++v)
      for (std::size_t k = 0; k < L; ++k) seen_[*v * L + k] = frontier_[*v * L + k] = 0;
    word full[L];
    for (std::size_t k = 0; k < L; ++k) {
      const std::size_t bits = count > 64 * k ? std::min<std::size_t>(64, count - 64 * k) : 0;
      full[k] = bits == 64 ? ~word(0) : ((word(1) << bits) - 1);
    }
    for (std::size_t b = 0; b < count; ++b) seen_[sources[b] * L + b / 64] = frontier_[sources[b] * L + b / 64] |= word(1) << (b % 64);
    DistanceTotals totals;
    for (std::uint64_t level = 1;; ++level) {
      std::uint64_t reached = 0, reached_within = 0;
      for (auto p = begin; p != end; ++p) {
        const std::size_t v = *p;
        word* next = next_.data() + v * L;
        const word* seen = seen_.data() + v * L;
        bool done = true;
        for (std::size_t k = 0; k < L; ++k) done = done && seen[k] == full[k];
        if (done) {
          for (std::size_t k = 0; k < L; ++k) next[k] = 0;
          continue;
        }
        word x[L] = {};
        for (auto u : g.neighbors(v))
          for (std::size_t k = 0; k < L; ++k) x[k] |= frontier_[std::size_t(u) * L + k];
        std::uint64_t c = 0;
        for (std::size_t k = 0; k < L; ++k) {
          next[k] = x[k] & ~seen[k];
          c += std::uint64_t(std::popcount(next[k]));
        }
        reached += c;
        reached_within += order.label(std::uint32_t(v)) == which ? c : 0;
      }
      if (reached == 0) break;
      totals.all += level * reached;
      totals.within += level * reached_within;
      for (auto p = begin; p != end; ++p)
        for (std::size_t k = 0; k < L; ++k) {
          const std::size_t i = *p * L + k;
          seen_[i] |= next_[i];
          frontier_[i] = next_[i];
        }
    }
    return totals;
  }

 private:
  std::vector<std::uint64_t> seen_, frontier_, next_;
};

/// DistanceTotals of g, `which` a component label (summarize_components), on `threads` threads:
/// integers, so the same for any number.
inline DistanceTotals distance_totals(const NetworkGraph& graph, std::uint32_t which, std::size_t threads) {
  const NetworkGraph g = breadth_first_renumbering(graph).graph;  // near numbers: a gather reads a few cache lines
  const ComponentOrder order(g);
  std::vector<std::uint32_t> sources;  // a lone vertex has no distance to sum
  for (auto v : order.members)
    if (order.size_of(v) > 1) sources.push_back(v);
  using Bfs = MultiSourceBfs<4>;  // 256 sources a pass: twice as fast as 64 at 10^4 vertices, no faster at 512
  const std::size_t batches = (sources.size() + Bfs::batch - 1) / Bfs::batch;
  std::vector<DistanceTotals> per_batch(batches);
  threads = usable_threads(threads);
  std::vector<std::unique_ptr<Bfs>> workers(threads);  // made by the thread that first needs one
  parallel_for(threads, batches, [&](std::size_t b, std::size_t worker) {
    if (!workers[worker]) workers[worker] = std::make_unique<Bfs>(g.vertex_count());
    const std::size_t count = std::min<std::size_t>(Bfs::batch, sources.size() - Bfs::batch * b);
    per_batch[b] = with_fast_popcount([&] { return (*workers[worker])(g, order, sources.data() + Bfs::batch * b, count, which); });
  });
  DistanceTotals totals;
  for (const auto& t : per_batch) {
    totals.all += t.all;
    totals.within += t.within;
  }
  return totals;
}

/// The mean over the largest component's ordered pairs, from sum(), their distances' sum.
template <class Sum>
double mean_over_largest(const NetworkGraph& g, const ComponentSummary& c, Sum&& sum) {
  if (g.vertex_count() == 0) return std::numeric_limits<double>::quiet_NaN();
  const double nc = double(c.largest);
  if (c.largest < 2) return 0.0;
  return double(sum()) / (nc * (nc - 1));
}
/// The mean over the largest component by multi-source BFS, on `threads` threads.
inline double mean_shortest_path(const NetworkGraph& g, const ComponentSummary& c, std::size_t threads = 1) {
  return mean_over_largest(g, c, [&] { return distance_totals(g, c.largest_label, threads).within; });
}
/// The same from each source's distance sum (Brandes' BFS: betweenness_centrality.hpp).
inline double mean_shortest_path(const NetworkGraph& g, const ComponentSummary& c, const std::vector<std::uint64_t>& distance_sums) {
  return mean_over_largest(g, c, [&] {
    std::uint64_t sum = 0;
    for (std::size_t v = 0; v < distance_sums.size(); ++v)
      if (c.label[v] == c.largest_label) sum += distance_sums[v];
    return sum;
  });
}
}  // namespace detail

/// Mean of d(s,t) over ordered pairs s≠t of the largest component; 0 when it has one vertex,
/// NaN for the empty graph. On `threads` threads, the same value for any number.
template <class Graph>
double mean_shortest_path(const Graph& graph, std::size_t threads = 1) {
  const auto& g = detail::to_network_graph(graph);
  return detail::mean_shortest_path(g, detail::summarize_components(g), threads);
}

}  // namespace acto
