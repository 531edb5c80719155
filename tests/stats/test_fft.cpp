// fft/ifft against numpy.fft.fft (fixtures/fft.txt) and a long-double direct DFT.
#include <catch2/catch.hpp>

#include <cmath>
#include <complex>
#include <numbers>
#include <string>
#include <vector>

#include "acto/stats/fft.hpp"
#include "stats_fixture.hpp"

namespace stats_fft {  // each file its own namespace: a folder's files compile as one unit

namespace {
std::vector<std::complex<double>> complex_column(const Eigen::MatrixXd& m) {
  std::vector<std::complex<double>> z;
  for (Eigen::Index i = 0; i < m.rows(); ++i) z.emplace_back(m(i, 0), m(i, 1));
  return z;
}
double max_abs(const std::vector<std::complex<double>>& z) {
  double m = 0;
  for (const auto& v : z) m = std::max(m, std::abs(v));
  return m;
}
}  // namespace

TEST_CASE("stats/fft: equals numpy fft for radix-2 and Bluestein lengths") {
  const acto::test::StatsFixture f("fft.txt");
  for (int n : {1, 2, 3, 7, 16, 60, 97, 256}) {
    INFO("n = " << n);
    // (built with append: GCC 12 gives a false -Wrestrict on "n" + std::to_string(n))
    std::string key = std::to_string(n);
    key.insert(0, 1, 'n');
    const auto x = complex_column(f.matrix(key + ".in"));
    const auto want = complex_column(f.matrix(key + ".out"));
    const auto got = acto::fft(x);
    REQUIRE(got.size() == want.size());
    double worst = 0;  // per element, relative to |X_k|
    for (std::size_t k = 0; k < got.size(); ++k)
      worst = std::max(worst, std::abs(got[k] - want[k]) / std::abs(want[k]));
    CHECK(worst <= 1e-9);
    const auto back = acto::ifft(got);
    double round_trip = 0;
    for (std::size_t k = 0; k < back.size(); ++k)
      round_trip = std::max(round_trip, std::abs(back[k] - x[k]));
    CHECK(round_trip <= 1e-13 * max_abs(x));
  }
}

TEST_CASE("stats/fft: every length up to 70 equals a direct DFT") {
  for (std::size_t n = 1; n <= 70; ++n) {
    INFO("n = " << n);
    std::vector<std::complex<double>> x(n);
    for (std::size_t j = 0; j < n; ++j)
      x[j] = {std::sin(0.37 * double(j) + 0.1), std::cos(1.3 * double(j) * double(j))};
    const auto got = acto::fft(x);
    double worst = 0;
    for (std::size_t k = 0; k < n; ++k) {
      std::complex<long double> sum = 0;
      for (std::size_t j = 0; j < n; ++j) {
        const long double phase = -2.0L * std::numbers::pi_v<long double> *
                                  static_cast<long double>((j * k) % n) / static_cast<long double>(n);
        sum += std::complex<long double>(x[j].real(), x[j].imag()) *
               std::complex<long double>(std::cos(phase), std::sin(phase));
      }
      worst = std::max(worst, std::abs(got[k] - std::complex<double>(double(sum.real()),
                                                                   double(sum.imag()))));
    }
    CHECK(worst <= 1e-13 * double(n) * max_abs(x));
  }
  REQUIRE_THROWS_AS(acto::fft(std::vector<std::complex<double>>{}), acto::error);
  REQUIRE_THROWS_WITH(acto::fft(std::vector<std::complex<double>>{}),
                      Catch::Matchers::Contains("fft length = 0"));
}

}  // namespace stats_fft
