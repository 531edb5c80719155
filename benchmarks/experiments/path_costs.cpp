// Experiment behind the cost model of conjugate gradients' `auto` paths (IntegratorParameters'
// cost weights): the processor time of one step from one saved state, for each solver path and
// two tolerances, so that a path's cost splits into a part per iteration and a part per step,
//     t = t_step + iterations × t_iteration,
// from the same state and seed (the same iterations every repetition, so that repeating averages
// the machine's noise out instead of mixing states). Scenes as acto_paper_scene builds them.
// Not built by CMake; research code:
//   g++ -std=c++20 -O3 -DNDEBUG -Iinclude -I/usr/include/eigen3 (one line)
//       benchmarks/experiments/path_costs.cpp -o path_costs
//   ./path_costs CKPT [valency=6] [multilinkers=1000] [steric=1] [repetitions=15] [box=2]
#include <algorithm>
#include <cstdio>
#include <ctime>
#include <string>
#include <vector>

#include <acto/integrate/scene_blocks.hpp>

#include "paper_state.hpp"
using namespace experiments;

static double cpu_now() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return double(t.tv_sec) + 1e-9 * double(t.tv_nsec);
}

struct Path {
  const char* name;
  IntegratorParameters p;
};

template <int V, class... Extra>
int run(const std::string& ckpt, std::size_t multilinkers, int repetitions, double side) {
  using S = PaperScene<V, Extra...>;
  const S scene = paper_scene<V, Extra...>(ckpt, multilinkers, side);
  std::vector<Path> paths;
  for (double tolerance : {0.05, 0.002}) {
    const IntegratorParameters base{.dt = 0.004, .tolerance = tolerance};
    IntegratorParameters p = base;
    paths.push_back({"bicgstab", p});
    p.solver = Solver::conjugate_gradient;
    p.eliminate_solids = Elimination::never;
    paths.push_back({"every_body", p});
    p.preconditioner = Preconditioner::block;
    paths.push_back({"body_blocks", p});
    p.preconditioner = Preconditioner::none;
    p.eliminate_solids = Elimination::always;
    paths.push_back({"eliminated", p});
    p.eliminate_solids = Elimination::coarse;
    paths.push_back({"coarse", p});
  }
  // One integrator per path, warm across repetitions (its buffers sized), as along a trajectory.
  std::vector<ImplicitEuler> integrators;
  for (const auto& path : paths) integrators.emplace_back(path.p);
  std::vector<std::vector<double>> times(paths.size());
  std::vector<int> iterations(paths.size());
  std::vector<bool> took(paths.size());
  for (int rep = 0; rep < repetitions; ++rep)
    for (std::size_t k = 0; k < paths.size(); ++k) {
      S copy = scene;
      const double t0 = cpu_now();
      const StepReport r = integrators[k].step(copy);
      times[k].push_back(cpu_now() - t0);
      iterations[k] = r.iterations;
      took[k] = !r.fell_back && (paths[k].p.eliminate_solids != Elimination::always || r.eliminated) &&
                (paths[k].p.eliminate_solids != Elimination::coarse || r.coarse);
    }
  // The solids' factor's fill at this state (SolidElimination::fill), as the eliminated path has it.
  double fill = 0;
  {
    S copy = scene;
    auto& objects = copy.objects();
    step_system(copy, 0.004);  // prepares the objects and the effects
    SolidCouplings<3> couplings;
    couplings.reset(objects);
    copy.for_each_effect([&](const auto& e, std::uint32_t) {
      if constexpr (has_solid_couplings<std::decay_t<decltype(e)>, 3>) e.add_solid_couplings(objects, couplings);
    });
    auto blocks =
        preconditioner_blocks(copy, [](const BodyRef& b) { return b.kind == BodyRef::Kind::solid ? BlockForm::rigid : BlockForm::per_axis; });
    SolidElimination<3> elimination;
    if (elimination.prepare(objects, blocks, couplings, 0.004)) fill = elimination.fill();
  }
  std::printf("fill %.3f\n", fill);
  const std::size_t half = paths.size() / 2;
  std::printf("%-12s %8s %6s %8s %6s %12s %10s\n", "path", "ms@0.05", "it", "ms@0.002", "it", "ms/iteration", "ms/step");
  for (std::size_t k = 0; k < half; ++k) {
    auto median = [&](std::size_t i) {
      auto v = times[i];
      std::nth_element(v.begin(), v.begin() + long(v.size() / 2), v.end());
      return 1e3 * v[v.size() / 2];
    };
    const double a = median(k), b = median(k + half);
    const int ia = iterations[k], ib = iterations[k + half];
    const double per = ib != ia ? (b - a) / (ib - ia) : 0.0;
    std::printf("%-12s %8.3f %6d %8.3f %6d %12.4f %10.3f%s\n", paths[k].name, a, ia, b, ib, per, a - ia * per,
                took[k] && took[k + half] ? "" : "  (path not taken)");
  }
  return 0;
}

int main(int argc, char** argv) {
  if (argc < 2) return 2;
  const std::string ckpt = argv[1];
  const int valency = argc > 2 ? std::atoi(argv[2]) : 6;
  const std::size_t multilinkers = argc > 3 ? std::size_t(std::atol(argv[3])) : 1000;
  const bool steric = argc > 4 ? std::atoi(argv[4]) != 0 : true;
  const int repetitions = argc > 5 ? std::atoi(argv[5]) : 15;
  const double side = argc > 6 ? std::atof(argv[6]) : 2.0;
  if (valency == 2) return steric ? run<2, Steric>(ckpt, multilinkers, repetitions, side) : run<2>(ckpt, multilinkers, repetitions, side);
  return steric ? run<6, Steric>(ckpt, multilinkers, repetitions, side) : run<6>(ckpt, multilinkers, repetitions, side);
}
