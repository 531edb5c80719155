#pragma once
// The step's schemes every hard case runs with: Cytosim's, the compensated noise, and that with
// the held solid motion (integrate/noise_scheme.hpp, integrate/solid_motion.hpp).
#include <string>

#include "acto/integrate/noise_scheme.hpp"
#include "acto/integrate/solid_motion.hpp"

namespace stability_support {

struct StepScheme {
  acto::NoiseScheme noise;
  acto::SolidMotion motion;
  std::string name() const { return std::string(acto::name_of(noise)) + " + " + std::string(acto::name_of(motion)); }
};

/// Scheme `index`, 0 to 2: GENERATE(0, 1, 2) runs a case with each.
inline StepScheme step_scheme(int index) {
  return {index == 0 ? acto::NoiseScheme::cytosim : acto::NoiseScheme::compensated,
          index == 2 ? acto::SolidMotion::held : acto::SolidMotion::best_fit};
}

}  // namespace stability_support
