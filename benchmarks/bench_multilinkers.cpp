// Cost of multilinkers and steric added to a fiber scene (2 µm box, the paper's parameters):
// time per step (the Time column) and Krylov iterations per step (krylov) of fibers alone, + Multilinkers<6>, + Steric, the paper's full high-motor scene
// (1:1:1:1), and the parts: the steric contact search (hashed grid rebuild + pairs) and the
// multilinker kinetics. Multilinkers start next to a filament with two hands bound, and every
// scene is warmed up before timing, so the figures are those of a bound network.
#include <benchmark/benchmark.h>

#include "step_loop.hpp"

#include <cstdint>

#include "acto/abp.hpp"
#include "acto/mechanics.hpp"

namespace {
using namespace acto;
using Box3 = Box<3>;
using ML = Multilinkers<6>;

constexpr double side = 2.0;

// Each multilinker m sits 7 nm beside filament m mod N, two hands bound near it.
template <class Scene>
void add_bound_multilinkers(Scene& scene, std::size_t count, std::uint64_t seed) {
  auto& o = scene.objects();
  auto& ml = scene.template effect<ML>();
  RandomStream random(seed, 0, channel::setup, 7);
  for (std::size_t m = 0; m < count; ++m) {
    const std::size_t f = m % o.num_fibers();
    const double s = 0.05 + 0.4 * random.uniform();
    const Vec3 t = o.fiber(f).direction(s);
    const Vec3 normal = t.unitOrthogonal();
    ml.add(o, Vec3(o.fiber(f).position(s) + 0.007 * normal));
    ml.attach(o, m, 0, f, s, random.exponential());
    ml.attach(o, m, 1, f, std::min(0.5, s + 0.004), random.exponential());
  }
}

template <class Scene>
void run(benchmark::State& state, Scene& scene, int warmup) {
  bench::run_steps(state, scene, {.dt = 0.004}, warmup);
}

void BM_Fibers(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<3, Bending, Brownian, Confinement<Box3>> scene({}, Bending{}, Brownian{}, Confinement<Box3>(Box3(side), 100));
  place_fibers(scene.objects(), n, {}, Box3(side), 1);
  run(state, scene, 20);
}

void BM_FibersMultilinkers(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<3, Bending, Brownian, Confinement<Box3>, ML> scene({}, Bending{}, Brownian{}, Confinement<Box3>(Box3(side), 100), ML{});
  place_fibers(scene.objects(), n, {}, Box3(side), 1);
  add_bound_multilinkers(scene, n, 2);
  run(state, scene, 50);
}

void BM_FibersMultilinkersSteric(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<3, Bending, Brownian, Confinement<Box3>, ML, Steric> scene({}, Bending{}, Brownian{},
                                                                   Confinement<Box3>(Box3(side), 100), ML{}, Steric{});
  place_fibers(scene.objects(), n, {}, Box3(side), 1);
  add_bound_multilinkers(scene, n, 2);
  run(state, scene, 50);
}

// The paper's high-motor scene: N filaments, N crosslinkers, N motors, N multilinkers (V = 6),
// steric on the multilinker centres, warmed up 1 s so that the couples have bound.
void BM_PaperScene(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  using Crosslinkers = Couples<Hand<Binder>>;
  using Motors = Couples<Hand<Motor>>;
  Scene<3, Bending, Brownian, Confinement<Box3>, Crosslinkers, Motors, ML, Steric> scene(
      {}, Bending{}, Brownian{}, Confinement<Box3>(Box3(side), 100),
      Crosslinkers(n, Box3(side), {.stiffness = 250}, paper_binder(), paper_binder()),
      Motors(n, Box3(side), {.stiffness = 250}, paper_motor(), paper_motor()), ML{}, Steric{});
  place_fibers(scene.objects(), n, {}, Box3(side), 1);
  scene.effect<ML>().place(scene.objects(), n, Box3(side), 1);
  run(state, scene, 250);
}

// Steric contact search alone (hashed grid rebuild + pair tests) on N multilinker centres.
void BM_StericPrepare(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<3, ML, Steric> scene({}, ML{}, Steric{});
  scene.effect<ML>().place(scene.objects(), n, Box3(side), 3);
  auto& steric = scene.effect<Steric>();
  for (auto _ : state) {
    steric.prepare(scene.objects(), scene.context(0.004, channel::effect_base + 1));
    benchmark::DoNotOptimize(steric.contacts<3>().data());
  }
}

// Multilinker kinetics alone (unbinding counters, binding search through the segment grid).
void BM_MultilinkerKinetics(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<3, ML> scene({}, ML{});
  place_fibers(scene.objects(), n, {}, Box3(side), 1);
  add_bound_multilinkers(scene, n, 2);
  scene.refresh_grid_reach();
  auto& ml = scene.effect<ML>();
  std::uint64_t step = 0;
  for (auto _ : state) {
    scene.set_clock(step++, 0);  // a new step: the segment grid is rebuilt, as in a run
    ml.after_step(scene.objects(), scene.context(0.004, channel::effect_base));
  }
}
}  // namespace

BENCHMARK(BM_Fibers)->Arg(250)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FibersMultilinkers)->Arg(250)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_FibersMultilinkersSteric)->Arg(250)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_PaperScene)->Arg(250)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_StericPrepare)->Arg(1000)->Arg(10000)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_MultilinkerKinetics)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
