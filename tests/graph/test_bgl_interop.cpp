// acto's algorithms on a user's boost::adjacency_list give what they give on NetworkGraph, and
// NetworkGraph models the BGL concepts (BGL's own algorithms run on it).
#include <catch2/catch.hpp>

#include <algorithm>
#include <random>
#include <vector>

#include <boost/graph/adjacency_list.hpp>
#include <boost/graph/betweenness_centrality.hpp>
#include <boost/graph/breadth_first_search.hpp>
#include <boost/graph/bron_kerbosch_all_cliques.hpp>
#include <boost/graph/graph_concepts.hpp>

#include "acto/graph.hpp"

namespace graph_bgl_interop {  // each file its own namespace: a folder's files compile as one unit

namespace {
using List = boost::adjacency_list<boost::vecS, boost::vecS, boost::undirectedS>;
std::vector<std::pair<int, int>> random_edges(int n, double p, unsigned seed) {
  std::mt19937 rng(seed);
  std::bernoulli_distribution coin(p);
  std::vector<std::pair<int, int>> e;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j)
      if (coin(rng)) e.push_back({i, j});
  return e;
}
}  // namespace

TEST_CASE("NetworkGraph models BGL's graph concepts", "[graph]") {
  BOOST_CONCEPT_ASSERT((boost::VertexListGraphConcept<acto::NetworkGraph>));
  BOOST_CONCEPT_ASSERT((boost::EdgeListGraphConcept<acto::NetworkGraph>));
  BOOST_CONCEPT_ASSERT((boost::IncidenceGraphConcept<acto::NetworkGraph>));
  BOOST_CONCEPT_ASSERT((boost::AdjacencyGraphConcept<acto::NetworkGraph>));
  const acto::NetworkGraph g(4, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}});
  std::size_t count = 0;
  auto [eb, ee] = edges(g);
  for (; eb != ee; ++eb, ++count) CHECK(source(*eb, g) < target(*eb, g));
  CHECK(count == 3);
  // BGL's BFS on NetworkGraph
  std::vector<std::size_t> dist(4, 0);
  boost::breadth_first_search(g, 0u, boost::visitor(boost::make_bfs_visitor(boost::record_distances(
                                          boost::make_iterator_property_map(dist.begin(), get(boost::vertex_index, g)),
                                          boost::on_tree_edge()))));
  CHECK(dist == std::vector<std::size_t>{0, 1, 2, 3});
}

TEST_CASE("order parameters on boost::adjacency_list equal those on NetworkGraph", "[graph]") {
  const auto e = random_edges(60, 0.12, 4);
  List list(60);
  for (auto [u, v] : e) add_edge(u, v, list);
  const acto::NetworkGraph g(60, e);
  const auto a = acto::order_parameters(list), b = acto::order_parameters(g);
  CHECK(a.edges == b.edges);
  CHECK(a.clique_number == b.clique_number);
  CHECK(a.communities == b.communities);
  CHECK(a.modularity == b.modularity);
  CHECK(a.average_clustering == b.average_clustering);
  CHECK(a.betweenness_max == b.betweenness_max);
  CHECK(a.eigenvector_mean == b.eigenvector_mean);
  CHECK(a.mean_shortest_path == b.mean_shortest_path);
  // property-map outputs on the adjacency_list
  std::vector<double> c(60);
  acto::clustering(list, boost::make_iterator_property_map(c.begin(), get(boost::vertex_index, list)));
  CHECK(c == b.clustering);
}

TEST_CASE("Brandes agrees with BGL's brandes_betweenness_centrality", "[graph]") {
  const auto e = random_edges(80, 0.08, 5);
  List list(80);
  for (auto [u, v] : e) add_edge(u, v, list);
  std::vector<double> bgl(80), ours(80);
  boost::brandes_betweenness_centrality(
      list, boost::centrality_map(boost::make_iterator_property_map(bgl.begin(), get(boost::vertex_index, list))));
  acto::betweenness_centrality(list, boost::make_iterator_property_map(ours.begin(), get(boost::vertex_index, list)),
                               acto::BetweennessScale::unnormalized);
  // BGL halves its ordered-pair sums on undirected graphs too: unordered pairs, SI Eq. 7
  for (int v = 0; v < 80; ++v) CHECK(ours[std::size_t(v)] == Approx(bgl[std::size_t(v)]).margin(1e-9));
}

namespace {
// BGL's Bron–Kerbosch enumerates every maximal clique: the largest one's size, 1 if edgeless.
struct LargestClique {
  std::size_t& size;
  template <class Clique, class Graph>
  void clique(const Clique& c, const Graph&) const { size = std::max(size, std::size_t(c.size())); }
};
// acto's clique is a clique of g of the expected size, by both search paths.
void check_clique(const acto::NetworkGraph& g, std::size_t expected) {
  for (std::size_t bit_limit : {acto::detail::BitMatrix::max_vertices, std::size_t(0)}) {
    const auto clique = acto::detail::maximum_clique(g, bit_limit);
    CHECK(clique.size() == expected);
    for (auto u : clique)
      for (auto w : clique)
        if (u < w) CHECK(std::binary_search(g.neighbors(u).begin(), g.neighbors(u).end(), w));
  }
}
}  // namespace

TEST_CASE("maximum clique equals BGL's Bron-Kerbosch on random graphs, and a planted clique is found", "[graph]") {
  unsigned seed = 11;
  for (int n : {12, 25, 40})
    for (double p : {0.2, 0.5, 0.8}) {
      if (n == 40 && p > 0.6) continue;  // BGL's enumeration of every maximal clique: too many
      const auto edges = random_edges(n, p, seed++);
      List list{static_cast<std::size_t>(n)};
      for (auto [a, b] : edges) add_edge(std::size_t(a), std::size_t(b), list);
      std::size_t reference = 1;
      boost::bron_kerbosch_all_cliques(list, LargestClique{reference});
      INFO("n " << n << " p " << p);
      check_clique(acto::NetworkGraph(std::size_t(n), edges), reference);
    }
  // A sparse G(300, 0.05) holds cliques of 4 or so; 14 planted vertices make a clique of exactly
  // 14 (a 15th would need an outside vertex joined to all 14: probability ~ 300 × 0.05^14).
  auto edges = random_edges(300, 0.05, 5);
  for (int i = 0; i < 14; ++i)
    for (int j = i + 1; j < 14; ++j) edges.push_back({7 + 20 * i, 7 + 20 * j});
  check_clique(acto::NetworkGraph(300, edges), 14);
}

}  // namespace graph_bgl_interop
