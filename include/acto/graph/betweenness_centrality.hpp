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
#include <memory>
#include <vector>

#include "acto/core/parallel.hpp"
#include "acto/graph/components.hpp"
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

/// Brandes from one source on CSR rows, the plain algorithm (graphs too large for bit rows), with
/// its own scratch: one per thread.
class CsrBrandes {
 public:
  explicit CsrBrandes(std::size_t n) : sigma_(n, 0.0), dist_(n, -1), order_(n + 1) {}  // +1: the branch-free push writes one past the last
  /// Writes δ_s(v) into delta[v] (zero on entry) for every v that s reaches but s; returns
  /// Σ_t d(s, t) over them (the mean shortest path needs no second all-pairs search).
  std::uint64_t operator()(const NetworkGraph& g, std::uint32_t s, double* delta) {
    double* sigma = sigma_.data();
    std::int32_t* dist = dist_.data();
    std::uint32_t* order = order_.data();
    std::size_t head = 0, tail = 0;
    order[tail++] = s;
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
    std::uint64_t distances = 0;
    for (std::size_t i = 0; i < tail; ++i) distances += std::uint64_t(dist[order[i]]);
    for (std::size_t i = tail; i-- > 1;) {
      const auto w = order[i];
      const double coeff = (1.0 + delta[w]) / sigma[w];
      const auto dw = dist[w];
      for (auto v : g.neighbors(w)) delta[v] += dist[v] == dw - 1 ? sigma[v] * coeff : 0.0;
    }
    delta[s] = 0;  // the source's own sum is no betweenness
    for (std::size_t i = 0; i < tail; ++i) {
      dist[order[i]] = -1;
      sigma[order[i]] = 0;
    }
    return distances;
  }

 private:
  std::vector<double> sigma_;
  std::vector<std::int32_t> dist_;
  std::vector<std::uint32_t> order_;
};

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

/// Brandes from one source with BFS levels as bit sets: the next level is the OR of the
/// frontier's rows, and the path counts σ(v) = Σ σ(u) over u ∈ N(v) ∩ level — edges inside a
/// level, which dense spatial graphs have in plenty, are never touched. Scratch for one thread.
class BitsBrandes {
 public:
  BitsBrandes(std::size_t n, const BitMatrix& bits) : bits_(bits), sigma_(n + 64, 0.0), weight_(n + 64, 0.0), seen_(bits.words()) {
    order_.reserve(n);
  }
  /// As CsrBrandes's.
  std::uint64_t operator()(std::uint32_t s, double* delta_out) {
    const std::size_t W = bits_.words();
    double* sigma = sigma_.data();
    double* weight = weight_.data();
    order_.clear();
    level_start_.clear();
    levels_.assign(W, 0);  // level d occupies words [d*W, (d+1)*W)
    std::fill(seen_.begin(), seen_.end(), 0);
    levels_[s >> 6] |= std::uint64_t(1) << (s & 63);
    seen_[s >> 6] |= std::uint64_t(1) << (s & 63);
    sigma[s] = 1;
    order_.push_back(s);
    level_start_.push_back(0);
    for (std::size_t d = 0;; ++d) {
      const std::size_t begin = level_start_[d], end = order_.size();
      levels_.resize((d + 2) * W, 0);
      std::uint64_t* next = levels_.data() + (d + 1) * W;
      const std::uint64_t* cur = levels_.data() + d * W;
      for (std::size_t i = begin; i < end; ++i) {
        const std::uint64_t* r = bits_.row(order_[i]);
        for (std::size_t k = 0; k < W; ++k) next[k] |= r[k];
      }
      bool any = false;
      for (std::size_t k = 0; k < W; ++k) {
        next[k] &= ~seen_[k];
        seen_[k] |= next[k];
        any = any || next[k];
      }
      if (!any) break;
      double total = 0;
      for (std::size_t i = begin; i < end; ++i) total += sigma[order_[i]];
      level_start_.push_back(order_.size());
      const std::size_t count = end - begin;
      if (d <= 1) {
        // σ = 1 on level 1, so σ on level 2 is just how many level-1 neighbours: a popcount.
        for_each_bit(next, W, [&](std::size_t v) {
          order_.push_back(std::uint32_t(v));
          sigma[v] = double(and_count(cur, bits_.row(v), W));
        });
      } else {
        for_each_bit(next, W, [&](std::size_t v) {
          order_.push_back(std::uint32_t(v));
          sigma[v] = masked_sum(cur, bits_.row(v), W, count, total, sigma);
        });
      }
    }
    // Backwards: δ(u) = σ(u) Σ_{v ∈ N(u) ∩ next level} (1 + δ(v)) / σ(v).
    const std::size_t depth = level_start_.size();
    level_start_.push_back(order_.size());
    std::uint64_t distances = 0;
    for (std::size_t d = 1; d < depth; ++d) distances += d * (level_start_[d + 1] - level_start_[d]);
    for (std::size_t i = level_start_[depth - 1]; i < order_.size(); ++i) {
      const auto v = order_[i];
      weight[v] = 1.0 / sigma[v];  // δ = 0 on the last level
    }
    for (std::size_t d = depth - 1; d-- > 0;) {
      const std::uint64_t* nxt = levels_.data() + (d + 1) * W;
      const std::size_t count = level_start_[d + 2] - level_start_[d + 1];
      double total = 0;
      for (std::size_t i = level_start_[d + 1]; i < level_start_[d + 2]; ++i) total += weight[order_[i]];
      for (std::size_t i = level_start_[d]; i < level_start_[d + 1]; ++i) {
        const auto u = order_[i];
        const double delta = sigma[u] * masked_sum(nxt, bits_.row(u), W, count, total, weight);
        if (d > 0) {
          delta_out[u] = delta;
          weight[u] = (1.0 + delta) / sigma[u];
        }
      }
    }
    for (auto v : order_) sigma[v] = 0;
    return distances;
  }

