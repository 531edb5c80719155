#pragma once
// Exact maximum clique (the paper's clique number, §E.2) by bitset branch and bound: Tomita's
// colouring bound (Tomita & Seki 2003, "MCQ") computed bit-parallel as in San Segundo, Rodríguez-
// Losada & Jiménez, Comput. Oper. Res. 38, 571 (2011) ("BBMC"), vertices in degeneracy order.
// BGL's bron_kerbosch_all_cliques enumerates every maximal clique instead (hopeless on the dense
// 1000-filament graphs) and reports 0 for an edgeless graph, whose clique number is 1.
#include <algorithm>
#include <bit>
#include <cstddef>
#include <cstdint>
#include <deque>
#include <vector>

#include "acto/graph/detail/bit_matrix.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

namespace detail {

/// Matula–Beck peeling: vertices by non-decreasing removal degree (bucket queue, O(n + m)).
/// Also returns each vertex's core number and a clique lower bound: when the remaining graph has
/// min degree = size − 1 it is a clique.
struct Degeneracy {
  std::vector<std::uint32_t> order;  // removal order
  std::vector<std::uint32_t> core;
  std::size_t clique_bound = 0;
};
inline Degeneracy degeneracy(const NetworkGraph& g) {
  const std::size_t n = g.vertex_count();
  Degeneracy d;
  d.core.assign(n, 0);
  std::vector<std::uint32_t> deg(n), pos(n), vert(n);
  std::size_t max_deg = 0;
  for (std::size_t v = 0; v < n; ++v) {
    deg[v] = std::uint32_t(g.degree_of(v));
    max_deg = std::max<std::size_t>(max_deg, deg[v]);
  }
  std::vector<std::uint32_t> bin(max_deg + 2, 0);
  for (std::size_t v = 0; v < n; ++v) ++bin[deg[v] + 1];
  for (std::size_t k = 1; k < bin.size(); ++k) bin[k] += bin[k - 1];
  std::vector<std::uint32_t> start(bin.begin(), bin.end());
  for (std::size_t v = 0; v < n; ++v) {
    pos[v] = start[deg[v]]++;
    vert[pos[v]] = std::uint32_t(v);
  }
  // bin[k] = first position of degree-k vertices in `vert`.
  std::uint32_t k_core = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const auto v = vert[i];
    k_core = std::max(k_core, deg[v]);
    d.core[v] = k_core;
    if (d.clique_bound == 0 && deg[v] + 1 == n - i) d.clique_bound = n - i;
    for (auto u : g.neighbors(v)) {
      if (pos[u] <= i) continue;
      // move u from its degree bucket to the one below: swap with that bucket's first vertex
      const auto du = deg[u];
      const std::uint32_t first = std::max<std::uint32_t>(bin[du], std::uint32_t(i + 1));
      const auto w = vert[first];
      if (w != u) {
        std::swap(vert[first], vert[pos[u]]);
        pos[w] = pos[u];
        pos[u] = first;
      }
      bin[du] = first + 1;
      --deg[u];
    }
  }
  d.order = std::move(vert);
  return d;
}

/// BBMC on a bit matrix whose vertex numbering is the branching order (best candidates first).
class MaxCliqueSearch {
 public:
  explicit MaxCliqueSearch(const BitMatrix& adj) : adj_(adj), W_(adj.words()) {}

  /// Largest clique containing `prefix` (already a clique, size `prefix_size`) within `candidates`;
  /// improves `best` (a size) and returns whether it did.
  bool run(const std::vector<std::uint64_t>& candidates, std::size_t prefix_size, std::size_t& best) {
    best_ = best;
    improved_ = false;
    current_.clear();
    level(0).P = candidates;
    search(prefix_size);
    best = best_;
    return improved_;
  }
  /// Vertices (bit indices) of the last improving clique, without the prefix.
  const std::vector<std::uint32_t>& clique() const { return clique_; }

