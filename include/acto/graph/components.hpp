#pragma once
// Connected components (through BGL's connected_components) and the largest one.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <vector>

#include <boost/graph/connected_components.hpp>

#include "acto/graph/network_graph.hpp"

namespace acto {

/// Components of a graph: a label per vertex (0..count-1, numbered in order of their lowest
/// vertex), the size of each, and which one is the largest (the lowest label among equals).
struct ComponentSummary {
  std::vector<std::uint32_t> label;  ///< component of each vertex
  std::vector<std::size_t> size;     ///< number of vertices of each component
  std::size_t count = 0;             ///< number of components (isolated vertices count)
  std::size_t largest = 0;           ///< size of the largest component (0 for the empty graph)
  std::uint32_t largest_label = 0;   ///< label of the largest component
};

namespace detail {
inline ComponentSummary summarize_components(const NetworkGraph& g) {
  ComponentSummary c;
  const std::size_t n = g.vertex_count();
  c.label.assign(n, 0);
  if (n == 0) return c;
  c.count = std::size_t(boost::connected_components(
      g, boost::make_iterator_property_map(c.label.begin(), get(boost::vertex_index, g))));
  // BGL labels components in DFS start order, i.e. by lowest vertex: keep that numbering.
  c.size.assign(c.count, 0);
  for (auto l : c.label) ++c.size[l];
  c.largest_label = std::uint32_t(std::max_element(c.size.begin(), c.size.end()) - c.size.begin());
  c.largest = c.size[c.largest_label];
  return c;
}
}  // namespace detail

/// Connected components of any undirected BGL graph, indexed by its vertex_index.
template <class Graph>
ComponentSummary connected_component_summary(const Graph& graph) {
  return detail::summarize_components(detail::to_network_graph(graph));
}

}  // namespace acto
