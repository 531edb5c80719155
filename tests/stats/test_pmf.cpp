// U = -ln P from a kernel density estimate: against SciPy (fixtures/kde.txt) and a harmonic well.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "acto/stats/pmf.hpp"
#include "stats_fixture.hpp"

namespace stats_pmf {  // each file its own namespace: a folder's files compile as one unit

using Catch::Matchers::Contains;

TEST_CASE("stats/pmf: minus log of the scipy density plain and shifted to a zero minimum") {
  const acto::test::StatsFixture f("kde.txt");
  const acto::GaussianKde kde(f.vector("sample"));
  const std::vector<double> grid = f.vector("grid");
  const acto::Pmf plain = acto::potential_of_mean_force(kde, grid);
  CHECK(plain.xi == grid);
  CHECK(acto::test::max_relative_error(plain.density, f.vector("scott.density")) <= 1e-9);
  CHECK(acto::test::max_relative_error(plain.energy, f.vector("scott.pmf")) <= 1e-9);
  const acto::Pmf shifted = acto::potential_of_mean_force(kde, grid, {.zero_minimum = true});
  // U is O(1..10) kT: an absolute floor of 1 kT stands for the values near the zero minimum
  CHECK(acto::test::max_relative_error(shifted.energy, f.vector("scott.pmf_zero_min"), 1.0) <= 1e-9);
  CHECK(*std::min_element(shifted.energy.begin(), shifted.energy.end()) == 0.0);
}

TEST_CASE("stats/pmf: gaussian sample gives a harmonic well") {
  // N(0, s^2) sample, s = 0.5: E[p_hat] is the N(0, s^2 + h^2) density, so U(xi) - U(0) =
  // xi^2 / (2 (s^2 + h^2)). The relative sampling error of p_hat at 2 s is about 0.023 for
  // n = 1e5 (sqrt(1 / (n h 2 sqrt(pi) p))), i.e. 0.023 kT in U: the tolerance 0.1 kT is 4 of those.
  const double s = 0.5;
  const std::vector<double> x = acto::test::normal_sample(100000, 21, s);
  const acto::GaussianKde kde(x);
  std::vector<double> grid;
  for (int i = -40; i <= 40; ++i) grid.push_back(i * 2 * s / 40);
  const acto::Pmf pmf = acto::potential_of_mean_force(kde, grid, {.zero_minimum = true});
  const double var = s * s + kde.bandwidth() * kde.bandwidth();
  const double u0 = pmf.energy[40];
  double worst = 0;
  for (std::size_t i = 0; i < grid.size(); ++i)
    worst = std::max(worst, std::abs(pmf.energy[i] - u0 - grid[i] * grid[i] / (2 * var)));
  CHECK(worst < 0.1);
  CHECK(u0 < 0.02);  // the minimum (0) is at the centre, within sampling noise

  // the sample overload: Scott's rule on 200 points from min - 3h to max + 3h
  const acto::Pmf whole = acto::potential_of_mean_force(x, 200, acto::BandwidthRule::scott,
                                                        {.zero_minimum = true});
  REQUIRE(whole.xi.size() == 200);
  CHECK(whole.xi.front() == Approx(*std::min_element(x.begin(), x.end()) - 3 * kde.bandwidth()));
  const auto lowest = std::min_element(whole.energy.begin(), whole.energy.end());
  CHECK(*lowest == 0.0);
  CHECK(std::abs(whole.xi[static_cast<std::size_t>(lowest - whole.energy.begin())]) < 0.1);
}

TEST_CASE("stats/pmf: zero density gives plus infinity and is left out of the minimum") {
  const std::vector<double> p{0.0, 0.5, 0.25, 0.0};
  const std::vector<double> u = acto::pmf_from_density(p);
  CHECK(u[0] == std::numeric_limits<double>::infinity());
  CHECK(u[1] == Approx(std::log(2.0)));
  CHECK(u[3] == std::numeric_limits<double>::infinity());
  const std::vector<double> z = acto::pmf_from_density(p, {.zero_minimum = true});
  CHECK(z[1] == 0.0);
  CHECK(z[2] == Approx(std::log(2.0)));
  CHECK(std::isinf(z[0]));
  const std::vector<double> none = acto::pmf_from_density(std::vector<double>{0.0, 0.0},
                                                          {.zero_minimum = true});
  CHECK((std::isinf(none[0]) && std::isinf(none[1])));
  // far from a sample every kernel underflows: P = 0 exactly, U = +inf
  const acto::GaussianKde kde(std::vector<double>{0.0, 1.0, 2.0});
  const acto::Pmf far = acto::potential_of_mean_force(kde, std::vector<double>{1.0, 1e4});
  CHECK(std::isfinite(far.energy[0]));
  CHECK(far.energy[1] == std::numeric_limits<double>::infinity());
}

TEST_CASE("stats/pmf: bad density throws naming the value") {
  REQUIRE_THROWS_AS(acto::pmf_from_density(std::vector<double>{0.1, -0.2}), acto::error);
  REQUIRE_THROWS_WITH(acto::pmf_from_density(std::vector<double>{0.1, -0.2}),
                      Contains("density[1] = -0.2") && Contains(">= 0"));
  REQUIRE_THROWS_WITH(acto::pmf_from_density(std::vector<double>{NAN}), Contains("density[0] = nan"));
  const acto::GaussianKde kde(std::vector<double>{0.0, 1.0, 2.0});
  REQUIRE_THROWS_WITH(acto::potential_of_mean_force(kde, std::vector<double>{}),
                      Contains("grid size = 0"));
  REQUIRE_THROWS_WITH(acto::potential_of_mean_force(std::vector<double>{}), Contains("sample size = 0"));
}

}  // namespace stats_pmf
