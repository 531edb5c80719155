// Sampled betweenness (acto/graph/betweenness_sampling.hpp) against exact Brandes: on a spatial
// graph of 10^4 vertices (the size docs/graphs.md states the error at), and on a small graph
// whose paths tell a uniform path draw from a biased one; fixed seeds, so the tests are
// deterministic. Riondato & Kornaropoulos's guarantee: every vertex within ε at once with
// probability >= 1 − δ. The estimates here are several times closer than ε; a failure means the
// estimator is wrong (biased, a wrong normalisation or path draw), not bad luck, which a correct
// one meets with probability < δ.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/graph.hpp"
#include "geometric_graph.hpp"

namespace graph_betweenness_sampling {  // each file its own namespace: a folder's files compile as one unit

namespace {
using graph_test::geometric;
std::vector<double> exact(const acto::NetworkGraph& g) {
  std::vector<double> b(g.vertex_count());
  acto::betweenness_centrality(g, b.data(), acto::BetweennessScale::normalized, 2);
  return b;
}
// The variance over ordered pairs s ≠ t of X = d(s, t) − 1 (0 when no path), from the BFS of
// every `stride`-th source: Σ_v of the estimate × (n−2)/n is the mean of r draws of X.
double inner_vertices_variance(const acto::NetworkGraph& g, std::size_t stride) {
  const std::size_t n = g.vertex_count();
  double sum = 0, sum2 = 0, pairs = 0;
  std::vector<int> dist(n);
  std::vector<std::uint32_t> queue;
  for (std::size_t s = 0; s < n; s += stride) {
    std::fill(dist.begin(), dist.end(), -1);
    queue.assign(1, std::uint32_t(s));
    dist[s] = 0;
    for (std::size_t head = 0; head < queue.size(); ++head)
      for (auto w : g.neighbors(queue[head]))
        if (dist[w] < 0) dist[w] = dist[queue[head]] + 1, queue.push_back(w);
    for (auto t : queue)
      if (t != s) sum += dist[t] - 1, sum2 += double(dist[t] - 1) * (dist[t] - 1);
    pairs += double(n - 1);
  }
  const double mean = sum / pairs;
  return sum2 / pairs - mean * mean;
}
}  // namespace

TEST_CASE("sampled betweenness at 10^4 vertices: every vertex within epsilon of Brandes, unbiased", "[graph]") {
#ifdef ACTO_SANITIZED
  const std::size_t n = 800;  // Brandes under the sanitizers; the guarantee holds at any size
  const double epsilon = 0.02;
#else
  const std::size_t n = 10000;
  const double epsilon = 0.01;  // OrderParameterSettings's default
#endif
  const double delta = 0.1;
  const auto g = geometric(n, std::cbrt(3.0 * 16 / (4 * std::numbers::pi * double(n))), 11);  // mean degree ~16 less the walls'
  const auto want = exact(g);
  const auto got = acto::sampled_betweenness(g, epsilon, delta, 5, 2);
  REQUIRE(got.samples == acto::detail::sample_size(epsilon * double(n - 2) / double(n), delta, got.vertex_diameter));
  double worst = 0;
  for (std::size_t v = 0; v < n; ++v) worst = std::max(worst, std::abs(got.centrality[v] - want[v]));
  INFO(g.edge_count() << " edges, VD <= " << got.vertex_diameter << ", " << got.samples << " pairs, largest error " << worst);
  CHECK(worst <= epsilon);
  CHECK(std::abs(*std::max_element(got.centrality.begin(), got.centrality.end()) - *std::max_element(want.begin(), want.end())) <= epsilon);
  // Unbiased: Σ_v estimate × (n−2)/n averages r draws of X, whose mean Σ_v exact × (n−2)/n is;
  // within 4 standard errors.
  double total = 0, exact_total = 0;
  for (std::size_t v = 0; v < n; ++v) total += got.centrality[v], exact_total += want[v];
  const double scale = double(n - 2) / double(n);
  CHECK(std::abs(total - exact_total) * scale <= 4 * std::sqrt(inner_vertices_variance(g, 10) / double(got.samples)));
}

TEST_CASE("sampled betweenness: the same values on any thread count, other values for another seed", "[graph]") {
  const std::size_t n = 2000;
  const auto g = geometric(n, std::cbrt(3.0 * 16 / (4 * std::numbers::pi * double(n))), 12);
  const double epsilon = 0.02, delta = 0.1;
  const auto one = acto::sampled_betweenness(g, epsilon, delta, 5, 1);
  REQUIRE(acto::parallel_loops_available());
  const acto::AllowThreads allow(3);  // 3 threads even on a 2-core machine
  for (const std::size_t threads : {2, 3}) CHECK(acto::sampled_betweenness(g, epsilon, delta, 5, threads).centrality == one.centrality);
  CHECK(acto::sampled_betweenness(g, epsilon, delta, 6, 1).centrality != one.centrality);  // the seed names the draws
}

TEST_CASE("sampled betweenness: a path drawn in proportion to the shortest paths through each vertex", "[graph]") {
  // 20 leaves on hub 0; from 0 to 9 one path runs through 1 and 3, five through 2 and one of 4..8.
  // A draw uniform over the predecessors instead of over the paths would credit 1 with
  // half the leaves' paths to 9, not a sixth: 0.017 more than its betweenness, 3.4 ε here.
  std::vector<std::pair<int, int>> edges{{0, 1}, {0, 2}, {1, 3}, {3, 9}};
  for (int v = 4; v <= 8; ++v) edges.insert(edges.end(), {{2, v}, {v, 9}});
  for (int leaf = 10; leaf < 30; ++leaf) edges.push_back({0, leaf});
  const acto::NetworkGraph g(30, edges);
  const double epsilon = 0.005;
  const auto want = exact(g);
  const auto got = acto::sampled_betweenness(g, epsilon, 0.1, 3, 2);
  INFO(got.samples << " pairs");
  for (std::size_t v = 0; v < 30; ++v) {
    INFO("vertex " << v << ": exact " << want[v]);
    CHECK(std::abs(got.centrality[v] - want[v]) <= epsilon);
  }
}

TEST_CASE("sampled betweenness: the sample size and the vertex-diameter bound", "[graph]") {
  // r = (1/2ε²)(⌊log₂(VD − 2)⌋ + 1 + ln(1/δ)): ε = 0.01, δ = 0.1, VD = 17 give 5000 (3 + 1 + ln 10).
  CHECK(acto::detail::sample_size(0.01, 0.1, 17) == std::uint64_t(std::ceil(5000 * (4 + std::log(10.0)))));
  CHECK(acto::detail::sample_size(0.01, 0.1, 2) == 0);  // no shortest path has an inner vertex
  // A path's ecc from its end is n − 1: the bound 2 ecc + 1 is cut to the n vertices it has.
  std::vector<std::pair<int, int>> path;
  for (int i = 0; i + 1 < 9; ++i) path.push_back({i, i + 1});
  const acto::NetworkGraph p9(9, path);
  CHECK(acto::detail::vertex_diameter_bound(p9, acto::detail::ComponentOrder(p9)) == 9);
  // A star seen from its centre (vertex 0): ecc 1, VD <= 3.
  const acto::NetworkGraph star(6, std::vector<std::pair<int, int>>{{0, 1}, {0, 2}, {0, 3}, {0, 4}, {0, 5}});
  CHECK(acto::detail::vertex_diameter_bound(star, acto::detail::ComponentOrder(star)) == 3);
}

TEST_CASE("sampled betweenness: exact zeros where no path has an inner vertex, and bad settings named", "[graph]") {
  std::vector<std::pair<int, int>> k6;
  for (int i = 0; i < 6; ++i)
    for (int j = i + 1; j < 6; ++j) k6.push_back({i, j});
  const auto complete = acto::sampled_betweenness(acto::NetworkGraph(6, k6), 0.1, 0.1);
  CHECK(complete.samples > 0);  // VD <= 3 from one BFS, though it is 2: every draw credits nobody
  CHECK(complete.centrality == std::vector<double>(6, 0.0));
  const auto pairs = acto::sampled_betweenness(acto::NetworkGraph(4, std::vector<std::pair<int, int>>{{0, 1}, {2, 3}}), 0.1, 0.1);
  CHECK(pairs.samples == 0);  // components of two: VD = 2, nothing to draw
  CHECK(pairs.centrality == std::vector<double>(4, 0.0));
  const acto::NetworkGraph g(3, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}});
  CHECK_THROWS_WITH(acto::sampled_betweenness(g, 0.0, 0.1), Catch::Contains("epsilon"));
  CHECK_THROWS_WITH(acto::sampled_betweenness(g, 0.1, 1.0), Catch::Contains("delta"));
}

}  // namespace graph_betweenness_sampling
