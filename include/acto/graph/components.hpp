#pragma once
// Connected components (through BGL's connected_components) and the largest one; for the
// all-pairs searches, the vertices component by component and a BFS renumbering of the graph.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <utility>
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

/// The vertices component by component (components by their lowest vertex, each one's vertices
/// ascending or, after breadth_first(), in BFS order), and where each component starts.
struct ComponentOrder {
  ComponentSummary components;
  std::vector<std::uint32_t> members;
  std::vector<std::size_t> first;  // members of component c: [first[c], first[c + 1])

  explicit ComponentOrder(const NetworkGraph& g) : components(summarize_components(g)), members(g.vertex_count()) {
    first.assign(components.count + 1, 0);
    for (std::size_t c = 0; c < components.count; ++c) first[c + 1] = first[c] + components.size[c];
    std::vector<std::size_t> fill(first.begin(), first.end() - 1);
    for (std::size_t v = 0; v < members.size(); ++v) members[fill[components.label[v]]++] = std::uint32_t(v);
  }
  std::uint32_t label(std::uint32_t v) const { return components.label[v]; }
  std::size_t size_of(std::uint32_t v) const { return components.size[components.label[v]]; }
  /// Each component's vertices in the order of a BFS from its lowest: vertices near in the
  /// order are near in the graph.
  void breadth_first(const NetworkGraph& g) {
    std::vector<char> seen(members.size(), 0);
    for (std::size_t c = 0; c < components.count; ++c) {
      std::size_t tail = first[c];
      seen[members[tail++]] = 1;  // the lowest vertex stays first
      for (std::size_t head = first[c]; head < tail; ++head)
        for (auto w : g.neighbors(members[head]))
          if (!seen[w]) seen[w] = 1, members[tail++] = w;
    }
  }
};

/// g renumbered component by component, each in BFS order from its lowest vertex: neighbours get
/// near numbers, so a search reads fewer cache lines. The components keep their labels.
struct Renumbering {
  NetworkGraph graph;
  std::vector<std::uint32_t> old_of, new_of;  // a vertex's number in g, and in `graph`
};
inline Renumbering breadth_first_renumbering(const NetworkGraph& g) {
  ComponentOrder order(g);
  order.breadth_first(g);
  Renumbering r;
  r.old_of = std::move(order.members);
  r.new_of.resize(g.vertex_count());
  for (std::size_t i = 0; i < r.old_of.size(); ++i) r.new_of[r.old_of[i]] = std::uint32_t(i);
  std::vector<std::pair<std::uint32_t, std::uint32_t>> edges;
  edges.reserve(g.edge_count());
  for (std::size_t v = 0; v < g.vertex_count(); ++v)
    for (auto u : g.neighbors(v))
      if (u > v) edges.emplace_back(r.new_of[v], r.new_of[u]);
  r.graph = NetworkGraph(g.vertex_count(), edges);
  return r;
}
}  // namespace detail

/// Connected components of any undirected BGL graph, indexed by its vertex_index.
template <class Graph>
ComponentSummary connected_component_summary(const Graph& graph) {
  return detail::summarize_components(detail::to_network_graph(graph));
}

}  // namespace acto
