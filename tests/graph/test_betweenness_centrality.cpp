// Brandes on several threads (acto/graph/betweenness_centrality.hpp): each vertex's sum runs over
// the sources in increasing order whatever the thread count, so 2 and 3 threads give the
// one-thread values bit for bit, on both kernels, on connected and fragmented graphs. (The
// one-thread values are NetworkX's: test_fixtures.cpp.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <utility>
#include <vector>

#include "acto/core/parallel.hpp"
#include "acto/graph.hpp"
#include "geometric_graph.hpp"

namespace graph_betweenness_centrality {  // each file its own namespace: a folder's files compile as one unit

namespace {
using graph_test::geometric;
bool same_bits(const std::vector<double>& a, const std::vector<double>& b) {
  return a.size() == b.size() && std::memcmp(a.data(), b.data(), a.size() * sizeof(double)) == 0;
}
// Brandes as one loop over the sources in increasing order, each source's δ added to every vertex
// as it is found: the single-threaded sum the threaded one must reproduce bit for bit.
std::vector<double> brandes_one_loop(const acto::NetworkGraph& g) {
  const std::size_t n = g.vertex_count();
  std::vector<double> bc(n, 0.0), sigma(n), delta(n);
  std::vector<int> dist(n);
  std::vector<std::uint32_t> order;
  for (std::size_t s = 0; s < n; ++s) {
    std::fill(dist.begin(), dist.end(), -1);
    std::fill(sigma.begin(), sigma.end(), 0.0);
    std::fill(delta.begin(), delta.end(), 0.0);
    order.assign(1, std::uint32_t(s));
    dist[s] = 0;
    sigma[s] = 1;
    for (std::size_t head = 0; head < order.size(); ++head) {
      const auto u = order[head];
      for (auto w : g.neighbors(u)) {
        if (dist[w] < 0) dist[w] = dist[u] + 1, order.push_back(w);
        if (dist[w] == dist[u] + 1) sigma[w] += sigma[u];
      }
    }
    for (std::size_t i = order.size(); i-- > 1;) {
      const auto w = order[i];
      const double coeff = (1.0 + delta[w]) / sigma[w];
      for (auto v : g.neighbors(w))
        if (dist[v] == dist[w] - 1) delta[v] += sigma[v] * coeff;
      bc[w] += delta[w];
    }
  }
  return bc;
}
}  // namespace

TEST_CASE("Brandes: the one-loop sum over the sources, bit for bit, on any thread count", "[graph]") {
  const acto::AllowThreads allow(3);
  for (const double radius : {0.15, 0.08, 0.03}) {  // connected, fragmented, mostly lone vertices
    const auto g = geometric(500, radius, 5);
    INFO("radius " << radius << ", " << g.edge_count() << " edges");
    const auto want = brandes_one_loop(g);
    for (const std::size_t threads : {1, 2, 3}) CHECK(same_bits(acto::detail::brandes_csr(g, nullptr, threads), want));
  }
}

TEST_CASE("Brandes: 2 and 3 threads give the one-thread values bit for bit", "[graph]") {
  REQUIRE(acto::parallel_loops_available());  // else the threads below would be one
  const acto::AllowThreads allow(3);  // 3 threads even on a 2-core machine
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
  const acto::AllowThreads allow(3);
  const auto g = geometric(300, 0.12, 3);
  std::vector<double> one(g.vertex_count()), three(g.vertex_count());
  acto::betweenness_centrality(g, one.data());
  acto::betweenness_centrality(g, three.data(), acto::BetweennessScale::normalized, 3);
  CHECK(same_bits(one, three));
}

TEST_CASE("Brandes: a path's betweenness on several threads, components of every size", "[graph]") {
  const acto::AllowThreads allow(3);
  // P_5 (0-1-2-3-4), a lone vertex 5, an edge 6-7, P_3 (8-9-10): β(i) = i(n−1−i) on each path.
  const acto::NetworkGraph g(11, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {3, 4}, {6, 7}, {8, 9}, {9, 10}});
  for (const std::size_t threads : {1, 2, 3}) {
    const auto b = acto::detail::betweenness(g, nullptr, acto::BetweennessScale::unnormalized, nullptr, threads);
    CHECK(b == std::vector<double>{0, 3, 4, 3, 0, 0, 0, 0, 0, 1, 0});
  }
}

}  // namespace graph_betweenness_centrality
