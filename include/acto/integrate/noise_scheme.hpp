#pragma once
// NoiseScheme: the covariance of the step's random displacement (IntegratorParameters::noise;
// docs/numerics.md, "Compensated noise").
//   cytosim      2kTτ M: Cytosim's, the default. With θ = 1 it damps the equilibrium variance
//                of a linear mode of rate λ to 2/(2 + λτ).
//   compensated  2kTτ M + (2θ − 1) kT τ² M(−K)M: for linear forces the step's stationary
//                covariance is then kT(−K)⁻¹ at any τ. The extra term is drawn as τ√(2θ − 1) M g,
//                g a random force of covariance kT(−K), summed over the effects' stiffness terms
//                (the add_thermal_force hook, model/effect.hpp).
#include <string>
#include <string_view>

#include "acto/core/error.hpp"

namespace acto {

enum class NoiseScheme { cytosim, compensated };

/// "cytosim" or "compensated".
inline std::string_view name_of(NoiseScheme s) { return s == NoiseScheme::compensated ? "compensated" : "cytosim"; }

/// The scheme named `text` ("cytosim" or "compensated"); acto::error naming `what` otherwise.
inline NoiseScheme parse_noise_scheme(std::string_view text, std::string_view what = "noise scheme") {
  if (text == "cytosim") return NoiseScheme::cytosim;
  if (text == "compensated") return NoiseScheme::compensated;
  throw_parameter(what, std::string(text), "cytosim or compensated");
}

}  // namespace acto
