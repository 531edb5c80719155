#pragma once
// A random geometric graph for the betweenness tests: n points uniform in the unit cube, an edge
// below distance `radius`; a spatial graph like the proximity graph's, connected at large radii,
// in many components and lone vertices at small ones.
#include <cstddef>
#include <cstdint>
#include <utility>
#include <vector>

#include "acto/core/random.hpp"
#include "acto/graph/network_graph.hpp"

namespace graph_test {

inline acto::NetworkGraph geometric(std::size_t n, double radius, std::uint64_t seed) {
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

}  // namespace graph_test
