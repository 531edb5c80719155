// GaussianKde against scipy.stats.gaussian_kde (fixtures/kde.txt) and against the normal density.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <vector>

#include "acto/stats/kde.hpp"
#include "stats_fixture.hpp"

namespace stats_kde {  // each file its own namespace: a folder's files compile as one unit

using acto::BandwidthRule;
using acto::GaussianKde;
using Catch::Matchers::Contains;

namespace {
GaussianKde make_case(const acto::test::StatsFixture& f, const std::string& name) {
  const std::vector<double> sample = f.vector("sample");
  const std::vector<double> weights = name.starts_with("weighted") ? f.vector("weights")
                                                                   : std::vector<double>{};
  if (name == "factor_0.3") return GaussianKde(sample, 0.3, weights);
  const auto rule = name.ends_with("silverman") ? BandwidthRule::silverman : BandwidthRule::scott;
  return GaussianKde(sample, rule, weights);
}
}  // namespace

TEST_CASE("stats/kde: factor bandwidth and density equal scipy gaussian_kde") {
  const acto::test::StatsFixture f("kde.txt");
  const std::vector<double> grid = f.vector("grid");
  for (const std::string name :
       {"scott", "silverman", "factor_0.3", "weighted_scott", "weighted_silverman"}) {
    INFO("case " << name);
    const GaussianKde kde = make_case(f, name);
    CHECK(std::abs(kde.factor() / f.scalar(name + ".factor") - 1) <= 1e-12);
    CHECK(std::abs(kde.bandwidth() / f.scalar(name + ".bandwidth") - 1) <= 1e-12);
    CHECK(std::abs(kde.neff() / f.scalar(name + ".neff") - 1) <= 1e-12);
    CHECK(acto::test::max_relative_error(kde.evaluate(grid), f.vector(name + ".density")) <= 1e-9);
    CHECK(std::abs(kde.integrate_box(-0.5, 1.0) / f.scalar(name + ".box") - 1) <= 1e-9);
  }
}

TEST_CASE("stats/kde: rules follow Scott and Silverman formulas") {
  CHECK(acto::scott_factor(1000.0) == Approx(std::pow(1000.0, -0.2)).epsilon(1e-15));
  CHECK(acto::silverman_factor(1000.0) == Approx(std::pow(750.0, -0.2)).epsilon(1e-15));
  CHECK(acto::scott_factor(1000.0, 2) == Approx(std::sqrt(0.1)).epsilon(1e-14));  // 1000^(-1/6)
}

TEST_CASE("stats/kde: equal weights give the unweighted estimate") {
  const std::vector<double> x = acto::test::normal_sample(300, 7);
  const std::vector<double> w(x.size(), 3.5);
  const GaussianKde plain(x), weighted(x, BandwidthRule::scott, w);
  CHECK(weighted.bandwidth() == Approx(plain.bandwidth()).epsilon(1e-12));
  for (double v : {-2.0, -0.3, 0.0, 1.1, 2.5}) CHECK(weighted(v) == Approx(plain(v)).epsilon(1e-12));
}

TEST_CASE("stats/kde: large gaussian sample integrates to one and approaches the normal density") {
  // E[p_hat] for a N(0,1) sample is exactly the N(0, 1 + h^2) density. At n = 1e5, Scott's
  // h = 0.1 and the sampling std of p_hat(0) is sqrt(phi(0) / (n h 2 sqrt(pi))) = 0.0034: the
  // tolerance 0.015 is 4.4 of those (the seed is fixed, so the test is deterministic).
  const std::vector<double> x = acto::test::normal_sample(100000, 11);
  const GaussianKde kde(x);
  CHECK(kde.factor() == Approx(0.1).epsilon(1e-12));
  CHECK(kde.integrate_box(-INFINITY, INFINITY) == Approx(1.0).epsilon(1e-10));  // 1e5 terms
  const double var = 1.0 + kde.bandwidth() * kde.bandwidth();
  double worst = 0;
  for (int i = -60; i <= 60; ++i) {
    const double v = i * 0.05;
    const double normal = std::exp(-0.5 * v * v / var) / std::sqrt(2 * std::numbers::pi * var);
    worst = std::max(worst, std::abs(kde(v) - normal));
  }
  CHECK(worst < 0.015);

  // trapezoid rule over the default grid (3 bandwidths beyond the extremes) of a smaller sample
  const std::vector<double> y = acto::test::normal_sample(2000, 12);
  const GaussianKde small(y);
  const std::vector<double> grid = small.grid(2001);
  const std::vector<double> p = small.evaluate(grid);
  double integral = 0;
  for (std::size_t i = 1; i < grid.size(); ++i)
    integral += 0.5 * (p[i] + p[i - 1]) * (grid[i] - grid[i - 1]);
  // the grid misses the kernels' tails beyond 3 h: 2 Phi(-3) / n = 1.3e-6 of the mass
  const double inside = small.integrate_box(grid.front(), grid.back());
  CHECK(inside == Approx(1.0 - 2 * 0.0013498980316301 / 2000).epsilon(2e-7));
  CHECK(integral == Approx(inside).epsilon(1e-8));
  CHECK(grid.front() == Approx(*std::min_element(y.begin(), y.end()) - 3 * small.bandwidth()));
  CHECK(grid.back() == Approx(*std::max_element(y.begin(), y.end()) + 3 * small.bandwidth()));
  CHECK(small(grid.back() + 1e3) == 0.0);  // every kernel underflows this far out
}

TEST_CASE("stats/kde: bad input throws naming the parameter") {
  const std::vector<double> x{1.0, 2.0, 4.0};
  REQUIRE_THROWS_AS(GaussianKde(std::vector<double>{}), acto::error);
  REQUIRE_THROWS_WITH(GaussianKde(std::vector<double>{}), Contains("sample size = 0") && Contains(">= 2"));
  REQUIRE_THROWS_WITH(GaussianKde(std::vector<double>{1.0}), Contains("sample size = 1"));
  REQUIRE_THROWS_WITH(GaussianKde(std::vector<double>{2.0, 2.0, 2.0}),
                      Contains("bandwidth = 0") && Contains("zero variance"));
  REQUIRE_THROWS_WITH(GaussianKde(x, 0.0), Contains("bandwidth factor = 0") && Contains("> 0"));
  REQUIRE_THROWS_WITH(GaussianKde(x, -1.0), Contains("bandwidth factor = -1"));
  REQUIRE_THROWS_WITH(GaussianKde(x, std::nan("")), Contains("bandwidth factor = nan"));
  REQUIRE_THROWS_WITH(GaussianKde(std::vector<double>{1.0, NAN, 3.0}),
                      Contains("sample[1] = nan") && Contains("finite"));
  REQUIRE_THROWS_WITH(GaussianKde(x, BandwidthRule::scott, std::vector<double>{1.0, 2.0}),
                      Contains("weights size = 2") && Contains("3"));
  REQUIRE_THROWS_WITH(GaussianKde(x, BandwidthRule::scott, std::vector<double>{1.0, -2.0, 1.0}),
                      Contains("weights[1] = -2") && Contains(">= 0"));
  REQUIRE_THROWS_WITH(GaussianKde(x, BandwidthRule::scott, std::vector<double>{0.0, 0.0, 0.0}),
                      Contains("weights sum = 0"));
  REQUIRE_THROWS_WITH(GaussianKde(x, BandwidthRule::scott, std::vector<double>{0.0, 5.0, 0.0}),
                      Contains("effective sample size = 1"));
  REQUIRE_THROWS_WITH(GaussianKde(x).grid(1), Contains("grid points = 1"));
}

}  // namespace stats_kde
