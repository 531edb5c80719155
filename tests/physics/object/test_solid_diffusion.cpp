// Free Brownian motion of ASYMMETRIC solids (points' centroid off the drag centre) against Stokes
// (docs/validation.md): the drag centre c = Σ Rᵢxᵢ / Σ Rᵢ translates with D = kT/(6πη ΣRᵢ) and no
// drift, and the body turns with D_r = kT/ξᵣ about c. A sphere carrying one massless anchor, two
// beads of different radii, multilinkers of Tammes valency 2–7 (7: its anchors' centroid is off
// the sphere's centre). Each tolerance is 4 standard errors of its estimate (stated beside it).
#include <catch2/catch.hpp>

#include <cmath>
#include <functional>
#include <vector>

#include "acto/effect/brownian.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/object/multilinker_solid.hpp"
#include "acto/scene.hpp"

#include "../../support/statistics.hpp"

namespace physics_object_solid_diffusion {  // each file its own namespace: a folder's files compile as one unit

namespace {
constexpr int scale = acto::testing::sanitizer_scale(4);  // sanitizer builds: 4× fewer samples, tolerances √4 wider

constexpr double eta = 0.1, kT = 0.0042, pi = acto::units::pi;

// What a run measures, each estimate with its standard error.
struct Diffusion {
  double step_ratio = 0, step_error = 0;  // one-step MSD / (2·Dim·D·dt)
  double lag_ratio = 0, lag_error = 0;    // MSD over `lag` steps / (2·Dim·D·dt·lag)
  double drift = 0, drift_error = 0;      // mean displacement a step along the body axis (µm)
  double correlation = 0, correlation_windows = 0;  // ⟨u(t)·u(0)⟩ of the body axis at t = turn_lag·dt
};

template <int Dim>
struct Body {
  std::vector<acto::Vec<Dim>> points;
  std::vector<double> radii;
  // The body axis (unit) from the solid's current points: the drift's and rotation's reference.
  std::function<acto::Vec<Dim>(const acto::Solid<Dim>&)> axis;
};

// `count` copies of `body` (far apart, free), `steps` steps of dt; D the expected translational
// diffusion coefficient.
template <int Dim>
Diffusion run(const Body<Dim>& body, int count, int steps, double dt, double D, int lag, int turn_lag) {
  using V = acto::Vec<Dim>;
  acto::Scene<Dim, acto::Brownian> scene{{.medium = {.kT = kT, .viscosity = eta}, .seed = 17}, acto::Brownian{}};
  for (int i = 0; i < count; ++i) {
    std::vector<V> points = body.points;
    for (auto& p : points) p[0] += 0.2 * i;
    scene.objects().add_solid(points, body.radii);
  }
  acto::ImplicitEuler integrate({.dt = dt});
  const auto n = static_cast<std::size_t>(count);
  std::vector<V> start(n), last(n), axis(n), turn_start(n);
  for (std::size_t i = 0; i < n; ++i) {
    const auto s = scene.objects().solid(i);
    start[i] = last[i] = s.centre();
    axis[i] = turn_start[i] = body.axis(s);
  }
  double step_sum = 0, lag_sum = 0, drift_sum = 0, corr_sum = 0;
  long step_n = 0, lag_n = 0, corr_n = 0;
  for (int k = 1; k <= steps; ++k) {
    integrate.step(scene);
    for (std::size_t i = 0; i < n; ++i) {
      const auto s = scene.objects().solid(i);
      const V now = s.centre();
      step_sum += (now - last[i]).squaredNorm();
      drift_sum += (now - last[i]).dot(axis[i]);  // along the axis at the step's start
      ++step_n;
      last[i] = now;
      axis[i] = body.axis(s);
      if (k % lag == 0) {
        lag_sum += (now - start[i]).squaredNorm();
        ++lag_n;
        start[i] = now;
      }
      if (turn_lag > 0 && k % turn_lag == 0) {
        corr_sum += axis[i].dot(turn_start[i]);
        ++corr_n;
        turn_start[i] = axis[i];
      }
    }
  }
  // A displacement is Gaussian, 2D dt per axis: |Δ|²/(2·Dim·D·dt) has variance 2/Dim, Δ·u
  // variance 2D dt; steps and windows are independent.
  Diffusion d;
  d.step_ratio = step_sum / step_n / (2 * Dim * D * dt);
  d.step_error = std::sqrt(2.0 / Dim / step_n);
  d.lag_ratio = lag_sum / lag_n / (2 * Dim * D * dt * lag);
  d.lag_error = std::sqrt(2.0 / Dim / lag_n);
  d.drift = drift_sum / step_n;
  d.drift_error = std::sqrt(2 * D * dt / step_n);
  d.correlation = corr_n ? corr_sum / corr_n : 0;
  d.correlation_windows = static_cast<double>(corr_n);
  return d;
}

void check_translation(const Diffusion& d) {
  INFO("one-step MSD / Stokes " << d.step_ratio << " ± " << d.step_error << ", lag MSD / Stokes " << d.lag_ratio << " ± "
                                << d.lag_error << ", drift " << 1e3 * d.drift << " ± " << 1e3 * d.drift_error << " nm a step");
  CHECK(std::abs(d.step_ratio - 1) < 4 * d.step_error);
  CHECK(std::abs(d.lag_ratio - 1) < 4 * d.lag_error);
  CHECK(std::abs(d.drift) < 4 * d.drift_error);
}

// ⟨u(t)·u(0)⟩ = exp(−2 D_r t) in 3D. One window's u·u₀ has variance 1/3 + (2/3)e^{−6D_r t} −
// e^{−4D_r t}. The linearised rotation turns a step's angle θ into atan θ (multilinker_solid.hpp):
// per step ⟨cos⟩ = 1 − σ² + 3σ⁴ against e^{−σ²} = 1 − σ² + σ⁴/2 (σ² = 2D_r dt), a relative
// excess 2.5σ²·2D_r t after t, allowed on top of 4 standard errors.
void check_rotation(const Diffusion& d, double Dr, double dt, int turn_lag) {
  const double x = 2 * Dr * dt * turn_lag, expect = std::exp(-x);
  const double variance = 1.0 / 3 + 2.0 / 3 * std::exp(-3 * x) - std::exp(-2 * x);
  const double bias = 2.5 * (2 * Dr * dt) * x * expect;
  INFO("⟨u(t)·u(0)⟩ at 2 D_r t = " << x << ": " << d.correlation << " vs " << expect << " (" << d.correlation_windows << " windows)");
  CHECK(std::abs(d.correlation - expect) < bias + 4 * std::sqrt(variance / d.correlation_windows));
}

// A 20 nm sphere carrying one massless anchor on its surface: drag centre the sphere's centre,
// centroid halfway to the anchor. D = kT/(6πηR), D_r = kT/(8πηR³).
constexpr double sphere = 0.02;
Body<3> anchored_sphere() {
  return {{acto::Vec3::Zero(), acto::Vec3(sphere, 0, 0)},
          {sphere, 0.0},
          [](const acto::Solid<3>& s) { return acto::Vec3(acto::Vec3(s.point(1)) - acto::Vec3(s.point(0))).normalized(); }};
}
// Beads of 20 and 10 nm touching (30 nm apart): drag centre 10 nm from the large bead, centroid
// 15 nm. D = kT/(6πη(R₁ + R₂)); the axis turns with ξ⊥ = 8πη(R₁³ + R₂³) + 6πη(R₁d₁² + R₂d₂²),
// dᵢ the beads' distances to the drag centre (the rotational drag about it; the spin about the
// axis moves no point).
constexpr double big = 0.02, small = 0.01, gap = big + small;
template <int Dim>
Body<Dim> dumbbell() {
  acto::Vec<Dim> far = acto::Vec<Dim>::Zero();
  far[0] = gap;
  return {{acto::Vec<Dim>::Zero(), far},
          {big, small},
          [](const acto::Solid<Dim>& s) { return acto::Vec<Dim>(acto::Vec<Dim>(s.point(1)) - acto::Vec<Dim>(s.point(0))).normalized(); }};
}
double dumbbell_rotational_drag() {
  const double d1 = gap * small / (big + small), d2 = gap * big / (big + small);
  return 8 * pi * eta * (big * big * big + small * small * small) + 6 * pi * eta * (big * d1 * d1 + small * d2 * d2);
}
}  // namespace

TEST_CASE("An anchored sphere's centre diffuses as Stokes, without drift (dt = 1 ms)", "[physics][solid]") {
  // 2 D_r dt ≈ 0.42: large per-step turns, where restoring about the centroid drifted 2 nm a step.
  const double dt = 1e-3, D = kT / (6 * pi * eta * sphere);
  check_translation(run(anchored_sphere(), 1000 / scale, 500, dt, D, 50, 0));
}

TEST_CASE("An anchored sphere diffuses and turns as Stokes (dt = 10 µs)", "[physics][solid]") {
  const double dt = 1e-5, D = kT / (6 * pi * eta * sphere), Dr = kT / (8 * pi * eta * sphere * sphere * sphere);
  const int turn_lag = static_cast<int>(std::lround(0.25 / (Dr * dt)));  // 2 D_r t = 0.5
  const Diffusion d = run(anchored_sphere(), 500 / scale, 2400, dt, D, 480, turn_lag);
  check_translation(d);
  check_rotation(d, Dr, dt, turn_lag);
}

TEST_CASE("Two beads of unequal radii: the drag centre diffuses as Stokes (dt = 1 ms)", "[physics][solid]") {
  const double dt = 1e-3, D = kT / (6 * pi * eta * (big + small));
  check_translation(run(dumbbell<3>(), 1000 / scale, 500, dt, D, 50, 0));
}

TEST_CASE("Two beads of unequal radii diffuse and turn as Stokes (dt = 10 µs)", "[physics][solid]") {
  const double dt = 1e-5, D = kT / (6 * pi * eta * (big + small)), Dr = kT / dumbbell_rotational_drag();
  const int turn_lag = static_cast<int>(std::lround(0.25 / (Dr * dt)));
  const Diffusion d = run(dumbbell<3>(), 500 / scale, 2400, dt, D, 480, turn_lag);
  check_translation(d);
  check_rotation(d, Dr, dt, turn_lag);
}

TEST_CASE("Two beads of unequal radii in 2D: the drag centre diffuses as Stokes", "[physics][solid]") {
  const double dt = 1e-3, D = kT / (6 * pi * eta * (big + small));
  check_translation(run(dumbbell<2>(), 1000 / scale, 500, dt, D, 50, 0));
}

namespace {
// Multilinkers of valency V (20 nm sphere, η = 0.1, dt = 1 ms): symmetric for V = 2–6; for V = 7
// the Tammes anchors' centroid is 0.054 R off the centre, the axis the drift would follow.
template <int V>
void check_multilinker(int count) {
  using M = acto::MultilinkerSolid<V>;
  Body<3> body;
  acto::Objects<3> one;
  M::add(one, acto::Vec3::Zero(), Eigen::Matrix3d::Identity(), sphere);
  for (std::size_t i = 0; i < one.num_points(); ++i) {
    body.points.push_back(one.point(i));
    body.radii.push_back(one.solid(0).radius(i));
  }
  body.axis = [](const acto::Solid<3>& s) {
    acto::Vec3 sum = acto::Vec3::Zero();
    for (std::size_t i = 1; i < s.num_points(); ++i) sum += acto::Vec3(s.point(i)) - acto::Vec3(s.point(0));
    return sum.norm() > 1e-3 * sphere ? acto::Vec3(sum.normalized()) : acto::Vec3(acto::Vec3(s.point(1)) - acto::Vec3(s.point(0))).normalized();
  };
  const double dt = 1e-3, D = kT / (6 * pi * eta * sphere);
  const Diffusion d = run(body, count / scale, 600, dt, D, 50, 0);
  INFO("valency " << V);
  check_translation(d);
  CHECK(std::abs(d.step_ratio - 1) < 0.01 * scale);  // 4 standard errors are ≤ 0.94 % here
}
}  // namespace

TEST_CASE("Multilinkers of valency 2 to 7 diffuse as Stokes", "[physics][solid][multilinker]") {
  check_multilinker<2>(200);
  check_multilinker<3>(200);
  check_multilinker<4>(200);
  check_multilinker<5>(200);
  check_multilinker<6>(200);
  // Restored about its centroid, valency 7 drifted ≈ 0.17 nm a step along it: 600 bodies make
  // that 7 standard errors.
  check_multilinker<7>(600);
}

}  // namespace physics_object_solid_diffusion
