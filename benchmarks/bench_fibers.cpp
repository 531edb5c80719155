// Step cost of thermal fibers against their number (100 … 10,000 fibers of 0.5 µm, segmentation
// 0.1 µm), the box scaled to keep the paper's density (1000 fibers in 8 µm³): fibers alone, and
// with confinement. Counters: vertices (µs per vertex = time / vertices), solver iterations per step.
#include <benchmark/benchmark.h>

#include <cmath>

#include <acto/model/block_stiffness.hpp>
#include <acto/integrate/body_block_preconditioner.hpp>
#include <acto/integrate/scene_blocks.hpp>
#include <acto/mechanics.hpp>

#include "step_loop.hpp"

namespace {
using namespace acto;

Box<3> paper_density_box(std::size_t fibers) { return Box<3>(2.0 * std::cbrt(static_cast<double>(fibers) / 1000.0)); }

template <class Scene>
void run(benchmark::State& state, Scene& scene, Preconditioner preconditioner) {
  bench::run_steps(state, scene, {.dt = 0.004, .preconditioner = preconditioner, .solver = Solver::bicgstab});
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

// The paper's 6-point fibers' preconditioner blocks (bending in the block), formed and ready to
// factor, for the blocks' kernels alone.
struct FiberBlocks {
  explicit FiberBlocks(std::size_t n) : scene({.medium = {}, .seed = 1}, Bending{}, Brownian{}) {
    place_fibers(scene.objects(), n, FiberParameters{}, paper_density_box(n), 1);
    scene.objects().prepare();
    blocks = preconditioner_blocks(scene, [](const BodyRef&) { return BlockForm::per_axis; });
  }
  Scene<3, Bending, Brownian> scene;
  BlockStiffness<3> blocks;
  BodyBlockPreconditioner<3> preconditioner;
};

// One application of conjugate gradients' fiber blocks (BodyBlockPreconditioner::apply, the
// KKT solve of each fiber): the kernel run once per iteration of the eliminated and blocked paths.
void fiber_blocks_apply(benchmark::State& state) {
  FiberBlocks f(static_cast<std::size_t>(state.range(0)));
  const auto& objects = f.scene.objects();
  if (!f.preconditioner.factor(objects, f.blocks, 0.004)) state.SkipWithError("blocks not positive definite");
  const Eigen::VectorXd r = Eigen::VectorXd::Ones(objects.positions().size());
  Eigen::VectorXd z, u;
  for (auto _ : state) {
    f.preconditioner.apply(objects, r, z, u);
    benchmark::DoNotOptimize(z.data());
    benchmark::ClobberMemory();
  }
  state.counters["points"] = static_cast<double>(objects.num_points());
}

// Factoring those blocks (BodyBlockPreconditioner::factor: each fiber's A⁻¹ and constraint
// Schur complement inverted), once per step.
void fiber_blocks_factor(benchmark::State& state) {
  FiberBlocks f(static_cast<std::size_t>(state.range(0)));
  for (auto _ : state) {
    const bool ok = f.preconditioner.factor(f.scene.objects(), f.blocks, 0.004);
    benchmark::DoNotOptimize(ok);
    if (!ok) {
      state.SkipWithError("blocks not positive definite");
      break;
    }
    benchmark::ClobberMemory();
  }
  state.counters["points"] = static_cast<double>(f.scene.objects().num_points());
}
}  // namespace

// Second argument: 0 = no preconditioner, 1 = exact per-body blocks, 2 = isotropic fiber blocks.
BENCHMARK(fibers_alone)->ArgsProduct({{100, 1000, 10000}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);
BENCHMARK(fibers_confined)->ArgsProduct({{100, 1000, 10000}, {0, 1, 2}})->Unit(benchmark::kMicrosecond);
BENCHMARK(fiber_blocks_apply)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK(fiber_blocks_factor)->Arg(1000)->Unit(benchmark::kMicrosecond);
BENCHMARK_MAIN();
