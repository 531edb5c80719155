// Cost of couples in the paper's crosslinked scene (1000 filaments of 0.5 µm in a 2 µm box,
// Bending + Confinement + Brownian, dt = 4 ms): ms per step with N crosslinkers + N motors,
// warmed up so that the network is bound; the kinetics alone; and the binding search through
// the segment grid against a brute-force scan of every segment.
#include <benchmark/benchmark.h>

#include "step_loop.hpp"

#include <cstdint>
#include <type_traits>
#include <vector>

#include "acto/mechanics.hpp"

namespace {
using namespace acto;
using Box3 = Box<3>;
using Crosslinkers = Couples<Hand<Binder>>;
using Myosins = Couples<Hand<Motor>>;
using Network = Scene<3, Bending, Confinement<Box3>, Brownian, Crosslinkers, Myosins>;

constexpr double side = 2.0;
constexpr int warmup = 250;  // 1 s: motors ~95% bound, crosslinkers ~25%

Network network(std::size_t couples) {
  const Box3 box(side);
  Network scene({.seed = 1}, Bending{}, Confinement<Box3>(box, 100), Brownian{},
                Crosslinkers(couples, box, {}, paper_binder(), paper_binder()),
                Myosins(couples, box, {}, paper_motor(), paper_motor()));
  place_fibers(scene.objects(), 1000, FiberParameters{}, box, 1);
  return scene;
}

void BM_CrosslinkedStep(benchmark::State& state) {
  auto scene = network(static_cast<std::size_t>(state.range(0)));
  bench::run_steps(state, scene, {.dt = 0.004}, warmup);
  const auto m = scene.effect<Myosins>().counts(), x = scene.effect<Crosslinkers>().counts();
  state.counters["links"] = static_cast<double>(m.doubly_bound + x.doubly_bound);
}

// The kinetics of both populations alone (binding search, unbinding, walking), on a bound
// network: what the couples add besides their terms in the solve.
void BM_CouplesKinetics(benchmark::State& state) {
  auto scene = network(static_cast<std::size_t>(state.range(0)));
  ImplicitEuler integrate({.dt = 0.004});
  for (int i = 0; i < warmup; ++i) integrate.step(scene);
  for (auto _ : state) {
    scene.refresh_grid_reach();
    scene.for_each_effect([&](auto& e, std::uint32_t channel) {
      if constexpr (has_after_step<std::decay_t<decltype(e)>, 3>) e.after_step(scene.objects(), scene.context(0.004, channel));
    });
    scene.set_clock(scene.step_count() + 1, scene.time() + 0.004);
  }
  state.counters["ms/step"] = benchmark::Counter(static_cast<double>(state.iterations()) * 1e-3,
                                                 benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// 2000 binding queries (the paper scene's singly bound hands are a few hundred per step) at
// points near the filaments, range 50 nm; the grid variant includes its rebuild.
struct SearchFixture {
  Objects<3> objects;
  std::vector<Vec3> queries;
  SearchFixture() {
    place_fibers(objects, 1000, FiberParameters{}, Box3(side), 2);
    RandomStream random(2, 0, 1, 0);
    for (int q = 0; q < 2000; ++q) {
      const auto fiber = objects.fiber(random.below(1000));
      queries.push_back(fiber.position(0.5 * random.uniform()) + Vec3::Constant(0.03 * (random.uniform() - 0.5)));
    }
  }
};

void BM_BindingSearchGrid(benchmark::State& state) {
  SearchFixture fx;
  SegmentGrid<3> grid;
  std::vector<BindingCandidate> out;
  std::size_t found = 0;
  for (auto _ : state) {
    grid.rebuild(fx.objects, 0.05);
    for (const auto& q : fx.queries) {
      binding_candidates(fx.objects, grid, q, 0.05, out);
      found += out.size();
    }
  }
  benchmark::DoNotOptimize(found);
  state.counters["candidates/query"] =
      static_cast<double>(found) / static_cast<double>(state.iterations() * fx.queries.size());
}

void BM_BindingSearchBruteForce(benchmark::State& state) {
  SearchFixture fx;
  std::vector<BindingCandidate> out;
  std::size_t found = 0;
  for (auto _ : state) {
    for (const auto& q : fx.queries) {
      binding_candidates_brute_force(fx.objects, q, 0.05, out);
      found += out.size();
    }
  }
  benchmark::DoNotOptimize(found);
}

void BM_SegmentGridRebuild(benchmark::State& state) {
  SearchFixture fx;
  SegmentGrid<3> grid;
  for (auto _ : state) grid.rebuild(fx.objects, 0.05);
  state.counters["entries"] = static_cast<double>(grid.num_entries());
}
}  // namespace

BENCHMARK(BM_CrosslinkedStep)->Arg(0)->Arg(250)->Arg(500)->Arg(1000)->Arg(2000)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_CouplesKinetics)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BindingSearchGrid)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_BindingSearchBruteForce)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SegmentGridRebuild)->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
