#pragma once
// Betweenness centrality by Brandes' algorithm (U. Brandes, J. Math. Sociol. 25, 163 (2001)):
// one BFS per source counting shortest paths σ, then dependencies δ accumulated backwards.
// Paper SI Eq. 7 defines β(v) = Σ_{s,t≠v} g(s,t|v)/g(s,t) over unordered pairs (Fig. 2: B has 4).
// NetworkX's default normalisation for undirected graphs multiplies that by 2/((n-1)(n-2)).
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <vector>

#include "acto/graph/detail/bit_matrix.hpp"
#include "acto/graph/detail/vertex_map.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// How betweenness values are scaled.
enum class BetweennessScale {
  unnormalized,  ///< pairs {s,t} counted once (paper SI Eq. 7)
  normalized     ///< NetworkX's default: × 2/((n-1)(n-2)) (no scaling when n <= 2)
};

namespace detail {

/// Brandes on CSR rows: the plain algorithm, used on graphs too large for bit rows. With
/// `distance_sums`, also each source's Σ_t d(s, t) over the vertices it reaches (its BFS gives
/// them: the mean shortest path needs no second all-pairs search).
inline std::vector<double> brandes_csr(const NetworkGraph& g, std::vector<std::uint64_t>* distance_sums = nullptr) {
  const std::size_t n = g.vertex_count();
  std::vector<double> bc(n, 0.0), sigma(n), delta(n);
  std::vector<std::int32_t> dist(n);
  std::vector<std::uint32_t> order(n + 1);  // +1: the branch-free push writes one past the last
  if (distance_sums) distance_sums->assign(n, 0);
  for (std::size_t s = 0; s < n; ++s) {
    std::fill(dist.begin(), dist.end(), -1);
    std::fill(sigma.begin(), sigma.end(), 0.0);
    std::size_t head = 0, tail = 0;
    order[tail++] = std::uint32_t(s);
    dist[s] = 0;
    sigma[s] = 1;
    // Branch-free relaxations: on spatial graphs "is w new / on a shortest path" is a coin flip
    // the predictor loses, so both outcomes are computed and selected.
    while (head < tail) {
      const auto u = order[head++];
      const auto du = dist[u];
      const double su = sigma[u];
      for (auto w : g.neighbors(u)) {
        const bool fresh = dist[w] < 0;
        dist[w] = fresh ? du + 1 : dist[w];
        order[tail] = w;
        tail += fresh;
        sigma[w] += dist[w] == du + 1 ? su : 0.0;
      }
    }
    if (distance_sums)
      for (std::size_t i = 0; i < tail; ++i) (*distance_sums)[s] += std::uint64_t(dist[order[i]]);
    for (std::size_t i = 0; i < tail; ++i) delta[order[i]] = 0;
    for (std::size_t i = tail; i-- > 1;) {
      const auto w = order[i];
      const double coeff = (1.0 + delta[w]) / sigma[w];
      const auto dw = dist[w];
      for (auto v : g.neighbors(w)) delta[v] += dist[v] == dw - 1 ? sigma[v] * coeff : 0.0;
      bc[w] += delta[w];
    }
  }
  return bc;
}

/// Σ x[i] over the set bits i of (a & b), or, when that set is the larger part of a,
/// total − Σ x[i] over a & ~b: whichever touches fewer entries (exact for integer σ < 2^53).
inline double masked_sum(const std::uint64_t* a, const std::uint64_t* b, std::size_t words, std::size_t count_a,
                         double total_a, const double* x) {
  std::size_t inside = 0;
  for (std::size_t i = 0; i < words; ++i) inside += std::size_t(std::popcount(a[i] & b[i]));
  // Σ x over the set bits of mask(i), with two accumulators: the adds are independent chains.
  auto sum_bits = [&](auto mask) {
    double s0 = 0, s1 = 0;
    for (std::size_t i = 0; i < words; ++i) {
      std::uint64_t m = mask(i);
      const double* xi = x + (i << 6);
      while (m) {
        s0 += xi[std::countr_zero(m)];
        m &= m - 1;
        if (!m) break;
        s1 += xi[std::countr_zero(m)];
        m &= m - 1;
      }
    }
    return s0 + s1;
  };
  if (2 * inside <= count_a) return sum_bits([&](std::size_t i) { return a[i] & b[i]; });
  return total_a - sum_bits([&](std::size_t i) { return a[i] & ~b[i]; });
}

/// Brandes with BFS levels as bit sets: the next level is the OR of the frontier's rows, and the
/// path counts σ(v) = Σ σ(u) over u ∈ N(v) ∩ level — edges inside a level, which dense spatial
/// graphs have in plenty, are never touched. `distance_sums` as brandes_csr's, from the levels' sizes.
inline std::vector<double> brandes_bits(const NetworkGraph& g, const BitMatrix& bits,
                                        std::vector<std::uint64_t>* distance_sums = nullptr) {
  const std::size_t n = g.vertex_count();
  const std::size_t W = bits.words();
  std::vector<double> bc(n, 0.0), sigma(n + 64, 0.0), weight(n + 64, 0.0);
  std::vector<std::uint64_t> levels;  // level d occupies words [d*W, (d+1)*W)
  std::vector<std::uint64_t> seen(W);
  std::vector<std::uint32_t> order;  // vertices level after level
  std::vector<std::size_t> level_start;
  order.reserve(n);
  if (distance_sums) distance_sums->assign(n, 0);
  for (std::size_t s = 0; s < n; ++s) {
    order.clear();
    level_start.clear();
    levels.assign(W, 0);
    std::fill(seen.begin(), seen.end(), 0);
    levels[s >> 6] |= std::uint64_t(1) << (s & 63);
    seen[s >> 6] |= std::uint64_t(1) << (s & 63);
    sigma[s] = 1;
    order.push_back(std::uint32_t(s));
    level_start.push_back(0);
    for (std::size_t d = 0;; ++d) {
      const std::size_t begin = level_start[d], end = order.size();
      levels.resize((d + 2) * W, 0);
      std::uint64_t* next = levels.data() + (d + 1) * W;
      const std::uint64_t* cur = levels.data() + d * W;
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint64_t* r = bits.row(order[i]);
        for (std::size_t k = 0; k < W; ++k) next[k] |= r[k];
      }
      bool any = false;
      for (std::size_t k = 0; k < W; ++k) {
        next[k] &= ~seen[k];
        seen[k] |= next[k];
        any = any || next[k];
      }
      if (!any) break;
      double total = 0;
      for (std::size_t i = begin; i < end; ++i) total += sigma[order[i]];
      level_start.push_back(order.size());
      const std::size_t count = end - begin;
      if (d <= 1) {
        // σ = 1 on level 1, so σ on level 2 is just how many level-1 neighbours: a popcount.
        for_each_bit(next, W, [&](std::size_t v) {
          order.push_back(std::uint32_t(v));
          sigma[v] = double(and_count(cur, bits.row(v), W));
        });
      } else {
        for_each_bit(next, W, [&](std::size_t v) {
          order.push_back(std::uint32_t(v));
          sigma[v] = masked_sum(cur, bits.row(v), W, count, total, sigma.data());
        });
      }
    }
    // Backwards: δ(u) = σ(u) Σ_{v ∈ N(u) ∩ next level} (1 + δ(v)) / σ(v).
    const std::size_t depth = level_start.size();
    level_start.push_back(order.size());
    if (distance_sums)
      for (std::size_t d = 1; d < depth; ++d) (*distance_sums)[s] += d * (level_start[d + 1] - level_start[d]);
    for (std::size_t i = level_start[depth - 1]; i < order.size(); ++i) {
      const auto v = order[i];
      weight[v] = 1.0 / sigma[v];  // δ = 0 on the last level
    }
    for (std::size_t d = depth - 1; d-- > 0;) {
      const std::uint64_t* nxt = levels.data() + (d + 1) * W;
      const std::size_t count = level_start[d + 2] - level_start[d + 1];
      double total = 0;
      for (std::size_t i = level_start[d + 1]; i < level_start[d + 2]; ++i) total += weight[order[i]];
      for (std::size_t i = level_start[d]; i < level_start[d + 1]; ++i) {
        const auto u = order[i];
        const double delta = sigma[u] * masked_sum(nxt, bits.row(u), W, count, total, weight.data());
        if (d > 0) {
          bc[u] += delta;
          weight[u] = (1.0 + delta) / sigma[u];
        }
      }
    }
    for (auto v : order) sigma[v] = 0;
  }
  return bc;
}

