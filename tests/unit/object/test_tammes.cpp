// Tammes placements: smallest angles against the published optima (Tammes 1930; Schütte & van
// der Waerden 1951; Danzer 1963; Robinson 1961; Sloane's tables of spherical codes).
#include <catch2/catch.hpp>

#include <cmath>

#include "acto/object/tammes.hpp"

namespace unit_tammes {  // each file its own namespace: a folder's files compile as one unit

namespace {
double min_angle_degrees(const std::vector<acto::Vec3>& p) {
  const double d = acto::min_pairwise_distance<3>(p);
  return 2 * std::asin(d / 2) * 180 / acto::units::pi;
}
}  // namespace

TEST_CASE("Tammes points are unit vectors, as many as asked", "[tammes]") {
  for (int v = 1; v <= 12; ++v) {
    const auto p = acto::tammes_points<3>(v);
    REQUIRE(p.size() == static_cast<std::size_t>(v));
    for (const auto& q : p) CHECK(q.norm() == Approx(1).margin(1e-12));
  }
}

TEST_CASE("Tammes smallest angles match the known optima", "[tammes]") {
  // Optimal smallest angles in degrees; V ≤ 6 and 12 are exact, the others numerical: the
  // optimiser is asked for 0.005° (the published values are given to 1e-4°).
  struct Case { int v; double degrees; double tolerance; };
  const Case cases[] = {{2, 180.0, 1e-9},      {3, 120.0, 1e-9},      {4, 109.4712206, 1e-6},
                        {5, 90.0, 1e-9},       {6, 90.0, 1e-9},       {7, 77.8695421, 5e-3},
                        {8, 74.8584922, 5e-3}, {9, 70.5287794, 5e-3}, {10, 66.1468220, 5e-3},
                        {11, 63.4349488, 5e-3}, {12, 63.4349488, 1e-6}};
  for (const auto& c : cases) {
    INFO("V = " << c.v);
    const double got = min_angle_degrees(acto::tammes_points<3>(c.v));
    CHECK(got == Approx(c.degrees).margin(c.tolerance));
    CHECK(got <= c.degrees + 1e-6);  // never better than the proven optimum
  }
}

TEST_CASE("Tammes placement is deterministic", "[tammes]") {
  const auto a = acto::tammes_points<3>(7), b = acto::tammes_points<3>(7);
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i] == b[i]);
}

TEST_CASE("Tammes in 2D is the regular polygon", "[tammes]") {
  for (int v = 2; v <= 8; ++v) {
    const auto p = acto::tammes_points<2>(v);
    CHECK(acto::min_pairwise_distance<2>(p) == Approx(2 * std::sin(acto::units::pi / v)));
  }
}

TEST_CASE("Tammes rejects an invalid valency, naming it", "[tammes]") {
  CHECK_THROWS_WITH(acto::tammes_points<3>(0), Catch::Contains("valency"));
  CHECK_THROWS_AS(acto::tammes_points<3>(-3), acto::error);
  CHECK_THROWS_AS(acto::tammes_points<3>(65), acto::error);
}

}  // namespace unit_tammes
