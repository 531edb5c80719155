#pragma once
// Degree-based order parameters: graph density, mean degree, mean neighbour degree
// (paper §E.1 and SI Eqs. 5–6; NetworkX's density and average_neighbor_degree).
#include <cmath>
#include <cstddef>
#include <limits>
#include <vector>

#include "acto/graph/detail/vertex_map.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// 2|E| / (|V|(|V|-1)); 0 when |V| <= 1 (as NetworkX).
template <class Graph>
double graph_density(const Graph& graph) {
  const auto& g = detail::to_network_graph(graph);
  const double n = double(g.vertex_count());
  return n <= 1 ? 0.0 : 2.0 * double(g.edge_count()) / (n * (n - 1));
}

/// 2|E| / |V|; NaN for the empty graph.
template <class Graph>
double mean_degree(const Graph& graph) {
  const auto& g = detail::to_network_graph(graph);
  if (g.vertex_count() == 0) return std::numeric_limits<double>::quiet_NaN();
  return 2.0 * double(g.edge_count()) / double(g.vertex_count());
}

namespace detail {
/// k_nn(v) = mean degree of v's neighbours, 0 for an isolated vertex.
inline std::vector<double> neighbor_degrees(const NetworkGraph& g) {
  std::vector<double> knn(g.vertex_count(), 0.0);
  for (std::size_t v = 0; v < g.vertex_count(); ++v) {
    std::size_t sum = 0;
    for (auto u : g.neighbors(v)) sum += g.degree_of(u);
    if (g.degree_of(v) > 0) knn[v] = double(sum) / double(g.degree_of(v));
  }
  return knn;
}
inline double mean_of(const std::vector<double>& x) {
  if (x.empty()) return std::numeric_limits<double>::quiet_NaN();
  double s = 0;
  for (double v : x) s += v;
  return s / double(x.size());
}
}  // namespace detail

/// Writes k_nn(v) (mean degree of v's neighbours; 0 when isolated) into `knn`.
template <class Graph, class PropertyMap>
void average_neighbor_degree(const Graph& graph, PropertyMap knn) {
  detail::put_by_index(graph, knn, detail::neighbor_degrees(detail::to_network_graph(graph)));
}

/// Mean over all vertices of k_nn(v), isolated vertices counting 0 (SI Eq. 6); NaN when empty.
template <class Graph>
double mean_neighbor_degree(const Graph& graph) {
  return detail::mean_of(detail::neighbor_degrees(detail::to_network_graph(graph)));
}

}  // namespace acto
