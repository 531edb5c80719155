// Brownian motion of free solids against Stokes (docs/validation.md): translational
// D = kT / (6πηR), rotational D_r = kT / (8πηR³). Tolerances come from the sampling error of
// each estimate.
#include <catch2/catch.hpp>

#include <cmath>
#include <vector>

#include "acto/effect/brownian.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/object/multilinker_solid.hpp"
#include "acto/scene.hpp"

#include "../support/statistics.hpp"

namespace physics_solid_diffusion {  // each file its own namespace: a folder's files compile as one unit

using acto::Vec3;

namespace {
constexpr int scale = acto::testing::sanitizer_scale(4);  // sanitizer builds: ~4× fewer samples, tolerances √4 wider

struct Run {
  acto::Scene<3, acto::Brownian> scene{{.medium = {}, .seed = 11}, acto::Brownian{}};
  std::vector<acto::MultilinkerSolid<6>> bodies;
  Run(int count, double radius) {
    for (int i = 0; i < count; ++i)
      bodies.push_back(acto::MultilinkerSolid<6>::add(scene.objects(), Vec3(0.05 * i, 0, 0), Eigen::Matrix3d::Identity(), radius));
  }
  Vec3 centre(int i) const { return scene.objects().point(bodies[static_cast<std::size_t>(i)].centre_point()); }
  // Body frame: the octahedron's anchors 0, 2, 4 are the body's x, y, z axes.
  Eigen::Matrix3d frame(int i) const {
    Eigen::Matrix3d r;
    for (int a = 0; a < 3; ++a)
      r.col(a) = (Vec3(scene.objects().point(bodies[static_cast<std::size_t>(i)].anchor_point(2 * a))) - centre(i)).normalized();
    return r;
  }
};
}  // namespace

TEST_CASE("Solid translational diffusion matches Stokes (paper's 6 nm multilinker, dt = 4 ms)", "[physics][solid]") {
  const int count = 400 / scale, steps = 250, lag = 50;
  const double dt = 0.004, radius = 0.006;
  Run run(count, radius);
  acto::ImplicitEuler integrate({.dt = dt});
  const auto& medium = run.scene.objects().medium();
  const double D = medium.kT / (6 * acto::units::pi * medium.viscosity * radius);
  std::vector<Vec3> start(static_cast<std::size_t>(count)), last(start);
  for (int i = 0; i < count; ++i) start[static_cast<std::size_t>(i)] = last[static_cast<std::size_t>(i)] = run.centre(i);
  double step_sum = 0, lag_sum = 0;
  long step_samples = 0, lag_samples = 0;
  for (int s = 1; s <= steps; ++s) {
    integrate.step(run.scene);
    for (int i = 0; i < count; ++i) {
      const auto k = static_cast<std::size_t>(i);
      const Vec3 now = run.centre(i);
      step_sum += (now - last[k]).squaredNorm();
      ++step_samples;
      last[k] = now;
      if (s % lag == 0) {
        lag_sum += (now - start[k]).squaredNorm();
        ++lag_samples;
        start[k] = now;
      }
    }
  }
  // Each sample is 2D dt·χ²₃: relative standard error √(2/3 / n). 5 SE (and no bias: a free
  // solid's translation is exact).
  const double per_step = step_sum / step_samples / (6 * D * dt);
  const double per_lag = lag_sum / lag_samples / (6 * D * dt * lag);
  INFO("D from one-step MSD / Stokes = " << per_step << ", from lag " << lag << ": " << per_lag);
  CHECK(per_step == Approx(1).margin(5 * std::sqrt(2.0 / 3 / step_samples)));
  CHECK(per_lag == Approx(1).margin(5 * std::sqrt(2.0 / 3 / lag_samples)));
}

TEST_CASE("Solid rotational diffusion matches Stokes (small per-step angle)", "[physics][solid]") {
  // R = 50 nm: D_r = kT/(8πηR³) ≈ 2.67 rad²/s; dt = 0.2 ms gives σ² = 2 D_r dt ≈ 1.1e-3 rad² per
  // axis and step, where the linearised rotation + best-fit rigid transform turns an angle θ
  // into atan θ: a bias −(10/3)σ² ≈ −0.36 % on ⟨φ²⟩ (see multilinker_solid.hpp).
  const int count = 100 / scale, steps = 2500;
  const double dt = 2e-4, radius = 0.05;
  Run run(count, radius);
  acto::ImplicitEuler integrate({.dt = dt});
  const auto& medium = run.scene.objects().medium();
  const double Dr = medium.kT / (8 * acto::units::pi * medium.viscosity * radius * radius * radius);
  const int lag = static_cast<int>(std::lround(0.25 / (Dr * dt)));  // 2 D_r t = 0.5
  std::vector<std::vector<Eigen::Matrix3d>> frames(static_cast<std::size_t>(count));
  for (int i = 0; i < count; ++i) frames[static_cast<std::size_t>(i)].push_back(run.frame(i));
  for (int s = 1; s <= steps; ++s) {
    integrate.step(run.scene);
    for (int i = 0; i < count; ++i) frames[static_cast<std::size_t>(i)].push_back(run.frame(i));
  }
  double phi2 = 0, corr = 0;
  long n_phi = 0, n_corr = 0;
  for (const auto& f : frames) {
    for (std::size_t s = 1; s < f.size(); ++s) {
      const double c = std::clamp(((f[s - 1].transpose() * f[s]).trace() - 1) / 2, -1.0, 1.0);
      const double phi = std::acos(c);
      phi2 += phi * phi;
      ++n_phi;
    }
    for (std::size_t s = 0; s + static_cast<std::size_t>(lag) < f.size(); s += 25)
      for (int a = 0; a < 3; ++a) {
        corr += f[s].col(a).dot(f[s + static_cast<std::size_t>(lag)].col(a));
        ++n_corr;
      }
  }
  const double sigma2 = 2 * Dr * dt;
  const double ratio = phi2 / n_phi / (3 * sigma2);
  // ⟨φ²⟩ = 3σ²: samples are σ²χ²₃ (relative SE √(2/3/n)); allow the 0.36 % bias + 5 SE.
  INFO("D_r from one-step rotation / Stokes = " << ratio << " (" << n_phi << " samples)");
  CHECK(ratio == Approx(1).margin(0.004 + 5 * std::sqrt(2.0 / 3 / n_phi)));
  // ⟨u(t)·u(0)⟩ = exp(−2 D_r t) (3D). Independent windows ≈ count·3·steps/lag, variance of
  // one sample 1/3 + (2/3)e^{−3/2} − e^{−1} ≈ 0.114: 4 SE.
  const double expect = std::exp(-2 * Dr * dt * lag);
  const double windows = 3.0 * count * steps / lag;
  INFO("orientation autocorrelation at 2 D_r t = " << 2 * Dr * dt * lag << ": " << corr / n_corr << " vs " << expect);
  CHECK(corr / n_corr == Approx(expect).margin(4 * std::sqrt(0.114 / windows)));
}

}  // namespace physics_solid_diffusion
