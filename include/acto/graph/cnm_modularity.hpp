#pragma once
// Communities by greedy modularity maximisation, the heap-based algorithm of Clauset, Newman &
// Moore, Phys. Rev. E 70, 066111 (2004) (paper §E.2 (i), its ref. 36). Start from singletons;
// repeatedly merge the pair of adjacent communities with the largest ΔQ while ΔQ >= 0.
//   ΔQ_ij = 2 (e_ij − a_i a_j) initially (1/(2m) − k_i k_j/(2m)² per side), and on merging i into j
//   ΔQ'_jk = ΔQ_ik + ΔQ_jk (k adjacent to both), ΔQ_ik − 2 a_j a_k (i only), ΔQ_jk − 2 a_i a_k
//   (j only), a_j' = a_i + a_j  (CNM Eqs. 10a–c).
// Each community keeps its ΔQ row (sorted sparse rows, or a dense matrix for n <= 2048) with the
// row maximum cached; an indexed max-heap holds the row maxima (the paper's heap H). Ties go to the pair with the lowest community ids, the lower one
// merged into the higher, with NetworkX's floating-point expressions, so that NetworkX's
// greedy_modularity_communities and this give the same partition.
#include <algorithm>
#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <memory>
#include <queue>
#include <vector>

#include "acto/graph/detail/bit_matrix.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto {

/// A partition of the vertices into communities and its modularity.
struct Communities {
  std::vector<std::uint32_t> membership;  ///< community of each vertex, 0..count-1 by lowest vertex
  std::size_t count = 0;                  ///< number of communities (isolated vertices are singletons)
  double modularity = 0;                  ///< Newman's Q of the partition; NaN without edges
};

namespace detail {

/// Q = Σ_c [ L_c/m − (d_c/2m)² ] (L_c: edges inside c, d_c: total degree of c).
inline double modularity_of(const NetworkGraph& g, const std::vector<std::uint32_t>& membership, std::size_t count) {
  const double m = double(g.edge_count());
  if (m == 0) return std::numeric_limits<double>::quiet_NaN();
  std::vector<double> inside(count, 0.0), total(count, 0.0);
  for (std::size_t v = 0; v < g.vertex_count(); ++v) {
    total[membership[v]] += double(g.degree_of(v));
    for (auto u : g.neighbors(v))
      if (membership[u] == membership[v]) inside[membership[v]] += 0.5;
  }
  double q = 0;
  for (std::size_t c = 0; c < count; ++c) q += inside[c] / m - (total[c] / (2 * m)) * (total[c] / (2 * m));
  return q;
}

/// Relabels arbitrary labels to 0..count-1 in order of their lowest vertex.
inline std::size_t compact_labels(std::vector<std::uint32_t>& label) {
  std::vector<std::uint32_t> map(label.size(), UINT32_MAX);
  std::uint32_t next = 0;
  for (auto& l : label) {
    if (map[l] == UINT32_MAX) map[l] = next++;
    l = map[l];
  }
  return next;
}

/// What both row representations share: ΔQ row maxima, the heap of row maxima, the a_i, and the
/// merge loop.
class CnmHeap {
 protected:
  struct Best {
    double dq = -std::numeric_limits<double>::infinity();
    std::uint32_t key = UINT32_MAX;
  };
  explicit CnmHeap(const NetworkGraph& g)
      : n_(g.vertex_count()), q0_(1.0 / double(g.edge_count())), a_(n_), best_(n_), slot_(n_, absent) {
    for (std::size_t v = 0; v < n_; ++v) a_[v] = double(g.degree_of(v)) * q0_ * 0.5;
  }
  static bool better(double dq, std::uint32_t key, const Best& b) { return dq > b.dq || (dq == b.dq && key < b.key); }
  // NetworkX's initial ΔQ and its a_x a_w + a_w a_x (= 2 a_x a_w exactly)
  double initial(std::uint32_t v, std::uint32_t u) const {
    const double p = a_[v] * a_[u];
    return q0_ * 1.0 - (p + p);
  }
  double cross(std::uint32_t x, std::uint32_t w) const {
    const double p = a_[x] * a_[w];
    return p + p;
  }
  void publish(std::uint32_t r, Best b) {
    best_[r] = b;
    if (b.key == UINT32_MAX) remove(r);
    else if (slot_[r] == absent) insert(r);
    else sift(slot_[r]);
  }
  // After row w's entry for v became dq and its entry for u went away: keep its maximum right.
  template <class Rescan>
  void after_update(std::uint32_t w, std::uint32_t u, std::uint32_t v, double dq, Rescan&& rescan) {
    const Best old = best_[w];
    if (dq > old.dq)  // beats every other entry, including any tie with the old maximum
      publish(w, Best{dq, v});
    else if (old.key == u || old.key == v)  // the maximum went away or went down: look again
      rescan(w);
    else if (better(dq, v, old))
      publish(w, Best{dq, v});
  }
  // Takes merges while ΔQ >= 0; merge(u, v) merges u into v. Returns each vertex's community.
  template <class Merge>
  std::vector<std::uint32_t> run_merges(Merge&& merge) {
    std::vector<std::uint32_t> parent(n_);
    for (std::size_t v = 0; v < n_; ++v) parent[v] = std::uint32_t(v);
    while (!heap_.empty()) {
      const std::uint32_t row = heap_[0];
      const Best top = best_[row];
      if (top.dq < 0) break;
      merge(row, top.key);
      a_[top.key] += a_[row];
      a_[row] = 0;
      parent[row] = top.key;
    }
    for (std::size_t v = 0; v < n_; ++v) {  // resolve chains (each vertex merged once)
      std::uint32_t r = std::uint32_t(v);
      while (parent[r] != r) r = parent[r];
      parent[v] = r;
    }
    return parent;
  }