 private:
  const BitMatrix& bits_;
  std::vector<double> sigma_, weight_;
  std::vector<std::uint64_t> levels_, seen_;
  std::vector<std::uint32_t> order_;  // vertices level after level
  std::vector<std::size_t> level_start_;
};

/// Σ_s δ_s(v) for every v, each vertex's terms added in increasing s, as one loop over the
/// sources adds them: the same bits on any number of threads. Windows of sources run in
/// parallel, each writing its own row; then the rows are added vertex by vertex, over the
/// window's components only (a source reaches nothing else), so lone vertices and small
/// components cost what they cost the loop. make_worker() gives one thread's kernel:
/// worker(s, row) writes δ_s into the zeroed row and returns Σ_t d(s, t), stored in distance_sums.
template <class MakeWorker>
std::vector<double> sum_over_sources(const NetworkGraph& g, std::size_t threads, MakeWorker&& make_worker,
                                     std::vector<std::uint64_t>* distance_sums) {
  const std::size_t n = g.vertex_count();
  std::vector<double> bc(n, 0.0);
  if (distance_sums) distance_sums->assign(n, 0);
  threads = usable_threads(threads);
  const ComponentOrder order(g);
  std::vector<std::uint32_t> sources;  // a lone vertex is on no path and has none
  for (auto v : order.members)
    if (order.size_of(v) > 1) sources.push_back(v);
  // 8 tasks a thread between barriers (balance, and little waiting when a thread is descheduled);
  // the rows are window × n doubles: at most 2^24 (128 MiB), or one row a thread on huge graphs.
  const std::size_t most_rows = (std::size_t(1) << 24) / std::max<std::size_t>(n, 1);
  const std::size_t window = threads == 1 ? 1 : std::max(threads, std::min(8 * threads, most_rows));
  std::vector<double> rows(std::min(window, std::max<std::size_t>(sources.size(), 1)) * n, 0.0);
  std::vector<std::unique_ptr<decltype(make_worker())>> workers(threads);  // made by the thread that first needs one
  constexpr std::size_t chunk = 4096;  // vertices per task when the rows are added
  for (std::size_t a = 0; a < sources.size(); a += window) {
    const std::size_t count = std::min(window, sources.size() - a);
    parallel_for(threads, count, [&](std::size_t k, std::size_t worker) {
      const std::uint32_t s = sources[a + k];
      if (!workers[worker]) workers[worker] = std::make_unique<decltype(make_worker())>(make_worker());
      const std::uint64_t distances = (*workers[worker])(s, rows.data() + k * n);
      if (distance_sums) (*distance_sums)[s] = distances;
    });
    const std::size_t lo = order.first[order.label(sources[a])], hi = order.first[order.label(sources[a + count - 1]) + 1];
    parallel_for(threads, (hi - lo + chunk - 1) / chunk, [&](std::size_t b, std::size_t) {
      for (std::size_t q = lo + b * chunk; q < std::min(hi, lo + (b + 1) * chunk); ++q) {
        const std::uint32_t v = order.members[q];
        double x = bc[v];
        for (std::size_t k = 0; k < count; ++k) {
          double& r = rows[k * n + v];
          x += r;
          r = 0;
        }
        bc[v] = x;
      }
    });
  }
  return bc;
}

