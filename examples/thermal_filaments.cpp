// Thermal filaments in the paper's box: measures the persistence length from the end-to-end
// distance and compares it with κ/kT, for Cytosim's backward Euler (θ = 1) and the trapezoidal
// rule (θ = ½), at the paper's time step.
//
//   acto_thermal_filaments [--filaments 1000] [--time 2]     (--help: every flag)
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <iostream>

#include "acto/mechanics.hpp"
#include "acto/step_warnings.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/program.hpp"
#include "acto_app/progress.hpp"
#include "acto_app/warnings.hpp"

namespace {
// Worm-like chain: ⟨R²⟩ = 2 Lp L − 2 Lp² (1 − e^{−L/Lp}) (Kratky & Porod 1949), solved for Lp.
double persistence_from_r2(double r2, double length) {
  double lo = 1e-3, hi = 1e6;
  for (int i = 0; i < 200; ++i) {
    const double lp = std::sqrt(lo * hi);
    const double model = 2 * lp * length - 2 * lp * lp * (1 - std::exp(-length / lp));
    (model < r2 ? lo : hi) = lp;
  }
  return std::sqrt(lo * hi);
}

double measure(std::size_t filaments, double duration, double theta, int threads) {
  using namespace acto;
  const Box<3> box(2.0);
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = 1}, Bending{},
                                                          Confinement<Box<3>>(box, 100.0), Brownian{});
  const FiberParameters fiber;  // the paper's: 0.5 µm, 5 segments, κ = 0.075 pN·µm²
  place_fibers(scene.objects(), filaments, fiber, box, 1);
  ImplicitEuler integrate({.dt = 0.004, .theta = theta, .threads = threads});
  app::print_step_warnings(std::cerr, step_warnings(scene, integrate.parameters()));
  const int steps = static_cast<int>(duration / 0.004), burn_in = steps / 5;
  double r2 = 0;
  long samples = 0;
  const auto start = std::chrono::steady_clock::now();
  app::Progress progress;
  for (int s = 0; s < steps; ++s) {
    integrate.step(scene);
    if (s >= burn_in) {
      for (std::size_t f = 0; f < scene.objects().num_fibers(); ++f) r2 += scene.objects().fiber(f).end_to_end().squaredNorm();
      samples += static_cast<long>(filaments);
    }
    if (s % 50 == 0 || s + 1 == steps) {
      const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      const double rate = (s + 1) / elapsed;
      progress.update("  θ = %.1f  t = %6.2f s  %7.0f steps/s  ETA %5.1f s", theta, scene.time(), rate, (steps - s - 1) / rate);
    }
  }
  return persistence_from_r2(r2 / static_cast<double>(samples), fiber.length);
}
}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Thermal filaments in the paper's 2 um box: the persistence length measured from <R^2>, against kappa/kT,\n"
               "for backward Euler (theta = 1, Cytosim's) and the trapezoidal rule (theta = 1/2), dt = 4 ms.",
               "acto_thermal_filaments"};
  std::size_t filaments = 1000;
  double duration = 2.0;
  int threads = 1;
  acto::app::add_count(cli, "--filaments", filaments, "number of filaments (0.5 um each)", std::size_t(1), std::size_t(1'000'000));
  acto::app::add_real(cli, "--time", duration, "simulated time per integrator (s), at least a step; the first fifth is burn-in",
                      0.004, 1e6);
  acto::app::add_threads(cli, threads);
  return acto::app::run(argc, argv, cli, [&](acto::app::Run& run) {
    const double expected = 0.075 / 0.0042;
    run.begin_stepping();
    std::printf("%zu filaments of 0.5 um in a 2 um box, dt = 4 ms, %.1f s: persistence length from <R^2>\n", filaments, duration);
    std::printf("  kappa/kT                        = %6.1f um\n", expected);
    for (double theta : {1.0, 0.5}) {
      const double lp = measure(filaments, duration, theta, threads);
      std::printf("  measured, theta = %.1f %-10s = %6.1f um (%+.0f%%)\n", theta, theta == 1 ? "(Cytosim)" : "(trapez.)", lp,
                  100 * (lp / expected - 1));
    }
  });
}
