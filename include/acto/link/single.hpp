#pragma once
// SingleState: a grafted single (docs/model.md; Cytosim's `single grafted`): one hand on a
// Hookean link of rest length 0 to an anchor point of a solid. The link is the same LinkSpring as a
// couple's, between the anchor (an Interpolation of weight 0) and the hand's interpolated
// position. Plain data, so a population is a vector of PODs (checkpointing). The kinetics live
// in effect/multilinkers.hpp.
#include <cstddef>
#include <cstdint>

#include "acto/hand/hand.hpp"
#include "acto/model/link_spring.hpp"
#include "acto/object/interpolation.hpp"

namespace acto {

struct SingleState {
  std::size_t anchor = 0;  ///< flat index of the solid point the single is grafted on
  HandState hand{};        ///< its hand: free, or bound to (fiber, abscissa)

  bool bound() const { return hand.bound(); }
  /// The link of a bound single: from the anchor (end a) to the hand (end b).
  LinkSpring link(double stiffness) const { return {Interpolation{anchor, 0.0}, hand.at, stiffness, 0.0}; }
};

/// The seed paper's multilinker hand (`binder_multivalence`, its Table S.I; docs/model.md):
/// kon 5 /s, range 6 nm, koff 0.1 /s.
inline Hand<Binder> paper_multilinker_hand() {
  return {.binding_rate = 5, .binding_range = 0.006, .unbinding = {.rate = 0.1}};
}

}  // namespace acto
