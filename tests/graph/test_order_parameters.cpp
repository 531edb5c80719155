// OrderParameterSettings (acto/graph/order_parameters.hpp): every value the same, bit for bit, on
// 1, 2 and 3 threads; sampled betweenness keeps betweenness_mean and the mean shortest path exact
// and says so in the record (acto/graph/order_parameter_record.hpp); bad settings are named.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/random.hpp"
#include "acto/graph.hpp"
#include "acto/graph/order_parameter_record.hpp"

namespace graph_order_parameters {  // each file its own namespace: a folder's files compile as one unit

namespace {
// Random 0.5 µm filaments of 5 segments in a cube of side `side`: the proximity graph at the
// paper's density for side 2 and 1000 filaments, denser or sparser as the cube shrinks or grows.
acto::FilamentSnapshot<3> filaments(std::size_t count, double side, std::uint64_t seed) {
  acto::RandomStream random(seed, 0, 1, 0);
  acto::FilamentSnapshot<3> s;
  for (std::size_t f = 0; f < count; ++f) {
    const acto::Vec3 c(side * random.uniform(), side * random.uniform(), side * random.uniform());
    acto::Vec3 d(random.gaussian(), random.gaussian(), random.gaussian());
    d.normalize();
    std::vector<acto::Vec3> p;
    for (int k = 0; k <= 5; ++k) p.push_back(c + (0.1 * k - 0.25) * d);
    s.add_filament(p);
  }
  return s;
}
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }  // NaN equals NaN
void check_same(const acto::OrderParameters& a, const acto::OrderParameters& b) {
  const auto ra = acto::order_parameter_record(a), rb = acto::order_parameter_record(b);
  REQUIRE(ra.size() == rb.size());
  for (std::size_t i = 0; i < ra.size(); ++i) {
    INFO(ra[i].first);
    CHECK(ra[i].first == rb[i].first);
    CHECK(same(ra[i].second, rb[i].second));
  }
  CHECK(std::memcmp(&a.betweenness_mean_unnormalized, &b.betweenness_mean_unnormalized, sizeof(double)) == 0);
  CHECK(a.betweenness == b.betweenness);
  CHECK(a.clustering == b.clustering);
  CHECK(a.eigenvector == b.eigenvector);
  CHECK(a.community == b.community);
}
}  // namespace

TEST_CASE("order parameters: 2 and 3 threads give the one-thread values bit for bit, exact and sampled", "[graph]") {
  REQUIRE(acto::parallel_loops_available());
  const acto::AllowThreads allow(3);  // 3 threads even on a 2-core machine
  for (const double side : {1.2, 2.0, 4.0}) {  // dense (bit rows), the paper's t = 0, fragmented
    INFO("side " << side);
    const auto g = acto::proximity_graph(filaments(700, side, 3));
    for (auto method : {acto::BetweennessMethod::exact, acto::BetweennessMethod::sampled}) {
      acto::OrderParameterSettings s;
      s.betweenness = method;
      s.epsilon = 0.05;
      const auto one = acto::order_parameters(g, s);
      for (const std::size_t threads : {2, 3}) {
        s.threads = threads;
        check_same(one, acto::order_parameters(g, s));
      }
    }
    // The default is the exact set on one thread.
    check_same(acto::order_parameters(g), acto::order_parameters(g, acto::OrderParameterSettings{}));
  }
}

