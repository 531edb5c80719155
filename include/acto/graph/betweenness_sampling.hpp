#pragma once
// Betweenness estimated from sampled shortest paths (M. Riondato & E. M. Kornaropoulos, "Fast
// approximation of betweenness centrality through sampling", Data Min. Knowl. Discov. 30, 438
// (2016)): r ordered pairs (s, t) drawn uniformly, one shortest s–t path drawn uniformly among
// them, each inner vertex credited 1/r. With r = (c/ε²)(⌊log₂(VD − 2)⌋ + 1 + ln(1/δ)), c = 1/2
// and VD a bound on the vertex diameter, all the estimates are within ε of the betweenness at
// once with probability at least 1 − δ (their Theorem 2; docs/graphs.md, "Cost and scaling").
// Each path comes from a balanced bidirectional BFS (as in KADABRA, Borassi & Natale, ESA 2016):
// two balls of half the radius instead of one.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/random.hpp"
#include "acto/graph/betweenness_centrality.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// The sampled estimate and what it rests on.
struct SampledBetweenness {
  std::vector<double> centrality;   ///< per vertex, normalised as NetworkX's (× 2/((n−1)(n−2)))
  std::uint64_t samples = 0;        ///< r, the pairs drawn
  std::size_t vertex_diameter = 0;  ///< the bound VD used (vertices on a longest shortest path)
};

namespace detail {

/// VD ≤ 2 ecc(v) + 1 for any v of a component (a shortest path runs through at most ecc(v)
/// levels on either side of v), and ≤ its size: the largest over components, one BFS each.
inline std::size_t vertex_diameter_bound(const NetworkGraph& g, const ComponentOrder& order) {
  std::vector<std::int32_t> dist(g.vertex_count(), -1);
  std::vector<std::uint32_t> queue;
  std::size_t bound = 0;
  for (std::size_t c = 0; c + 1 < order.first.size(); ++c) {
    const std::size_t size = order.first[c + 1] - order.first[c];
    if (size <= bound) continue;
    queue.assign(1, order.members[order.first[c]]);
    dist[queue[0]] = 0;
    std::int32_t ecc = 0;
    for (std::size_t head = 0; head < queue.size(); ++head) {
      const auto u = queue[head];
      ecc = dist[u];
      for (auto w : g.neighbors(u))
        if (dist[w] < 0) dist[w] = dist[u] + 1, queue.push_back(w);
    }
    bound = std::max(bound, std::min(size, 2 * std::size_t(ecc) + 1));
  }
  return bound;
}

/// Riondato & Kornaropoulos's r for an error ε on their normalisation (1/(n(n−1)) over ordered
/// pairs) and failure probability δ; 0 when no shortest path has an inner vertex (VD < 3).
inline std::uint64_t sample_size(double epsilon, double delta, std::size_t vertex_diameter) {
  if (vertex_diameter < 3) return 0;
  constexpr double c = 0.5;  // their universal constant, as they use it
  const double floor_log = std::floor(std::log2(double(vertex_diameter - 2)));
  return std::uint64_t(std::ceil(c / (epsilon * epsilon) * (floor_log + 1 + std::log(1 / delta))));
}

/// Draws one shortest s–t path uniformly and credits its inner vertices; one thread's scratch.
class PathSampler {
 public:
  explicit PathSampler(std::size_t n) : dist_{std::vector<std::int32_t>(n, -1), std::vector<std::int32_t>(n, -1)},
                                        sigma_{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)} {}

  template <class Credit>
  void operator()(const NetworkGraph& g, std::uint32_t s, std::uint32_t t, RandomStream& random, Credit&& credit) {
    const std::uint32_t ends[2] = {s, t};
    for (int side = 0; side < 2; ++side) {
      frontier_[side].assign(1, ends[side]);
      visited_[side].assign(1, ends[side]);
      dist_[side][ends[side]] = 0;
      sigma_[side][ends[side]] = 1;
    }
    meet_.clear();
    // Grow the side whose next level costs less (the degrees of its frontier), a whole level at a
    // time, until a new vertex is one the other side has reached: every shortest path crosses
    // exactly one such vertex, and both sides' σ are final there.
    while (meet_.empty()) {
      const int side = frontier_cost(g, 0) <= frontier_cost(g, 1) ? 0 : 1;
      if (!expand(g, side)) break;  // s and t apart: the caller checks components, never here
      for (auto w : frontier_[side])
        if (dist_[1 - side][w] >= 0) meet_.push_back(w);
    }
    if (!meet_.empty()) {
      double total = 0;
      for (auto w : meet_) total += sigma_[0][w] * sigma_[1][w];
      const double pick = random.uniform() * total;
      std::uint32_t mid = meet_.back();
      double running = 0;
      for (auto w : meet_)
        if ((running += sigma_[0][w] * sigma_[1][w]) > pick) {
          mid = w;
          break;
        }
      if (mid != s && mid != t) credit(mid);
      walk_back(g, 0, mid, s, random, credit);
      walk_back(g, 1, mid, t, random, credit);
    }
    for (int side = 0; side < 2; ++side)
      for (auto v : visited_[side]) dist_[side][v] = -1, sigma_[side][v] = 0;
  }

