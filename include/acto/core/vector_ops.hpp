#pragma once
// Reductions over long vectors on the threads of the enclosing with_threads (core/parallel.hpp),
// equal for any thread count: a sum is taken over chunks fixed by the vector's length and added
// in chunk order, so a vector of at most reduction_chunk entries gives exactly Eigen's one pass.
#include <algorithm>
#include <cstddef>

#include <Eigen/Core>

#include "acto/core/parallel.hpp"

namespace acto {

/// aᵀb (a and b of one length).
inline double parallel_dot(const Eigen::VectorXd& a, const Eigen::VectorXd& b) {
  return ordered_sum(std::size_t(a.size()), [&](std::size_t begin, std::size_t end) {
    const auto n = Eigen::Index(end - begin), first = Eigen::Index(begin);
    return a.segment(first, n).dot(b.segment(first, n));
  });
}

/// ‖a‖∞, the largest |aᵢ| (0 for an empty vector); a maximum, so exact in any order.
inline double parallel_max_abs(const Eigen::VectorXd& a) {
  const std::size_t n = std::size_t(a.size());
  if (n <= reduction_chunk) return n ? a.lpNorm<Eigen::Infinity>() : 0.0;
  const std::size_t chunks = (n + reduction_chunk - 1) / reduction_chunk;
  Eigen::VectorXd maxima(static_cast<Eigen::Index>(chunks));
  parallel_chunks(chunks, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c) {
      const std::size_t first = c * reduction_chunk, last = std::min(n, first + reduction_chunk);
      maxima[Eigen::Index(c)] = a.segment(Eigen::Index(first), Eigen::Index(last - first)).lpNorm<Eigen::Infinity>();
    }
  });
  return maxima.template maxCoeff<Eigen::PropagateNaN>();
}

}  // namespace acto
