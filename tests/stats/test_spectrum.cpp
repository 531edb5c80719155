// Welch PSD against scipy.signal.welch (fixtures/welch.txt) and analytic spectra.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "acto/stats/spectrum.hpp"
#include "stats_fixture.hpp"

namespace stats_spectrum {  // each file its own namespace: a folder's files compile as one unit

using acto::WelchOptions;
using Catch::Matchers::Contains;

namespace {
double integral(const acto::Spectrum& s) {  // Σ P df, df = f_1 − f_0
  double sum = 0;
  for (double p : s.power) sum += p;
  return sum * (s.frequencies[1] - s.frequencies[0]);
}
double population_variance(const std::vector<double>& x) {
  double mean = 0, ss = 0;
  for (double v : x) mean += v;
  mean /= double(x.size());
  for (double v : x) ss += (v - mean) * (v - mean);
  return ss / double(x.size());
}
void check_against(const acto::test::StatsFixture& f, const std::string& name,
                   const std::vector<double>& x, const WelchOptions& options) {
  INFO("case " << name);
  const acto::Spectrum s = acto::welch(x, options);
  const std::vector<double> want = f.vector(name + ".pxx");
  CHECK(acto::test::max_relative_error(s.frequencies, f.vector(name + ".f")) <= 1e-12);
  // relative to each bin, with a floor of 1e-13 of the peak for bins that are pure round-off
  // (the DC bin of a boxcar window after removing the mean is 1e-31 in SciPy)
  const double peak = *std::max_element(want.begin(), want.end());
  CHECK(acto::test::max_relative_error(s.power, want, 1e-13 * peak) <= 1e-9);
}
}  // namespace

TEST_CASE("stats/spectrum: welch equals scipy signal welch") {
  const acto::test::StatsFixture f("welch.txt");
  const std::vector<double> x = f.vector("signal");
  const double fs = f.scalar("fs");
  using acto::Detrend;
  check_against(f, "default", x, {.fs = fs});
  check_against(f, "nperseg_100", x, {.fs = fs, .nperseg = 100});
  check_against(f, "overlap_10", x, {.fs = fs, .nperseg = 64, .noverlap = 10});
  check_against(f, "nfft_300", x, {.fs = fs, .nperseg = 128, .nfft = 300});
  check_against(f, "nfft_301", x, {.fs = fs, .nperseg = 128, .nfft = 301});
  check_against(f, "linear", x, {.fs = fs, .nperseg = 200, .detrend = Detrend::linear});
  check_against(f, "no_detrend", x, {.fs = fs, .nperseg = 128, .detrend = Detrend::none});
  check_against(f, "spectrum", x,
                {.fs = fs, .nperseg = 128, .scaling = acto::SpectralScaling::spectrum});
  check_against(f, "boxcar", x, {.fs = fs, .nperseg = 128, .window = acto::SpectralWindow::boxcar});
  check_against(f, "odd_127", x, {.fs = fs, .nperseg = 127});
  // shorter than 256 samples: the default nperseg is the signal length
  check_against(f, "short", f.vector("short_signal"), {.fs = fs});
}

TEST_CASE("stats/spectrum: white noise is flat at two sigma squared over fs") {
  // one-sided PSD of white noise of variance s^2 sampled at fs: 2 s^2 / fs. With 2^16 samples,
  // 511 Hann segments of 256: each bin has a relative std of about 1/sqrt(511 * 0.95), the mean
  // over 127 interior bins about 0.4 %: tolerance 2 %.
  const double s = 1.5, fs = 20.0;
  const std::vector<double> x = acto::test::normal_sample(1 << 16, 51, s);
  const acto::Spectrum p = acto::welch(x, {.fs = fs});
  REQUIRE(p.power.size() == 129);
  CHECK(p.frequencies.back() == fs / 2);
  double mean = 0;
  for (std::size_t k = 1; k + 1 < p.power.size(); ++k) mean += p.power[k];
  mean /= double(p.power.size() - 2);
  CHECK(mean == Approx(2 * s * s / fs).epsilon(0.02));
  // Parseval: the integral of the PSD is the variance (same sampling error)
  CHECK(integral(p) == Approx(s * s).epsilon(0.02));
  CHECK(integral(p) == Approx(population_variance(x)).epsilon(0.02));
}

TEST_CASE("stats/spectrum: Parseval is exact for one boxcar segment") {
  // one segment, rectangular window, mean removed: Σ P df = (1/n) Σ (x - mean)^2 exactly
  for (std::size_t n : {64u, 75u}) {  // radix-2 and Bluestein
    INFO("n = " << n);
    const std::vector<double> x = acto::test::normal_sample(n, 52 + n);
    const acto::Spectrum p = acto::welch(
        x, {.fs = 3.0, .nperseg = n, .window = acto::SpectralWindow::boxcar});
    CHECK(integral(p) == Approx(population_variance(x)).epsilon(1e-12));
  }
}

TEST_CASE("stats/spectrum: a sine peaks at its frequency with its power") {
  const double fs = 100.0;
  for (double f0 : {12.5, 13.3}) {  // on a bin (12.5 = 32 fs / 256) and between bins
    INFO("f0 = " << f0);
    std::vector<double> x(20000);
    for (std::size_t j = 0; j < x.size(); ++j)
      x[j] = 2.0 * std::sin(2 * std::numbers::pi * f0 * double(j) / fs);
    const acto::Spectrum p = acto::welch(x, {.fs = fs});
    const auto peak = std::max_element(p.power.begin(), p.power.end());
    const double f_peak = p.frequencies[std::size_t(peak - p.power.begin())];
    const double df = fs / 256;
    CHECK(std::abs(f_peak - f0) <= df / 2);
    if (f0 == 12.5) CHECK(f_peak == 12.5);
    // the sine's power A^2 / 2 = 2, spread by the window over a few bins
    CHECK(integral(p) == Approx(2.0).epsilon(0.01));
  }
}

TEST_CASE("stats/spectrum: a one-sample signal has one zero bin as scipy") {
  const acto::Spectrum p = acto::welch(std::vector<double>{3.0}, {.fs = 2.0});
  CHECK(p.frequencies == std::vector<double>{0.0});
  CHECK(p.power == std::vector<double>{0.0});
}

TEST_CASE("stats/spectrum: bad input throws naming the parameter") {
  const std::vector<double> x(100, 1.0);
  REQUIRE_THROWS_AS(acto::welch(std::vector<double>{}), acto::error);
  REQUIRE_THROWS_WITH(acto::welch(std::vector<double>{}), Contains("signal size = 0"));
  REQUIRE_THROWS_WITH(acto::welch(x, {.fs = -2.0}), Contains("fs = -2") && Contains("> 0"));
  REQUIRE_THROWS_WITH(acto::welch(x, {.fs = 0.0}), Contains("fs = 0"));
  REQUIRE_THROWS_WITH(acto::welch(x, {.nperseg = 101}),
                      Contains("nperseg = 101") && Contains("signal length 100"));
  REQUIRE_THROWS_WITH(acto::welch(x, {.nperseg = 50, .noverlap = 50}),
                      Contains("noverlap = 50") && Contains("< nperseg = 50"));
  REQUIRE_THROWS_WITH(acto::welch(x, {.nperseg = 50, .nfft = 49}),
                      Contains("nfft = 49") && Contains(">= nperseg = 50"));
  std::vector<double> bad(x);
  bad[7] = INFINITY;
  REQUIRE_THROWS_WITH(acto::welch(bad), Contains("signal[7] = inf") && Contains("finite"));
}

}  // namespace stats_spectrum
