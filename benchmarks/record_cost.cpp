// record_cost: what one record of the order parameters costs against what the simulation costs
// (issue 38, docs/graphs.md "Cost and scaling"). For each size N it takes the paper scene at the
// paper's concentration (N filaments, motors, crosslinkers and multilinkers, V = 6, steric, box
// 2 (N/1000)^(1/3) µm), steps it --steps steps (the step's cost: the target is one simulated
// second's steps, 250 at τ = 4 ms), and times one record (proximity graph, order_parameters,
// polymer shape) for each thread count, exact and sampled, side by side; then the exponents of
// both against N and the sampled estimate's error against the exact values.
//   record_cost [--sizes 1000,3000,10000,100000] [--steps 250] [--frames DIR] [--threads 1,2]
//               [--exact-up-to 10000] [--epsilon 0.01] [--delta 0.1] [--out FILE.csv]
// --frames DIR keeps each size's frame (DIR/paper_N<N>_steps<S>.csv) and reuses it: the step's
// cost is then taken from DIR/paper_N<N>_steps<S>.step, written beside it.
#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <acto/graph.hpp>
#include <acto/integrate/implicit_euler.hpp>
#include <acto/io/csv.hpp>
#include <acto/observe/snapshot.hpp>
#include <acto/record/frame_csv.hpp>
#include <acto/scenes/paper.hpp>

#include "acto_app/flags.hpp"
#include "acto_app/output.hpp"
#include "acto_app/program.hpp"
#include "power_law.hpp"