TEST_CASE("order parameters, sampled: the mean exact from the distance sums, the record names the estimate", "[graph]") {
  const auto g = acto::proximity_graph(filaments(800, 2.0, 9));
  const auto exact = acto::order_parameters(g);
  acto::OrderParameterSettings s;
  s.betweenness = acto::BetweennessMethod::sampled;
  s.epsilon = 0.02;
  s.delta = 0.05;
  s.threads = 2;
  const auto sampled = acto::order_parameters(g, s);
  // Σ_v β(v) = Σ over pairs of (d − 1): the same mean as Brandes', to rounding.
  CHECK(sampled.betweenness_mean == Approx(exact.betweenness_mean).epsilon(1e-12));
  CHECK(sampled.betweenness_mean_unnormalized == Approx(exact.betweenness_mean_unnormalized).epsilon(1e-12));
  CHECK(sampled.mean_shortest_path == exact.mean_shortest_path);  // integer sums: the same double
  CHECK(std::abs(sampled.betweenness_max - exact.betweenness_max) <= s.epsilon);
  CHECK(sampled.betweenness_max_unnormalized == Approx(sampled.betweenness_max * (800.0 - 1) * (800.0 - 2) / 2));
  CHECK(sampled.betweenness_method == acto::BetweennessMethod::sampled);
  CHECK(sampled.betweenness_samples > 0);
  CHECK(sampled.modularity == exact.modularity);  // the rest is untouched

  const auto names = [](const acto::OrderParameterRecord& r) {
    std::vector<std::string> v;
    for (const auto& e : r) v.push_back(e.first);
    return v;
  };
  auto want = names(acto::order_parameter_record(exact));
  CHECK(std::find(want.begin(), want.end(), "betweenness_epsilon") == want.end());
  want.insert(std::find(want.begin(), want.end(), "betweenness_max") + 1, {"betweenness_epsilon", "betweenness_delta"});
  const auto record = acto::order_parameter_record(sampled);
  CHECK(names(record) == want);
  const auto value = [&](const std::string& key) {
    return std::find_if(record.begin(), record.end(), [&](const auto& e) { return e.first == key; })->second;
  };
  CHECK(value("betweenness_epsilon") == 0.02);
  CHECK(value("betweenness_delta") == 0.05);
}

TEST_CASE("order parameters: mean shortest path by multi-source BFS on several threads, every component", "[graph]") {
  const acto::AllowThreads allow(3);
  // P_4 (0-1-2-3), a triangle 4-5-6, a lone vertex 7: distances Σ 20 on the path, 6 in the triangle.
  const acto::NetworkGraph g(8, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}, {2, 3}, {4, 5}, {5, 6}, {4, 6}});
  for (const std::size_t threads : {1, 2, 3}) {
    const auto t = acto::detail::distance_totals(g, 0, threads);
    CHECK(t.all == 26);
    CHECK(t.within == 20);
    CHECK(acto::mean_shortest_path(g, threads) == 20.0 / 12);
  }
  // Several batches of sources, against Brandes' distance sums.
  const auto big = acto::proximity_graph(filaments(900, 2.5, 4));
  std::vector<std::uint64_t> sums;
  acto::detail::brandes_csr(big, &sums);
  const auto c = acto::detail::summarize_components(big);
  std::uint64_t all = 0, within = 0;
  for (std::size_t v = 0; v < sums.size(); ++v) all += sums[v], within += c.label[v] == c.largest_label ? sums[v] : 0;
  for (const std::size_t threads : {1, 3}) {
    const auto t = acto::detail::distance_totals(big, c.largest_label, threads);
    CHECK(t.all == all);
    CHECK(t.within == within);
  }
}

TEST_CASE("order parameters: bad settings are named with their value and range", "[graph]") {
  const acto::NetworkGraph g(3, std::vector<std::pair<int, int>>{{0, 1}, {1, 2}});
  acto::OrderParameterSettings s;
  s.threads = 0;
  CHECK_THROWS_WITH(acto::order_parameters(g, s), "threads = 0 is out of range: expected [1, 1024]");
  s = {};
  s.epsilon = 1.5;
  CHECK_THROWS_WITH(acto::order_parameters(g, s), "epsilon = 1.5 is out of range: expected [0.0001, 0.5]");
  s = {};
  s.delta = 0;
  CHECK_THROWS_WITH(acto::order_parameters(g, s), "delta = 0 is out of range: expected [1e-06, 0.5]");
  s = {};
  s.epsilon = 0.5;  // the ends are accepted
  s.delta = 1e-6;
  s.betweenness = acto::BetweennessMethod::sampled;
  CHECK_NOTHROW(acto::order_parameters(g, s));
  s.delta = 0.6;
  CHECK_THROWS_WITH(s.validate("analysis."), "analysis.delta = 0.6 is out of range: expected [1e-06, 0.5]");
}

}  // namespace graph_order_parameters
