// Fiber geometry, drag and the constraint projection.
#include <catch2/catch.hpp>

#include <acto/mechanics.hpp>

namespace unit_fiber_geometry {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

TEST_CASE("segment count is the one whose length is closest to the segmentation", "[unit][fiber]") {
  FiberParameters p;
  CHECK(p.segments() == 5);  // 0.5 / 0.1
  p.length = 0.54;
  CHECK(p.segments() == 5);
  p.length = 0.56;
  CHECK(p.segments() == 6);
  p.length = 0.03;  // shorter than one segment: one segment
  CHECK(p.segments() == 1);
}

TEST_CASE("fiber drag follows the orientation-averaged cylinder of docs/model.md", "[unit][fiber]") {
  // ξ = π η · 3L / (ln(L/2r) + 0.32) = 0.711 pN·s/µm for L = 0.5, r = 0.0125, η = 0.5.
  CHECK(fiber_drag(0.5, 0.0125, 0.5) == Approx(0.7106).epsilon(2e-4));
  // Very short fibers: a sphere of radius max(r, L/2), continuous where the cylinder formula
  // turns (L/2r = e^0.68).
  CHECK(fiber_drag(0.02, 0.0125, 0.5) == Approx(units::pi * 0.5 * 6 * 0.0125));
  const double turn = 2 * 0.0125 * std::exp(0.68);
  CHECK(fiber_drag(turn * (1 - 1e-9), 0.0125, 0.5) == Approx(fiber_drag(turn * (1 + 1e-9), 0.0125, 0.5)).epsilon(1e-6));
}

TEMPLATE_TEST_CASE_SIG("fiber points, ends, interpolation and directions", "[unit][fiber]", ((int D), D), 2, 3) {
  Objects<D> objects;
  Vec<D> dir = Vec<D>::Zero();
  dir[0] = 3;  // not normalised: the constructor normalises
  const auto i = objects.add_fiber(FiberParameters{}, Vec<D>::Zero(), dir);
  const auto fiber = objects.fiber(i);
  CHECK(fiber.num_points() == 6);
  CHECK(fiber.segment_length() == Approx(0.1));
  CHECK(fiber.minus_end().norm() == Approx(0).margin(1e-15));
  CHECK(fiber.plus_end()[0] == Approx(0.5));
  CHECK(fiber.position(0.25)[0] == Approx(0.25));
  CHECK(fiber.position(0.5)[0] == Approx(0.5));
  const Interpolation at = fiber.interpolate(0.25);
  CHECK(at.point == fiber.first_point() + 2);
  CHECK(at.weight == Approx(0.5));
  CHECK(fiber.direction(0.33)[0] == Approx(1));
  CHECK_THROWS_AS(fiber.position(0.6), acto::error);
  CHECK_THROWS_AS(fiber.position(-0.01), acto::error);
}

TEMPLATE_TEST_CASE_SIG("the mobility–projection keeps segment lengths to first order", "[unit][projection]", ((int D), D), 2, 3) {
  Objects<D> objects;
  RandomStream random(3, 0, 0, 0);
  std::vector<Vec<D>> points;
  Vec<D> p = Vec<D>::Zero();
  FiberParameters params{.length = 1.0, .segmentation = 0.1, .rigidity = 0.075, .radius = 0.0125};
  for (int i = 0; i <= params.segments(); ++i) {
    points.push_back(p);
    Vec<D> step;
    for (int d = 0; d < D; ++d) step[d] = random.gaussian();
    step[0] += 3;
    p += 0.1 * step.normalized();
  }
  objects.add_fiber(params, points);
  objects.prepare();
  Coordinates f(objects.positions().size()), v(f.size()), w(f.size());
  for (Eigen::Index k = 0; k < f.size(); ++k) f[k] = random.gaussian();
  objects.apply_mobility(f, v);
  const auto fiber = objects.fiber(0);
  for (int s = 0; s < fiber.num_segments(); ++s) {
    const Vec<D> t = (fiber.point(s + 1) - fiber.point(s)).normalized();
    const Vec<D> dv = v.template segment<D>(D * (s + 1)) - v.template segment<D>(D * s);
    CHECK(std::abs(t.dot(dv)) < 1e-12 * v.norm());
  }
  // μP is μ times a projector: applying it twice scales by μ once more.
  const double mu = fiber.num_points() / fiber.drag();
  objects.apply_mobility(v, w);
  CHECK((w - mu * v).norm() < 1e-10 * w.norm());
  // The total force is transmitted: the centre of mass moves with the mobility 1/ξ.
  Vec<D> total = Vec<D>::Zero(), mean_v = Vec<D>::Zero();
  for (int k = 0; k < fiber.num_points(); ++k) {
    total += f.template segment<D>(D * k);
    mean_v += v.template segment<D>(D * k) / fiber.num_points();
  }
  CHECK((mean_v - total / fiber.drag()).norm() < 1e-12 * total.norm() / fiber.drag());
}

TEST_CASE("restoration makes lengths exact after a large perturbation", "[unit][projection]") {
  Objects<3> objects;
  objects.add_fiber(FiberParameters{}, Vec3::Zero(), Vec3::UnitX());
  RandomStream random(5, 0, 0, 0);
  for (Eigen::Index k = 0; k < objects.positions().size(); ++k) objects.positions()[k] += 0.01 * random.gaussian();
  CHECK(objects.max_segment_error() > 1e-3);
  objects.restore_constraints(0);
  CHECK(objects.max_segment_error() < 1e-12);
}

}  // namespace unit_fiber_geometry