  std::size_t n_;
  double q0_;
  std::vector<double> a_;
  std::vector<Best> best_;

 private:
  // The paper's heap H, indexed: one entry per row with a maximum, ordered as the merges are taken
  // (the largest ΔQ, then the lowest row), and each row's slot in it, so a row's new maximum moves
  // its entry instead of adding one (a lazy heap piles up stale entries, and sifting them is slow).
  static constexpr std::uint32_t absent = UINT32_MAX;
  bool above(std::uint32_t x, std::uint32_t y) const {
    return best_[x].dq > best_[y].dq || (best_[x].dq == best_[y].dq && x < y);
  }
  void place(std::size_t i, std::uint32_t r) {
    heap_[i] = r;
    slot_[r] = std::uint32_t(i);
  }
  void sift(std::size_t i) {
    const std::uint32_t r = heap_[i];
    for (; i > 0 && above(r, heap_[(i - 1) / 2]); i = (i - 1) / 2) place(i, heap_[(i - 1) / 2]);
    for (;;) {
      std::size_t c = 2 * i + 1;
      if (c >= heap_.size()) break;
      if (c + 1 < heap_.size() && above(heap_[c + 1], heap_[c])) ++c;
      if (!above(heap_[c], r)) break;
      place(i, heap_[c]);
      i = c;
    }
    place(i, r);
  }
  void insert(std::uint32_t r) {
    heap_.push_back(r);
    sift(heap_.size() - 1);
  }
  void remove(std::uint32_t r) {
    const std::uint32_t i = slot_[r];
    if (i == absent) return;
    slot_[r] = absent;
    const std::uint32_t last = heap_.back();
    heap_.pop_back();
    if (last == r) return;
    place(i, last);
    sift(i);
  }
  std::vector<std::uint32_t> heap_, slot_;
};

/// Rows as sorted (neighbour, ΔQ) vectors: memory O(|E|), for any size.
class SparseCnm : CnmHeap {
 public:
  explicit SparseCnm(const NetworkGraph& g) : CnmHeap(g), rows_(n_) {
    for (std::size_t v = 0; v < n_; ++v) {
      auto& row = rows_[v];
      row.reserve(g.degree_of(v));
      for (auto u : g.neighbors(v)) row.push_back({u, initial(std::uint32_t(v), u)});
      rescan(std::uint32_t(v));
    }
  }
  std::vector<std::uint32_t> run() {
    return run_merges([this](std::uint32_t u, std::uint32_t v) { merge(u, v); });
  }

