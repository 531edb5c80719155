// Graph analytics cost: each order parameter and the whole set on proximity graphs of random
// filament snapshots (0.5 µm filaments of 5 segments, centre uniform in a cube, direction uniform,
// d_cut = 0.2 µm). Configurations: N = 250, 500, 1000 filaments at the paper's t = 0 state
// (2 µm box) and at graph densities ~0.14 and ~0.42 (the paper's V = 2 and V = 6 networks at
// 600 s), reached by shrinking the box: its side is found by bisection on the density.
// ACTO_GRAPH_DUMP=DIR writes every configuration's graph (DIR/<config>_edges.csv) and snapshot
// (DIR/<config>_vertices.csv) and exits, for benchmarks/graph_reference.py (igraph, NetworkX).
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <random>
#include <string>
#include <vector>

#include "acto/graph.hpp"

namespace {

acto::FilamentSnapshot<3> random_snapshot(int filaments, double side, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0, side);
  std::normal_distribution<double> normal;
  acto::FilamentSnapshot<3> s;
  for (int f = 0; f < filaments; ++f) {
    const acto::Vec3 c(uniform(rng), uniform(rng), uniform(rng));
    acto::Vec3 d(normal(rng), normal(rng), normal(rng));
    d.normalize();
    std::vector<acto::Vec3> p;
    for (int k = 0; k <= 5; ++k) p.push_back(c + (0.1 * k - 0.25) * d);
    s.add_filament(p);
  }
  return s;
}

struct Config {
  std::string name;
  acto::FilamentSnapshot<3> snapshot;
  acto::NetworkGraph graph;
  double side = 2.0;
};

// Box side giving the target density (density falls as the box grows): bisection, fixed seed.
Config make_config(int filaments, double target_density) {
  Config c;
  const unsigned seed = 7;
  if (target_density <= 0) {
    c.name = std::string("t0_N").append(std::to_string(filaments));  // append: dodges GCC 12's -Wrestrict false positive
  } else {
    c.name = std::string("d").append(std::to_string(int(target_density * 100 + 0.5))).append("_N").append(std::to_string(filaments));
    double lo = 0.05, hi = 4.0;
    for (int it = 0; it < 30; ++it) {
      const double mid = 0.5 * (lo + hi);
      const double d = acto::graph_density(acto::proximity_graph(random_snapshot(filaments, mid, seed)));
      (d > target_density ? lo : hi) = mid;
    }
    c.side = 0.5 * (lo + hi);
  }
  c.snapshot = random_snapshot(filaments, c.side, seed);
  c.graph = acto::proximity_graph(c.snapshot);
  return c;
}

std::vector<Config>& configs() {
  static std::vector<Config> all = [] {
    std::vector<Config> v;
    for (double density : {0.0, 0.14, 0.42})
      for (int n : {250, 500, 1000}) v.push_back(make_config(n, density));
    return v;
  }();
  return all;
}

template <class F>
void run(benchmark::State& state, const Config& c, F f) {
  for (auto _ : state) benchmark::DoNotOptimize(f(c));
  state.counters["nodes"] = double(c.graph.vertex_count());
  state.counters["edges"] = double(c.graph.edge_count());
  state.counters["density"] = acto::graph_density(c.graph);
  state.counters["box_um"] = c.side;
}

void dump(const std::string& dir) {
  for (const auto& c : configs()) {
    std::ofstream e(dir + "/" + c.name + "_edges.csv");
    e << "u,v\n";
    for (std::size_t v = 0; v < c.graph.vertex_count(); ++v)
      for (auto u : c.graph.neighbors(v))
        if (u > v) e << v << ',' << u << '\n';
    std::ofstream x(dir + "/" + c.name + "_vertices.csv");
    x.precision(17);
    x << "filament,vertex,x,y,z\n";
    for (std::size_t f = 0; f < c.snapshot.filaments(); ++f) {
      auto p = c.snapshot.filament(f);
      for (std::size_t k = 0; k < p.size(); ++k) x << f << ',' << k << ',' << p[k].x() << ',' << p[k].y() << ',' << p[k].z() << '\n';
    }
    std::printf("%s: %zu nodes, %zu edges, density %.4f, box %.4f um\n", c.name.c_str(), c.graph.vertex_count(),
                c.graph.edge_count(), acto::graph_density(c.graph), c.side);
  }
}

}  // namespace

int main(int argc, char** argv) {
  if (const char* dir = std::getenv("ACTO_GRAPH_DUMP")) {
    dump(dir);
    return 0;
  }
  using G = acto::NetworkGraph;
  struct Op {
    const char* name;
    double (*f)(const Config&);
  };
  const Op ops[] = {
      {"construction", [](const Config& c) { return double(acto::proximity_graph(c.snapshot).edge_count()); }},
      {"density", [](const Config& c) { return acto::graph_density(c.graph); }},
      {"clustering", [](const Config& c) { return acto::average_clustering(c.graph); }},
      {"clique", [](const Config& c) { return double(acto::clique_number(c.graph)); }},
      {"cnm", [](const Config& c) { return acto::cnm_communities(c.graph).modularity; }},
      {"assortativity", [](const Config& c) { return acto::degree_assortativity(c.graph); }},
      {"neighbor_degree", [](const Config& c) { return acto::mean_neighbor_degree(c.graph); }},
      {"betweenness", [](const Config& c) {
         std::vector<double> b(c.graph.vertex_count());
         acto::betweenness_centrality(c.graph, b.data());
         return b.empty() ? 0.0 : b[0];
       }},
      {"eigenvector", [](const Config& c) { return acto::eigenvector_centrality(c.graph).mean; }},
      {"shortest_path", [](const Config& c) { return acto::mean_shortest_path(c.graph); }},
      {"components", [](const Config& c) { return double(acto::connected_component_summary(c.graph).count); }},
      {"all", [](const Config& c) { return acto::order_parameters(c.graph).modularity; }},
      {"all_from_vertices", [](const Config& c) { return acto::order_parameters(G(acto::proximity_graph(c.snapshot))).modularity; }},
  };
  for (const auto& op : ops)
    for (const auto& c : configs())
      benchmark::RegisterBenchmark((std::string(op.name) + "/" + c.name).c_str(),
                                   [f = op.f, &c](benchmark::State& s) { run(s, c, f); })
          ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
