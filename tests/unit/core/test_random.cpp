// The same seed gives the same trajectory, bit for bit; another seed another one.
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <vector>

#include <acto/mechanics.hpp>

namespace unit_reproducibility {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
Coordinates run(std::uint64_t seed, int steps, Solver solver = Solver::bicgstab) {
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = seed}, Bending{},
                                                          Confinement<Box<3>>(Box<3>(1.0), 100.0), Brownian{});
  place_fibers(scene.objects(), 50, FiberParameters{}, Box<3>(1.0), seed);
  ImplicitEuler integrator({.dt = 0.004, .solver = solver});
  for (int i = 0; i < steps; ++i) integrator.step(scene);
  CHECK(scene.step_count() == static_cast<std::uint64_t>(steps));
  CHECK(scene.time() == Approx(0.004 * steps));
  return scene.objects().positions();
}
}  // namespace

TEST_CASE("same seed, same trajectory bit for bit", "[unit][random]") {
  const Coordinates a = run(42, 30), b = run(42, 30), c = run(43, 30);
  REQUIRE(a.size() == b.size());
  CHECK(std::memcmp(a.data(), b.data(), sizeof(double) * static_cast<std::size_t>(a.size())) == 0);
  CHECK((a - c).norm() > 1e-3);
  // Conjugate gradients too; its trajectory is another one (the same within the tolerance).
  const Coordinates d = run(42, 30, Solver::conjugate_gradient), e = run(42, 30, Solver::conjugate_gradient);
  CHECK(std::memcmp(d.data(), e.data(), sizeof(double) * static_cast<std::size_t>(d.size())) == 0);
  CHECK((a - d).norm() > 0);
}

TEST_CASE("random streams: independent names give independent draws, moments are right", "[unit][random]") {
  RandomStream a(1, 0, 5, 0), b(1, 0, 5, 1), c(1, 1, 5, 0), a2(1, 0, 5, 0);
  CHECK(a.next_u64() != b.next_u64());
  CHECK(a2.next_u64() != c.next_u64());
  RandomStream r(9, 3, 2, 1);
  const int n = 200000;
  double s = 0, s2 = 0, e = 0, u = 0;
  for (int i = 0; i < n; ++i) {
    const double g = r.gaussian();
    s += g;
    s2 += g * g;
    e += r.exponential();
    u += r.uniform();
  }
  // Standard errors: 1/√n = 0.0022 for the means, √(2/n) = 0.0032 for the variance.
  CHECK(std::abs(s / n) < 0.011);
  CHECK(std::abs(s2 / n - 1) < 0.016);
  CHECK(std::abs(e / n - 1) < 0.011);
  CHECK(std::abs(u / n - 0.5) < 0.0033);
  std::uint64_t total = 0;
  for (int i = 0; i < 20000; ++i) total += r.poisson(3.5);
  CHECK(std::abs(static_cast<double>(total) / 20000 - 3.5) < 0.06);  // σ/√n = 0.013
}

TEST_CASE("gaussian deviates follow the normal law, tails included", "[unit][random]") {
  // The ziggurat's table: strips of decreasing width from the base's V/f(R) to 0 at the top.
  const auto& z = detail::NormalZiggurat::table();
  CHECK(z.x(1) == detail::NormalZiggurat::tail_start);
  CHECK(z.x(detail::NormalZiggurat::strips) == 0);
  for (int i = 0; i < detail::NormalZiggurat::strips; ++i) CHECK(z.x(i + 1) < z.x(i));
  // Each strip has the area V: x_i (f(x_{i+1}) − f(x_i)) = V (the last one closes at f(0) = 1).
  const auto f = [](double x) { return std::exp(-0.5 * x * x); };
  CHECK(z.x(detail::NormalZiggurat::strips - 1) * (1 - f(z.x(detail::NormalZiggurat::strips - 1))) ==
        Approx(detail::NormalZiggurat::strip_area).epsilon(1e-6));

  RandomStream r(7, 11, 3, 5);
  const int n = 1000000;
  std::vector<double> g(n);
  for (double& v : g) v = r.gaussian();
  double s2 = 0, s4 = 0;
  int beyond_tail = 0, beyond_one = 0;
  for (double v : g) {
    s2 += v * v;
    s4 += v * v * v * v;
    beyond_tail += std::abs(v) > detail::NormalZiggurat::tail_start;
    beyond_one += std::abs(v) > 1;
  }
  // Standard errors at n = 10⁶: variance √2/√n = 0.0014, fourth moment √96/√n = 0.0098.
  CHECK(std::abs(s2 / n - 1) < 0.007);
  CHECK(std::abs(s4 / n - 3) < 0.05);
  // P(|g| > R) = erfc(R/√2) = 5.76e-4: 576 ± 24 expected; P(|g| > 1) = 0.3173: 317311 ± 465.
  CHECK(std::abs(beyond_tail - n * std::erfc(detail::NormalZiggurat::tail_start / std::sqrt(2.0))) < 5 * 24);
  CHECK(std::abs(beyond_one - n * std::erfc(1 / std::sqrt(2.0))) < 5 * 465);
  // Kolmogorov–Smirnov against Φ: D < 1.95/√n rejects a correct sampler once in a thousand.
  std::sort(g.begin(), g.end());
  double d = 0;
  for (int i = 0; i < n; ++i) {
    const double phi = 0.5 * std::erfc(-g[static_cast<std::size_t>(i)] / std::sqrt(2.0));
    d = std::max({d, std::abs(phi - static_cast<double>(i) / n), std::abs(phi - static_cast<double>(i + 1) / n)});
  }
  CHECK(d < 1.95 / std::sqrt(static_cast<double>(n)));
}

}  // namespace unit_reproducibility
