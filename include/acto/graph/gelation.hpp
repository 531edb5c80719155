#pragma once
// Gelation order parameters (paper appendix A.2, Eqs. A.5–A.8) on the binding graph: clusters are
// connected groups of >= 2 filaments; with N_f filaments and cluster sizes N_ci (i = 1..N_c):
//   gel fraction Σ N_ci / N_f, mean cluster (1/N_c) Σ N_ci / N_f, largest max N_ci / N_f,
//   std sqrt((1/N_c) Σ (N_ci − mean)²) / N_f (population standard deviation).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <limits>

#include "acto/graph/components.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// Cluster statistics of a binding graph, sizes normalised by the number of filaments.
struct Gelation {
  std::size_t clusters = 0;   ///< N_c, components with >= 2 filaments
  double gel_fraction = 0;    ///< Σ N_ci / N_f (0 without clusters; NaN when N_f = 0)
  double mean_cluster = 0;    ///< mean N_ci / N_f (NaN without clusters: a mean over nothing)
  double largest_cluster = 0; ///< max N_ci / N_f (0 without clusters; NaN when N_f = 0)
  double cluster_std = 0;     ///< population std of N_ci / N_f (NaN without clusters)
};

namespace detail {
inline Gelation gelation_of(const ComponentSummary& c, std::size_t filaments) {
  Gelation r;
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double nf = double(filaments);
  double sum = 0, largest = 0;
  for (auto s : c.size)
    if (s >= 2) {
      ++r.clusters;
      sum += double(s);
      largest = std::max(largest, double(s));
    }
  if (filaments == 0) return {0, nan, nan, nan, nan};
  r.gel_fraction = sum / nf;
  r.largest_cluster = largest / nf;
  if (r.clusters == 0) {
    r.mean_cluster = r.cluster_std = nan;
    return r;
  }
  const double mean = sum / double(r.clusters);
  double var = 0;
  for (auto s : c.size)
    if (s >= 2) var += (double(s) - mean) * (double(s) - mean);
  r.mean_cluster = mean / nf;
  r.cluster_std = std::sqrt(var / double(r.clusters)) / nf;
  return r;
}
}  // namespace detail

/// Gelation order parameters of a binding graph (any undirected BGL graph; one vertex per filament).
template <class Graph>
Gelation gelation(const Graph& binding) {
  const auto& g = detail::to_network_graph(binding);
  return detail::gelation_of(detail::summarize_components(g), g.vertex_count());
}

}  // namespace acto
