#pragma once
// CoupleState: one couple, two hands joined by a Hookean link (docs/model.md), as plain data so
// a population is a vector of PODs (checkpointing). The kinetics live in effect/couples.hpp.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <utility>
#include <vector>

#include "acto/hand/hand.hpp"
#include "acto/model/link_spring.hpp"

namespace acto {

struct CoupleState {
  std::array<HandState, 2> hands{};  ///< hand A (0) and hand B (1)
  /// Position of a free couple when it diffuses (no fast diffusion); NaN until placed.
  std::array<double, 3> position{std::numeric_limits<double>::quiet_NaN(), std::numeric_limits<double>::quiet_NaN(),
                                 std::numeric_limits<double>::quiet_NaN()};

  int num_bound() const { return int(hands[0].bound()) + int(hands[1].bound()); }
  bool free() const { return num_bound() == 0; }
  bool doubly_bound() const { return num_bound() == 2; }
  /// Doubly bound to two different fibers: it links a filament pair.
  bool bridging() const { return doubly_bound() && hands[0].fiber != hands[1].fiber; }
  /// The link of a doubly bound couple.
  LinkSpring link(double stiffness, double rest_length) const {
    return {hands[0].at, hands[1].at, stiffness, rest_length};
  }
};

/// How many couples are in each state.
struct CoupleCounts {
  std::size_t free = 0;
  std::size_t singly_bound = 0;
  std::size_t doubly_bound = 0;  ///< includes the (rare, min_loop permitting) same-fiber links
  std::size_t bridging = 0;      ///< doubly bound to two different fibers
  std::size_t total() const { return free + singly_bound + doubly_bound; }
};

inline CoupleCounts count_couples(const std::vector<CoupleState>& couples) {
  CoupleCounts c;
  for (const auto& s : couples) {
    switch (s.num_bound()) {
      case 0: ++c.free; break;
      case 1: ++c.singly_bound; break;
      default: ++c.doubly_bound; break;
    }
    c.bridging += s.bridging() ? 1 : 0;
  }
  return c;
}

/// The filament pairs linked right now by some couple: (a, b) with a < b, sorted, unique.
inline std::vector<std::pair<std::uint32_t, std::uint32_t>> linked_pairs(const std::vector<CoupleState>& couples) {
  std::vector<std::pair<std::uint32_t, std::uint32_t>> pairs;
  for (const auto& s : couples)
    if (s.bridging()) pairs.emplace_back(std::min(s.hands[0].fiber, s.hands[1].fiber), std::max(s.hands[0].fiber, s.hands[1].fiber));
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
  return pairs;
}

}  // namespace acto
