#pragma once
// Neighbour sets as bit rows: n x n bits, 64 per word. On dense graphs (the paper's networks reach
// density 0.4) a row AND + popcount replaces a sorted-list merge, 64 vertices per instruction.
#include <bit>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <vector>

#include "acto/core/cpu_dispatch.hpp"
#include "acto/graph/network_graph.hpp"

namespace acto::detail {

/// Dense adjacency of an n-vertex graph, one row of ceil(n/64) words per vertex.
class BitMatrix {
 public:
  using word = std::uint64_t;
  /// Largest n for which algorithms pick bit rows: 16384^2 bits = 32 MiB.
  static constexpr std::size_t max_vertices = 16384;

  BitMatrix() = default;
  BitMatrix(std::size_t n, std::size_t words_per_row) : n_(n), w_(words_per_row), bits_(n * w_, 0) {}
  explicit BitMatrix(const NetworkGraph& g) : BitMatrix(g.vertex_count(), words_for(g.vertex_count())) {
    for (std::size_t v = 0; v < n_; ++v)
      for (auto u : g.neighbors(v)) set(v, u);
  }

  static std::size_t words_for(std::size_t n) { return (n + 63) / 64; }
  std::size_t size() const { return n_; }
  std::size_t words() const { return w_; }
  word* row(std::size_t v) { return bits_.data() + v * w_; }
  const word* row(std::size_t v) const { return bits_.data() + v * w_; }
  void set(std::size_t v, std::size_t u) { row(v)[u >> 6] |= word(1) << (u & 63); }
  bool test(std::size_t v, std::size_t u) const { return (row(v)[u >> 6] >> (u & 63)) & 1U; }

 private:
  std::size_t n_ = 0;
  std::size_t w_ = 0;
  std::vector<word> bits_;
};

/// Bit rows of g when they pay off, else null (callers fall back to CSR rows): n small enough
/// for n² bits, and a mean degree of at least half a row's words (a row operation costs W words,
/// a CSR pass over the same neighbours about the degree).
inline std::unique_ptr<BitMatrix> bits_if_dense(const NetworkGraph& g) {
  const std::size_t n = g.vertex_count();
  if (n > BitMatrix::max_vertices || 4 * g.edge_count() < n * BitMatrix::words_for(n)) return nullptr;
  return std::make_unique<BitMatrix>(g);
}

/// popcount(a & b) over `words` words.
inline std::size_t and_count(const std::uint64_t* a, const std::uint64_t* b, std::size_t words) {
  std::size_t c = 0;
  for (std::size_t i = 0; i < words; ++i) c += std::size_t(std::popcount(a[i] & b[i]));
  return c;
}

/// Calls f(index) for every set bit of the `words`-word set a & b, ascending.
template <class F>
void for_each_and_bit(const std::uint64_t* a, const std::uint64_t* b, std::size_t words, F&& f) {
  for (std::size_t i = 0; i < words; ++i) {
    std::uint64_t x = a[i] & b[i];
    while (x) {
      f((i << 6) | std::size_t(std::countr_zero(x)));
      x &= x - 1;
    }
  }
}

/// Calls f(index) for every set bit of the `words`-word set a, ascending.
template <class F>
void for_each_bit(const std::uint64_t* a, std::size_t words, F&& f) {
  for (std::size_t i = 0; i < words; ++i) {
    std::uint64_t x = a[i];
    while (x) {
      f((i << 6) | std::size_t(std::countr_zero(x)));
      x &= x - 1;
    }
  }
}

}  // namespace acto::detail