/// Brandes on CSR rows (U. Brandes 2001), summed over ordered (s, t), on `threads` threads.
/// With `distance_sums`, also each source's Σ_t d(s, t).
inline std::vector<double> brandes_csr(const NetworkGraph& g, std::vector<std::uint64_t>* distance_sums = nullptr,
                                       std::size_t threads = 1) {
  return sum_over_sources(
      g, threads,
      [&] {
        return [&g, kernel = CsrBrandes(g.vertex_count())](std::uint32_t s, double* row) mutable { return kernel(g, s, row); };
      },
      distance_sums);
}

/// Brandes with bit-set levels (dense graphs): as brandes_csr.
inline std::vector<double> brandes_bits(const NetworkGraph& g, const BitMatrix& bits, std::vector<std::uint64_t>* distance_sums = nullptr,
                                        std::size_t threads = 1) {
  return sum_over_sources(
      g, threads,
      [&] {
        return [kernel = BitsBrandes(g.vertex_count(), bits)](std::uint32_t s, double* row) mutable {
          return with_fast_popcount([&] { return kernel(s, row); });
        };
      },
      distance_sums);
}

/// Brandes sums over ordered (s, t): halve for unordered pairs, then scale.
inline void scale_betweenness(std::vector<double>& bc, BetweennessScale scale) {
  const double n = double(bc.size());
  double f = 0.5;
  if (scale == BetweennessScale::normalized) f = n > 2 ? 1.0 / ((n - 1) * (n - 2)) : 1.0;
  for (auto& b : bc) b *= f;
}

inline std::vector<double> betweenness(const NetworkGraph& g, const BitMatrix* bits, BetweennessScale scale,
                                       std::vector<std::uint64_t>* distance_sums = nullptr, std::size_t threads = 1) {
  auto bc = bits ? brandes_bits(g, *bits, distance_sums, threads) : brandes_csr(g, distance_sums, threads);
  scale_betweenness(bc, scale);
  return bc;
}
}  // namespace detail

/// Writes the betweenness of every vertex into `centrality`, computed on `threads` threads (the
/// same values for any number).
template <class Graph, class PropertyMap>
void betweenness_centrality(const Graph& graph, PropertyMap centrality,
                            BetweennessScale scale = BetweennessScale::normalized, std::size_t threads = 1) {
  const auto& g = detail::to_network_graph(graph);
  auto bits = detail::bits_if_dense(g);
  detail::put_by_index(graph, centrality, detail::betweenness(g, bits.get(), scale, nullptr, threads));
}

}  // namespace acto
