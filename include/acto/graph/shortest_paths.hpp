#pragma once
// Mean shortest-path length on the largest connected component (paper §E.2; NetworkX's
// average_shortest_path_length, which raises on a disconnected graph: we restrict to the largest
// component, the lowest-numbered one among equals).
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "acto/graph/components.hpp"
#include "acto/graph/detail/bit_matrix.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

namespace detail {
/// Σ_{s≠t} d(s,t) over the ordered pairs of the vertices with `label[v] == which`.
/// Word-parallel BFS: 64 sources advance together, one bit each in a word per vertex, so one pass
/// over the arcs moves 64 frontiers by one level (cost ~ diameter · |E| · n/64).
inline std::uint64_t distance_sum(const NetworkGraph& g, const std::vector<std::uint32_t>& label,
                                  std::uint32_t which) {
  using word = std::uint64_t;
  const std::size_t n = g.vertex_count();
  std::vector<std::uint32_t> members;
  for (std::size_t v = 0; v < n; ++v)
    if (label[v] == which) members.push_back(std::uint32_t(v));
  std::vector<word> seen(n), frontier(n), next(n);
  std::uint64_t total = 0;
  for (std::size_t first = 0; first < members.size(); first += 64) {
    std::fill(seen.begin(), seen.end(), 0);
    std::fill(frontier.begin(), frontier.end(), 0);
    const std::size_t batch = std::min<std::size_t>(64, members.size() - first);
    for (std::size_t b = 0; b < batch; ++b) {
      seen[members[first + b]] |= word(1) << b;
      frontier[members[first + b]] |= word(1) << b;
    }
    const word full = batch == 64 ? ~word(0) : ((word(1) << batch) - 1);
    for (std::uint64_t level = 1;; ++level) {
      std::uint64_t reached = 0;
      for (auto v : members) {
        if (seen[v] == full) {
          next[v] = 0;
          continue;
        }
        word x = 0;
        for (auto u : g.neighbors(v)) x |= frontier[u];
        x &= ~seen[v];
        next[v] = x;
        reached += std::uint64_t(std::popcount(x));
      }
      if (reached == 0) break;
      total += level * reached;
      for (auto v : members) {
        seen[v] |= next[v];
        frontier[v] = next[v];
      }
    }
  }
  return total;
}
/// The mean over the largest component's ordered pairs, from sum(), their distances' sum.
template <class Sum>
double mean_over_largest(const NetworkGraph& g, const ComponentSummary& c, Sum&& sum) {
  if (g.vertex_count() == 0) return std::numeric_limits<double>::quiet_NaN();
  const double nc = double(c.largest);
  if (c.largest < 2) return 0.0;
  return double(sum()) / (nc * (nc - 1));
}
inline double mean_shortest_path(const NetworkGraph& g, const ComponentSummary& c) {
  return mean_over_largest(g, c, [&] { return with_fast_popcount([&] { return distance_sum(g, c.label, c.largest_label); }); });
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
/// NaN for the empty graph.
template <class Graph>
double mean_shortest_path(const Graph& graph) {
  const auto& g = detail::to_network_graph(graph);
  return detail::mean_shortest_path(g, detail::summarize_components(g));
}

}  // namespace acto
