#pragma once
// One named row of order parameters, in the order and with the names acto_order_parameters
// prints: the network set, then polymer shape (vertex input), then gelation (with links).
// The run recorder writes the same names as CSV columns, so a time series and a snapshot
// analysed by the tool line up. Sampled betweenness adds betweenness_epsilon and
// betweenness_delta after betweenness_max: their presence says the estimate is one.
#include <algorithm>
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "acto/graph/gelation.hpp"
#include "acto/graph/network_graph.hpp"
#include "acto/graph/order_parameters.hpp"
#include "acto/graph/polymer.hpp"

namespace acto {

/// (name, value) in the tool's order; counts as doubles; undefined values are NaN.
using OrderParameterRecord = std::vector<std::pair<std::string, double>>;

inline OrderParameterRecord order_parameter_record(const OrderParameters& p, const PolymerShape* polymer = nullptr,
                                                   const Gelation* gel = nullptr) {
  OrderParameterRecord r = {{"nodes", double(p.nodes)},
                            {"edges", double(p.edges)},
                            {"density", p.density},
                            {"mean_degree", p.mean_degree},
                            {"average_clustering", p.average_clustering},
                            {"clique_number", double(p.clique_number)},
                            {"communities", double(p.communities)},
                            {"modularity", p.modularity},
                            {"assortativity", p.assortativity},
                            {"mean_neighbor_degree", p.mean_neighbor_degree},
                            {"betweenness_mean", p.betweenness_mean},
                            {"betweenness_max", p.betweenness_max},
                            {"eigenvector_mean", p.eigenvector_mean},
                            {"spectral_radius", p.spectral_radius},
                            {"mean_shortest_path", p.mean_shortest_path},
                            {"components", double(p.components)},
                            {"largest_component", double(p.largest_component)}};
  if (p.betweenness_method == BetweennessMethod::sampled) {
    const auto max = std::find_if(r.begin(), r.end(), [](const auto& e) { return e.first == "betweenness_max"; });
    r.insert(max + 1, {{"betweenness_epsilon", p.betweenness_epsilon}, {"betweenness_delta", p.betweenness_delta}});
  }
  if (polymer) r.insert(r.end(), {{"rg", polymer->rg}, {"asphericity", polymer->asphericity}, {"shape", polymer->shape}});
  if (gel)
    r.insert(r.end(), {{"clusters", double(gel->clusters)},
                       {"gel_fraction", gel->gel_fraction},
                       {"mean_cluster", gel->mean_cluster},
                       {"largest_cluster", gel->largest_cluster},
                       {"cluster_std", gel->cluster_std}});
  return r;
}

}  // namespace acto
