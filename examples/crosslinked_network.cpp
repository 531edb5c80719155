// A crosslinked, motor-driven actin network: the seed paper's high-motor scene without
// multilinkers (1000 filaments of 0.5 µm, 1000 α-actinin crosslinkers, 1000 myosin motors in a
// 2 µm box, fast diffusion, dt = 4 ms). Prints, over time, the fraction of each kind of couple
// that is free, singly and doubly bound, and the number of filament pairs linked right now.
//
//   acto_crosslinked_network [--time 4] [--box 2] [--seed 1]     (--help: every flag)
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <iostream>
#include <string>

#include "acto/mechanics.hpp"
#include "acto/step_warnings.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/program.hpp"
#include "acto_app/warnings.hpp"

namespace {

struct Options {
  double time = 4, box = 2;
  std::uint64_t seed = 1;
  int threads = 1;  // inside each step
};

int simulate(const Options& o, acto::app::Run& run) {
  using namespace acto;
  using Crosslinkers = Couples<Hand<Binder>>;  // two binders, k = 250 pN/µm
  using Myosins = Couples<Hand<Motor>>;        // two motors, k = 250 pN/µm
  const Box<3> box(o.box);
  Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, Myosins> scene(
      {.seed = o.seed}, Bending{}, Confinement<Box<3>>(box, 100), Brownian{},
      Crosslinkers(1000, box, {.stiffness = 250}, paper_binder(), paper_binder()),
      Myosins(1000, box, {.stiffness = 250}, paper_motor(), paper_motor()));
  try {
    place_fibers(scene.objects(), 1000, FiberParameters{}, box, o.seed);
  } catch (const acto::error& e) {  // a box too small for the filaments
    char side[32];
    std::snprintf(side, sizeof side, "%g", o.box);
    throw app::usage_error("--box = " + std::string(side) + ": " + e.what());
  }

  ImplicitEuler integrate({.dt = 0.004, .threads = o.threads});
  app::print_step_warnings(std::cerr, step_warnings(scene, integrate.parameters()));
  const auto steps = static_cast<long>(o.time / 0.004 + 0.5);
  const long every = 100;  // 0.4 s
  run.begin_stepping();
  std::printf("# time(s)  crosslinkers: free single double | motors: free single double | linked pairs  krylov\n");
  for (long i = 1; i <= steps; ++i) {
    const StepReport report = integrate.step(scene);
    if (i % every != 0 && i != steps) continue;
    const auto x = scene.effect<Crosslinkers>().counts(), m = scene.effect<Myosins>().counts();
    auto share = [](std::size_t k, const CoupleCounts& c) { return static_cast<double>(k) / static_cast<double>(c.total()); };
    // A filament pair linked by both kinds counts once.
    auto pairs = scene.effect<Crosslinkers>().linked_pairs();
    const auto motor_pairs = scene.effect<Myosins>().linked_pairs();
    pairs.insert(pairs.end(), motor_pairs.begin(), motor_pairs.end());
    std::sort(pairs.begin(), pairs.end());
    pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
    std::printf("%8.2f   %6.3f %6.3f %6.3f | %6.3f %6.3f %6.3f | %6zu  %3d\n", report.time, share(x.free, x),
                share(x.singly_bound, x), share(x.doubly_bound, x), share(m.free, m), share(m.singly_bound, m),
                share(m.doubly_bound, m), pairs.size(), report.iterations);
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"A crosslinked, motor-driven actin network: 1000 filaments, 1000 crosslinkers and 1000 motors in a box;\n"
               "prints the couples' bound fractions and the linked filament pairs every 0.4 s.",
               "acto_crosslinked_network"};
  Options o;
  acto::app::add_positive(cli, "--time", o.time, "simulated time (s)", 1e6);
  acto::app::add_positive(cli, "--box", o.box, "side of the cubic box (µm)", 1e3);
  acto::app::add_count(cli, "--seed", o.seed, "random seed", std::uint64_t(0), UINT64_MAX);
  acto::app::add_threads(cli, o.threads);
  return acto::app::run(argc, argv, cli, [&](acto::app::Run& run) { return simulate(o, run); });
}
