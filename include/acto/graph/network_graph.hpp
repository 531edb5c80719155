#pragma once
// NetworkGraph: the compact immutable undirected graph every acto graph algorithm runs on.
// Adjacency in compressed sparse rows (offsets + sorted targets, each edge stored in both rows),
// exposed through Boost.Graph's graph_traits as a VertexListGraph, EdgeListGraph, IncidenceGraph
// and AdjacencyGraph, so BGL algorithms (connected_components, write_graphml, ...) run on it and
// acto's algorithms, written against the same concepts, also run on a user's adjacency_list.
// Why not boost::compressed_sparse_row_graph: it has no undirected variant.
#include <algorithm>
#include <cstddef>
#include <cstdint>
#include <iterator>
#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include <boost/graph/graph_traits.hpp>
#include <boost/graph/properties.hpp>
#include <boost/iterator/counting_iterator.hpp>
#include <boost/property_map/property_map.hpp>

#include "acto/core/error.hpp"

namespace acto {

/// An edge of a NetworkGraph seen from `source` (BGL edge descriptor; undirected).
struct NetworkEdge {
  std::uint32_t source = 0;
  std::uint32_t target = 0;
  friend bool operator==(const NetworkEdge& a, const NetworkEdge& b) {
    return (a.source == b.source && a.target == b.target) || (a.source == b.target && a.target == b.source);
  }
};

/// Compact immutable simple undirected graph: vertices 0..n-1, no self-loops, no parallel edges.
class NetworkGraph {
 public:
  using vertex_type = std::uint32_t;

  NetworkGraph() : offsets_(1, 0) {}

  /// Builds from n vertices and a list of (u, v) pairs; self-loops and repeated pairs are
  /// dropped (a simple graph is what the order parameters are defined on).
  /// Throws acto::error naming the edge when an endpoint is >= n.
  template <class EdgeRange>
  NetworkGraph(std::size_t n, const EdgeRange& edge_list) {
    if (n > std::size_t(UINT32_MAX)) throw_parameter("num_vertices", n, "<= 2^32 - 1");
    std::vector<std::uint64_t> count(n + 1, 0);
    for (const auto& [a, b] : edge_list) {
      check_endpoint(a, n);
      check_endpoint(b, n);
      if (a == b) continue;
      ++count[std::size_t(a) + 1];
      ++count[std::size_t(b) + 1];
    }
    for (std::size_t i = 0; i < n; ++i) count[i + 1] += count[i];
    targets_.resize(count[n]);
    std::vector<std::uint64_t> fill(count.begin(), count.end() - 1);
    for (const auto& [a, b] : edge_list) {
      if (a == b) continue;
      targets_[fill[std::size_t(a)]++] = vertex_type(b);
      targets_[fill[std::size_t(b)]++] = vertex_type(a);
    }
    // Sort each row and drop duplicates, compacting in place.
    offsets_.assign(n + 1, 0);
    std::size_t out = 0;
    for (std::size_t v = 0; v < n; ++v) {
      auto first = targets_.begin() + std::ptrdiff_t(count[v]);
      auto last = targets_.begin() + std::ptrdiff_t(count[v + 1]);
      std::sort(first, last);
      last = std::unique(first, last);
      out = std::size_t(std::copy(first, last, targets_.begin() + std::ptrdiff_t(out)) - targets_.begin());
      offsets_[v + 1] = out;
    }
    targets_.resize(out);
    targets_.shrink_to_fit();
  }

  /// Builds from any BGL graph (VertexListGraph + AdjacencyGraph with a vertex_index map).
  template <class Graph>
  static NetworkGraph from_graph(const Graph& g) {
    using traits = boost::graph_traits<Graph>;
    static_assert(std::is_convertible_v<typename traits::directed_category, boost::undirected_tag>,
                  "acto's graph algorithms are defined on undirected graphs");
    const auto index = get(boost::vertex_index, g);
    std::vector<std::pair<std::size_t, std::size_t>> list;
    auto [vb, ve] = vertices(g);
    for (; vb != ve; ++vb) {
      const std::size_t u = std::size_t(get(index, *vb));
      auto [ab, ae] = adjacent_vertices(*vb, g);
      for (; ab != ae; ++ab) {
        const std::size_t w = std::size_t(get(index, *ab));
        if (u < w) list.emplace_back(u, w);
      }
    }
    return NetworkGraph(std::size_t(num_vertices(g)), list);
  }

  /// Number of vertices.
  std::size_t vertex_count() const { return offsets_.size() - 1; }
  /// Number of (undirected) edges.
  std::size_t edge_count() const { return targets_.size() / 2; }
  /// Neighbours of v, sorted ascending.
  std::span<const vertex_type> neighbors(std::size_t v) const {
    return {targets_.data() + offsets_[v], targets_.data() + offsets_[v + 1]};
  }
  /// Number of neighbours of v.
  std::size_t degree_of(std::size_t v) const { return std::size_t(offsets_[v + 1] - offsets_[v]); }
  /// Row offsets (size n+1) and concatenated sorted rows (size 2|E|): the CSR arrays.
  const std::vector<std::uint64_t>& offsets() const { return offsets_; }
  const std::vector<vertex_type>& targets() const { return targets_; }

