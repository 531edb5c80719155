#pragma once
// Bending: elastic energy of every fiber, E = (κ / 2ℓ³) Σᵢ |xᵢ₊₁ − 2xᵢ + xᵢ₋₁|², free ends
// (docs/model.md; Nedelec & Foethke 2007, Eq. 9). Linear in x, so its Jacobian is exact and constant:
// K = −(κ/ℓ³) D₂ᵀD₂ on each axis.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "acto/core/parallel.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/step_context.hpp"
#include "acto/model/thermal_force.hpp"
#include "acto/object/objects.hpp"

namespace acto {

struct Bending {
  static constexpr std::string_view name = "Bending";
  static constexpr bool stiffness_couples_solids = false;  // its stiffness keeps within bodies or fibers
  static constexpr bool stiffness_joins_fibers = false;

  template <int Dim>
  void add_force(const Objects<Dim>& objects, Coordinates& f) const {
    apply(objects, objects.positions(), f);
  }
  template <int Dim>
  void add_stiffness(const Objects<Dim>& objects, const Coordinates& v, Coordinates& out) const {
    apply(objects, v, out);
  }
  template <int Dim>
  void add_preconditioner(const Objects<Dim>& objects, BlockStiffness<Dim>& blocks) const {
    constexpr double w[3] = {1, -2, 1};
    for (std::size_t i = 0; i < objects.num_fibers(); ++i) {
      const auto fiber = objects.fiber(i);
      const double k = fiber.bending_stiffness();
      const std::size_t body = blocks.body_of(fiber.first_point());
      for (int c = 1; c < fiber.num_segments(); ++c) blocks.add_isotropic_outer(body, fiber.first_point() + c - 1, w, 3, -k);
    }
  }
  /// g += √(kT κ/ℓ³) D₂ᵀ η per fiber and axis, of covariance kT(−K): the compensated noise's
  /// random force (integrate/noise_scheme.hpp), one stream per fiber.
  template <int Dim>
  void add_thermal_force(const Objects<Dim>& objects, const StepContext<Dim>& context, Coordinates& g) const {
    const double kT = objects.medium().kT;
    for (std::size_t i = 0; i < objects.num_fibers(); ++i) {
      const auto fiber = objects.fiber(i);
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(i));
      const double s = std::sqrt(kT * fiber.bending_stiffness());
      const auto first = static_cast<Eigen::Index>(fiber.first_point());
      for (int c = 1; c < fiber.num_segments(); ++c) {
        const Eigen::Index p = Dim * (first + c);
        const Vec<Dim> eta = s * gaussian_vector<Dim>(random);
        g.template segment<Dim>(p - Dim) += eta;
        g.template segment<Dim>(p) -= 2 * eta;
        g.template segment<Dim>(p + Dim) += eta;
      }
    }
  }
  template <int Dim>
  double energy(const Objects<Dim>& objects) const {
    double e = 0;
    for (std::size_t i = 0; i < objects.num_fibers(); ++i) {
      const auto fiber = objects.fiber(i);
      for (int c = 1; c < fiber.num_segments(); ++c)
        e += 0.5 * fiber.bending_stiffness() * (fiber.point(c - 1) - 2 * fiber.point(c) + fiber.point(c + 1)).squaredNorm();
    }
    return e;
  }

 private:
  // out += −(κ/ℓ³) D₂ᵀ D₂ u on every fiber: the force for u = x, the Jacobian product for u = v.
  // Fibers on the threads of the enclosing with_threads: each writes its own points only.
  template <int Dim>
  static void apply(const Objects<Dim>& objects, const Coordinates& u, Coordinates& out) {
    parallel_chunks(objects.num_fibers(), 64, [&](std::size_t begin, std::size_t end) { apply(objects, u, out, begin, end); });
  }
  template <int Dim>
  static void apply(const Objects<Dim>& objects, const Coordinates& u, Coordinates& out, std::size_t begin, std::size_t end) {
    for (std::size_t i = begin; i < end; ++i) {
      const auto fiber = objects.fiber(i);
      const double k = fiber.bending_stiffness();
      const auto first = static_cast<Eigen::Index>(fiber.first_point());
      for (int c = 1; c < fiber.num_segments(); ++c) {
        const Eigen::Index p = Dim * (first + c);
        const Vec<Dim> curvature = u.template segment<Dim>(p - Dim) - 2 * u.template segment<Dim>(p) +
                                   u.template segment<Dim>(p + Dim);
        out.template segment<Dim>(p - Dim) -= k * curvature;
        out.template segment<Dim>(p) += 2 * k * curvature;
        out.template segment<Dim>(p + Dim) -= k * curvature;
      }
    }
  }
};

}  // namespace acto
