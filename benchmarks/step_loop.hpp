#pragma once
// The timing loop every step benchmark shares: warm up, time integrate.step, report the mean
// Krylov iterations per step ("krylov") and the minor page faults per step ("faults": memory
// mapped afresh each step: the symptom of vectors allocated per solve).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <algorithm>

#include <acto/integrate/implicit_euler.hpp>

namespace acto::bench {

template <class Scene>
void run_steps(benchmark::State& state, Scene& scene, IntegratorParameters parameters = {}, int warmup = 5) {
  ImplicitEuler integrate(parameters);
  for (int i = 0; i < warmup; ++i) integrate.step(scene);
  long iterations = 0, steps = 0;
  auto minor_faults = [] {
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    return usage.ru_minflt;
  };
  const long faults = minor_faults();
  for (auto _ : state) {
    iterations += integrate.step(scene).iterations;
    ++steps;
  }
  state.counters["krylov"] = static_cast<double>(iterations) / static_cast<double>(std::max(1L, steps));
  state.counters["faults"] = static_cast<double>(minor_faults() - faults) / static_cast<double>(std::max(1L, steps));
}

}  // namespace acto::bench