namespace {

struct Clock {  // wall and process CPU seconds (the CPU of every thread)
  double wall = 0, cpu = 0;
  static Clock now() {
    timespec ts{};
    clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
    return {std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count(),
            double(ts.tv_sec) + 1e-9 * double(ts.tv_nsec)};
  }
  Clock operator-(const Clock& o) const { return {wall - o.wall, cpu - o.cpu}; }
};
template <class F>
Clock timed(F&& f) {
  const Clock start = Clock::now();
  f();
  return Clock::now() - start;
}

struct Frame {
  acto::FilamentSnapshot<3> snapshot;
  double step_cpu_ms = 0, step_wall_ms = 0;
};

// The paper scene at N filaments after `steps` steps, or the frame kept from an earlier run.
Frame paper_frame(std::size_t n, std::size_t steps, const std::string& dir) {
  const std::string stem = dir.empty() ? "" : dir + "/paper_N" + std::to_string(n) + "_steps" + std::to_string(steps);
  Frame f;
  if (!stem.empty() && std::filesystem::exists(stem + ".csv") && std::filesystem::exists(stem + ".step")) {
    f.snapshot = acto::io::read_vertices_csv(stem + ".csv");
    std::ifstream(stem + ".step") >> f.step_cpu_ms >> f.step_wall_ms;
    return f;
  }
  acto::PaperParameters p;
  p.filaments = p.motors = p.crosslinkers = p.multilinkers = n;
  p.box = 2.0 * std::cbrt(double(n) / 1000.0);
  auto scene = acto::make_paper_scene<6, acto::Steric>(p);
  acto::ImplicitEuler integrate(acto::IntegratorParameters{});
  const Clock t = timed([&] {
    for (std::size_t s = 0; s < steps; ++s) integrate.step(scene);
  });
  f.step_cpu_ms = 1e3 * t.cpu / double(std::max<std::size_t>(steps, 1));
  f.step_wall_ms = 1e3 * t.wall / double(std::max<std::size_t>(steps, 1));
  f.snapshot = acto::filament_snapshot(scene.objects());
  if (!stem.empty()) {
    acto::record::write_frame_csv(stem + ".csv", f.snapshot);
    std::ofstream(stem + ".step") << f.step_cpu_ms << ' ' << f.step_wall_ms << '\n';
  }
  return f;
}

struct Row {
  std::size_t n = 0, edges = 0, threads = 1;
  std::string method;
  double step_ms = 0, wall = 0, cpu = 0;
  double proximity = 0, betweenness = 0, cnm = 0, rest = 0;  // wall seconds of the parts
  acto::OrderParameters p;
};

// One record as the recorder makes it, and its parts timed one by one.
Row record(const Frame& f, const acto::OrderParameterSettings& s) {
  Row r;
  r.threads = s.threads;
  r.method = s.betweenness == acto::BetweennessMethod::exact ? "exact" : "sampled";
  r.step_ms = f.step_cpu_ms;
  const Clock whole = timed([&] {
    const auto g = acto::proximity_graph(f.snapshot);
    r.p = acto::order_parameters(g, s);
    volatile double rg = acto::polymer_shape(f.snapshot).rg;
    (void)rg;
  });
  r.wall = whole.wall;
  r.cpu = whole.cpu;
  namespace d = acto::detail;
  acto::NetworkGraph g;
  r.proximity = timed([&] { g = acto::proximity_graph(f.snapshot); }).wall;
  r.edges = g.edge_count();
  r.n = g.vertex_count();
  r.cnm = timed([&] { d::cnm_communities(g); }).wall;
  r.betweenness = timed([&] {
                    const auto comp = d::summarize_components(g);
                    acto::OrderParameters scratch;
                    scratch.nodes = g.vertex_count();
                    const auto bits = d::bits_if_dense(g);
                    if (s.betweenness == acto::BetweennessMethod::exact) d::betweenness_exact(g, bits.get(), comp, s.threads, scratch);
                    else d::betweenness_sampled(g, comp, s, scratch);
                  }).wall;
  r.rest = std::max(0.0, r.wall - r.proximity - r.cnm - r.betweenness);
  return r;
}

void print_errors(const Row& exact, const Row& sampled, double epsilon) {
  double worst = 0;
  for (std::size_t v = 0; v < exact.p.betweenness.size(); ++v)
    worst = std::max(worst, std::abs(exact.p.betweenness[v] - sampled.p.betweenness[v]));
  std::printf("N = %zu, sampled (eps %g, %llu pairs) against exact: max |error| over vertices %.3g (%.2f eps); "
              "betweenness_max %.5g vs %.5g (%+.1f%%); betweenness_mean %.9g vs %.9g; mean_shortest_path %.9g vs %.9g\n",
              exact.n, epsilon, static_cast<unsigned long long>(sampled.p.betweenness_samples), worst, worst / epsilon,
              sampled.p.betweenness_max, exact.p.betweenness_max, 100 * (sampled.p.betweenness_max / exact.p.betweenness_max - 1),
              sampled.p.betweenness_mean, exact.p.betweenness_mean, sampled.p.mean_shortest_path, exact.p.mean_shortest_path);
}

struct Options {
  std::vector<double> sizes{1000, 3000, 10000, 100000}, threads{1, 2};
  std::size_t steps = 250, exact_up_to = 10000;
  double epsilon = 0.01, delta = 0.1;
  std::string frames, out;
};

int run(const Options& o) {
  std::vector<Row> rows;
  std::printf("%8s %9s %9s %8s %-8s %3s %10s %10s %7s %9s %12s %8s %8s\n", "N", "edges", "step_ms", "target_s", "method", "thr",
              "record_s", "cpu_s", "ratio", "prox_s", "betw+path_s", "cnm_s", "rest_s");
  for (double size : o.sizes) {
    const auto n = std::size_t(size);
    const Frame frame = paper_frame(n, o.steps, o.frames);
    std::vector<Row> exact, sampled;
    for (double t : o.threads) {
      acto::OrderParameterSettings s;
      s.threads = std::size_t(t);
      s.epsilon = o.epsilon;
      s.delta = o.delta;
      for (auto method : {acto::BetweennessMethod::exact, acto::BetweennessMethod::sampled}) {
        if (method == acto::BetweennessMethod::exact && n > o.exact_up_to) continue;
        s.betweenness = method;
        Row r = record(frame, s);
        const double target = 0.25 * r.step_ms;  // 250 steps, in seconds
        std::printf("%8zu %9zu %9.2f %8.1f %-8s %3zu %10.3f %10.3f %7.2f %9.3f %12.3f %8.3f %8.3f\n", r.n, r.edges, r.step_ms, target,
                    r.method.c_str(), r.threads, r.wall, r.cpu, r.wall / target, r.proximity, r.betweenness, r.cnm, r.rest);
        std::fflush(stdout);
        (method == acto::BetweennessMethod::exact ? exact : sampled).push_back(r);
        rows.push_back(std::move(r));
      }
    }
    if (!exact.empty() && !sampled.empty()) print_errors(exact.front(), sampled.front(), o.epsilon);
    for (std::size_t i = 1; i < exact.size(); ++i)
      if (exact[i].p.betweenness != exact[0].p.betweenness) std::printf("N = %zu: exact values differ between thread counts!\n", n);
    for (std::size_t i = 1; i < sampled.size(); ++i)
      if (sampled[i].p.betweenness != sampled[0].p.betweenness) std::printf("N = %zu: sampled values differ between thread counts!\n", n);
  }
  for (const char* method : {"exact", "sampled"})
    for (double t : o.threads) {
      std::vector<double> x, y, ys;
      for (const auto& r : rows)
        if (r.method == method && r.threads == std::size_t(t)) x.push_back(double(r.n)), y.push_back(r.wall), ys.push_back(r.step_ms);
      if (x.size() >= 2)
        std::printf("exponent against N, %s, %zu thread(s): record %.2f (step %.2f), over N = %g..%g\n", method, std::size_t(t),
                    acto::bench::power_law_exponent(x, y), acto::bench::power_law_exponent(x, ys), x.front(), x.back());
    }
  if (!o.out.empty()) {
    std::ofstream csv(o.out);
    csv << "filaments,edges,step_ms,method,threads,record_s,record_cpu_s,proximity_s,betweenness_s,cnm_s,rest_s,betweenness_max,"
           "betweenness_mean,mean_shortest_path\n";
    csv.precision(9);
    for (const auto& r : rows)
      csv << r.n << ',' << r.edges << ',' << r.step_ms << ',' << r.method << ',' << r.threads << ',' << r.wall << ',' << r.cpu << ','
          << r.proximity << ',' << r.betweenness << ',' << r.cnm << ',' << r.rest << ',' << r.p.betweenness_max << ','
          << r.p.betweenness_mean << ',' << r.p.mean_shortest_path << '\n';
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli("What one record of the order parameters costs against one simulated second of the paper scene, by size, "
               "threads and betweenness method.",
               "record_cost");
  Options o;
  acto::app::add_reals(cli, "--sizes", o.sizes, "numbers of filaments", 10.0, 1e7);
  acto::app::add_count(cli, "--steps", o.steps, "steps before the record (their mean cost is the step's)", std::size_t{1}, std::size_t{100000});
  acto::app::add_reals(cli, "--threads", o.threads, "thread counts, side by side", 1.0, 1024.0);
  acto::app::add_count(cli, "--exact-up-to", o.exact_up_to, "largest N with exact betweenness", std::size_t{0}, std::size_t{10'000'000});
  acto::app::add_real(cli, "--epsilon", o.epsilon, "sampled betweenness: the error bound", 1e-6, 0.999);
  acto::app::add_real(cli, "--delta", o.delta, "sampled betweenness: its failure probability", 1e-9, 0.999);
  acto::app::add_text(cli, "--frames", o.frames, "keep and reuse each size's frame in DIR")->type_name("DIR");
  acto::app::add_text(cli, "--out", o.out, "also write the rows as CSV to FILE")->type_name("FILE");
  return acto::app::run(argc, argv, cli, [&] {
    if (!o.out.empty()) acto::app::require_writable_file("--out", o.out);
    if (!o.frames.empty()) std::filesystem::create_directories(o.frames);
    return run(o);
  });
}
