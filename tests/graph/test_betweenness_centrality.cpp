// Brandes on several threads (acto/graph/betweenness_centrality.hpp): each vertex's sum runs over
// the sources in increasing order whatever the thread count, so 2 and 3 threads give the
// one-thread values bit for bit, on both kernels, on connected and fragmented graphs. (The
// one-thread values are NetworkX's: test_fixtures.cpp.)
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "acto/core/random.hpp"
#include "acto/graph.hpp"
#include "acto/graph/detail/parallel.hpp"

namespace graph_betweenness_centrality {  // each file its own namespace: a folder's files compile as one unit

namespace {
// n points uniform in the unit cube, an edge below distance `radius`: a spatial graph like the
// proximity graph's, connected at large radii, many components and lone vertices at small ones.
acto::NetworkGraph geometric(std::size_t n, double radius, std::uint64_t seed) {
  acto::RandomStream random(seed, 0, 0, 0);
  std::vector<double> x(3 * n);
  for (auto& c : x) c = random.uniform();
  std::vector<std::pair<std::size_t, std::size_t>> edges;
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = i + 1; j < n; ++j) {
      double d2 = 0;
      for (int k = 0; k < 3; ++k) d2 += (x[3 * i + k] - x[3 * j + k]) * (x[3 * i + k] - x[3 * j + k]);
      if (d2 < radius * radius) edges.emplace_back(i, j);
    }
  return acto::NetworkGraph(n, edges);
}
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
}  // namespace

TEST_CASE("Brandes: 2 and 3 threads give the one-thread values bit for bit", "[graph]") {
  REQUIRE(acto::detail::parallel_loops_available());  // else the threads below would be one
  const acto::detail::AllowThreads allow(3);  // 3 threads even on a 2-core machine
  // connected and dense (bit rows), connected and sparse, fragmented, mostly lone vertices
  for (const double radius : {0.3, 0.15, 0.08, 0.03}) {
    const auto g = geometric(600, radius, 7);
    INFO("radius " << radius << ", " << g.edge_count() << " edges");
    const auto bits = acto::detail::BitMatrix(g);
    std::vector<std::uint64_t> sums1, sums_t, bit_sums1, bit_sums_t;
    const auto csr1 = acto::detail::brandes_csr(g, &sums1, 1);
    const auto bits1 = acto::detail::brandes_bits(g, bits, &bit_sums1, 1);
    CHECK(sums1 == bit_sums1);
    for (const std::size_t threads : {2, 3}) {
      INFO(threads << " threads");
      CHECK(same_bits(acto::detail::brandes_csr(g, &sums_t, threads), csr1));
      CHECK(sums_t == sums1);
      CHECK(same_bits(acto::detail::brandes_bits(g, bits, &bit_sums_t, threads), bits1));
      CHECK(bit_sums_t == sums1);
    }
  }
}

TEST_CASE("Brandes: the public call takes a thread count and gives the same values", "[graph]") {
  const acto::detail::AllowThreads allow(3);
  const auto g = geometric(300, 0.12, 3);
  std::vector<double> one(g.vertex_count()), three(g.vertex_count());
  acto::betweenness_centrality(g, one.data());
  acto::betweenness_centrality(g, three.data(), acto::BetweennessScale::normalized, 3);
  CHECK(same_bits(one, three));
}

TEST_CASE("Brandes: a path's betweenness on several threads, components of every size", "[graph]") {
  const acto::detail::AllowThreads allow(3);
  // P_5 (0-1-2-3-4), a lone vertex 5, an edge 6-7, P_3 (8-9-10): β(i) = i(n−1−i) on each path.
  const acto::NetworkGraph g(11, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {6, 7}, {8, 9}, {9, 10}});
  for (const std::size_t threads : {1, 2, 3}) {
    const auto b = acto::detail::betweenness(g, nullptr, acto::BetweennessScale::unnormalized, nullptr, threads);
    CHECK(b == std::vector<double>{0, 3, 4, 3, 0, 0, 0, 0, 0, 1, 0});
  }
}

}  // namespace graph_betweenness_centrality
