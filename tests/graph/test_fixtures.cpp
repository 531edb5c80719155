// Order parameters against NetworkX on the committed fixtures (fixtures/make_fixtures.py wrote
// them): counts exact, reals to 1e-9, CNM modularity to 1e-6 (NetworkX's own accumulation order).
#include <catch2/catch.hpp>

#include <cmath>
#include <cstdint>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "acto/graph.hpp"
#include "acto/io/csv.hpp"

namespace graph_fixtures {  // each file its own namespace: a folder's files compile as one unit

namespace {
using Values = std::map<std::string, double>;

const std::map<std::string, Values>& expected() {
  static const auto all = [] {
    std::map<std::string, Values> m;
    acto::io::CsvReader csv("fixtures/expected.csv");
    const auto cg = csv.column("graph"), ck = csv.column("key"), cv = csv.column("value");
    while (csv.next()) {
      m[csv.text(cg)][csv.text(ck)] = csv.text(cv) == "nan" ? std::nan("") : csv.real(cv);
    }
    return m;
  }();
  return all;
}

acto::NetworkGraph read_edges(const std::string& name) {
  const auto n = std::size_t(expected().at(name).at("nodes"));
  return acto::NetworkGraph(n, acto::io::read_pairs_csv("fixtures/" + name + "_edges.csv", "u", "v",
                                                        std::int64_t(n), "nodes", false));
}

void check_real(const Values& e, const std::string& key, double actual, double tolerance = 1e-9) {
  INFO(key);
  const double want = e.at(key);
  if (std::isnan(want)) {
    CHECK(std::isnan(actual));
  } else {
    CHECK(actual == Approx(want).epsilon(tolerance).margin(tolerance * 1e-3));
  }
}

void check_network(const Values& e, const acto::OrderParameters& p) {
  using P = acto::OrderParameters;
  for (auto [key, member] : {std::pair{"nodes", &P::nodes}, {"edges", &P::edges}, {"clique_number", &P::clique_number},
                             {"components", &P::components}, {"largest_component", &P::largest_component},
                             {"communities", &P::communities}}) {  // these fixtures have no CNM merge ties
    INFO(key);
    CHECK(double(p.*member) == e.at(key));
  }
  check_real(e, "modularity", p.modularity, 1e-6);
  for (auto [key, member] :
       {std::pair{"density", &P::density}, {"mean_degree", &P::mean_degree},
        {"average_clustering", &P::average_clustering}, {"assortativity", &P::assortativity},
        {"mean_neighbor_degree", &P::mean_neighbor_degree}, {"betweenness_mean", &P::betweenness_mean},
        {"betweenness_max", &P::betweenness_max}, {"betweenness_mean_unnormalized", &P::betweenness_mean_unnormalized},
        {"betweenness_max_unnormalized", &P::betweenness_max_unnormalized},
        {"eigenvector_mean", &P::eigenvector_mean}, {"spectral_radius", &P::spectral_radius},
        {"mean_shortest_path", &P::mean_shortest_path}})
    check_real(e, key, p.*member);
}
}  // namespace

TEST_CASE("NetworkX fixtures: random geometric graphs and the karate club", "[graph]") {
  for (const std::string name : {"rgg_sparse", "rgg_medium", "rgg_dense", "rgg_3d", "karate"}) {
    SECTION(name) {
      const auto g = read_edges(name);
      check_network(expected().at(name), acto::order_parameters(g));
    }
  }
}

TEST_CASE("NetworkX fixtures: the fallback paths without bit rows agree", "[graph]") {
  for (const std::string name : {"rgg_medium", "rgg_dense", "karate"}) {
    SECTION(name) {
      const auto g = read_edges(name);
      const auto bits = acto::detail::bits_if_dense(g);
      REQUIRE(bits);
      CHECK(acto::detail::triangle_counts(g, nullptr) == acto::detail::triangle_counts(g, bits.get()));
      std::vector<std::uint64_t> sums_a, sums_b;
      const auto a = acto::detail::brandes_csr(g, &sums_a), b = acto::detail::brandes_bits(g, *bits, &sums_b);
      for (std::size_t v = 0; v < a.size(); ++v) CHECK(a[v] == Approx(b[v]).epsilon(1e-12).margin(1e-12));
      // Their BFS's distance sums, against the word-parallel BFS of shortest_paths.hpp.
      CHECK(sums_a == sums_b);
      const auto components = acto::detail::summarize_components(g);
      CHECK(acto::detail::mean_shortest_path(g, components, sums_a) == acto::detail::mean_shortest_path(g, components));
      CHECK(acto::detail::SparseCnm(g).run() == acto::detail::DenseCnm(g).run());  // same merges
      const auto clique = acto::detail::maximum_clique(g, 0);  // local bit matrices per vertex
      CHECK(double(clique.size()) == expected().at(name).at("clique_number"));
      for (auto u : clique)
        for (auto w : clique)
          if (u < w) CHECK(std::binary_search(g.neighbors(u).begin(), g.neighbors(u).end(), w));
    }
  }
}

TEST_CASE("NetworkX fixtures: filament snapshots (proximity graph, polymer, gelation)", "[graph]") {
  for (const std::string name : {"snapshot_a", "snapshot_b"}) {
    SECTION(name) {
      const auto& e = expected().at(name);
      const auto snapshot = acto::io::read_vertices_csv("fixtures/" + name + "_vertices.csv");
      REQUIRE(double(snapshot.filaments()) == e.at("nodes"));
      const auto g = acto::proximity_graph(snapshot, 0.2);
      check_network(e, acto::order_parameters(g));
      const auto shape = acto::polymer_shape(snapshot);
      check_real(e, "rg", shape.rg);
      check_real(e, "asphericity", shape.asphericity);
      check_real(e, "shape", shape.shape);
      const auto links = acto::io::read_pairs_csv("fixtures/" + name + "_links.csv", "filament_a", "filament_b",
                                                  std::int64_t(snapshot.filaments()), "filaments", true);
      const auto gel = acto::gelation(acto::binding_graph(snapshot.filaments(), links));
      CHECK(double(gel.clusters) == e.at("clusters"));
      check_real(e, "gel_fraction", gel.gel_fraction);
      check_real(e, "mean_cluster", gel.mean_cluster);
      check_real(e, "largest_cluster", gel.largest_cluster);
      check_real(e, "cluster_std", gel.cluster_std);
    }
  }
}

}  // namespace graph_fixtures
