#pragma once
// Units: micrometre (µm), second (s), piconewton (pN); energies in pN·µm.
namespace acto::units {

/// Thermal energy at ~30 °C, Cytosim's default (pN·µm).
inline constexpr double kT_default = 0.0042;
/// Viscosity used by the seed paper (pN·s/µm²).
inline constexpr double viscosity_paper = 0.5;
/// Nanometre in µm.
inline constexpr double nm = 1e-3;
inline constexpr double pi = 3.14159265358979323846;

}  // namespace acto::units