 private:
  std::size_t frontier_cost(const NetworkGraph& g, int side) const {
    std::size_t cost = 0;
    for (auto u : frontier_[side]) cost += g.degree_of(u);
    return cost;
  }
  bool expand(const NetworkGraph& g, int side) {
    auto& dist = dist_[side];
    auto& sigma = sigma_[side];
    next_.clear();
    for (auto u : frontier_[side]) {
      const std::int32_t d = dist[u] + 1;
      for (auto w : g.neighbors(u)) {
        if (dist[w] < 0) {
          dist[w] = d;
          next_.push_back(w);
        }
        if (dist[w] == d) sigma[w] += sigma[u];
      }
    }
    visited_[side].insert(visited_[side].end(), next_.begin(), next_.end());
    frontier_[side].swap(next_);
    return !frontier_[side].empty();
  }
  // From v to the side's end: a predecessor u drawn with probability σ(u)/σ(v), level by level.
  template <class Credit>
  void walk_back(const NetworkGraph& g, int side, std::uint32_t v, std::uint32_t end, RandomStream& random, Credit&& credit) {
    const auto& dist = dist_[side];
    const auto& sigma = sigma_[side];
    while (v != end) {
      const double pick = random.uniform() * sigma[v];
      std::uint32_t chosen = end;
      double running = 0;
      for (auto u : g.neighbors(v)) {
        if (dist[u] != dist[v] - 1) continue;
        chosen = u;  // the last predecessor if rounding leaves `running` short of `pick`
        if ((running += sigma[u]) > pick) break;
      }
      if (chosen != end) credit(chosen);
      v = chosen;
    }
  }

  std::vector<std::int32_t> dist_[2];
  std::vector<double> sigma_[2];
  std::vector<std::uint32_t> frontier_[2], visited_[2], next_, meet_;
};

/// The estimate on `threads` threads: sample i draws from its own counter-based stream (seed, i),
/// and credits are counted in integers, so the result does not depend on the thread count.
inline SampledBetweenness sampled_betweenness(const NetworkGraph& graph, double epsilon, double delta, std::uint64_t seed,
                                              std::size_t threads) {
  const std::size_t n = graph.vertex_count();
  SampledBetweenness r;
  r.centrality.assign(n, 0.0);
  if (n < 3) return r;
  // Pairs drawn by the caller's numbers, searched in BFS numbering (near numbers: fewer cache misses).
  const Renumbering renumbered = breadth_first_renumbering(graph);
  const NetworkGraph& g = renumbered.graph;
  const ComponentOrder order(g);
  r.vertex_diameter = vertex_diameter_bound(g, order);
  // NetworkX's normalisation is theirs × n/(n − 2): ε on it asks for ε (n − 2)/n on theirs.
  r.samples = sample_size(epsilon * double(n - 2) / double(n), delta, r.vertex_diameter);
  if (r.samples == 0) return r;
  threads = usable_threads(threads);
  constexpr std::uint64_t block = 256;  // samples a task
  const std::uint64_t tasks = (r.samples + block - 1) / block;
  struct Worker {
    explicit Worker(std::size_t n) : sampler(n), count(n, 0) {}
    PathSampler sampler;
    std::vector<std::uint64_t> count;  // credits: integers, summed in any order to the same total
  };
  std::vector<std::unique_ptr<Worker>> workers(threads);  // made by the thread that first needs one
  constexpr std::uint32_t channel = 0xB7C;  // this estimator's streams, apart from any other use of the seed
  parallel_for(threads, std::size_t(tasks), [&](std::size_t task, std::size_t worker) {
    if (!workers[worker]) workers[worker] = std::make_unique<Worker>(n);
    auto& count = workers[worker]->count;
    for (std::uint64_t i = task * block; i < std::min(r.samples, (task + 1) * block); ++i) {
      RandomStream random(seed, i, channel, 0);
      const std::uint32_t s = random.below(std::uint32_t(n));
      std::uint32_t t = random.below(std::uint32_t(n - 1));
      t += t >= s;
      const std::uint32_t a = renumbered.new_of[s], b = renumbered.new_of[t];
      if (order.label(a) != order.label(b)) continue;  // no path: the pair counts, credits nothing
      workers[worker]->sampler(g, a, b, random, [&](std::uint32_t v) { ++count[v]; });
    }
  });
  const double scale = double(n) / double(n - 2) / double(r.samples);
  for (std::size_t v = 0; v < n; ++v) {
    std::uint64_t total = 0;
    for (const auto& w : workers)
      if (w) total += w->count[v];
    r.centrality[renumbered.old_of[v]] = double(total) * scale;
  }
  return r;
}
}  // namespace detail

/// Sampled betweenness of any undirected BGL graph (entries by vertex_index), normalised as
/// NetworkX's: every entry within `epsilon` of the exact value with probability >= 1 − `delta`.
/// The same values for a given seed on any number of threads.
template <class Graph>
SampledBetweenness sampled_betweenness(const Graph& graph, double epsilon, double delta, std::uint64_t seed = 1,
                                       std::size_t threads = 1) {
  if (!(epsilon > 0 && epsilon < 1)) throw_parameter("epsilon", epsilon, "(0, 1)");
  if (!(delta > 0 && delta < 1)) throw_parameter("delta", delta, "(0, 1)");
  return detail::sampled_betweenness(detail::to_network_graph(graph), epsilon, delta, seed, threads);
}

}  // namespace acto
