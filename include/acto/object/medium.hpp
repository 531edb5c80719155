#pragma once
// Medium: the physical constants every object of a scene shares.
#include "acto/core/error.hpp"
#include "acto/core/units.hpp"

namespace acto {

/// Physical constants shared by all objects of a scene.
struct Medium {
  double kT = units::kT_default;                ///< thermal energy (pN·µm)
  double viscosity = units::viscosity_paper;    ///< η (pN·s/µm²)
  void validate() const {
    require_positive("kT (pN·µm)", kT);
    require_positive("viscosity (pN·s/µm²)", viscosity);
  }
};

}  // namespace acto
