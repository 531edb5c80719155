// A crosslinked, motor-driven actin network: the seed paper's high-motor scene without
// multilinkers (1000 filaments of 0.5 µm, 1000 α-actinin crosslinkers, 1000 myosin motors in a
// 2 µm box, fast diffusion, dt = 4 ms). Prints, over time, the fraction of each kind of couple
// that is free, singly and doubly bound, and the number of filament pairs linked right now.
//
//   acto_crosslinked_network [seconds = 4] [box side µm = 2] [seed = 1]
#include <algorithm>
#include <cstdio>
#include <cstdlib>

#include "acto/mechanics.hpp"

int main(int argc, char** argv) {
  using namespace acto;
  const double seconds = argc > 1 ? std::atof(argv[1]) : 4.0;
  const double side = argc > 2 ? std::atof(argv[2]) : 2.0;
  const auto seed = static_cast<std::uint64_t>(argc > 3 ? std::atoll(argv[3]) : 1);

  using Crosslinkers = Couples<Hand<Binder>>;  // two binders, k = 250 pN/µm
  using Myosins = Couples<Hand<Motor>>;        // two motors, k = 250 pN/µm
  const Box<3> box(side);
  Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, Myosins> scene(
      {.seed = seed}, Bending{}, Confinement<Box<3>>(box, 100), Brownian{},
      Crosslinkers(1000, box, {.stiffness = 250}, paper_binder(), paper_binder()),
      Myosins(1000, box, {.stiffness = 250}, paper_motor(), paper_motor()));
  place_fibers(scene.objects(), 1000, FiberParameters{}, box, seed);

  ImplicitEuler integrate({.dt = 0.004});
  const auto steps = static_cast<long>(seconds / 0.004 + 0.5);
  const long every = 100;  // 0.4 s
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
}
