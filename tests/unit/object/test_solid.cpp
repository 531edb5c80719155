// Solid<Dim> and MultilinkerSolid<V>: construction, drag, rigid mobility, exact shape.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <Eigen/Geometry>

#include "acto/effect/brownian.hpp"
#include "acto/effect/confinement.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/object/multilinker_solid.hpp"
#include "acto/scene.hpp"
#include "acto/space/box.hpp"

namespace unit_solid {  // each file its own namespace: a folder's files compile as one unit

using acto::Vec3;

TEST_CASE("Solid: invalid construction throws acto::error naming the parameter", "[solid]") {
  acto::Objects<3> o;
  CHECK_THROWS_WITH(o.add_solid({Vec3::Zero()}, {}), Catch::Contains("radii"));
  CHECK_THROWS_WITH(o.add_solid({Vec3::Zero()}, {-1.0}), Catch::Contains("radius"));
  CHECK_THROWS_WITH(o.add_solid({Vec3::Zero(), Vec3::Ones()}, {0.0, 0.0}), Catch::Contains("sum of solid point radii"));
  CHECK_THROWS_WITH(o.add_solid({Vec3::Constant(NAN)}, {1.0}), Catch::Contains("solid point"));
}

TEST_CASE("MultilinkerSolid: anchors on the sphere, Stokes drag of the centre", "[solid][multilinker]") {
  acto::Objects<3> o;
  const Vec3 c(0.1, -0.2, 0.3);
  const auto m = acto::MultilinkerSolid<6>::add(o, c);
  const auto s = o.solid(m.solid());
  REQUIRE(s.num_points() == 7);
  CHECK((Vec3(o.point(m.centre_point())) - c).norm() < 1e-15);
  CHECK(o.confined(m.centre_point()));
  for (int a = 0; a < 6; ++a) {
    CHECK((Vec3(o.point(m.anchor_point(a))) - c).norm() == Approx(0.006));
    CHECK_FALSE(o.confined(m.anchor_point(a)));
  }
  const double eta = o.medium().viscosity, r = 0.006;
  CHECK(s.drag_translation() == Approx(6 * acto::units::pi * eta * r));
  CHECK(s.drag_translation() == Approx(0.0565).epsilon(1e-3));  // the paper's multilinker (docs/model.md)
  CHECK(s.drag_rotation() == Approx(8 * acto::units::pi * eta * r * r * r));
  CHECK((s.centre() - c).norm() < 1e-15);
}

TEST_CASE("MultilinkerSolid: invalid parameters throw, naming them", "[solid][multilinker]") {
  acto::Objects<3> o;
  CHECK_THROWS_WITH(acto::MultilinkerSolid<3>::add(o, Vec3::Zero(), Eigen::Matrix3d::Identity(), 0.0),
                    Catch::Contains("multilinker radius"));
  CHECK_THROWS_WITH(acto::MultilinkerSolid<3>::add(o, Vec3::Constant(INFINITY)), Catch::Contains("centre"));
  CHECK_THROWS_WITH(acto::MultilinkerSolid<3>::add(o, Vec3::Zero(), Eigen::Matrix3d::Identity() * 2), Catch::Contains("rotation"));
  CHECK(o.num_solids() == 0);
}

TEST_CASE("Solid mobility is a rigid motion from total force and torque", "[solid]") {
  acto::Objects<3> o;
  const auto m = acto::MultilinkerSolid<6>::add(o, Vec3::Zero());
  o.prepare();
  const auto s = o.solid(m.solid());
  acto::Coordinates f = acto::Coordinates::Zero(static_cast<Eigen::Index>(3 * o.num_points())), v(f.size());
  // Tangential force F on anchor 0 (at +R x̂): translation F/ξₜ, rotation ω = R F / ξᵣ about z.
  const Vec3 anchor = o.point(m.anchor_point(0));
  const Vec3 force(0, 1, 0);
  f.segment<3>(3 * static_cast<Eigen::Index>(m.anchor_point(0))) = force;
  o.apply_mobility(f, v);
  const Vec3 torque = anchor.cross(force);
  for (std::size_t i = 0; i < s.num_points(); ++i) {
    const Vec3 expect = force / s.drag_translation() + (torque / s.drag_rotation()).cross(Vec3(s.point(i)));
    CHECK((Vec3(v.segment<3>(3 * static_cast<Eigen::Index>(i))) - expect).norm() < 1e-9 * expect.norm());
  }
}

TEST_CASE("Solid restoration keeps the drag centre where a rigid step moved it, whatever its points", "[solid]") {
  // Three beads of unequal radii and a massless anchor: centroid far off the drag centre c. A
  // step's motion v + ω × (xᵢ − c), with a turn of 0.5 rad, moves c by v exactly; restoring about
  // the centroid g would add −½[ω]×²(g − c) (here 1 nm).
  acto::Objects<3> o;
  const std::size_t s = o.add_solid({Vec3(0.1, 0, 0), Vec3(0.13, 0.01, 0), Vec3(0.1, 0.05, 0.02), Vec3(0.16, -0.03, 0.01)},
                                    {0.02, 0.005, 0.01, 0.0});
  o.prepare();
  const Vec3 c = o.solid(s).centre(), v(1e-3, -2e-3, 5e-4), omega(0.3, -0.2, 0.35);
  for (std::size_t i = 0; i < 4; ++i) o.positions().segment<3>(3 * static_cast<Eigen::Index>(i)) += v + omega.cross(Vec3(o.point(i)) - c);
  o.restore_constraints(1);
  CHECK((o.solid(s).centre() - (c + v)).norm() < 1e-15);
  CHECK(o.max_shape_error() < 1e-15);
}

namespace {
// A paper multilinker at c, anchors along ±x̂, ±ŷ, ±ẑ (an isotropic shape: Σ aaᵀ = 2R²I), its
// points moved by the rigid step v + ω × (xᵢ − c).
struct TurnedMultilinker {
  acto::Objects<3> o;
  acto::MultilinkerSolid<6> m;
  Vec3 c;
  TurnedMultilinker(const Vec3& centre, const Vec3& v, const Vec3& omega)
      : m(acto::MultilinkerSolid<6>::add_with_anchors(o, centre, {Vec3::UnitX(), -Vec3::UnitX(), Vec3::UnitY(), -Vec3::UnitY(),
                                                                  Vec3::UnitZ(), -Vec3::UnitZ()})) {
    o.prepare();
    c = o.solid(m.solid()).centre();
    for (std::size_t i = 0; i < o.num_points(); ++i)
      o.positions().segment<3>(3 * static_cast<Eigen::Index>(i)) += v + omega.cross(Vec3(o.point(i)) - c);
  }
  Vec3 at(std::size_t point) const { return o.point(point); }
};
}  // namespace

TEST_CASE("Solid best fit turns by atan of the step's angle and moves a pivot off", "[solid]") {
  // A turn of θ = 2.5 rad about anchor 0 (at c + R x̂, ω ⊥ its arm): the step keeps that anchor
  // in place, the best fit about the drag centre turns by atan θ and moves it by (√(1 + θ²) − 1) R.
  const double theta = 2.5, radius = acto::MultilinkerSolid<6>::default_radius;
  const Vec3 omega(0, 0, theta);
  const Vec3 arm0(radius, 0, 0);
  TurnedMultilinker t(Vec3(0.1, 0.2, 0.3), -omega.cross(arm0), omega);
  const Vec3 pivot = t.at(t.m.anchor_point(0));
  CHECK((pivot - (t.c + arm0)).norm() < 1e-15);
  t.o.restore_constraints(1);
  CHECK((t.at(t.m.anchor_point(0)) - pivot).norm() == Approx((std::sqrt(1 + theta * theta) - 1) * radius).epsilon(1e-9));
  const Vec3 turned = t.at(t.m.anchor_point(0)) - t.at(t.m.centre_point());
  CHECK(std::atan2(turned.y(), turned.x()) == Approx(std::atan(theta)).epsilon(1e-9));
}

TEST_CASE("Solid held motion turns by the step's exact angle, keeping what holds it", "[solid]") {
  const double theta = 2.5, radius = acto::MultilinkerSolid<6>::default_radius;
  const Vec3 omega(0, 0, theta), arm0(radius, 0, 0);
  SECTION("nothing held: the drag centre moves by v, every point turns by |ω| about it") {
    const Vec3 v(1e-3, -2e-3, 5e-4);
    TurnedMultilinker t(Vec3(0.1, 0.2, 0.3), v, omega);
    std::vector<double> hold(t.o.num_points(), 0.0);
    std::vector<Vec3> arms;
    for (std::size_t i = 0; i < t.o.num_points(); ++i) arms.push_back(Vec3(t.o.solid_arm(t.m.solid(), i)));
    t.o.restore_constraints(1, hold);
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(theta, Vec3::UnitZ()).toRotationMatrix();
    CHECK((t.at(t.m.centre_point()) - (t.c + v)).norm() < 1e-15);
    for (std::size_t i = 0; i < t.o.num_points(); ++i) CHECK((t.at(i) - (t.c + v + turn * arms[i])).norm() < 1e-15);
    CHECK(t.o.max_shape_error() < 1e-15);
  }
  SECTION("an anchor held by a spring stays where the step put it, to the drag's share") {
    TurnedMultilinker t(Vec3(0.1, 0.2, 0.3), -omega.cross(arm0), omega);
    const Vec3 pivot = t.at(t.m.anchor_point(0));
    std::vector<double> hold(t.o.num_points(), 0.0);
    // θτk of the paper's 200 pN/µm link at 4 ms against the sphere's drag 6πηR: the anchor
    // ends ξ/(ξ + θτk) of the best fit's throw from its place at most.
    const double drag = 6 * acto::units::pi * t.o.medium().viscosity * radius, held = 0.004 * 200;
    hold[t.m.anchor_point(0)] = held;
    t.o.restore_constraints(1, hold);
    // At most that share of |v| + |(I − R)a₀| ≤ (θ + 2)R; the best fit's throw is 1.69 R.
    CHECK((t.at(t.m.anchor_point(0)) - pivot).norm() < drag / (drag + held) * (theta + 2) * radius);
    hold[t.m.anchor_point(0)] = 1e12;  // held rigidly: the pivot stays to rounding
    TurnedMultilinker u(Vec3(0.1, 0.2, 0.3), -omega.cross(arm0), omega);
    u.o.restore_constraints(1, hold);
    CHECK((u.at(u.m.anchor_point(0)) - pivot).norm() < 1e-12);
    CHECK(u.o.max_shape_error() < 1e-15);
    const Vec3 turned = u.at(u.m.anchor_point(2)) - u.at(u.m.centre_point()), before = Vec3(u.o.solid_arm(u.m.solid(), 3));
    CHECK(std::acos(turned.normalized().dot(before.normalized())) == Approx(theta).epsilon(1e-9));
  }
  SECTION("weights of another size are refused, naming them") {
    TurnedMultilinker t(Vec3::Zero(), Vec3::Zero(), omega);
    std::vector<double> hold(3, 0.0);
    CHECK_THROWS_WITH(t.o.restore_constraints(1, hold), Catch::Contains("solid hold weights"));
  }
  SECTION("a negative or non-finite weight is refused, naming the point, before anything moves") {
    TurnedMultilinker t(Vec3::Zero(), Vec3::Zero(), omega);
    const acto::Coordinates before = t.o.positions();
    std::vector<double> hold(t.o.num_points(), 0.0);
    for (const double bad : {-1.0, std::nan(""), HUGE_VAL}) {
      hold[1] = bad;
      CHECK_THROWS_WITH(t.o.restore_constraints(1, hold), Catch::Contains("solid hold weight of") && Catch::Contains(">= 0"));
      CHECK(t.o.positions() == before);
    }
  }
}

namespace {
template <int Dim>
void check_shape_preserved() {
  using V = acto::Vec<Dim>;
  acto::Scene<Dim, acto::Brownian, acto::Confinement<acto::Box<Dim>>> scene(
      {.medium = {}, .seed = 7}, acto::Brownian{}, acto::Confinement<acto::Box<Dim>>(acto::Box<Dim>(0.3), 100));
  acto::RandomStream random(3, 0, 0, 0);
  for (int s = 0; s < 20; ++s) {
    std::vector<V> points;
    std::vector<double> radii;
    for (int i = 0; i < 5; ++i) {
      V p;
      for (int d = 0; d < Dim; ++d) p[d] = 0.2 * random.uniform() - 0.1;
      points.push_back(p + V::Constant(0.14));  // partly outside: confinement pushes on it
      radii.push_back(i % 2 ? 0.0 : 0.002 + 0.01 * random.uniform());
    }
    scene.objects().add_solid(points, radii);
  }
  acto::ImplicitEuler integrate({.dt = 0.004});
  const double size = 0.2;
  double worst = 0;
  for (int step = 0; step < 200; ++step) {
    integrate.step(scene);
    worst = std::max(worst, scene.objects().max_shape_error() / size);
  }
  INFO("largest relative shape error " << worst);
  CHECK(worst < 1e-9);
}
}  // namespace

TEST_CASE("Solid shape is preserved to 1e-9 after every step (3D)", "[solid]") { check_shape_preserved<3>(); }
TEST_CASE("Solid shape is preserved to 1e-9 after every step (2D)", "[solid]") { check_shape_preserved<2>(); }

}  // namespace unit_solid
