// Every invalid parameter throws acto::error naming the parameter, its value and the range.
#include <catch2/catch.hpp>

#include <acto/mechanics.hpp>

namespace unit_parameters {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using Catch::Matchers::Contains;

TEST_CASE("invalid fiber parameters throw acto::error naming them", "[unit][error]") {
  Objects<3> objects;
  FiberParameters p;
  p.rigidity = -1;
  CHECK_THROWS_WITH(objects.add_fiber(p, Vec3::Zero(), Vec3::UnitX()), Contains("fiber rigidity") && Contains("-1") && Contains(">= 0"));
  p = {};
  p.segmentation = 0;
  CHECK_THROWS_WITH(objects.add_fiber(p, Vec3::Zero(), Vec3::UnitX()), Contains("fiber segmentation") && Contains("> 0"));
  p = {};
  p.length = -0.5;
  CHECK_THROWS_WITH(objects.add_fiber(p, Vec3::Zero(), Vec3::UnitX()), Contains("fiber length") && Contains("-0.5"));
  p = {};
  p.radius = 0;
  CHECK_THROWS_WITH(objects.add_fiber(p, Vec3::Zero(), Vec3::UnitX()), Contains("fiber radius"));
  CHECK_THROWS_WITH(objects.add_fiber(FiberParameters{}, Vec3::Zero(), Vec3::Zero()), Contains("fiber direction"));
  CHECK_THROWS_WITH(objects.add_fiber(FiberParameters{}, std::vector<Vec3>(3, Vec3::Zero())), Contains("number of fiber points") && Contains("6"));
  CHECK_THROWS_AS(objects.add_fiber(FiberParameters{}, Vec3::Constant(std::nan("")), Vec3::UnitX()), acto::error);
  CHECK(objects.num_fibers() == 0);
}

TEST_CASE("invalid scene, shape and integrator parameters throw acto::error", "[unit][error]") {
  CHECK_THROWS_WITH(Objects<3>(Medium{.kT = 0, .viscosity = 0.5}), Contains("kT") && Contains("> 0"));
  CHECK_THROWS_WITH(Objects<2>(Medium{.kT = 0.0042, .viscosity = -2}), Contains("viscosity") && Contains("-2"));
  CHECK_THROWS_WITH(Box<3>(0.0), Contains("box side") && Contains("> 0"));
  CHECK_THROWS_WITH(Box<2>(Vec2(1, -3)), Contains("box side 1") && Contains("-3"));
  CHECK_THROWS_WITH(Sphere<3>(-1), Contains("sphere radius"));
  CHECK_THROWS_WITH(Confinement<Box<3>>(Box<3>(2), 0), Contains("confinement stiffness") && Contains("0"));
  CHECK_THROWS_WITH(ImplicitEuler({.dt = 0}), Contains("dt") && Contains("> 0"));
  CHECK_THROWS_WITH(ImplicitEuler({.dt = -0.004}), Contains("dt") && Contains("-0.004"));
  CHECK_THROWS_WITH(ImplicitEuler({.dt = 0.004, .tolerance = 0}), Contains("tolerance"));
  CHECK_THROWS_WITH(ImplicitEuler({.dt = 0.004, .tolerance = 0.05, .max_iterations = 0}), Contains("max_iterations"));
}

TEST_CASE("a fiber longer than its box can hold is refused", "[unit][error]") {
  Objects<3> objects;
  FiberParameters p;
  p.length = 4.0;  // the 2 µm cube's diagonal is 3.46 µm
  CHECK_THROWS_WITH(place_fibers(objects, 1, p, Box<3>(2.0), 1), Contains("fiber length") && Contains("4") && Contains("diameter"));
  CHECK_NOTHROW(place_fibers(objects, 3, FiberParameters{}, Box<3>(2.0), 1));
  CHECK(objects.num_fibers() == 3);
}

TEST_CASE("solids with no drag or mismatched radii are refused", "[unit][error]") {
  Objects<3> objects;
  CHECK_THROWS_WITH(objects.add_solid({Vec3::Zero()}, {0.0}), Contains("radii") && Contains("> 0"));
  CHECK_THROWS_WITH(objects.add_solid({Vec3::Zero(), Vec3::UnitX()}, {0.1}), Contains("solid points / radii"));
  CHECK_THROWS_WITH(objects.add_solid({Vec3::Zero()}, {-0.1}), Contains("solid point radius"));
}

}  // namespace unit_parameters
