// scale: how a step of the paper's scene grows with its size (docs/performance.md, "Scale"). The paper's
// concentration at N filaments: every species N, the cube's side 2·(N/1000)^⅓ µm, V = 6, steric.
// For each size: build, warm up, time a number of steps; print ms per step (processor time of the
// process and wall-clock), Krylov iterations per step, the solve paths taken, and memory (peak and
// current resident set from /proc/self/status, heap in use from mallinfo2) per filament. One
// table line and one JSON line per size. Run one size per process for a clean peak resident set.
// The integrator has no per-phase timers: attribute time with `perf record` on this program.
#include <malloc.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <ctime>
#include <fstream>
#include <string>
#include <utility>
#include <vector>

#include <CLI/CLI.hpp>
#include <Eigen/Core>

#include <acto/integrate/implicit_euler.hpp>
#include <acto/scenes/paper.hpp>

#include "power_law.hpp"

namespace {
using namespace acto;

// A field of /proc/self/status in kB (VmHWM: peak resident set, VmRSS: current), 0 if absent.
double status_kb(const std::string& field) {
  std::ifstream in("/proc/self/status");
  std::string line;
  while (std::getline(in, line))
    if (line.rfind(field + ":", 0) == 0) return std::stod(line.substr(field.size() + 1));
  return 0;
}

// Resets VmHWM to the current resident set (Linux ≥ 4.0), so that a later VmHWM is the peak of
// what ran in between.
void reset_peak() {
  std::ofstream out("/proc/self/clear_refs");
  out << "5";
}

double heap_bytes() {
  const struct mallinfo2 info = mallinfo2();
  return static_cast<double>(info.uordblks + info.hblkhd);
}

// FNV-1a of the positions' bytes: two builds that give the same trajectory give the same value.
std::uint64_t fingerprint(const Eigen::VectorXd& x) {
  std::uint64_t h = 14695981039346656037ull;
  const auto* bytes = reinterpret_cast<const unsigned char*>(x.data());
  for (std::size_t i = 0; i < sizeof(double) * static_cast<std::size_t>(x.size()); ++i) h = (h ^ bytes[i]) * 1099511628211ull;
  return h;
}

double cpu_seconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Experiment (--spatial-order): the same fibers as the paper scene draws, numbered along a Morton
// curve of their centres, so that fibers near in space are near in memory. A different trajectory
// (the objects' order sets the order of sums); what memory order is worth at large N.
std::uint64_t morton(const Vec<3>& x, const Vec<3>& lo, double width) {
  std::uint64_t code = 0;
  for (int d = 0; d < 3; ++d) {
    const auto q = static_cast<std::uint64_t>(std::clamp((x[d] - lo[d]) / width, 0.0, 1.0) * 1048575.0);
    for (int b = 0; b < 20; ++b) code |= ((q >> b) & 1u) << (3 * b + d);
  }
  return code;
}

template <int V>
PaperScene<V, Steric> make_spatial_scene(const PaperParameters& p) {
  const Box<3> box(p.box);
  PaperScene<V, Steric> scene({.medium = p.medium, .seed = p.seed}, Bending{}, Confinement<Box<3>>(box, p.confinement_stiffness),
                              Brownian{}, Crosslinkers(p.crosslinkers, box, p.crosslinker, p.crosslinker_hand1, p.crosslinker_hand2),
                              Motors(p.motors, box, p.motor, p.motor_hand1, p.motor_hand2),
                              Multilinkers<V>(p.multilinker, p.multilinker_hand), Steric(p.steric_parameters));
  Objects<3> drawn;
  place_fibers(drawn, p.filaments, p.fibers, box, p.seed);
  std::vector<std::pair<std::uint64_t, std::size_t>> order(drawn.num_fibers());
  const Vec<3> lo = Vec<3>::Constant(-p.box);
  for (std::size_t f = 0; f < order.size(); ++f) {
    const auto fiber = drawn.fiber(f);
    order[f] = {morton(0.5 * (fiber.point(0) + fiber.point(fiber.num_segments())), lo, 2 * p.box), f};
  }
  std::sort(order.begin(), order.end());
  for (const auto& [code, f] : order) {
    const auto fiber = drawn.fiber(f);
    std::vector<Vec<3>> points;
    for (int i = 0; i <= fiber.num_segments(); ++i) points.push_back(fiber.point(i));
    scene.objects().add_fiber(p.fibers, points);
  }
  scene.template effect<Multilinkers<V>>().place(scene.objects(), p.multilinkers, box, p.seed, p.anchors);
  return scene;
}

struct Options {
  std::vector<std::size_t> sizes{1000, 3000, 10000};
  int warmup = 100;  // 0.4 s at τ = 4 ms
  int steps = 100;
  std::uint64_t seed = 1;
  bool steric = true;
  bool spatial_order = false;
  std::vector<int> threads{1};  // each size is run once per count: the same states (the same trajectory)
};

struct Result {
  std::size_t n = 0;
  int threads = 1;
  double box = 0, build_s = 0, warmup_ms = 0, cpu_ms = 0, wall_ms = 0, iterations = 0;
  int eliminated = 0, coarse = 0, body_blocks = 0, fell_back = 0;
  std::uint64_t fingerprint = 0;  // of the positions after the last step
  double rss_base_kb = 0, rss_kb = 0, hwm_kb = 0, heap = 0, heap_scene = 0;  // heap: scene and integrator; heap_scene: as built
  double hwm_build_kb = 0, hwm_warmup_kb = 0, hwm_steps_kb = 0;  // peaks of the build, the warm-up, the timed steps
};

template <class Scene>
void time_steps(Scene& scene, const Options& o, Result& r) {
  IntegratorParameters parameters;  // acto_paper_scene's defaults: τ = 4 ms, CG `auto`
  parameters.threads = r.threads;
  ImplicitEuler integrate(parameters);
  reset_peak();  // where it cannot be reset, each peak below is the process's so far
  const double w0 = cpu_seconds();
  for (int i = 0; i < o.warmup; ++i) integrate.step(scene);
  r.warmup_ms = 1e3 * (cpu_seconds() - w0) / std::max(1, o.warmup);
  r.hwm_warmup_kb = status_kb("VmHWM");
  reset_peak();
  // On standard error, so that a profiler can be attached to the timed steps alone.
  std::fprintf(stderr, "# timing %zu filaments\n", scene.objects().num_fibers());
  long iterations = 0;
  const double c0 = cpu_seconds();
  const auto t0 = std::chrono::steady_clock::now();
  for (int i = 0; i < o.steps; ++i) {
    const StepReport s = integrate.step(scene);
    iterations += s.iterations;
    r.eliminated += s.eliminated;
    r.coarse += s.coarse;
    r.body_blocks += s.body_blocks;
    r.fell_back += s.fell_back;
  }
  const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  const double steps = std::max(1, o.steps);
  r.cpu_ms = 1e3 * (cpu_seconds() - c0) / steps;
  r.wall_ms = 1e3 * wall / steps;
  r.iterations = static_cast<double>(iterations) / steps;
  r.hwm_steps_kb = status_kb("VmHWM");
  // While the integrator lives: its workspaces are a good part of the memory.
  r.heap = heap_bytes();
  r.rss_kb = status_kb("VmRSS");
  r.fingerprint = fingerprint(scene.objects().positions());
}

Result run_size(std::size_t n, int threads, const Options& o) {
  Result r;
  r.n = n;
  r.threads = threads;
  r.box = 2.0 * std::cbrt(static_cast<double>(n) / 1000.0);
  r.rss_base_kb = status_kb("VmRSS");
  const double heap0 = heap_bytes();
  PaperParameters p;
  p.filaments = p.motors = p.crosslinkers = p.multilinkers = n;
  p.box = r.box;
  p.steric = o.steric;
  p.seed = o.seed;
  const double b0 = cpu_seconds();
  auto measure = [&](auto& scene) {
    r.build_s = cpu_seconds() - b0;
    r.hwm_build_kb = status_kb("VmHWM");
    r.heap_scene = heap_bytes() - heap0;
    time_steps(scene, o, r);
    r.heap -= heap0;
  };
  if (o.spatial_order) {
    auto scene = make_spatial_scene<6>(p);
    measure(scene);
  } else {
    with_paper_scene(p, measure);
  }
  r.hwm_kb = std::max({r.hwm_build_kb, r.hwm_warmup_kb, r.hwm_steps_kb});
  return r;
}

void print(const Result& r) {
  const double n = static_cast<double>(r.n);
  const double per_filament = 1024.0 * (r.rss_kb - r.rss_base_kb) / n;
  std::printf("%8zu %6.3f %9.3f %9.3f %7.1f %4d/%-4d %9.1f %9.1f %9.0f %9.0f %8.2f %9.3f %7d\n", r.n, r.box, r.cpu_ms, r.wall_ms,
              r.iterations, r.eliminated, r.coarse, r.hwm_kb / 1024.0, r.rss_kb / 1024.0, per_filament, r.heap / n, r.build_s,
              r.warmup_ms, r.threads);
  std::printf(
      "{\"filaments\":%zu,\"box_um\":%.4f,\"cpu_ms_per_step\":%.4f,\"wall_ms_per_step\":%.4f,\"iterations_per_step\":%.3f,"
      "\"eliminated_steps\":%d,\"coarse_steps\":%d,\"body_block_steps\":%d,\"fell_back_steps\":%d,\"peak_rss_mb\":%.2f,"
      "\"rss_mb\":%.2f,\"rss_bytes_per_filament\":%.1f,\"heap_bytes_per_filament\":%.1f,\"build_s\":%.3f,"
      "\"warmup_ms_per_step\":%.4f,\"peak_build_mb\":%.2f,\"peak_warmup_mb\":%.2f,\"peak_steps_mb\":%.2f,\"heap_scene_bytes_per_filament\":%.1f,\"positions_fnv\":\"%016llx\",\"threads\":%d}\n",
      r.n, r.box, r.cpu_ms, r.wall_ms, r.iterations, r.eliminated, r.coarse, r.body_blocks, r.fell_back, r.hwm_kb / 1024.0,
      r.rss_kb / 1024.0, per_filament, r.heap / n, r.build_s, r.warmup_ms, r.hwm_build_kb / 1024.0, r.hwm_warmup_kb / 1024.0,
      r.hwm_steps_kb / 1024.0, r.heap_scene / n, static_cast<unsigned long long>(r.fingerprint), r.threads);
  std::fflush(stdout);
}
// The fitted growth against N of one thread count's rows (two sizes at least): step, iterations,
// time per iteration.
void print_exponents(const std::vector<Result>& results, int threads) {
  std::vector<double> n, step, iterations, per_iteration;
  for (const Result& r : results) {
    if (r.threads != threads || !(r.iterations > 0)) continue;
    n.push_back(static_cast<double>(r.n));
    step.push_back(r.cpu_ms);
    iterations.push_back(r.iterations);
    per_iteration.push_back(r.cpu_ms / r.iterations);
  }
  if (n.size() < 2) return;
  std::printf("# exponents against N = %g..%g, %d thread(s): step %.3f, iterations %.3f, per iteration %.3f\n", n.front(),
              n.back(), threads, bench::power_law_exponent(n, step), bench::power_law_exponent(n, iterations),
              bench::power_law_exponent(n, per_iteration));
}
}  // namespace

