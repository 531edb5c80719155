// The statistics of collect's bands: Student's t quantiles against their closed forms (Boost.Math,
// acto/stats/student_t.hpp) and mean_band against a sample worked by hand.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>
#include <vector>

#include "acto/core/error.hpp"
#include "acto/stats/mean_band.hpp"
#include "acto/stats/student_t.hpp"

namespace bands_test {

TEST_CASE("student_t_quantile: the closed forms of 1 and 2 degrees of freedom, and the normal limit", "[campaign]") {
  for (const double p : {0.6, 0.9, 0.95, 0.975}) {
    INFO("p = " << p);
    // ν = 1 (Cauchy): tan(π(p − 1/2)); ν = 2: (2p − 1)/√(2p(1 − p)).
    CHECK(acto::student_t_quantile(p, 1) == Approx(std::tan(std::numbers::pi * (p - 0.5))).epsilon(1e-14));
    CHECK(acto::student_t_quantile(p, 2) == Approx((2 * p - 1) / std::sqrt(2 * p * (1 - p))).epsilon(1e-14));
    CHECK(acto::student_t_quantile(1 - p, 1) == Approx(-acto::student_t_quantile(p, 1)).epsilon(1e-14));  // symmetric
  }
  // Many degrees of freedom: the normal quantile z(0.95) = 1.6448536269514722, plus g1(z)/ν
  // (Cornish-Fisher: g1 = (z³ + z)/4).
  const double z = 1.6448536269514722, nu = 1e5;
  CHECK(acto::student_t_quantile(0.95, nu) == Approx(z + (z * z * z + z) / 4 / nu).epsilon(1e-9));
  CHECK_THROWS_AS(acto::student_t_quantile(1.0, 3), acto::error);
  CHECK_THROWS_AS(acto::student_t_quantile(0.95, 0), acto::error);
}

TEST_CASE("mean_band: mean, sample sd and 90% band of a sample, one value has no spread, none no mean", "[campaign]") {
  const std::vector<double> x = {1, 2, 4, 5};  // mean 3, Σ(x − 3)² = 10, sd √(10/3)
  const acto::MeanBand b = acto::mean_band(x);
  CHECK(b.n == 4);
  CHECK(b.mean == 3);
  CHECK(b.sd == Approx(std::sqrt(10.0 / 3)).epsilon(1e-15));
  const double half = acto::student_t_quantile(0.95, 3) * std::sqrt(10.0 / 3) / 2;
  CHECK(acto::student_t_quantile(0.95, 3) == Approx(2.3533634348018233).epsilon(1e-14));
  CHECK(b.lo == Approx(3 - half).epsilon(1e-15));
  CHECK(b.hi == Approx(3 + half).epsilon(1e-15));
  const std::vector<double> one = {2.5};
  const acto::MeanBand single = acto::mean_band(one);
  CHECK(single.mean == 2.5);
  CHECK(std::isnan(single.sd));
  CHECK(std::isnan(single.lo));
  CHECK(std::isnan(acto::mean_band(std::vector<double>{}).mean));
  CHECK_THROWS_AS(acto::mean_band(std::vector<double>{1, std::nan("")}), acto::error);
  CHECK_THROWS_AS(acto::mean_band(x, 1.0), acto::error);
}

}  // namespace bands_test
