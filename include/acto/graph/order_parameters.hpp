#pragma once
// All network-theory order parameters (docs/graphs.md) in one call, sharing the work: one
// compact graph, one set of bit rows (triangles and Brandes), one component labelling (shortest
// paths), one all-pairs BFS (Brandes', whose levels give the mean shortest path too).
// Conventions are those of the single-purpose headers (NetworkX's definitions; see each).
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "acto/graph/assortativity.hpp"
#include "acto/graph/betweenness_centrality.hpp"
#include "acto/graph/clique.hpp"
#include "acto/graph/clustering.hpp"
#include "acto/graph/cnm_modularity.hpp"
#include "acto/graph/components.hpp"
#include "acto/graph/degree.hpp"
#include "acto/graph/eigenvector_centrality.hpp"
#include "acto/graph/network_graph.hpp"
#include "acto/graph/shortest_paths.hpp"

namespace acto {

/// The network order parameters of a graph, plus the per-vertex values behind them.
struct OrderParameters {
  std::size_t nodes = 0;                ///< |V|
  std::size_t edges = 0;                ///< |E|
  double density = 0;                   ///< 2|E|/(|V|(|V|-1))
  double mean_degree = 0;               ///< 2|E|/|V|
  double average_clustering = 0;        ///< mean c_v (NetworkX; no extra 1/2)
  std::size_t clique_number = 0;        ///< size of a maximum clique
  std::size_t communities = 0;          ///< CNM community count
  double modularity = 0;                ///< CNM Q
  double assortativity = 0;             ///< Newman's r (NaN when undefined)
  double mean_neighbor_degree = 0;      ///< mean k_nn (isolated: 0)
  double betweenness_mean = 0;          ///< normalised as NetworkX
  double betweenness_max = 0;           ///< normalised as NetworkX
  double betweenness_mean_unnormalized = 0;  ///< unordered pairs, paper SI Eq. 7
  double betweenness_max_unnormalized = 0;   ///< unordered pairs, paper SI Eq. 7
  double eigenvector_mean = 0;          ///< mean of the unit-L2 principal eigenvector
  double spectral_radius = 0;           ///< λ_max of A
  double mean_shortest_path = 0;        ///< on the largest component
  std::size_t components = 0;           ///< connected components
  std::size_t largest_component = 0;    ///< vertices in the largest

  std::vector<double> clustering;       ///< c_v per vertex
  std::vector<double> betweenness;      ///< normalised betweenness per vertex
  std::vector<double> eigenvector;      ///< eigenvector centrality per vertex
  std::vector<std::uint32_t> community; ///< CNM community per vertex
};

namespace detail {
inline void mean_max(const std::vector<double>& x, double& mean, double& max) {
  mean = mean_of(x);
  max = x.empty() ? std::numeric_limits<double>::quiet_NaN() : *std::max_element(x.begin(), x.end());
}
}  // namespace detail

/// Every network order parameter of an undirected BGL graph (per-vertex values by vertex_index).
template <class Graph>
OrderParameters order_parameters(const Graph& graph) {
  const auto& g = detail::to_network_graph(graph);
  OrderParameters r;
  r.nodes = g.vertex_count();
  r.edges = g.edge_count();
  r.density = graph_density(g);
  r.mean_degree = mean_degree(g);
  r.mean_neighbor_degree = mean_neighbor_degree(g);
  r.assortativity = degree_assortativity(g);

  const auto bits = detail::bits_if_dense(g);
  r.clustering = detail::clustering_from_triangles(g, detail::triangle_counts(g, bits.get()));
  r.average_clustering = detail::mean_of(r.clustering);

  r.clique_number = detail::maximum_clique(g).size();

  auto cnm = detail::cnm_communities(g);
  r.communities = cnm.count;
  r.modularity = cnm.modularity;
  r.community = std::move(cnm.membership);

  std::vector<std::uint64_t> distance_sums;  // by source, from the same BFS: the mean shortest path's
  r.betweenness = detail::betweenness(g, bits.get(), BetweennessScale::unnormalized, &distance_sums);
  detail::mean_max(r.betweenness, r.betweenness_mean_unnormalized, r.betweenness_max_unnormalized);
  const double n = double(r.nodes);
  const double to_normalized = n > 2 ? 2.0 / ((n - 1) * (n - 2)) : 2.0;  // undo the halving when n <= 2
  for (auto& b : r.betweenness) b *= to_normalized;
  detail::mean_max(r.betweenness, r.betweenness_mean, r.betweenness_max);

  auto eig = detail::eigenvector_centrality(g);
  r.eigenvector = std::move(eig.centrality);
  r.eigenvector_mean = eig.mean;
  r.spectral_radius = r.nodes == 0 ? std::numeric_limits<double>::quiet_NaN() : eig.spectral_radius;

  const auto comp = detail::summarize_components(g);
  r.components = comp.count;
  r.largest_component = comp.largest;
  r.mean_shortest_path = detail::mean_shortest_path(g, comp, distance_sums);
  return r;
}

}  // namespace acto
