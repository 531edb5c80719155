// Fiber dynamics against analytic targets (docs/validation.md): centre-of-mass diffusion, bending
// relaxation of the first free–free mode, confinement.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include <acto/mechanics.hpp>

namespace physics_fiber_dynamics {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

TEMPLATE_TEST_CASE_SIG("fiber centre of mass diffuses with D = kT/ξ", "[physics][diffusion]", ((int D), D), 2, 3) {
#ifdef ACTO_SANITIZED
  const int fibers = 60;
#else
  const int fibers = 300;
#endif
  Scene<D, Bending, Brownian> scene({.medium = {}, .seed = 21}, Bending{}, Brownian{});
  for (int f = 0; f < fibers; ++f) {
    Vec<D> start = Vec<D>::Zero(), dir = Vec<D>::Zero();
    start[0] = 3.0 * f;
    dir[D - 1] = 1;
    scene.objects().add_fiber(FiberParameters{}, start, dir);
  }
  ImplicitEuler integrator({.dt = 0.004});
  auto centre = [&](int f) {
    const auto fiber = scene.objects().fiber(static_cast<std::size_t>(f));
    Vec<D> c = Vec<D>::Zero();
    for (int i = 0; i < fiber.num_points(); ++i) c += fiber.point(i) / fiber.num_points();
    return c;
  };
  // Non-overlapping windows of 25 steps (0.1 s): each gives an independent displacement.
  const int windows = 20, window = 25;
  double msd = 0;
  for (int w = 0; w < windows; ++w) {
    std::vector<Vec<D>> start(static_cast<std::size_t>(fibers));
    for (int f = 0; f < fibers; ++f) start[static_cast<std::size_t>(f)] = centre(f);
    for (int s = 0; s < window; ++s) integrator.step(scene);
    for (int f = 0; f < fibers; ++f) msd += (centre(f) - start[static_cast<std::size_t>(f)]).squaredNorm();
  }
  const double samples = double(windows) * fibers;
  msd /= samples;
  const double xi = scene.objects().fiber(0).drag();
  const double expected = 2 * D * (units::kT_default / xi) * window * 0.004;
  // The squared displacement of one sample has relative spread √(2/D): 4 standard errors.
  const double tolerance = 4 * std::sqrt(2.0 / D / samples);
  INFO("MSD " << msd << " µm², expected " << expected << " (tolerance " << tolerance * 100 << "%)");
  CHECK(std::abs(msd / expected - 1) < tolerance);
}

namespace {
// Relaxation rate of the first free–free mode of a fiber of n segments, over beam theory.
double bending_rate_ratio(int n) {
  // Euler–Bernoulli beam with free ends in a viscous medium (Wiggins et al., Phys. Rev. Lett. 80,
  // 3879, 1998): y(s, t) = φ₁(s) exp(−κ q₁⁴ t / ζ), ζ = ξ/L the drag per length.
  const double length = 1.0, q = 4.730040745 / length, kappa = 0.075;
  FiberParameters p{.length = length, .segmentation = length / n, .rigidity = kappa, .radius = 0.0125};
  const double sigma = (std::cosh(q * length) - std::cos(q * length)) / (std::sinh(q * length) - std::sin(q * length));
  auto mode = [&](double s) { return std::cosh(q * s) + std::cos(q * s) - sigma * (std::sinh(q * s) + std::sin(q * s)); };
  std::vector<Vec3> points;
  for (int i = 0; i <= n; ++i) {
    const double s = length * i / n;
    points.emplace_back(s, 1e-3 * length * mode(s), 0);  // small amplitude: linear regime
  }
  Scene<3, Bending> scene({.medium = {}, .seed = 1}, Bending{});
  scene.objects().add_fiber(p, points);
  const double rate = kappa * std::pow(q, 4) / (scene.objects().fiber(0).drag() / length);
  // λτ = 0.002: the backward-Euler rate error (≈ λτ/2) is 0.1%.
  const double dt = 0.002 / rate;
  ImplicitEuler integrator({.dt = dt, .tolerance = 1e-8});
  auto amplitude = [&] {
    double num = 0, den = 0;
    const auto f = scene.objects().fiber(0);
    for (int i = 0; i <= n; ++i) {
      const double m = mode(length * i / n);
      num += f.point(i)[1] * m;
      den += m * m;
    }
    return num / den;
  };
  const double a0 = amplitude();
  const int steps = 500;  // one relaxation time
  for (int s = 0; s < steps; ++s) integrator.step(scene);
  return -std::log(amplitude() / a0) / (steps * dt) / rate;
}
}  // namespace

TEST_CASE("a bent fiber relaxes at the rate of the first free–free mode, q₁L = 4.730", "[physics][bending]") {
  // The chain converges to the beam at first order: ratio ≈ 1 − 3/n (equal drag on every point,
  // end points included). Richardson's extrapolation 2r(2n) − r(n) removes that term.
  const double r40 = bending_rate_ratio(40), r80 = bending_rate_ratio(80);
  INFO("rate / beam theory: n = 40: " << r40 << ", n = 80: " << r80 << ", extrapolated " << 2 * r80 - r40);
  CHECK(r40 < r80);
  CHECK(r80 < 1.0);
  CHECK((1 - r40) / (1 - r80) == Approx(2).epsilon(0.1));  // first-order convergence
  CHECK(2 * r80 - r40 == Approx(1).epsilon(0.01));
}

TEST_CASE("a fiber started outside the box comes inside, thermal penetration ~ √(kT/k)", "[physics][confinement]") {
  const double k = 100, side = 1.0;
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = 5}, Bending{},
                                                          Confinement<Box<3>>(Box<3>(side), k), Brownian{});
  // One fiber entirely outside, beyond the +x face; 40 more inside to sample wall contacts.
  scene.objects().add_fiber(FiberParameters{}, Vec3(0.8, -0.25, 0), Vec3::UnitY());
  place_fibers(scene.objects(), 40, FiberParameters{}, Box<3>(side), 5);
  ImplicitEuler integrator({.dt = 0.004});
  for (int s = 0; s < 250; ++s) integrator.step(scene);  // 1 s ≫ ξ/(k·points) ≈ 1 ms
  const double scale = std::sqrt(units::kT_default / k);
  const auto first = scene.objects().fiber(0);
  for (int i = 0; i < first.num_points(); ++i) CHECK(first.point(i)[0] < side / 2 + 6 * scale);
  // Thermal penetration over the next second: RMS excess of points beyond a face.
  double sum2 = 0, worst = 0;
  long count = 0;
  for (int s = 0; s < 250; ++s) {
    integrator.step(scene);
    for (std::size_t i = 0; i < scene.objects().num_points(); ++i)
      for (int d = 0; d < 3; ++d) {
        const double excess = std::abs(scene.objects().point(i)[d]) - side / 2;
        if (excess > 0) {
          sum2 += excess * excess;
          worst = std::max(worst, excess);
          ++count;
        }
      }
  }
  REQUIRE(count > 100);
  const double rms = std::sqrt(sum2 / count);
  INFO("RMS penetration " << rms << " µm, √(kT/k) = " << scale << " µm, worst " << worst);
  // A free point on a half-harmonic wall has RMS penetration √(kT/k); fiber points are held by
  // their neighbours, so a range around it.
  CHECK(rms > 0.2 * scale);
  CHECK(rms < 2.0 * scale);
  CHECK(worst < 8 * scale);
}

}  // namespace physics_fiber_dynamics
