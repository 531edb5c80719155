#pragma once
// The timing loop every step benchmark shares: warm up, time integrate.step, report the mean
// BiCGStab iterations per step ("krylov").
#include <benchmark/benchmark.h>

#include <algorithm>

#include <acto/integrate/implicit_euler.hpp>

namespace acto::bench {

template <class Scene>
void run_steps(benchmark::State& state, Scene& scene, IntegratorParameters parameters = {}, int warmup = 5) {
  ImplicitEuler integrate(parameters);
  for (int i = 0; i < warmup; ++i) integrate.step(scene);
  long iterations = 0, steps = 0;
  for (auto _ : state) {
    iterations += integrate.step(scene).iterations;
    ++steps;
  }
  state.counters["krylov"] = static_cast<double>(iterations) / static_cast<double>(std::max(1L, steps));
}

}  // namespace acto::bench