int main(int argc, char** argv) {
  Options o;
  CLI::App app{"ms per step, iterations and memory of the paper scene at the paper's concentration against N"};
  app.add_option("--sizes", o.sizes, "filament counts (e.g. 1000 3000 10000 30000 100000)")->check(CLI::PositiveNumber);
  app.add_option("--warmup", o.warmup, "steps before timing (100 = the first 0.4 s)")->check(CLI::NonNegativeNumber);
  app.add_option("--steps", o.steps, "steps timed")->check(CLI::PositiveNumber);
  app.add_option("--seed", o.seed, "placement and random seed");
  app.add_option("--steric", o.steric, "steric repulsion between multilinkers (true/false)");
  app.add_flag("--spatial-order", o.spatial_order,
               "experiment: number the fibers along a Morton curve of their centres (V = 6, steric; another trajectory)");
  app.add_option("--threads", o.threads, "threads inside each step, each count in turn (e.g. 1 2); wall_ms is what they buy")
      ->check(CLI::Range(1, IntegratorParameters::max_threads));
  CLI11_PARSE(app, argc, argv);
  std::printf("# paper scene, 1:1:1:1, V = 6, box 2·(N/1000)^(1/3) µm; warm-up %d steps, %d timed; paths elim/coarse\n",
              o.warmup, o.steps);
  std::printf("# %6s %6s %9s %9s %7s %9s %9s %9s %9s %9s %8s %9s %7s\n", "N", "box", "cpu_ms", "wall_ms", "iters", "elim/crs",
              "peakMB", "rssMB", "rssB/fil", "heapB/fil", "build_s", "warm_ms", "threads");
  std::vector<Result> results;
  for (const std::size_t n : o.sizes)
    for (const int t : o.threads) print(results.emplace_back(run_size(n, t, o)));
  for (const int t : o.threads) print_exponents(results, t);
  return 0;
}
