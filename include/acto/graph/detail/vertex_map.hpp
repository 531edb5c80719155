#pragma once
// Writing per-vertex results (computed by index on a NetworkGraph) into a user's BGL property map.
#include <cstddef>
#include <vector>

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/property_map/property_map.hpp>

namespace acto::detail {

/// put(map, v, values[index(v)]) for every vertex v of g.
template <class Graph, class PropertyMap, class T>
void put_by_index(const Graph& g, PropertyMap map, const std::vector<T>& values) {
  const auto index = get(boost::vertex_index, g);
  auto [vb, ve] = vertices(g);
  for (; vb != ve; ++vb) put(map, *vb, values[std::size_t(get(index, *vb))]);
}

}  // namespace acto::detail