 private:
  struct Level {
    std::vector<std::uint64_t> P;  // candidates: common neighbours of the current clique
    std::vector<std::uint32_t> vertex, colour;
    std::vector<std::uint64_t> uncoloured, q;
    std::size_t size = 0;          // clique size at this level
    std::size_t next = 0;          // branching candidates left: vertex[0, next)
  };
  // A deque keeps references to existing levels valid while deeper ones are added.
  Level& level(std::size_t depth) {
    while (levels_.size() <= depth) levels_.emplace_back();
    return levels_[depth];
  }
  void enter(Level& L, std::size_t size) {
    colour_sort(L.P, size, L);
    L.size = size;
    L.next = L.vertex.size();
  }
  // Branch and bound from level 0, depth-first over explicit levels rather than by recursion, so
  // that with_fast_popcount's copy holds the whole search (a recursive call would leave the
  // POPCNT-compiled code). Candidates in descending colour; a level is done when its next
  // candidate's colour cannot beat best_.
  void search(std::size_t prefix_size) {
    std::size_t depth = 0;
    enter(level(0), prefix_size);
    for (;;) {
      Level& L = levels_[depth];
      bool descend = false;
      while (L.next > 0) {
        const std::size_t i = --L.next;
        if (L.size + L.colour[i] <= best_) {
          L.next = 0;
          break;
        }
        const auto v = L.vertex[i];
        const std::uint64_t* row = adj_.row(v);
        Level& child = level(depth + 1);
        child.P.resize(W_);
        bool any = false;
        for (std::size_t k = 0; k < W_; ++k) any |= (child.P[k] = L.P[k] & row[k]) != 0;
        current_.push_back(v);
        if (any) {
          enter(child, L.size + 1);
          descend = true;
          break;
        }
        if (L.size + 1 > best_) {
          best_ = L.size + 1;
          clique_ = current_;
          improved_ = true;
        }
        current_.pop_back();
        L.P[v >> 6] &= ~(std::uint64_t(1) << (v & 63));
      }
      if (descend) {
        ++depth;
        continue;
      }
      if (depth == 0) return;
      Level& parent = levels_[--depth];
      const auto v = parent.vertex[parent.next];  // the candidate whose subtree is done
      current_.pop_back();
      parent.P[v >> 6] &= ~(std::uint64_t(1) << (v & 63));
    }
  }
  // Greedy sequential colouring, one colour class per sweep of the candidate bits; only vertices
  // whose colour could still beat `best_` are kept as branching candidates (ascending colour).
  void colour_sort(const std::vector<std::uint64_t>& P, std::size_t size, Level& L) {
    L.vertex.clear();
    L.colour.clear();
    L.uncoloured = P;
    L.q.resize(W_);
    const std::size_t kmin = best_ >= size ? best_ - size + 1 : 1;
    std::uint32_t k = 0;
    std::size_t left = 0;
    for (auto w : P) left += std::size_t(std::popcount(w));
    while (left > 0) {
      ++k;
      L.q = L.uncoloured;
      for (std::size_t word = 0; word < W_; ++word) {
        while (L.q[word]) {
          const std::size_t v = (word << 6) | std::size_t(std::countr_zero(L.q[word]));
          const std::uint64_t* row = adj_.row(v);
          L.q[word] &= L.q[word] - 1;
          for (std::size_t j = word; j < W_; ++j) L.q[j] &= ~row[j];
          L.uncoloured[word] &= ~(std::uint64_t(1) << (v & 63));
          --left;
          if (k >= kmin) {
            L.vertex.push_back(std::uint32_t(v));
            L.colour.push_back(k);
          }
        }
      }
    }
  }

  const BitMatrix& adj_;
  std::size_t W_;
  std::size_t best_ = 0;
  bool improved_ = false;
  std::vector<std::uint32_t> current_, clique_;
  std::deque<Level> levels_;
};

