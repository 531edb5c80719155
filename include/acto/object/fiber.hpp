#pragma once
// Fiber<Dim>: an inextensible, bendable polar filament, a chain of points at equal spacing;
// minus end = first point, plus end = last (docs/model.md).
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/units.hpp"
#include "acto/core/vector.hpp"
#include "acto/object/interpolation.hpp"

namespace acto {

/// What a user sets for a fiber.
struct FiberParameters {
  double length = 0.5;        ///< contour length (µm)
  double segmentation = 0.1;  ///< desired segment length (µm); the actual one is length / n
  double rigidity = 0.075;    ///< bending rigidity κ (pN·µm²); persistence length κ/kT
  double radius = 0.0125;     ///< hydrodynamic radius (µm), for the drag only

  void validate() const {
    require_positive("fiber length (µm)", length);
    require_positive("fiber segmentation (µm)", segmentation);
    require_non_negative("fiber rigidity (pN·µm²)", rigidity);
    require_positive("fiber radius (µm)", radius);
  }
  /// Number of segments: n = max(1, round(L / segmentation)), the count whose segment length is
  /// closest to the segmentation (docs/model.md).
  int segments() const {
    const double n = std::round(length / segmentation);
    if (!(n < 1e6)) throw_parameter("fiber length / segmentation", length / segmentation, "< 1e6 segments");
    return std::max(1, static_cast<int>(n));
  }
};

/// Total drag of a fiber (pN·s/µm): orientation-averaged cylinder of Tirado & García de la Torre
/// (J. Chem. Phys. 71, 2581, 1979) as Cytosim uses it, ξ = π η 3L / (ln(L/2r) + 0.32). That
/// expression has its minimum 6πη·(L/2) at L/2r = e^0.68 and grows again (unphysically) below;
/// there a sphere of radius max(r, L/2) takes over, continuously. Shared equally by its points.
inline double fiber_drag(double length, double radius, double viscosity) {
  const double aspect = length / (2 * radius);
  if (aspect < std::exp(0.68)) return 6 * units::pi * viscosity * std::max(radius, length / 2);
  return units::pi * viscosity * 3 * length / (std::log(aspect) + 0.32);
}

namespace detail {
/// What the scene stores for one fiber; the points live in the scene's flat storage.
struct FiberRecord {
  FiberParameters parameters;
  std::size_t first_point = 0;  ///< index of the minus end in the flat storage
  int segments = 1;
  double segment_length = 0;  ///< µm, exact after each step
  double bending_stiffness = 0;  ///< κ/ℓ³ (pN/µm), the discrete bending modulus
  double drag = 0;            ///< total ξ (pN·s/µm)
  // Per-step projection cache: unit segment directions and the LDLᵀ of the tridiagonal JJᵀ.
  std::vector<double> direction;    // Dim × segments
  std::vector<double> tri_inverse;  // reciprocal pivots (multiplying is cheaper than dividing)
  std::vector<double> tri_lower;    // multipliers
  std::vector<double> multipliers;  // scratch: segment tensions
};
}  // namespace detail

/// A view of one fiber of a scene: its parameters and its points inside the flat storage.
template <int Dim>
class Fiber {
 public:
  Fiber(const detail::FiberRecord& record, const double* coordinates)
      : record_(&record), x_(coordinates) {}

  int num_points() const { return record_->segments + 1; }
  int num_segments() const { return record_->segments; }
  double length() const { return record_->parameters.length; }
  double segment_length() const { return record_->segment_length; }
  double rigidity() const { return record_->parameters.rigidity; }
  double radius() const { return record_->parameters.radius; }
  /// κ/ℓ³ (pN/µm): E = (κ/2ℓ³) Σ |xᵢ₊₁ − 2xᵢ + xᵢ₋₁|² (Nedelec & Foethke 2007, Eq. 9).
  double bending_stiffness() const { return record_->bending_stiffness; }
  /// Total drag ξ (pN·s/µm); each point has mobility num_points() / ξ.
  double drag() const { return record_->drag; }
  /// Index of the minus end in the scene's flat point storage.
  std::size_t first_point() const { return record_->first_point; }

  ConstPointMap<Dim> point(int i) const {
    return ConstPointMap<Dim>(x_ + Dim * (record_->first_point + static_cast<std::size_t>(i)));
  }
  Vec<Dim> minus_end() const { return point(0); }
  Vec<Dim> plus_end() const { return point(num_segments()); }

  /// Where abscissa s (µm from the minus end, in [0, L]) lies between two points.
  Interpolation interpolate(double abscissa) const {
    if (!(abscissa >= 0 && abscissa <= length()))
      throw_parameter("fiber abscissa (µm)", abscissa, "[0, " + detail::to_text(length()) + "]");
    const double u = abscissa / record_->segment_length;
    const int segment = std::min(static_cast<int>(u), num_segments() - 1);
    return {record_->first_point + static_cast<std::size_t>(segment), u - segment};
  }
  /// Position at abscissa s (interpolated between points).
  Vec<Dim> position(double abscissa) const {
    const Interpolation at = interpolate(abscissa);
    return (1 - at.weight) * point(static_cast<int>(at.point - first_point())) +
           at.weight * point(static_cast<int>(at.point - first_point()) + 1);
  }
  /// Unit direction (towards the plus end) of the segment holding abscissa s.
  Vec<Dim> direction(double abscissa) const {
    const int segment = static_cast<int>(interpolate(abscissa).point - first_point());
    return (point(segment + 1) - point(segment)).normalized();
  }
  /// End-to-end vector, minus to plus.
  Vec<Dim> end_to_end() const { return plus_end() - minus_end(); }

 private:
  const detail::FiberRecord* record_;
  const double* x_;
};

}  // namespace acto
