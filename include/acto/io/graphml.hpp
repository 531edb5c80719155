#pragma once
// GraphML export of a network with per-vertex attributes, through BGL's header-only write_graphml
// (only read_graphml needs the compiled libboost_graph), for Gephi, NetworkX and igraph.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include <boost/graph/graphml.hpp>
#include <boost/property_map/dynamic_property_map.hpp>

#include "acto/core/error.hpp"
#include "acto/graph/network_graph.hpp"
#include "acto/graph/order_parameters.hpp"
#include "acto/io/atomic_file.hpp"

namespace acto::io {

/// Named per-vertex attributes, each a vector indexed by vertex.
struct VertexAttributes {
  std::vector<std::pair<std::string, std::vector<double>>> reals;
  std::vector<std::pair<std::string, std::vector<std::uint32_t>>> integers;
};

/// The per-vertex attributes acto writes to GraphML: degree, clustering, betweenness, community.
inline VertexAttributes graphml_attributes(const NetworkGraph& graph, const OrderParameters& p) {
  std::vector<std::uint32_t> degree(p.nodes);
  for (std::size_t v = 0; v < p.nodes; ++v) degree[v] = static_cast<std::uint32_t>(graph.degree_of(v));
  VertexAttributes attributes;
  attributes.reals = {{"clustering", p.clustering}, {"betweenness", p.betweenness}};
  attributes.integers = {{"degree", degree}, {"community", p.community}};
  return attributes;
}

/// Writes g as undirected GraphML with the given vertex attributes.
inline void write_graphml(std::ostream& out, const NetworkGraph& g, VertexAttributes attributes) {
  // dynamic_properties wants writable maps (it also serves read_graphml): hence our own copy.
  boost::dynamic_properties dp;
  const auto index = get(boost::vertex_index, g);
  for (auto& [name, values] : attributes.reals) {
    if (values.size() != g.vertex_count()) throw_parameter(name + ".size()", values.size(), std::to_string(g.vertex_count()));
    dp.property(name, boost::make_iterator_property_map(values.begin(), index));
  }
  for (auto& [name, values] : attributes.integers) {
    if (values.size() != g.vertex_count()) throw_parameter(name + ".size()", values.size(), std::to_string(g.vertex_count()));
    dp.property(name, boost::make_iterator_property_map(values.begin(), index));
  }
  boost::write_graphml(out, g, index, dp, true);
}

/// Writes the GraphML file atomically (a reader never sees half a file).
inline void write_graphml(const std::filesystem::path& path, const NetworkGraph& g, const VertexAttributes& attributes) {
  write_atomically(path, [&](std::ostream& out) { write_graphml(out, g, attributes); });
}

}  // namespace acto::io