 private:
  struct Entry {
    std::uint32_t key;
    double dq;
  };
  void rescan(std::uint32_t r) {
    Best b;
    for (const auto& e : rows_[r])
      if (better(e.dq, e.key, b)) b = {e.dq, e.key};
    publish(r, b);
  }
  // Branch-free lower bound (Khuong & Morin, ACM JEA 22, 1.3 (2017)): the searches of the
  // neighbours' rows are most of a large graph's time, and a branchy search mispredicts half its steps.
  static Entry* find(std::vector<Entry>& row, std::uint32_t key) {
    if (row.empty()) return nullptr;
    Entry* base = row.data();
    for (std::size_t n = row.size(); n > 1;) {
      const std::size_t half = n / 2;
      base = base[half].key < key ? base + half : base;
      n -= half;
    }
    base += base->key < key;
    return (base != row.data() + row.size() && base->key == key) ? base : nullptr;
  }
  // Merge community u into v (u disappears); a_ is updated by the caller afterwards.
  void merge(std::uint32_t u, std::uint32_t v) {
    auto& ru = rows_[u];
    auto& rv = rows_[v];
    merged_.clear();
    std::size_t i = 0, j = 0;
    while (i < ru.size() || j < rv.size()) {
      if (i < ru.size() && ru[i].key == v) {
        ++i;
        continue;
      }
      if (j < rv.size() && rv[j].key == u) {
        ++j;
        continue;
      }
      if (j == rv.size() || (i < ru.size() && ru[i].key < rv[j].key)) {
        merged_.push_back({ru[i].key, ru[i].dq - cross(v, ru[i].key)});
        ++i;
      } else if (i == ru.size() || rv[j].key < ru[i].key) {
        merged_.push_back({rv[j].key, rv[j].dq - cross(u, rv[j].key)});
        ++j;
      } else {
        merged_.push_back({rv[j].key, rv[j].dq + ru[i].dq});
        ++i;
        ++j;
      }
    }
    for (const auto& e : merged_) update_neighbour_row(e.key, u, v, e.dq);
    rv.assign(merged_.begin(), merged_.end());
    ru.clear();
    ru.shrink_to_fit();
    publish(u, Best{});
    rescan(v);
  }
  // In row w: drop the entry of u, set the entry of v to dq.
  void update_neighbour_row(std::uint32_t w, std::uint32_t u, std::uint32_t v, double dq) {
    auto& row = rows_[w];
    Entry* eu = find(row, u);
    Entry* ev = find(row, v);
    if (ev) {
      ev->dq = dq;
      if (eu) row.erase(row.begin() + (eu - row.data()));
    } else {
      // u's entry becomes v's: move it to v's sorted place
      eu->key = v;
      eu->dq = dq;
      auto it = row.begin() + (eu - row.data());
      if (u < v) {
        auto to = std::lower_bound(it + 1, row.end(), v, [](const Entry& e, std::uint32_t k) { return e.key < k; });
        std::rotate(it, it + 1, to);
      } else {
        auto to = std::lower_bound(row.begin(), it, v, [](const Entry& e, std::uint32_t k) { return e.key < k; });
        std::rotate(to, it, it + 1);
      }
    }
    after_update(w, u, v, dq, [this](std::uint32_t r) { rescan(r); });
  }

  std::vector<std::vector<Entry>> rows_;
  std::vector<Entry> merged_;
};

/// Rows as a dense n x n ΔQ matrix plus community adjacency as bit rows: O(1) updates, for
/// n <= dense_limit (the 1000-filament graphs: 8 MB), where sorted rows spend their time shifting.
class DenseCnm : CnmHeap {
 public:
  static constexpr std::size_t dense_limit = 2048;
  explicit DenseCnm(const NetworkGraph& g)
      : CnmHeap(g), adj_(g), dq_(new double[n_ * n_]) {  // uninitialised: read only where adj_ has a bit
    for (std::size_t v = 0; v < n_; ++v) {
      for (auto u : g.neighbors(v)) dq_[v * n_ + u] = initial(std::uint32_t(v), u);
      rescan(std::uint32_t(v));
    }
  }
  std::vector<std::uint32_t> run() {
    return run_merges([this](std::uint32_t u, std::uint32_t v) { merge(u, v); });
  }

