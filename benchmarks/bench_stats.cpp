// Cost of the stats/ module: KDE evaluation, PMF, Welch PSD, FFT (radix-2 and Bluestein),
// correlation matrix, ECDF. Inputs are seeded (acto::RandomStream), sizes as in a long run's
// analysis: 1e4..1e5 samples of an order parameter, 2^16-sample time signals.
#include <benchmark/benchmark.h>

#include <Eigen/Core>
#include <complex>
#include <vector>

#include "acto/core/random.hpp"
#include "acto/stats.hpp"

namespace {
std::vector<double> gaussian(std::size_t n, std::uint64_t seed) {
  acto::RandomStream rng(seed, 0, acto::channel::setup, 0);
  std::vector<double> x(n);
  for (double& v : x) v = rng.gaussian();
  return x;
}

void bm_kde_evaluate(benchmark::State& state) {  // sample size n, 200 grid points
  const acto::GaussianKde kde(gaussian(static_cast<std::size_t>(state.range(0)), 1));
  const std::vector<double> grid = kde.grid(200);
  for (auto _ : state) benchmark::DoNotOptimize(kde.evaluate(grid));
  state.SetItemsProcessed(state.iterations() * state.range(0) * 200);
}
BENCHMARK(bm_kde_evaluate)->Arg(1000)->Arg(10000)->Arg(100000)->Unit(benchmark::kMillisecond);

void bm_pmf(benchmark::State& state) {  // construction + 200-point PMF
  const std::vector<double> x = gaussian(static_cast<std::size_t>(state.range(0)), 2);
  for (auto _ : state) benchmark::DoNotOptimize(acto::potential_of_mean_force(x));
}
BENCHMARK(bm_pmf)->Arg(10000)->Unit(benchmark::kMillisecond);

void bm_welch(benchmark::State& state) {  // signal length, default options (nperseg 256)
  const std::vector<double> x = gaussian(static_cast<std::size_t>(state.range(0)), 3);
  for (auto _ : state) benchmark::DoNotOptimize(acto::welch(x, {.fs = 250.0}));
  state.SetItemsProcessed(state.iterations() * state.range(0));
}
BENCHMARK(bm_welch)->Arg(1 << 16)->Arg(1 << 20)->Unit(benchmark::kMillisecond);

void bm_fft(benchmark::State& state) {  // length: powers of two radix-2, others Bluestein
  const std::vector<double> re = gaussian(static_cast<std::size_t>(state.range(0)), 4);
  std::vector<std::complex<double>> z(re.begin(), re.end());
  for (auto _ : state) benchmark::DoNotOptimize(acto::fft(z));
}
BENCHMARK(bm_fft)->Arg(256)->Arg(1000)->Arg(1024)->Arg(4096)->Arg(4097)->Unit(benchmark::kMicrosecond);

void bm_correlation(benchmark::State& state) {  // 10^4 observations of m order parameters
  const auto m = static_cast<Eigen::Index>(state.range(0));
  const std::vector<double> v = gaussian(static_cast<std::size_t>(10000 * m), 5);
  const Eigen::MatrixXd data = Eigen::Map<const Eigen::MatrixXd>(v.data(), 10000, m);
  for (auto _ : state) benchmark::DoNotOptimize(acto::correlation_matrix(data));
}
BENCHMARK(bm_correlation)->Arg(20)->Unit(benchmark::kMillisecond);

void bm_ecdf(benchmark::State& state) {  // construction (sort) and 1000 evaluations
  const std::vector<double> x = gaussian(static_cast<std::size_t>(state.range(0)), 6);
  std::vector<double> points;
  for (int i = 0; i < 1000; ++i) points.push_back(-4.0 + 0.008 * i);
  for (auto _ : state) {
    const acto::Ecdf F(x);
    benchmark::DoNotOptimize(F.evaluate(points));
  }
}
BENCHMARK(bm_ecdf)->Arg(100000)->Unit(benchmark::kMillisecond);
}  // namespace

BENCHMARK_MAIN();
