#pragma once
// Random placement of straight fibers inside a shape (uniform centre and direction).
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "acto/core/error.hpp"
#include "acto/core/random.hpp"
#include "acto/core/units.hpp"
#include "acto/core/vector.hpp"
#include "acto/object/objects.hpp"

namespace acto {

/// Uniform random unit vector.
template <int Dim>
Vec<Dim> random_direction(RandomStream& random) {
  if constexpr (Dim == 2) {
    const double a = 2 * units::pi * random.uniform();
    return Vec<Dim>(std::cos(a), std::sin(a));
  } else {
    const double z = 2 * random.uniform() - 1, a = 2 * units::pi * random.uniform();
    const double s = std::sqrt(std::max(0.0, 1 - z * z));
    return Vec<Dim>(s * std::cos(a), s * std::sin(a), z);
  }
}

/// Adds `count` straight fibers with uniform random centres and directions, each entirely
/// inside `shape` (rejection). Throws acto::error if a fiber cannot fit. Returns the index of
/// the first fiber added.
template <int Dim, class Shape>
std::size_t place_fibers(Objects<Dim>& objects, std::size_t count, const FiberParameters& p, const Shape& shape,
                         std::uint64_t seed) {
  p.validate();
  if (!(p.length < shape.diameter()))
    throw_parameter("fiber length (µm)", p.length, "< the confining shape's diameter " + detail::to_text(shape.diameter()));
  const std::size_t first = objects.num_fibers();
  RandomStream random(seed, 0, channel::setup, 0);
  for (std::size_t i = 0; i < count; ++i) {
    for (int attempt = 0;; ++attempt) {
      if (attempt == 100000) throw error("cannot place a fiber of length " + detail::to_text(p.length) + " µm inside the shape");
      const Vec<Dim> centre = shape.random_point(random);
      const Vec<Dim> dir = random_direction<Dim>(random);
      const Vec<Dim> minus = centre - 0.5 * p.length * dir, plus = centre + 0.5 * p.length * dir;
      if (shape.contains(minus) && shape.contains(plus)) {
        objects.add_fiber(p, minus, dir);
        break;
      }
    }
  }
  return first;
}

}  // namespace acto