/// Greedy cliques from each of the first `starts` vertices: repeatedly add the candidate with the
/// most neighbours among the remaining candidates. Returns the largest found.
inline std::vector<std::uint32_t> greedy_clique(const BitMatrix& adj, std::size_t starts) {
  const std::size_t W = adj.words();
  std::vector<std::uint32_t> best, clique;
  std::vector<std::uint64_t> cand(W);
  for (std::size_t s = 0; s < starts; ++s) {
    clique.assign(1, std::uint32_t(s));
    std::copy(adj.row(s), adj.row(s) + W, cand.begin());
    for (;;) {
      std::size_t pick = SIZE_MAX, most = 0;
      for_each_bit(cand.data(), W, [&](std::size_t u) {
        const std::size_t c = and_count(cand.data(), adj.row(u), W);
        if (pick == SIZE_MAX || c > most) pick = u, most = c;
      });
      if (pick == SIZE_MAX) break;
      clique.push_back(std::uint32_t(pick));
      const std::uint64_t* row = adj.row(pick);
      for (std::size_t k = 0; k < W; ++k) cand[k] &= row[k];
    }
    if (clique.size() > best.size()) best = clique;
  }
  return best;
}

// The dense path (n within the global bit rows): renumbered densest core first, each vertex's
// clique among its later neighbours in the degeneracy order searched on the global bit matrix.
inline void maximum_clique_dense(const NetworkGraph& g, const Degeneracy& d, std::vector<std::uint32_t>& best_clique) {
  const std::size_t n = g.vertex_count();
  std::size_t best = best_clique.size();
  // Renumber so that index i is the i-th vertex from the end of the peeling (densest core first);
  // the clique through i among lower indices (i's later neighbours in the degeneracy order, at
  // most core(i) of them) is searched with the candidates as a bit mask of the global rows.
  std::vector<std::uint32_t> old_of(d.order.rbegin(), d.order.rend()), new_of(n);
  for (std::size_t i = 0; i < n; ++i) new_of[old_of[i]] = std::uint32_t(i);
  BitMatrix adj(n, BitMatrix::words_for(n));
  for (std::size_t v = 0; v < n; ++v)
    for (auto u : g.neighbors(v)) adj.set(new_of[v], new_of[u]);
  // A good clique first makes the core and colour bounds prune most searches at once.
  best_clique = greedy_clique(adj, std::min<std::size_t>(n, 8));
  for (auto& v : best_clique) v = old_of[v];
  best = best_clique.size();
  MaxCliqueSearch search(adj);
  std::vector<std::uint64_t> P(adj.words());
  for (std::size_t i = 1; i < n; ++i) {
    if (d.core[old_of[i]] + 1 <= best) continue;
    const std::uint64_t* row = adj.row(i);
    std::size_t count = 0;
    for (std::size_t k = 0; k < P.size(); ++k) {
      const std::size_t lo = k << 6;
      P[k] = lo + 64 <= i ? row[k] : (lo < i ? row[k] & ((std::uint64_t(1) << (i - lo)) - 1) : 0);
      count += std::size_t(std::popcount(P[k]));
    }
    if (count + 1 <= best) continue;
    if (search.run(P, 1, best)) {
      best_clique = {old_of[i]};
      for (auto v : search.clique()) best_clique.push_back(old_of[v]);
    }
  }
}

// Removes from P (and its local degrees ldeg) every candidate with fewer than best - 1 neighbours
// in P, repeatedly; `local` maps a vertex to its index in P (UINT32_MAX elsewhere), cleared on return.
inline void peel_candidates(const NetworkGraph& g, std::size_t best, std::vector<std::uint32_t>& P, std::vector<std::uint32_t>& ldeg,
                            std::vector<std::uint32_t>& local) {
  std::vector<std::uint32_t> stack;
  std::vector<char> gone(P.size(), 0);
  for (std::size_t k = 0; k < P.size(); ++k)
    if (ldeg[k] + 1 < best) stack.push_back(std::uint32_t(k)), gone[k] = 1;
  while (!stack.empty()) {
    const auto k = stack.back();
    stack.pop_back();
    for (auto u : g.neighbors(P[k])) {
      const auto j = local[u];
      if (j == UINT32_MAX || gone[j]) continue;
      if (--ldeg[j] + 1 < best) stack.push_back(j), gone[j] = 1;
    }
  }
  for (auto u : P) local[u] = UINT32_MAX;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < P.size(); ++k)
    if (!gone[k]) P[kept] = P[k], ldeg[kept++] = ldeg[k];
  P.resize(kept);
  ldeg.resize(kept);
}

