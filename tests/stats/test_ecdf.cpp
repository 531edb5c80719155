// Empirical CDF against numpy searchsorted (fixtures/ecdf.txt) and exact small cases.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "acto/stats/ecdf.hpp"
#include "stats_fixture.hpp"

namespace stats_ecdf {  // each file its own namespace: a folder's files compile as one unit

using Catch::Matchers::Contains;

TEST_CASE("stats/ecdf: sorted values and evaluation equal numpy with ties") {
  const acto::test::StatsFixture f("ecdf.txt");
  const acto::Ecdf F(f.vector("sample"));
  CHECK(F.values() == f.vector("sorted"));
  CHECK(F.evaluate(f.vector("points")) == f.vector("cdf"));  // exact: count / n
  const std::vector<double> p = F.probabilities();
  REQUIRE(p.size() == 60);
  CHECK(p.front() == 1.0 / 60);
  CHECK(p.back() == 1.0);
}

TEST_CASE("stats/ecdf: steps survival and quantiles of a small sample") {
  const acto::Ecdf F(std::vector<double>{3.0, 1.0, 2.0, 2.0});
  CHECK(F.values() == std::vector<double>{1.0, 2.0, 2.0, 3.0});
  CHECK(F.probabilities() == std::vector<double>{0.25, 0.5, 0.75, 1.0});
  CHECK(F(0.5) == 0.0);
  CHECK(F(1.0) == 0.25);  // right-continuous
  CHECK(F(2.0) == 0.75);  // a tie takes its last step
  CHECK(F(2.5) == 0.75);
  CHECK(F(3.0) == 1.0);
  CHECK(F(INFINITY) == 1.0);
  CHECK(F.survival(2.0) == 0.25);
  CHECK(F.survival(-INFINITY) == 1.0);
  CHECK(F.quantile(0.0) == 1.0);
  CHECK(F.quantile(0.25) == 1.0);
  CHECK(F.quantile(0.26) == 2.0);
  CHECK(F.quantile(0.75) == 2.0);
  CHECK(F.quantile(0.76) == 3.0);
  CHECK(F.quantile(1.0) == 3.0);
  // p = 0.3 with n = 10: 0.3 * 10 rounds up to 3.0000000000000004, the answer is still x_(3)
  std::vector<double> ten;
  for (int i = 1; i <= 10; ++i) ten.push_back(i);
  CHECK(acto::Ecdf(ten).quantile(0.3) == 3.0);
  CHECK(acto::Ecdf(ten).quantile(0.7) == 7.0);
}

TEST_CASE("stats/ecdf: a large uniform sample approaches the identity") {
  // Dvoretzky-Kiefer-Wolfowitz: P(sup |F_n - F| > e) <= 2 exp(-2 n e^2); e = 0.01, n = 1e5 -> 4e-9
  acto::RandomStream rng(41, 0, acto::channel::setup, 0);
  std::vector<double> u(100000);
  for (double& v : u) v = rng.uniform();
  const acto::Ecdf F(u);
  double worst = 0;
  for (int i = 0; i <= 100; ++i) worst = std::max(worst, std::abs(F(i / 100.0) - i / 100.0));
  CHECK(worst < 0.01);
}

TEST_CASE("stats/ecdf: bad input throws naming the parameter") {
  REQUIRE_THROWS_AS(acto::Ecdf(std::vector<double>{}), acto::error);
  REQUIRE_THROWS_WITH(acto::Ecdf(std::vector<double>{}), Contains("sample size = 0") && Contains(">= 1"));
  REQUIRE_THROWS_WITH(acto::Ecdf(std::vector<double>{1.0, NAN}), Contains("sample[1] = nan"));
  const acto::Ecdf F(std::vector<double>{1.0});
  REQUIRE_THROWS_WITH(F.quantile(1.5), Contains("probability = 1.5") && Contains("[0, 1]"));
}

}  // namespace stats_ecdf
