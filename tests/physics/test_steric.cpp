// Steric repulsion (docs/model.md): grid against brute force, f = −∇E, separation of overlapping
// spheres and crossing segments, finite forces on degenerate geometry, parameter checks; the
// contacts found on threads are those of one thread, in the same order.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <vector>

#include "acto/effect/bending.hpp"
#include "acto/effect/brownian.hpp"
#include "acto/effect/steric.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/object/multilinker_solid.hpp"
#include "acto/scene.hpp"
#include "acto/core/cell_list.hpp"
#include "acto/core/parallel.hpp"

#include "../support/finite_difference.hpp"

namespace physics_steric {  // each file its own namespace: a folder's files compile as one unit

using acto::Vec3;

namespace {
acto::FiberParameters short_fiber() { return {.length = 0.3, .segmentation = 0.1, .rigidity = 0.075, .radius = 0.0125}; }

template <class Scene>
void fill_random(Scene& scene, int spheres, int fibers, double side, std::uint64_t seed) {
  acto::RandomStream random(seed, 0, 0, 0);
  auto point = [&] { return Vec3(side * random.uniform(), side * random.uniform(), side * random.uniform()); };
  for (int i = 0; i < spheres; ++i) acto::MultilinkerSolid<3>::add(scene.objects(), point());
  for (int i = 0; i < fibers; ++i)
    scene.objects().add_fiber(short_fiber(), point(), Vec3(random.gaussian(), random.gaussian(), random.gaussian()));
}
}  // namespace

// The grid's own contract, in 2D and 3D, about the origin (negative cells): every pair closer
// than the cutoff exactly once, as (i, j) with i < j, and none farther.
template <int Dim>
void check_cell_list(int points, double side, double cutoff) {
  acto::RandomStream random(11, Dim, 0, 0);
  std::vector<acto::Vec<Dim>> x(static_cast<std::size_t>(points));
  for (auto& p : x)
    for (int d = 0; d < Dim; ++d) p[d] = side * (random.uniform() - 0.5);
  acto::CellList<Dim> grid;
  grid.rebuild(x, cutoff);
  std::vector<std::pair<std::size_t, std::size_t>> found, expected;
  grid.for_each_pair([&](std::size_t i, std::size_t j) { found.emplace_back(i, j); });
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if ((x[i] - x[j]).squaredNorm() <= cutoff * cutoff) expected.emplace_back(i, j);
  std::sort(found.begin(), found.end());
  INFO("Dim " << Dim << ": " << expected.size() << " pairs");
  CHECK(expected.size() > 100);
  CHECK(found == expected);
}

TEST_CASE("The cell list visits every pair within the cutoff once, and no other", "[physics][steric]") {
  check_cell_list<2>(2000, 1.0, 0.02);
  check_cell_list<3>(2000, 0.3, 0.02);
}

TEST_CASE("Steric grid finds the same candidate pairs as brute force", "[physics][steric]") {
  for (bool fibers : {false, true}) {
    acto::Scene<3, acto::Steric> scene({}, acto::Steric({.range = 0.003, .fibers = fibers}));
    fill_random(scene, 1500, fibers ? 150 : 0, fibers ? 1.0 : 0.25, 5);
    const auto& steric = scene.effect<acto::Steric>();
    const auto grid = steric.candidate_pairs(scene.objects(), false);
    const auto brute = steric.candidate_pairs(scene.objects(), true);
    INFO("fibers " << fibers << ": " << brute.size() << " pairs");
    CHECK(brute.size() > 50);
    CHECK(grid == brute);
  }
}

TEST_CASE("Steric contacts found on 2 and 3 threads are one thread's, in its order", "[physics][steric]") {
  // 1650 elements: seven parts of the search on threads, each part's contacts joined in order.
  acto::Scene<3, acto::Steric> scene({}, acto::Steric({.range = 0.003, .fibers = true}));
  fill_random(scene, 1500, 150, 0.6, 9);
  auto& steric = scene.effect<acto::Steric>();
  steric.prepare(scene.objects(), scene.context(0.001, 0));
  const std::vector<acto::StericContact<3>> one = steric.contacts<3>();
  REQUIRE(one.size() > 100);
  const acto::AllowThreads allow(3);
  for (std::size_t threads : {2, 3}) {
    CAPTURE(threads);
    acto::with_threads(threads, [&] { steric.prepare(scene.objects(), scene.context(0.001, 0)); });
    const auto& many = steric.contacts<3>();
    REQUIRE(many.size() == one.size());
    std::size_t same = 0;
    for (std::size_t k = 0; k < one.size(); ++k)
      same += many[k].point == one[k].point && many[k].c == one[k].c && many[k].force == one[k].force &&
              many[k].direction == one[k].direction && many[k].contact == one[k].contact &&
              many[k].stiffness == one[k].stiffness && many[k].jacobian == one[k].jacobian && many[k].energy == one[k].energy;
    CHECK(same == one.size());
  }
}

TEST_CASE("Steric force is minus the gradient of its energy", "[physics][steric]") {
  // Pull zone on (range, k₋) so every branch is exercised; generic positions near contact.
  acto::Scene<3, acto::Steric> scene({}, acto::Steric({.push_stiffness = 500, .pull_stiffness = 100, .range = 0.01,
                                                       .fibers = true, .fiber_radius = 0.01}));
  auto& o = scene.objects();
  acto::MultilinkerSolid<3>::add(o, Vec3(0.001, 0.002, 0.0));
  acto::MultilinkerSolid<3>::add(o, Vec3(0.0093, -0.0021, 0.004));
  acto::MultilinkerSolid<3>::add(o, Vec3(0.02, 0.012, -0.003));
  o.add_fiber(short_fiber(), Vec3(-0.1, 0.021, 0.003), Vec3(1, 0.1, 0.05));
  o.add_fiber(short_fiber(), Vec3(0.05, -0.1, 0.031), Vec3(0.1, 1, -0.2));
  o.add_fiber(short_fiber(), Vec3(0.04, -0.1, 0.047), Vec3(0.05, 1, 0.3));
  auto& steric = scene.effect<acto::Steric>();
  steric.prepare(o, scene.context(0.004, 16));
  REQUIRE(steric.contacts<3>().size() >= 4);
  // Along random directions: f·u = −dE/du (the stiffness drops the compressed transverse
  // term by design, so only the force is checked here).
  for (unsigned seed = 1; seed <= 5; ++seed) {
    std::srand(seed);
    const acto::Coordinates u = acto::Coordinates::Random(o.positions().size());
    const auto check = acto::testing::check_gradient(steric, o, u, 1e-7);
    INFO("direction " << seed << ": f·u = " << check.force_along << ", relative error " << check.force_error);
    CHECK(std::abs(check.force_along) > 1e-3);
    CHECK(check.force_error < 1e-6);
  }
}

TEST_CASE("Two overlapping spheres separate to contact", "[physics][steric]") {
  acto::Scene<3, acto::Steric> scene({}, acto::Steric{});
  const auto a = acto::MultilinkerSolid<6>::add(scene.objects(), Vec3(0, 0, 0));
  const auto b = acto::MultilinkerSolid<6>::add(scene.objects(), Vec3(0.004, 0.001, 0));
  acto::ImplicitEuler integrate({.dt = 0.004});
  for (int s = 0; s < 20; ++s) integrate.step(scene);
  const double d = (Vec3(scene.objects().point(a.centre_point())) - Vec3(scene.objects().point(b.centre_point()))).norm();
  // Without noise the overlap decays by 1/(1 + τ·2k/ξ) ≈ 1/72 per step: gone to rounding.
  CHECK(d >= 0.012 - 1e-9);
  CHECK(d <= 0.012 + 1e-9);
}

TEST_CASE("Overlapping spheres with noise stay within the stiffness-limited tolerance", "[physics][steric]") {
  acto::Scene<3, acto::Steric, acto::Brownian> scene({.medium = {}, .seed = 3}, acto::Steric{}, acto::Brownian{});
  const auto a = acto::MultilinkerSolid<6>::add(scene.objects(), Vec3(0, 0, 0));
  const auto b = acto::MultilinkerSolid<6>::add(scene.objects(), Vec3(0.001, 0, 0));
  acto::ImplicitEuler integrate({.dt = 0.004});
  integrate.step(scene);
  const double d = (Vec3(scene.objects().point(a.centre_point())) - Vec3(scene.objects().point(b.centre_point()))).norm();
  // One step removes the overlap up to the noise; thermal overlap scale √(kT/k) ≈ 2.9 nm: 4×.
  CHECK(d >= 0.012 - 4 * std::sqrt(0.0042 / 500));
}

TEST_CASE("Two crossing segments separate to the contact distance", "[physics][steric]") {
  // The fibers cross exactly (d = 0): the direction comes from the segments' cross product.
  acto::Scene<3, acto::Steric, acto::Bending> scene({}, acto::Steric({.fibers = true}), acto::Bending{});
  auto& o = scene.objects();
  const auto f1 = o.add_fiber(short_fiber(), Vec3(-0.15, 0, 0), Vec3(1, 0, 0));
  const auto f2 = o.add_fiber(short_fiber(), Vec3(0.0, -0.15, 0), Vec3(0, 1, 0));
  acto::ImplicitEuler integrate({.dt = 0.004});
  for (int s = 0; s < 50; ++s) integrate.step(scene);
  const Vec3 p = o.fiber(f1).position(0.15), q = o.fiber(f2).position(0.15);
  INFO("separation " << (p - q).norm());
  CHECK((p - q).allFinite());
  CHECK((p - q).norm() >= 0.025 - 1e-6);
  CHECK(std::abs((p - q)[2]) > 0.02);  // pushed apart along z, not sliding in the plane
}

TEST_CASE("Coincident segments and coincident centres give finite forces", "[physics][steric]") {
  acto::Scene<3, acto::Steric> scene({}, acto::Steric({.fibers = true}));
  auto& o = scene.objects();
  o.add_fiber(short_fiber(), Vec3(0, 0, 0), Vec3(1, 0, 0));
  o.add_fiber(short_fiber(), Vec3(0, 0, 0), Vec3(1, 0, 0));
  acto::MultilinkerSolid<2>::add(o, Vec3(0, 0.5, 0));
  acto::MultilinkerSolid<2>::add(o, Vec3(0, 0.5, 0));
  auto& steric = scene.effect<acto::Steric>();
  steric.prepare(o, scene.context(0.004, 16));
  CHECK(steric.contacts<3>().size() >= 4);
  acto::Coordinates f = acto::Coordinates::Zero(o.positions().size());
  steric.add_force(o, f);
  CHECK(f.allFinite());
  CHECK(f.norm() > 0);
  for (const auto& c : steric.contacts<3>()) CHECK(c.force.norm() == Approx(500 * (c.point[1] == c.point[0] ? 0.012 : 0.025)));
  acto::ImplicitEuler integrate({.dt = 0.004});
  for (int s = 0; s < 30; ++s) integrate.step(scene);
  CHECK(o.positions().allFinite());
  CHECK(steric.energy(o) < 1e-12);
}

TEST_CASE("Steric rejects invalid parameters, naming them", "[physics][steric]") {
  CHECK_THROWS_WITH(acto::Steric({.push_stiffness = 0}), Catch::Contains("push_stiffness"));
  CHECK_THROWS_WITH(acto::Steric({.pull_stiffness = -1}), Catch::Contains("pull_stiffness"));
  CHECK_THROWS_WITH(acto::Steric({.range = NAN}), Catch::Contains("range"));
  CHECK_THROWS_WITH(acto::Steric({.fiber_radius = 0}), Catch::Contains("fiber_radius"));
  CHECK_THROWS_AS(acto::CellList<3>().rebuild({}, -1.0), acto::error);
}

}  // namespace physics_steric
