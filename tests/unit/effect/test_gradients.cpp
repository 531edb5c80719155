// Each effect's force is minus the gradient of its energy, and its stiffness the derivative of
// its force (central differences along a random displacement; errors O(h²)).
#include <catch2/catch.hpp>

#include <acto/mechanics.hpp>

#include "../../support/finite_difference.hpp"

namespace unit_gradients {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
template <int D>
Objects<D> bent_fibers(std::uint64_t seed, double spread) {
  Objects<D> objects;
  RandomStream random(seed, 0, 0, 0);
  for (int f = 0; f < 4; ++f) {
    std::vector<Vec<D>> points;
    Vec<D> p;
    for (int d = 0; d < D; ++d) p[d] = spread * (2 * random.uniform() - 1);
    for (int i = 0; i <= 5; ++i) {
      points.push_back(p);
      Vec<D> step;
      for (int d = 0; d < D; ++d) step[d] = random.gaussian();
      p += 0.1 * step.normalized();
    }
    objects.add_fiber(FiberParameters{}, points);
  }
  return objects;
}
template <int D>
Coordinates random_direction(const Objects<D>& objects, std::uint64_t seed) {
  RandomStream random(seed, 1, 0, 0);
  Coordinates u(objects.positions().size());
  for (Eigen::Index k = 0; k < u.size(); ++k) u[k] = random.gaussian();
  return u.normalized();
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("Bending force is −∇E and its stiffness is exact", "[unit][gradient]", ((int D), D), 2, 3) {
  auto objects = bent_fibers<D>(11, 0.5);
  Bending bending;
  const auto check = testing::check_gradient(bending, objects, random_direction(objects, 2), 1e-5);
  CHECK(std::abs(check.force_along) > 1e-3);
  CHECK(check.force_error < 1e-6);
  CHECK(check.stiffness_error < 1e-8);  // linear: differences are exact up to rounding
}

namespace {
// Confinement of fibers straddling the shape's boundary: many points outside.
template <int D, class Shape>
void check_confinement(const Shape& shape, double stiffness, std::uint64_t seed) {
  auto objects = bent_fibers<D>(seed, 0.6);
  Confinement<Shape> confinement(shape, stiffness);
  const auto check = testing::check_gradient(confinement, objects, random_direction(objects, seed + 1), 1e-7);
  CHECK(std::abs(check.force_along) > 1e-2);
  CHECK(check.force_error < 1e-6);
  CHECK(check.stiffness_error < 1e-6);
}
}  // namespace

TEMPLATE_TEST_CASE_SIG("Box confinement force is −∇E and its stiffness the Jacobian", "[unit][gradient]", ((int D), D), 2, 3) {
  check_confinement<D>(Box<D>(0.8), 100.0, 12);  // faces and corners
}

TEMPLATE_TEST_CASE_SIG("Sphere confinement force is −∇E and its stiffness the Jacobian", "[unit][gradient]", ((int D), D), 2, 3) {
  check_confinement<D>(Sphere<D>(0.5), 250.0, 13);
}

}  // namespace unit_gradients
