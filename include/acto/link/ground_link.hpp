#pragma once
// GroundLink: a Hookean spring of rest length 0 from a fixed point of space g (the ground: a
// grafted single's anchor, a clamp's target) to an interpolated point b of the scene
// (docs/model.md). E = ½ k |x_b − g|²; the force on b is f = −k (x_b − g), spread on b's two
// flanking points by its weights c = (1 − w, w); ∂f_m/∂x_n = −k c_m c_n I. Only b moves, so the
// stiffness stays inside b's body: it joins no two bodies, and the preconditioners take it whole.
#include <array>
#include <cmath>
#include <cstddef>

#include <Eigen/Core>

#include "acto/core/random.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/thermal_force.hpp"
#include "acto/object/interpolation.hpp"

namespace acto {

struct GroundLink {
  Interpolation at{};                   ///< the moving end b
  std::array<double, 3> ground{0, 0, 0};  ///< the fixed end g (µm; the first Dim used)
  double stiffness = 0;                 ///< k (pN/µm)

  /// d = x_b − g (µm).
  template <int Dim>
  Vec<Dim> extension(const Coordinates& x) const {
    Vec<Dim> d;
    at.position<Dim>(x.data(), d.data());
    for (int k = 0; k < Dim; ++k) d[k] -= ground[static_cast<std::size_t>(k)];
    return d;
  }
  /// The force on the moving end, −k d (pN).
  template <int Dim>
  Vec<Dim> force(const Coordinates& x) const {
    return -stiffness * extension<Dim>(x);
  }
  template <int Dim>
  double energy(const Coordinates& x) const {
    return 0.5 * stiffness * extension<Dim>(x).squaredNorm();
  }
  /// f += the force on b's flanking points.
  template <int Dim>
  void add_force(const Coordinates& x, Coordinates& f) const {
    spread<Dim>(force<Dim>(x).data(), f.data());
  }
  /// out += (∂f/∂x) v = −k c (cᵀ v).
  template <int Dim>
  void add_stiffness(const Coordinates& v, Coordinates& out) const {
    double u[Dim];
    at.position<Dim>(v.data(), u);
    for (int k = 0; k < Dim; ++k) u[k] *= -stiffness;
    spread<Dim>(u, out.data());
  }
  /// g += its random force of covariance kT(−K) = kT k c cᵀ ⊗ I, the compensated noise's
  /// (model/thermal_force.hpp): c_m √(kT k) η on b's flanking points, η from `random` (Dim draws).
  template <int Dim>
  void add_thermal_force(double kT, RandomStream& random, Coordinates& g) const {
    const Vec<Dim> u = std::sqrt(kT * stiffness) * gaussian_vector<Dim>(random);
    spread<Dim>(u.data(), g.data());
  }
  /// The same terms into b's body block: K(m, n) += −k c_m c_n I.
  template <int Dim>
  void add_preconditioner(BlockStiffness<Dim>& blocks) const {
    const double c[2] = {1 - at.weight, at.weight};
    blocks.add_isotropic_outer(blocks.body_of(at.point), at.point, c, 2, -stiffness);
  }

 private:
  // o += c_m g on b's flanking points (a zero weight leaves the second point, which may not exist).
  template <int Dim>
  void spread(const double* g, double* o) const {
    double* p = o + Dim * at.point;
    const double c0 = 1 - at.weight;
    for (int k = 0; k < Dim; ++k) p[k] += c0 * g[k];
    if (at.weight == 0) return;
    for (int k = 0; k < Dim; ++k) p[Dim + k] += at.weight * g[k];
  }
};

}  // namespace acto
