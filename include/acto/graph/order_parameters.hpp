#pragma once
// All network-theory order parameters (docs/graphs.md) in one call, sharing the work: one
// compact graph, one set of bit rows (triangles and Brandes), one component labelling (shortest
// paths), one all-pairs BFS (Brandes', whose levels give the mean shortest path too).
// Conventions are those of the single-purpose headers (NetworkX's definitions; see each).
// OrderParameterSettings: the threads of the all-pairs searches (the same values for any number)
// and, for large graphs, betweenness from sampled paths (docs/graphs.md, "Cost and scaling").
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/graph/assortativity.hpp"
#include "acto/graph/betweenness_centrality.hpp"
#include "acto/graph/betweenness_sampling.hpp"
#include "acto/graph/clique.hpp"
#include "acto/graph/clustering.hpp"
#include "acto/graph/cnm_modularity.hpp"
#include "acto/graph/components.hpp"
#include "acto/graph/degree.hpp"
#include "acto/graph/eigenvector_centrality.hpp"
#include "acto/graph/network_graph.hpp"
#include "acto/graph/shortest_paths.hpp"

namespace acto {

/// How betweenness is computed.
enum class BetweennessMethod {
  exact,   ///< Brandes, every source (the default)
  sampled  ///< Riondato & Kornaropoulos's estimate: every vertex within ε with probability 1 − δ
};

/// How order_parameters computes: threads, and exact or sampled betweenness. The programs'
/// --threads, --betweenness, --epsilon and --delta take the same ranges.
struct OrderParameterSettings {
  std::size_t threads = 1;  ///< threads of the all-pairs searches; 1 leaves a campaign one core a run
  BetweennessMethod betweenness = BetweennessMethod::exact;
  double epsilon = 0.01;    ///< sampled: the largest error of a vertex's normalised betweenness...
  double delta = 0.1;       ///< ...exceeded with probability at most δ
  std::uint64_t seed = 1;   ///< sampled: names the pairs' and paths' random streams

  static constexpr std::size_t max_threads = 1024;
  // Below these ε and δ the pairs drawn (~ ln(1/δ)/ε²) would cost more than the exact sum.
  static constexpr double min_epsilon = 1e-4, max_epsilon = 0.5;
  static constexpr double min_delta = 1e-6, max_delta = 0.5;
  /// acto::error naming the setting (after `prefix`), its value and its range.
  void validate(std::string_view prefix = "") const {
    const auto name = [&](const char* field) { return std::string(prefix) + field; };
    require_in_range(name("threads"), threads, std::size_t{1}, max_threads);
    if (betweenness != BetweennessMethod::exact && betweenness != BetweennessMethod::sampled)
      throw_parameter(name("betweenness"), static_cast<int>(betweenness), "exact (0) or sampled (1)");
    require_in_range(name("epsilon"), epsilon, min_epsilon, max_epsilon);
    require_in_range(name("delta"), delta, min_delta, max_delta);
  }
};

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
  /// How `betweenness` and betweenness_max were found; sampled: with these ε, δ and r pairs
  /// (betweenness_mean stays exact: the distance sums give it).
  BetweennessMethod betweenness_method = BetweennessMethod::exact;
  double betweenness_epsilon = 0, betweenness_delta = 0;
  std::uint64_t betweenness_samples = 0;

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

// Exact: Brandes, whose BFS also gives the distance sums of the mean shortest path.
inline void betweenness_exact(const NetworkGraph& g, const BitMatrix* bits, const ComponentSummary& comp, std::size_t threads,
                              OrderParameters& r) {
  std::vector<std::uint64_t> distance_sums;  // by source, from the same BFS: the mean shortest path's
  r.betweenness = betweenness(g, bits, BetweennessScale::unnormalized, &distance_sums, threads);
  mean_max(r.betweenness, r.betweenness_mean_unnormalized, r.betweenness_max_unnormalized);
  const double n = double(r.nodes);
  const double to_normalized = n > 2 ? 2.0 / ((n - 1) * (n - 2)) : 2.0;  // undo the halving when n <= 2
  for (auto& b : r.betweenness) b *= to_normalized;
  mean_max(r.betweenness, r.betweenness_mean, r.betweenness_max);
  r.mean_shortest_path = mean_shortest_path(g, comp, distance_sums);
}

// Sampled: the estimate for every vertex and the maximum; the mean exact from the distance sums of
// a multi-source BFS (Σ_v β(v) = Σ over pairs joined by a path of (d(s, t) − 1): each shortest
// path has d − 1 inner vertices), which give the mean shortest path too.
inline void betweenness_sampled(const NetworkGraph& g, const ComponentSummary& comp, const OrderParameterSettings& s,
                                OrderParameters& r) {
  auto sample = sampled_betweenness(g, s.epsilon, s.delta, s.seed, s.threads);
  r.betweenness = std::move(sample.centrality);
  r.betweenness_method = BetweennessMethod::sampled;
  r.betweenness_epsilon = s.epsilon;
  r.betweenness_delta = s.delta;
  r.betweenness_samples = sample.samples;
  const DistanceTotals totals = distance_totals(g, comp.largest_label, s.threads);
  std::uint64_t pairs = 0;  // ordered pairs joined by a path
  for (auto size : comp.size) pairs += std::uint64_t(size) * (size - 1);
  const double n = double(r.nodes);
  const double to_normalized = n > 2 ? 2.0 / ((n - 1) * (n - 2)) : 2.0;
  r.betweenness_mean_unnormalized = n == 0 ? std::numeric_limits<double>::quiet_NaN() : 0.5 * double(totals.all - pairs) / n;
  r.betweenness_mean = r.betweenness_mean_unnormalized * to_normalized;
  double ignored = 0;
  mean_max(r.betweenness, ignored, r.betweenness_max);
  r.betweenness_max_unnormalized = r.betweenness_max / to_normalized;
  r.mean_shortest_path = mean_over_largest(g, comp, [&] { return totals.within; });
}
}  // namespace detail

/// Every network order parameter of an undirected BGL graph (per-vertex values by vertex_index),
/// computed as `settings` says (by default exactly, on one thread).
template <class Graph>
OrderParameters order_parameters(const Graph& graph, const OrderParameterSettings& settings = {}) {
  settings.validate();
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

  auto eig = detail::eigenvector_centrality(g);
  r.eigenvector = std::move(eig.centrality);
  r.eigenvector_mean = eig.mean;
  r.spectral_radius = r.nodes == 0 ? std::numeric_limits<double>::quiet_NaN() : eig.spectral_radius;

  const auto comp = detail::summarize_components(g);
  r.components = comp.count;
  r.largest_component = comp.largest;
  if (settings.betweenness == BetweennessMethod::exact) detail::betweenness_exact(g, bits.get(), comp, settings.threads, r);
  else detail::betweenness_sampled(g, comp, settings, r);
  return r;
}

}  // namespace acto