 private:
  void rescan(std::uint32_t r) {
    Best b;
    const double* row = dq_.get() + std::size_t(r) * n_;
    for_each_bit(adj_.row(r), adj_.words(), [&](std::size_t k) {
      if (row[k] > b.dq) b = {row[k], std::uint32_t(k)};  // ascending keys: ties keep the lowest
    });
    publish(r, b);
  }
  void merge(std::uint32_t u, std::uint32_t v) {
    const std::size_t W = adj_.words();
    std::uint64_t* au = adj_.row(u);
    std::uint64_t* av = adj_.row(v);
    const double* du = dq_.get() + std::size_t(u) * n_;
    double* dv = dq_.get() + std::size_t(v) * n_;
    au[v >> 6] &= ~(std::uint64_t(1) << (v & 63));
    av[u >> 6] &= ~(std::uint64_t(1) << (u & 63));
    for (std::size_t k = 0; k < W; ++k) {
      std::uint64_t x = au[k] | av[k];
      while (x) {
        const std::uint32_t w = std::uint32_t((k << 6) | std::size_t(std::countr_zero(x)));
        x &= x - 1;
        const std::uint64_t bit = std::uint64_t(1) << (w & 63);
        const bool in_u = au[k] & bit, in_v = av[k] & bit;
        const double dq = in_u && in_v ? dv[w] + du[w] : in_v ? dv[w] - cross(u, w) : du[w] - cross(v, w);
        dv[w] = dq;
        dq_[std::size_t(w) * n_ + v] = dq;
        std::uint64_t* aw = adj_.row(w);
        aw[u >> 6] &= ~(std::uint64_t(1) << (u & 63));
        aw[v >> 6] |= std::uint64_t(1) << (v & 63);
        after_update(w, u, v, dq, [this](std::uint32_t r) { rescan(r); });
      }
      av[k] |= au[k];
      au[k] = 0;
    }
    publish(u, Best{});
    rescan(v);
  }

  BitMatrix adj_;
  std::unique_ptr<double[]> dq_;
};

inline Communities cnm_communities(const NetworkGraph& g) {
  Communities c;
  const std::size_t n = g.vertex_count();
  if (g.edge_count() == 0) {
    c.membership.resize(n);
    for (std::size_t v = 0; v < n; ++v) c.membership[v] = std::uint32_t(v);
    c.count = n;
    c.modularity = std::numeric_limits<double>::quiet_NaN();
    return c;
  }
  // dense rows up to n = 2048 (at most 32 MiB, touched only where edges are): faster even on the
  // sparse t = 0 graphs, where sorted rows spend their time in binary searches
  c.membership = n <= DenseCnm::dense_limit ? DenseCnm(g).run() : SparseCnm(g).run();
  c.count = compact_labels(c.membership);
  c.modularity = modularity_of(g, c.membership, c.count);
  return c;
}
}  // namespace detail

/// CNM greedy modularity communities of any undirected BGL graph (membership by vertex_index).
template <class Graph>
Communities cnm_communities(const Graph& graph) {
  return detail::cnm_communities(detail::to_network_graph(graph));
}

/// Newman's modularity Q of a partition given as a community label per vertex (by vertex_index).
template <class Graph>
double modularity(const Graph& graph, std::vector<std::uint32_t> membership) {
  const auto& g = detail::to_network_graph(graph);
  if (membership.size() != g.vertex_count())
    throw_parameter("membership.size()", membership.size(), "num_vertices = " + std::to_string(g.vertex_count()));
  const std::size_t count = detail::compact_labels(membership);
  return detail::modularity_of(g, membership, count);
}

}  // namespace acto