/// Brandes sums over ordered (s, t): halve for unordered pairs, then scale.
inline void scale_betweenness(std::vector<double>& bc, BetweennessScale scale) {
  const double n = double(bc.size());
  double f = 0.5;
  if (scale == BetweennessScale::normalized) f = n > 2 ? 1.0 / ((n - 1) * (n - 2)) : 1.0;
  for (auto& b : bc) b *= f;
}

inline std::vector<double> betweenness(const NetworkGraph& g, const BitMatrix* bits, BetweennessScale scale,
                                       std::vector<std::uint64_t>* distance_sums = nullptr) {
  auto bc = bits ? with_fast_popcount([&] { return brandes_bits(g, *bits, distance_sums); }) : brandes_csr(g, distance_sums);
  scale_betweenness(bc, scale);
  return bc;
}
}  // namespace detail

/// Writes the betweenness of every vertex into `centrality`.
template <class Graph, class PropertyMap>
void betweenness_centrality(const Graph& graph, PropertyMap centrality,
                            BetweennessScale scale = BetweennessScale::normalized) {
  const auto& g = detail::to_network_graph(graph);
  auto bits = detail::bits_if_dense(g);
  detail::put_by_index(graph, centrality, detail::betweenness(g, bits.get(), scale));
}

}  // namespace acto
