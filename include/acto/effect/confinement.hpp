#pragma once
// Confinement<Shape>: a one-sided Hookean spring k × (distance to the boundary) on every
// confined point outside the shape (fiber vertices; solid points with a radius), implicit
// (docs/model.md). Linearised at the step's start: the set of points outside and their Jacobians.
#include <cstddef>
#include <cstdint>
#include <string_view>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/core/parallel.hpp"
#include "acto/core/vector.hpp"
#include "acto/model/block_stiffness.hpp"
#include "acto/model/step_context.hpp"
#include "acto/model/thermal_force.hpp"
#include "acto/object/objects.hpp"

namespace acto {

template <class Shape>
class Confinement {
 public:
  static constexpr std::string_view name = "Confinement";
  static constexpr bool stiffness_couples_solids = false;  // its stiffness keeps within bodies or fibers
  static constexpr bool stiffness_joins_fibers = false;

  /// Objects confined inside `shape` by a spring of `stiffness` (pN/µm).
  Confinement(Shape shape, double stiffness) : shape_(std::move(shape)), stiffness_(stiffness) {
    require_positive("confinement stiffness (pN/µm)", stiffness);
  }
  const Shape& shape() const { return shape_; }
  double stiffness() const { return stiffness_; }

  template <int Dim>
  void prepare(Objects<Dim>& objects, const StepContext<Dim>&) {
    outside_.clear();
    matrices_.clear();
    for (std::size_t i = 0; i < objects.num_points(); ++i) {
      if (!objects.confined(i)) continue;
      Vec<Dim> force;
      Eigen::Matrix<double, Dim, Dim> k;
      double e;
      if (shape_.confine(Vec<Dim>(objects.point(i)), stiffness_, force, k, e)) {
        outside_.push_back(i);
        for (int r = 0; r < Dim; ++r)
          for (int c = 0; c < Dim; ++c) matrices_.push_back(k(r, c));
      }
    }
  }
  template <int Dim>
  void add_force(const Objects<Dim>& objects, Coordinates& f) const {
    // Evaluated at the current positions (not the cached set), so it is also right in tests; point
    // by point on the threads of the enclosing with_threads.
    parallel_chunks(objects.num_points(), 1024, [&](std::size_t begin, std::size_t end) {
      for (std::size_t i = begin; i < end; ++i) {
        if (!objects.confined(i)) continue;
        Vec<Dim> force;
        Eigen::Matrix<double, Dim, Dim> k;
        double e;
        if (shape_.confine(Vec<Dim>(objects.point(i)), stiffness_, force, k, e))
          f.template segment<Dim>(static_cast<Eigen::Index>(Dim * i)) += force;
      }
    });
  }
  template <int Dim>
  void add_stiffness(const Objects<Dim>&, const Coordinates& v, Coordinates& out) const {
    for (std::size_t n = 0; n < outside_.size(); ++n) {
      const auto p = static_cast<Eigen::Index>(Dim * outside_[n]);
      out.template segment<Dim>(p) += matrix<Dim>(n) * v.template segment<Dim>(p);
    }
  }
  template <int Dim>
  void add_preconditioner(const Objects<Dim>&, BlockStiffness<Dim>& blocks) const {
    for (std::size_t n = 0; n < outside_.size(); ++n) blocks.add(outside_[n], outside_[n], matrix<Dim>(n));
  }
  /// g += √kT (−K)^½ η on every point outside, of covariance kT(−K): the compensated noise's
  /// random force (integrate/noise_scheme.hpp), one stream per point.
  template <int Dim>
  void add_thermal_force(const Objects<Dim>& objects, const StepContext<Dim>& context, Coordinates& g) const {
    const double kT = objects.medium().kT;
    for (std::size_t n = 0; n < outside_.size(); ++n) {
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(outside_[n]));
      const Eigen::Matrix<double, Dim, Dim> root = stiffness_root<Dim>(Eigen::Matrix<double, Dim, Dim>(-kT * matrix<Dim>(n)));
      g.template segment<Dim>(static_cast<Eigen::Index>(Dim * outside_[n])) += root * gaussian_vector<Dim>(random);
    }
  }
  template <int Dim>
  double energy(const Objects<Dim>& objects) const {
    double total = 0;
    for (std::size_t i = 0; i < objects.num_points(); ++i) {
      if (!objects.confined(i)) continue;
      Vec<Dim> force;
      Eigen::Matrix<double, Dim, Dim> k;
      double e = 0;
      shape_.confine(Vec<Dim>(objects.point(i)), stiffness_, force, k, e);
      total += e;
    }
    return total;
  }
  /// Number of points outside at the last prepare().
  std::size_t num_outside() const { return outside_.size(); }

 private:
  template <int Dim>
  Eigen::Map<const Eigen::Matrix<double, Dim, Dim>> matrix(std::size_t n) const {
    return Eigen::Map<const Eigen::Matrix<double, Dim, Dim>>(matrices_.data() + Dim * Dim * n);
  }
  Shape shape_;
  double stiffness_;
  std::vector<std::size_t> outside_;
  std::vector<double> matrices_;
};

}  // namespace acto
