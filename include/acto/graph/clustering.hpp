#pragma once
// Triangles and the clustering coefficient (paper Eq. 5; NetworkX's clustering and
// average_clustering): c_v = 2 T_v / (k_v (k_v - 1)), 0 when k_v < 2, averaged over all vertices.
// The paper's Eq. 5 writes Γ = (1/(2|V|)) Σ_v Σ_ij A_vi A_ij A_vj / (k_v(k_v-1)); its double sum
// already equals 2 T_v, so its extra 1/2 halves the usual coefficient. We follow NetworkX and do
// not apply that 1/2.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "acto/graph/degree.hpp"
#include "acto/graph/detail/bit_matrix.hpp"
#include "acto/graph/detail/vertex_map.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

namespace detail {
inline std::vector<std::uint64_t> triangle_counts_kernel(const NetworkGraph& g, const BitMatrix* bits) {
  const std::size_t n = g.vertex_count();
  std::vector<std::uint64_t> t(n, 0);
  if (bits) {
    for (std::size_t v = 0; v < n; ++v) {
      std::uint64_t s = 0;
      for (auto u : g.neighbors(v)) s += and_count(bits->row(v), bits->row(u), bits->words());
      t[v] = s / 2;
    }
    return t;
  }
  for (std::size_t v = 0; v < n; ++v) {
    auto rv = g.neighbors(v);
    for (auto u : rv) {
      if (u <= v) continue;
      auto ru = g.neighbors(u);
      // common neighbours w of the edge (v, u): each triangle is seen from its three edges
      std::size_t i = 0, j = 0;
      while (i < rv.size() && j < ru.size()) {
        if (rv[i] < ru[j]) ++i;
        else if (ru[j] < rv[i]) ++j;
        else {
          ++t[rv[i]];
          ++i;
          ++j;
        }
      }
    }
  }
  return t;
}
/// T_v for every vertex. With bit rows: T_v = ½ Σ_{u∈N(v)} |N(u) ∩ N(v)|, one AND+popcount per
/// arc; without (large sparse graphs): the same sum by merging sorted rows, each edge once.
inline std::vector<std::uint64_t> triangle_counts(const NetworkGraph& g, const BitMatrix* bits) {
  return with_fast_popcount([&] { return triangle_counts_kernel(g, bits); });
}
inline std::vector<double> clustering_from_triangles(const NetworkGraph& g, const std::vector<std::uint64_t>& t) {
  std::vector<double> c(g.vertex_count(), 0.0);
  for (std::size_t v = 0; v < c.size(); ++v) {
    const double k = double(g.degree_of(v));
    if (k >= 2) c[v] = 2.0 * double(t[v]) / (k * (k - 1));
  }
  return c;
}
}  // namespace detail

/// Writes the number of triangles through each vertex into `triangles_map`.
template <class Graph, class PropertyMap>
void triangles(const Graph& graph, PropertyMap triangles_map) {
  const auto& g = detail::to_network_graph(graph);
  auto bits = detail::bits_if_dense(g);
  detail::put_by_index(graph, triangles_map, detail::triangle_counts(g, bits.get()));
}

/// Writes the local clustering coefficient c_v into `clustering_map`.
template <class Graph, class PropertyMap>
void clustering(const Graph& graph, PropertyMap clustering_map) {
  const auto& g = detail::to_network_graph(graph);
  auto bits = detail::bits_if_dense(g);
  detail::put_by_index(graph, clustering_map,
                       detail::clustering_from_triangles(g, detail::triangle_counts(g, bits.get())));
}

/// Mean of c_v over all vertices (0 for k_v < 2); NaN for the empty graph.
template <class Graph>
double average_clustering(const Graph& graph) {
  const auto& g = detail::to_network_graph(graph);
  auto bits = detail::bits_if_dense(g);
  return detail::mean_of(detail::clustering_from_triangles(g, detail::triangle_counts(g, bits.get())));
}

}  // namespace acto
