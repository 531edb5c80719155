// The paper's scene (1:1:1:1 in the 2 µm box): ms per step for 250, 500, 1000 filaments,
// V = 2 and 6, steric on and off; the cost of each effect added one at a time at 1000 filaments
// (fibers → + confinement → + crosslinkers → + motors → + multilinkers → + steric); memory per
// filament. Each scene is first run for 1 s so that binding has started, as in a real run;
// paper_after_20s runs 20 s first, where most of a long trajectory's time goes. The solver is
// an argument (the last): 0 BiCGStab (Cytosim's), 1 conjugate gradients, paths `auto`.
#include <benchmark/benchmark.h>

#include <malloc.h>

#include <acto/io/checkpoint.hpp>
#include <acto/mechanics.hpp>
#include <acto/scenes/paper.hpp>

#include <filesystem>

#include "step_loop.hpp"

namespace {
using namespace acto;
using Box3 = Box<3>;
const Box3 box(2.0);
constexpr int warmup = 250;  // 1 s of the paper's dt

// Heap bytes in use (glibc's mallinfo2): the scene's own memory, unlike the resident set, which
// does not shrink between benchmarks. Blocks above glibc's mmap threshold are mapped apart
// (hblkhd), and which ones depends on what ran before (the threshold rises as they are freed),
// so both parts count.
double heap_bytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd);
}

IntegratorParameters with_solver(std::int64_t solver) {
  return {.dt = 0.004, .solver = solver == 1 ? Solver::conjugate_gradient : Solver::bicgstab};
}

// make() builds and populates the scene after the first heap reading, so that what the effects'
// constructors allocate (the couples' arrays) counts.
template <class MakeScene>
void measure(benchmark::State& state, MakeScene&& make) {
  const double before = heap_bytes();
  auto scene = make(static_cast<std::size_t>(state.range(0)));
  bench::run_steps(state, scene, with_solver(state.range(1)), warmup);
  state.counters["bytes_per_filament"] = (heap_bytes() - before) / static_cast<double>(state.range(0));
}

// The paper's composition 1:1:1:1 at n filaments.
PaperParameters paper_of(std::size_t n, int valency = 6) {
  return {.filaments = n, .motors = n, .crosslinkers = n, .multilinkers = n, .valency = valency};
}
template <int V, bool WithSteric>
void paper(benchmark::State& state) {
  measure(state, [](std::size_t n) {
    if constexpr (WithSteric) return make_paper_scene<V, Steric>(paper_of(n, V));
    else return make_paper_scene<V>(paper_of(n, V));
  });
}

// The same scene after 20 s, when ~85% of the multilinker hands are bound (5% after 1 s): the
// cost of most of a long trajectory. The 20 s state is computed once (plain BiCGStab) and kept
// as a checkpoint, from which each solver runs: second argument the preconditioner (none 0,
// schur 4), third the solver (BiCGStab 0, conjugate gradients over every body 1, conjugate
// gradients with the solids eliminated 2, conjugate gradients `auto` 3; preconditioner block 1
// with conjugate gradients: the body blocks).
void paper_after_20s(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const IntegratorParameters parameters{
      .dt = 0.004,
      .preconditioner = static_cast<Preconditioner>(state.range(1)),
      .solver = state.range(2) > 0 ? Solver::conjugate_gradient : Solver::bicgstab,
      .eliminate_solids = state.range(2) == 2 ? Elimination::always : state.range(2) == 3 ? Elimination::automatic : Elimination::never};
  static const std::filesystem::path state_at_20s = [n] {
    auto scene = make_paper_scene<6, Steric>(paper_of(n));
    ImplicitEuler integrate({.dt = 0.004, .solver = Solver::bicgstab});
    for (int i = 0; i < 5000; ++i) integrate.step(scene);
    const auto file = std::filesystem::temp_directory_path() / "acto_bench_paper_20s.ckpt";
    save_checkpoint(scene, integrate, file);
    return file;
  }();
  auto scene = make_paper_scene<6, Steric>(paper_of(n));
  ImplicitEuler loader(parameters);  // the checkpoint's clock and dt; its trials start afresh below
  load_checkpoint(scene, loader, state_at_20s);
  bench::run_steps(state, scene, parameters, 0);
}

// The ladder, one effect more each rung.
// The rungs below the paper scene: fibers placed as the factory places them (seed 1).
template <class Scene>
Scene with_fibers(Scene scene, std::size_t n) {
  place_fibers(scene.objects(), n, FiberParameters{}, box, 1);
  return scene;
}
Crosslinkers crosslinkers(std::size_t n) { return Crosslinkers(n, box, {.stiffness = 250}, paper_binder(), paper_binder()); }
Motors motors(std::size_t n) { return Motors(n, box, {.stiffness = 250}, paper_motor(), paper_motor()); }
void ladder_1_fibers(benchmark::State& state) {
  measure(state, [](std::size_t n) { return with_fibers(Scene<3, Bending, Brownian>({.seed = 1}, Bending{}, Brownian{}), n); });
}
void ladder_2_confinement(benchmark::State& state) {
  measure(state, [](std::size_t n) {
    return with_fibers(Scene<3, Bending, Confinement<Box3>, Brownian>({.seed = 1}, Bending{}, Confinement<Box3>(box, 100), Brownian{}), n);
  });
}
void ladder_3_crosslinkers(benchmark::State& state) {
  measure(state, [](std::size_t n) {
    return with_fibers(Scene<3, Bending, Confinement<Box3>, Brownian, Crosslinkers>({.seed = 1}, Bending{}, Confinement<Box3>(box, 100),
                                                                                    Brownian{}, crosslinkers(n)),
                       n);
  });
}
void ladder_4_motors(benchmark::State& state) {
  measure(state, [](std::size_t n) {
    return with_fibers(Scene<3, Bending, Confinement<Box3>, Brownian, Crosslinkers, Motors>(
                           {.seed = 1}, Bending{}, Confinement<Box3>(box, 100), Brownian{}, crosslinkers(n), motors(n)),
                       n);
  });
}
void ladder_5_multilinkers(benchmark::State& state) { paper<6, false>(state); }
void ladder_6_steric(benchmark::State& state) { paper<6, true>(state); }
}  // namespace

BENCHMARK(paper<2, false>)->ArgsProduct({{250, 500, 1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(paper<2, true>)->ArgsProduct({{250, 500, 1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(paper<6, false>)->ArgsProduct({{250, 500, 1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(paper<6, true>)->ArgsProduct({{250, 500, 1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(paper_after_20s)->Args({1000, 0, 0})->Args({1000, 4, 0})->Args({1000, 0, 1})->Args({1000, 0, 2})->Args({1000, 1, 1})->Args({1000, 0, 3})->Iterations(250)->Unit(benchmark::kMillisecond);
BENCHMARK(ladder_1_fibers)->ArgsProduct({{1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(ladder_2_confinement)->ArgsProduct({{1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(ladder_3_crosslinkers)->ArgsProduct({{1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(ladder_4_motors)->ArgsProduct({{1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(ladder_5_multilinkers)->ArgsProduct({{1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK(ladder_6_steric)->ArgsProduct({{1000}, {0, 1}})->Unit(benchmark::kMillisecond);
BENCHMARK_MAIN();
