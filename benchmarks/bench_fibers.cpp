// Step cost of thermal fibers against their number (100 … 10,000 fibers of 0.5 µm, segmentation
// 0.1 µm), the box scaled to keep the paper's density (1000 fibers in 8 µm³): fibers alone, and
// with confinement. Counters: vertices (µs per vertex = time / vertices), solver iterations per step.
#include <benchmark/benchmark.h>

#include <cmath>

#include <acto/integrate/block_stiffness.hpp>
#include <acto/integrate/body_block_preconditioner.hpp>
#include <acto/integrate/scene_blocks.hpp>
#include <acto/mechanics.hpp>

#include "step_loop.hpp"

namespace {
using namespace acto;

Box<3> paper_density_box(std::size_t fibers) { return Box<3>(2.0 * std::cbrt(static_cast<double>(fibers) / 1000.0)); }

template <class Scene>
void run(benchmark::State& state, Scene& scene, Preconditioner preconditioner) {
  bench::run_steps(state, scene, {.dt = 0.004, .preconditioner = preconditioner});
  state.counters["vertices"] = static_cast<double>(scene.objects().num_points());  // µs/vertex = time / vertices
}

void fibers_alone(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<3, Bending, Brownian> scene({.medium = {}, .seed = 1}, Bending{}, Brownian{});
  place_fibers(scene.objects(), n, FiberParameters{}, paper_density_box(n), 1);
  run(state, scene, static_cast<Preconditioner>(state.range(1)));
}

void fibers_confined(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  const Box<3> box = paper_density_box(n);
  Scene<3, Bending, Confinement<Box<3>>, Brownian> scene({.medium = {}, .seed = 1}, Bending{},
                                                          Confinement<Box<3>>(box, 100.0), Brownian{});
  place_fibers(scene.objects(), n, FiberParameters{}, box, 1);
  run(state, scene, static_cast<Preconditioner>(state.range(1)));
}

// One application of conjugate gradients' fiber blocks (BodyBlockPreconditioner::apply, the
// KKT solve of each fiber: bending in the block), the paper's 6-point fibers: the kernel run once
// per iteration of the eliminated and blocked paths.
void fiber_blocks_apply(benchmark::State& state) {
  const auto n = static_cast<std::size_t>(state.range(0));
  Scene<3, Bending, Brownian> scene({.medium = {}, .seed = 1}, Bending{}, Brownian{});
  place_fibers(scene.objects(), n, FiberParameters{}, paper_density_box(n), 1);
  auto& objects = scene.objects();
  objects.prepare();
  auto blocks = preconditioner_blocks(scene, [](const BodyRef&) { return BlockForm::per_axis; });
  BodyBlockPreconditioner<3> preconditioner;
  if (!preconditioner.factor(objects, blocks, 0.004)) state.SkipWithError("blocks not positive definite");
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(objects.positions().size());
  Eigen::VectorXd z, u;
  for (auto _ : state) {
    preconditioner.apply(objects, r, z, u);
    benchmark::DoNotOptimize(z.data());
    benchmark::ClobberMemory();
  }
  state.counters["points"] = static_cast<double>(objects.num_points());
}
}  // namespace

// Second argument: 0 = no preconditioner, 1 = exact per-body blocks, 2 = isotropic fiber blocks.
BENCHMARK(fibers_alone)->ArgsProduct({{100, 1000, 10000}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);
BENCHMARK(fibers_confined)->ArgsProduct({{100, 1000, 10000}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);
BENCHMARK(fiber_blocks_apply)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
