#pragma once
// Unbinding laws of a bound hand: the rate koff(f) at which it detaches under a link force of
// magnitude f (docs/model.md). A user's own law is a struct with
// `double rate_at(double force) const` and `void validate(std::string_view who) const`.
#include <cmath>
#include <concepts>
#include <limits>
#include <string>
#include <string_view>

#include "acto/core/error.hpp"

namespace acto {

/// koff independent of the load.
struct ConstantUnbinding {
  double rate = 0.1;  ///< koff (1/s); 0 = never detaches

  double rate_at(double /*force*/) const { return rate; }
  void validate(std::string_view who) const { require_non_negative(std::string(who) + " unbinding rate (1/s)", rate); }
};

/// Bell's law koff·exp(|f|/f0) (G. I. Bell, Science 200, 618, 1978): load shortens the bond's
/// life. f0 = ∞ gives the constant rate (Cytosim's `unbinding = koff, inf`).
struct BellUnbinding {
  double rate = 0.1;                                     ///< koff at zero load (1/s)
  double force = std::numeric_limits<double>::infinity();  ///< characteristic force f0 (pN)

  double rate_at(double load) const { return std::isinf(force) ? rate : rate * std::exp(std::abs(load) / force); }
  void validate(std::string_view who) const {
    require_non_negative(std::string(who) + " unbinding rate (1/s)", rate);
    if (!(force > 0)) throw_parameter(std::string(who) + " unbinding force f0 (pN)", force, "> 0 (inf for no load dependence)");
  }
};

/// What a couple or single needs from an unbinding law.
template <class U>
concept UnbindingLaw = requires(const U& u, double f, std::string_view who) {
  { u.rate_at(f) } -> std::convertible_to<double>;
  u.validate(who);
};

}  // namespace acto