// The sparse path (large graphs): each vertex's clique among its later neighbours in the
// degeneracy order, in a small local bit matrix (size <= core number).
inline void maximum_clique_sparse(const NetworkGraph& g, const Degeneracy& d, std::vector<std::uint32_t>& best_clique) {
  const std::size_t n = g.vertex_count();
  std::size_t best = best_clique.size();
  std::vector<std::uint32_t> pos(n), local(n, UINT32_MAX);
  for (std::size_t i = 0; i < n; ++i) pos[d.order[i]] = std::uint32_t(i);
  for (std::size_t i = n; i-- > 0;) {
    const auto v = d.order[i];
    if (d.core[v] + 1 <= best) continue;
    std::vector<std::uint32_t> P;
    for (auto u : g.neighbors(v))
      if (pos[u] > i) P.push_back(u);
    if (P.size() + 1 <= best) continue;
    for (std::size_t k = 0; k < P.size(); ++k) local[P[k]] = std::uint32_t(k);
    std::vector<std::uint32_t> ldeg(P.size(), 0);
    for (std::size_t k = 0; k < P.size(); ++k)
      for (auto u : g.neighbors(P[k]))
        if (local[u] != UINT32_MAX) ++ldeg[k];
    // A member of a clique larger than `best` through v has >= best - 1 neighbours in P.
    peel_candidates(g, best, P, ldeg, local);
    if (P.size() + 1 <= best) continue;
    {
      std::vector<std::uint32_t> idx(P.size());
      for (std::size_t k = 0; k < P.size(); ++k) idx[k] = std::uint32_t(k);
      // The candidates in reverse degeneracy order.
      std::sort(idx.begin(), idx.end(), [&](auto a, auto b) { return pos[P[a]] > pos[P[b]]; });
      std::vector<std::uint32_t> Q(P.size());
      for (std::size_t k = 0; k < P.size(); ++k) Q[k] = P[idx[k]];
      P.swap(Q);
    }
    for (std::size_t k = 0; k < P.size(); ++k) local[P[k]] = std::uint32_t(k);
    BitMatrix adj(P.size(), BitMatrix::words_for(P.size()));
    for (std::size_t k = 0; k < P.size(); ++k)
      for (auto u : g.neighbors(P[k]))
        if (local[u] != UINT32_MAX) adj.set(k, local[u]);
    std::vector<std::uint64_t> all(adj.words(), ~std::uint64_t(0));
    if (P.size() % 64) all.back() = (std::uint64_t(1) << (P.size() % 64)) - 1;
    MaxCliqueSearch search(adj);
    if (search.run(all, 1, best)) {
      best_clique = {v};
      for (auto k : search.clique()) best_clique.push_back(P[k]);
    }
    for (auto u : P) local[u] = UINT32_MAX;
  }
}

inline std::vector<std::uint32_t> maximum_clique_kernel(const NetworkGraph& g, std::size_t bit_limit) {
  const std::size_t n = g.vertex_count();
  if (n == 0) return {};
  if (g.edge_count() == 0) return {0};
  const Degeneracy d = degeneracy(g);
  std::vector<std::uint32_t> best_clique = {0};
  if (n <= bit_limit) maximum_clique_dense(g, d, best_clique);
  else maximum_clique_sparse(g, d, best_clique);
  std::sort(best_clique.begin(), best_clique.end());
  return best_clique;
}

/// A maximum clique of g (vertex ids, ascending).
/// `bit_limit`: largest n searched with global bit rows (tests lower it to exercise the other path).
inline std::vector<std::uint32_t> maximum_clique(const NetworkGraph& g, std::size_t bit_limit = BitMatrix::max_vertices) {
  return with_fast_popcount([&] { return maximum_clique_kernel(g, bit_limit); });
}
}  // namespace detail

/// Vertices (by vertex_index) of one maximum clique; empty for the empty graph.
template <class Graph>
std::vector<std::uint32_t> maximum_clique(const Graph& graph) {
  return detail::maximum_clique(detail::to_network_graph(graph));
}

/// Size of a maximum clique: 0 for the empty graph, 1 for an edgeless one.
template <class Graph>
std::size_t clique_number(const Graph& graph) {
  return detail::maximum_clique(detail::to_network_graph(graph)).size();
}

}  // namespace acto
