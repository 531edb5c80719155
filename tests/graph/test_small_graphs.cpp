// Order parameters of small graphs whose values are known in closed form.
#include <catch2/catch.hpp>

#include <cmath>
#include <utility>
#include <vector>

#include "acto/graph.hpp"

namespace graph_small_graphs {  // each file its own namespace: a folder's files compile as one unit

namespace {
using Edges = std::vector<std::pair<int, int>>;
acto::NetworkGraph make(std::size_t n, const Edges& e) { return acto::NetworkGraph(n, e); }
acto::NetworkGraph complete(int n) {
  Edges e;
  for (int i = 0; i < n; ++i)
    for (int j = i + 1; j < n; ++j) e.push_back({i, j});
  return make(std::size_t(n), e);
}
acto::NetworkGraph path(int n) {
  Edges e;
  for (int i = 0; i + 1 < n; ++i) e.push_back({i, i + 1});
  return make(std::size_t(n), e);
}
std::vector<double> unnormalized_betweenness(const acto::NetworkGraph& g) {
  std::vector<double> b(g.vertex_count());
  acto::betweenness_centrality(g, b.data(), acto::BetweennessScale::unnormalized);
  return b;
}
// Fig. 2 of the paper: A=0, B=1, C=2, D=3, E=4.
const Edges fig2a{{0, 1}, {0, 2}, {1, 2}, {1, 4}, {3, 4}};
const Edges fig2b{{0, 2}, {1, 4}, {3, 4}};
}  // namespace

TEST_CASE("Fig. 2(a): one triangle, deg B = 3, betweenness B = 4, clique 3, connected", "[graph]") {
  const auto g = make(5, fig2a);
  CHECK(g.degree_of(1) == 3);
  std::vector<std::size_t> t(5);
  acto::triangles(g, t.data());
  CHECK(t == std::vector<std::size_t>{1, 1, 1, 0, 0});
  const auto b = unnormalized_betweenness(g);
  CHECK(b[1] == Approx(4.0));
  CHECK(b[4] == Approx(3.0));  // D's paths to A, B, C go through E
  CHECK(*std::max_element(b.begin(), b.end()) == b[1]);
  CHECK(acto::clique_number(g) == 3);
  const auto c = acto::connected_component_summary(g);
  CHECK(c.count == 1);
  const auto p = acto::order_parameters(g);
  CHECK(p.betweenness_max_unnormalized == Approx(4.0));
  CHECK(p.betweenness_max == Approx(4.0 * 2 / (4 * 3)));  // NetworkX's 2/((n-1)(n-2))
  CHECK(p.mean_shortest_path == Approx(1.7));           // D-A is 3 hops: D-E-B-A
}

TEST_CASE("Fig. 2(b): two components {A,C} and {B,D,E}, clique 2", "[graph]") {
  const auto g = make(5, fig2b);
  const auto c = acto::connected_component_summary(g);
  CHECK(c.count == 2);
  CHECK(c.largest == 3);
  CHECK(c.label[0] == c.label[2]);
  CHECK(c.label[1] == c.label[3]);
  CHECK(c.label[0] != c.label[1]);
  CHECK(acto::clique_number(g) == 2);
  CHECK(acto::mean_shortest_path(g) == Approx(4.0 / 3.0));  // on B-E-D: (1+1+2)·2 / 6
}

TEST_CASE("complete graph K6", "[graph]") {
  const auto p = acto::order_parameters(complete(6));
  CHECK(p.edges == 15);
  CHECK(p.density == 1.0);
  CHECK(p.mean_degree == 5.0);
  CHECK(p.average_clustering == 1.0);
  CHECK(p.clique_number == 6);
  CHECK(std::isnan(p.assortativity));  // regular
  CHECK(p.betweenness_max == 0.0);
  CHECK(p.eigenvector_mean == Approx(1 / std::sqrt(6.0)).epsilon(1e-12));
  CHECK(p.spectral_radius == Approx(5.0).epsilon(1e-12));
  CHECK(p.mean_shortest_path == 1.0);
  CHECK(p.communities == 1);
  CHECK(p.modularity == Approx(0.0).margin(1e-15));
  CHECK(p.mean_neighbor_degree == 5.0);
}

TEST_CASE("star with k leaves", "[graph]") {
  const int k = 7;
  Edges e;
  for (int i = 1; i <= k; ++i) e.push_back({0, i});
  const auto p = acto::order_parameters(make(k + 1, e));
  CHECK(p.average_clustering == 0.0);
  CHECK(p.clique_number == 2);
  CHECK(p.assortativity == Approx(-1.0));
  CHECK(p.betweenness_max_unnormalized == Approx(k * (k - 1) / 2.0));
  CHECK(p.betweenness_max == Approx(1.0));
  CHECK(p.spectral_radius == Approx(std::sqrt(double(k))).epsilon(1e-12));
  CHECK(p.eigenvector_mean == Approx((1 + std::sqrt(double(k))) / (std::sqrt(2.0) * (k + 1))).epsilon(1e-12));
  CHECK(p.mean_shortest_path == Approx(2.0 * k / (k + 1)));
  CHECK(p.mean_neighbor_degree == Approx((1.0 + k * k) / (k + 1)));
}

TEST_CASE("path P_n: betweenness i(n-1-i), mean distance (n+1)/3", "[graph]") {
  const int n = 9;
  const auto g = path(n);
  const auto b = unnormalized_betweenness(g);
  for (int i = 0; i < n; ++i) CHECK(b[std::size_t(i)] == Approx(double(i * (n - 1 - i))).margin(1e-12));
  const auto p = acto::order_parameters(g);
  CHECK(p.mean_shortest_path == Approx((n + 1) / 3.0));
  CHECK(p.clique_number == 2);
  CHECK(p.spectral_radius == Approx(2 * std::cos(M_PI / (n + 1))).epsilon(1e-12));
  CHECK(p.components == 1);
}

TEST_CASE("cycle C_7: regular, assortativity NaN", "[graph]") {
  Edges e;
  for (int i = 0; i < 7; ++i) e.push_back({i, (i + 1) % 7});
  const auto p = acto::order_parameters(make(7, e));
  CHECK(std::isnan(p.assortativity));
  CHECK(p.spectral_radius == Approx(2.0).epsilon(1e-12));
  CHECK(p.eigenvector_mean == Approx(1 / std::sqrt(7.0)).epsilon(1e-12));
  CHECK(p.mean_shortest_path == Approx(2.0));  // (n+1)/4 for odd n
  CHECK(p.average_clustering == 0.0);
  CHECK(p.clique_number == 2);
}

TEST_CASE("Petersen graph: 3-regular, triangle-free, diameter 2", "[graph]") {
  Edges e;
  for (int i = 0; i < 5; ++i) {
    e.push_back({i, (i + 1) % 5});
    e.push_back({i, i + 5});
    e.push_back({5 + i, 5 + (i + 2) % 5});
  }
  const auto p = acto::order_parameters(make(10, e));
  CHECK(std::isnan(p.assortativity));
  CHECK(p.clique_number == 2);
  CHECK(p.mean_shortest_path == Approx(5.0 / 3.0));
  CHECK(p.spectral_radius == Approx(3.0).epsilon(1e-12));
  CHECK(p.betweenness_mean_unnormalized == Approx(p.betweenness_max_unnormalized));
}

TEST_CASE("empty graph: counts 0, undefined means NaN", "[graph]") {
  const auto p = acto::order_parameters(acto::NetworkGraph{});
  CHECK(p.nodes == 0);
  CHECK(p.clique_number == 0);
  CHECK(p.components == 0);
  CHECK(p.largest_component == 0);
  CHECK(p.density == 0.0);
  CHECK(std::isnan(p.mean_degree));
  CHECK(std::isnan(p.average_clustering));
  CHECK(std::isnan(p.mean_shortest_path));
  CHECK(std::isnan(p.eigenvector_mean));
  CHECK(std::isnan(p.betweenness_mean));
  CHECK(std::isnan(p.modularity));
}

TEST_CASE("single node: clique 1, one component, no paths", "[graph]") {
  const auto p = acto::order_parameters(make(1, {}));
  CHECK(p.clique_number == 1);
  CHECK(p.components == 1);
  CHECK(p.largest_component == 1);
  CHECK(p.mean_shortest_path == 0.0);
  CHECK(p.density == 0.0);
  CHECK(p.mean_degree == 0.0);
  CHECK(p.communities == 1);
  CHECK(std::isnan(p.modularity));
  CHECK(std::isnan(p.assortativity));
  CHECK(p.eigenvector_mean == Approx(1.0));
  CHECK(p.spectral_radius == 0.0);
}

TEST_CASE("edgeless graph: clique number 1 (BGL's Bron-Kerbosch says 0)", "[graph]") {
  const auto g = make(4, {});
  CHECK(acto::clique_number(g) == 1);
  CHECK(acto::connected_component_summary(g).count == 4);
  CHECK(acto::cnm_communities(g).count == 4);
}

TEST_CASE("two disjoint K4: two communities, Q = 1/2, degenerate eigenvector is 1/sqrt(n)", "[graph]") {
  Edges e;
  for (int base : {0, 4})
    for (int i = 0; i < 4; ++i)
      for (int j = i + 1; j < 4; ++j) e.push_back({base + i, base + j});
  const auto g = make(8, e);
  const auto p = acto::order_parameters(g);
  CHECK(p.components == 2);
  CHECK(p.largest_component == 4);
  CHECK(p.clique_number == 4);
  CHECK(p.communities == 2);
  CHECK(p.modularity == Approx(0.5));
  CHECK(p.community[0] != p.community[4]);
  CHECK(p.eigenvector_mean == Approx(1 / std::sqrt(8.0)).epsilon(1e-12));
  CHECK(p.mean_shortest_path == 1.0);
  const auto clique = acto::maximum_clique(g);
  CHECK(clique.size() == 4);
}

TEST_CASE("isolated nodes count in the means", "[graph]") {
  const auto p = acto::order_parameters(make(6, {{0, 1}, {1, 2}, {0, 2}}));
  CHECK(p.components == 4);
  CHECK(p.largest_component == 3);
  CHECK(p.average_clustering == Approx(0.5));
  CHECK(p.mean_neighbor_degree == Approx(1.0));
  CHECK(p.mean_shortest_path == 1.0);
  CHECK(p.density == Approx(3.0 / 15.0));
}

TEST_CASE("self-loops and repeated edges are dropped", "[graph]") {
  const auto g = make(3, {{0, 1}, {1, 0}, {1, 1}, {0, 1}, {1, 2}});
  CHECK(g.edge_count() == 2);
  CHECK(g.degree_of(1) == 2);
  CHECK_THROWS_AS(make(3, {{0, 3}}), acto::error);
  CHECK_THROWS_WITH(make(3, {{-1, 0}}), Catch::Contains("edge endpoint = -1"));
}

TEST_CASE("gelation: clusters of >= 2 filaments over N, population std", "[graph]") {
  // clusters {0,1,2} and {3,4}; 5, 6, 7 free: N = 8
  const std::vector<std::pair<std::uint32_t, std::uint32_t>> links{{0, 1}, {1, 2}, {3, 4}};
  const auto gel = acto::gelation(acto::binding_graph(8, links));
  CHECK(gel.clusters == 2);
  CHECK(gel.gel_fraction == Approx(5.0 / 8));
  CHECK(gel.mean_cluster == Approx(2.5 / 8));
  CHECK(gel.largest_cluster == Approx(3.0 / 8));
  CHECK(gel.cluster_std == Approx(0.5 / 8));
  const auto none = acto::gelation(acto::binding_graph(3, {}));
  CHECK(none.clusters == 0);
  CHECK(none.gel_fraction == 0.0);
  CHECK(std::isnan(none.mean_cluster));
}

TEST_CASE("polymer: rod and sphere-like point sets", "[graph]") {
  std::vector<acto::Vec3> rod;
  for (int i = 0; i < 11; ++i) rod.emplace_back(0.1 * i, 0, 0);
  const auto r = acto::polymer_shape(rod);
  CHECK(r.rg == Approx(std::sqrt(0.1 * 0.1 * 10.0)));  // variance of 0..1 step 0.1 = 0.1
  CHECK(r.asphericity == Approx(1.0));                  // a rod: the paper's upper bound
  CHECK(r.shape == Approx(2.0));
  std::vector<acto::Vec3> octahedron{{1, 0, 0}, {-1, 0, 0}, {0, 1, 0}, {0, -1, 0}, {0, 0, 1}, {0, 0, -1}};
  const auto o = acto::polymer_shape(octahedron);
  CHECK(o.asphericity == Approx(0.0).margin(1e-15));
  CHECK(o.rg == Approx(1.0));
  const auto point = acto::polymer_shape(std::vector<acto::Vec3>{{1, 2, 3}});
  CHECK(point.rg == 0.0);
  CHECK(std::isnan(point.asphericity));
}

}  // namespace graph_small_graphs