 private:
  template <class T>
  static void check_endpoint(const T& x, std::size_t n) {
    bool bad = false;
    if constexpr (std::is_signed_v<T>) bad = x < 0;
    if (bad || std::size_t(x) >= n)
      throw_parameter("edge endpoint", x, "[0, " + std::to_string(n) + ")");
  }
  std::vector<std::uint64_t> offsets_;
  std::vector<vertex_type> targets_;
};

namespace detail {
/// Iterator over the out-edges of one vertex (or, with skip_back, over each edge once).
class NetworkEdgeIterator {
 public:
  using iterator_category = std::forward_iterator_tag;
  using value_type = NetworkEdge;
  using difference_type = std::ptrdiff_t;
  using pointer = const NetworkEdge*;
  using reference = NetworkEdge;

  NetworkEdgeIterator() = default;
  // Out-edges of `source`: positions [pos, end) of the targets array.
  NetworkEdgeIterator(const NetworkGraph* g, std::uint32_t source, std::uint64_t pos, bool all)
      : g_(g), source_(source), pos_(pos), all_(all) {
    if (all_) settle();
  }
  NetworkEdge operator*() const { return {source_, g_->targets()[pos_]}; }
  NetworkEdgeIterator& operator++() {
    ++pos_;
    if (all_) settle();
    return *this;
  }
  NetworkEdgeIterator operator++(int) {
    auto old = *this;
    ++*this;
    return old;
  }
  friend bool operator==(const NetworkEdgeIterator& a, const NetworkEdgeIterator& b) { return a.pos_ == b.pos_; }

 private:
  // Edge-list mode: advance to the next stored arc (source, target) with source < target.
  void settle() {
    const auto& off = g_->offsets();
    const auto& tgt = g_->targets();
    const std::uint64_t end = tgt.size();
    while (pos_ < end) {
      while (pos_ >= off[source_ + 1]) ++source_;
      if (tgt[pos_] > source_) return;
      ++pos_;
    }
  }
  const NetworkGraph* g_ = nullptr;
  std::uint32_t source_ = 0;
  std::uint64_t pos_ = 0;
  bool all_ = false;
};
}  // namespace detail

// ---- BGL interface (free functions found by ADL) -------------------------------------------
inline std::size_t num_vertices(const NetworkGraph& g) { return g.vertex_count(); }
inline std::size_t num_edges(const NetworkGraph& g) { return g.edge_count(); }
inline std::pair<boost::counting_iterator<std::uint32_t>, boost::counting_iterator<std::uint32_t>> vertices(
    const NetworkGraph& g) {
  return {boost::counting_iterator<std::uint32_t>(0),
          boost::counting_iterator<std::uint32_t>(std::uint32_t(g.vertex_count()))};
}
inline std::pair<const std::uint32_t*, const std::uint32_t*> adjacent_vertices(std::uint32_t v,
                                                                               const NetworkGraph& g) {
  auto row = g.neighbors(v);
  return {row.data(), row.data() + row.size()};
}
inline std::size_t out_degree(std::uint32_t v, const NetworkGraph& g) { return g.degree_of(v); }
inline std::size_t degree(std::uint32_t v, const NetworkGraph& g) { return g.degree_of(v); }
inline std::pair<detail::NetworkEdgeIterator, detail::NetworkEdgeIterator> out_edges(std::uint32_t v,
                                                                                     const NetworkGraph& g) {
  return {detail::NetworkEdgeIterator(&g, v, g.offsets()[v], false),
          detail::NetworkEdgeIterator(&g, v, g.offsets()[v + 1], false)};
}
inline std::pair<detail::NetworkEdgeIterator, detail::NetworkEdgeIterator> edges(const NetworkGraph& g) {
  return {detail::NetworkEdgeIterator(&g, 0, 0, true),
          detail::NetworkEdgeIterator(&g, std::uint32_t(g.vertex_count()), g.targets().size(), false)};
}
inline std::uint32_t source(const NetworkEdge& e, const NetworkGraph&) { return e.source; }
inline std::uint32_t target(const NetworkEdge& e, const NetworkGraph&) { return e.target; }
inline boost::typed_identity_property_map<std::uint32_t> get(boost::vertex_index_t, const NetworkGraph&) {
  return {};
}

}  // namespace acto

namespace boost {
/// BGL traits of acto::NetworkGraph.
template <>
struct graph_traits<acto::NetworkGraph> {
  struct traversal_category : vertex_list_graph_tag, edge_list_graph_tag, incidence_graph_tag,
                              adjacency_graph_tag {};
  using vertex_descriptor = std::uint32_t;
  using edge_descriptor = acto::NetworkEdge;
  using directed_category = undirected_tag;
  using edge_parallel_category = disallow_parallel_edge_tag;
  using vertex_iterator = counting_iterator<std::uint32_t>;
  using adjacency_iterator = const std::uint32_t*;
  using out_edge_iterator = acto::detail::NetworkEdgeIterator;
  using edge_iterator = acto::detail::NetworkEdgeIterator;
  using vertices_size_type = std::size_t;
  using edges_size_type = std::size_t;
  using degree_size_type = std::size_t;
  static vertex_descriptor null_vertex() { return UINT32_MAX; }
};
template <>
struct property_map<acto::NetworkGraph, vertex_index_t> {
  using type = typed_identity_property_map<std::uint32_t>;
  using const_type = type;
};
}  // namespace boost

namespace acto::detail {
/// The NetworkGraph of any BGL graph: a reference when it already is one, else a compact copy.
template <class Graph>
decltype(auto) to_network_graph(const Graph& g) {
  if constexpr (std::is_same_v<Graph, NetworkGraph>)
    return (g);
  else
    return NetworkGraph::from_graph(g);
}
}  // namespace acto::detail
