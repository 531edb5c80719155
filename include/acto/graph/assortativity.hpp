#pragma once
// Degree assortativity (Newman, Phys. Rev. Lett. 89, 208701 (2002), Eq. 4; NetworkX's
// degree_assortativity_coefficient): the Pearson correlation of the degrees at the two ends of
// each edge, every edge counted in both directions.
#include <cstddef>
#include <limits>

#include "acto/graph/network_graph.hpp"

namespace acto {

/// Newman's r in [-1, 1]. NaN when undefined: no edge, or every vertex that has an edge has the
/// same degree (regular graphs), where the degree variance over edge ends is zero.
template <class Graph>
double degree_assortativity(const Graph& graph) {
  const auto& g = detail::to_network_graph(graph);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (g.edge_count() == 0) return nan;
  // The degree variance over arc ends vanishes exactly when all non-isolated degrees agree:
  // test that in integers rather than trusting a floating-point difference of large sums.
  std::size_t k0 = 0;
  bool regular = true;
  long double s1 = 0, s2 = 0, s12 = 0;  // Σ k_u, Σ k_u², Σ k_u k_v over arcs (u, v)
  for (std::size_t v = 0; v < g.vertex_count(); ++v) {
    const std::size_t kv = g.degree_of(v);
    if (kv == 0) continue;
    if (k0 == 0) k0 = kv;
    regular = regular && kv == k0;
    const long double k = (long double)(kv);
    s1 += k * k;
    s2 += k * k * k;
    std::size_t sum_nb = 0;
    for (auto u : g.neighbors(v)) sum_nb += g.degree_of(u);
    s12 += k * (long double)(sum_nb);
  }
  if (regular) return nan;
  const long double arcs = (long double)(2 * g.edge_count());
  const long double mean = s1 / arcs;
  return double((s12 / arcs - mean * mean) / (s2 / arcs - mean * mean));
}

}  // namespace acto
