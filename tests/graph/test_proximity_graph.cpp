// The cell-list proximity graph equals the all-pairs one, including pairs across cell borders.
#include <catch2/catch.hpp>

#include <cmath>
#include <random>
#include <vector>

#include "acto/graph/proximity_graph.hpp"

namespace graph_proximity_graph {  // each file its own namespace: a folder's files compile as one unit

namespace {
template <int Dim>
acto::FilamentSnapshot<Dim> random_snapshot(int filaments, double side, unsigned seed, int segments = 5) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> uniform(0, side);
  std::normal_distribution<double> normal;
  acto::FilamentSnapshot<Dim> s;
  for (int f = 0; f < filaments; ++f) {
    acto::Vec<Dim> c, d;
    for (int k = 0; k < Dim; ++k) c[k] = uniform(rng), d[k] = normal(rng);
    d.normalize();
    std::vector<acto::Vec<Dim>> p;
    for (int k = 0; k <= segments; ++k) p.push_back(c + (0.1 * k - 0.05 * segments) * d);
    s.add_filament(p);
  }
  return s;
}
template <int Dim>
void check_same(const acto::FilamentSnapshot<Dim>& s, double cutoff) {
  const auto a = acto::proximity_graph(s, cutoff);
  const auto b = acto::proximity_graph_all_pairs(s, cutoff);
  REQUIRE(a.vertex_count() == b.vertex_count());
  CHECK(a.edge_count() == b.edge_count());
  CHECK(a.offsets() == b.offsets());
  CHECK(a.targets() == b.targets());
}
}  // namespace

TEST_CASE("cell list == all pairs on random 3D snapshots", "[graph]") {
  for (unsigned seed = 1; seed <= 6; ++seed) {
    const auto s = random_snapshot<3>(150 + 40 * int(seed), 0.6 + 0.4 * seed, seed);
    check_same(s, 0.2);
    check_same(s, 0.07);  // cells much smaller than a filament
    check_same(s, 0.9);   // few, large cells
  }
}

TEST_CASE("cell list == all pairs in 2D and on a spread-out snapshot", "[graph]") {
  check_same(random_snapshot<2>(300, 1.5, 9), 0.2);
  auto far = random_snapshot<3>(50, 1.0, 10);
  for (auto& p : far.points) p *= 200.0;  // 200 µm box: 10^9 cells of 0.2 µm, 250 of them used
  check_same(far, 0.2);
  check_same(far, 30.0);
}

TEST_CASE("cell list == all pairs on crowded snapshots (many centres a cell)", "[graph]") {
  // 400 filaments in a 0.5 µm box: ~30 segment centres a 0.2 µm cell, cells sharing buckets.
  const auto dense = random_snapshot<3>(400, 0.5, 11);
  check_same(dense, 0.2);
  check_same(dense, 0.05);
  check_same(random_snapshot<2>(400, 0.4, 12), 0.2);
  const auto g = acto::proximity_graph(dense, 0.2);
  CHECK(g.edge_count() > 400 * 399 / 5);  // density above 0.4: a crowded snapshot indeed
}

TEST_CASE("pairs straddling cell borders at the cutoff", "[graph]") {
  // Two-point filaments whose centres sit on a lattice of spacing d_cut ± tiny, so that every
  // neighbour pair lies across a cell border, some just inside the cutoff, some just outside.
  const double cut = 0.2;
  acto::FilamentSnapshot<3> s;
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> pick(0, 2);
  const double spacing[3] = {cut * (1 - 1e-9), cut, cut * (1 + 1e-9)};
  double x = 0;
  for (int i = 0; i < 40; ++i) {
    const acto::Vec3 c(x, 0.0, 0.0);
    const acto::Vec3 half(0, 0, 0.01);
    std::vector<acto::Vec3> p{c - half, c + half};
    s.add_filament(p);
    x += spacing[pick(rng)];
  }
  check_same(s, cut);
  const auto g = acto::proximity_graph(s, cut);
  CHECK(g.edge_count() > 0);
  CHECK(g.edge_count() < 39);  // some consecutive pairs are (just) too far
}

TEST_CASE("proximity graph: distance between segment centres, strict cutoff, validation", "[graph]") {
  acto::FilamentSnapshot<3> s;
  // filament 0: segment centre at (0.05,0,0); filament 1: centre at (0.05, 0.15, 0)
  s.add_filament(std::vector<acto::Vec3>{{0, 0, 0}, {0.1, 0, 0}});
  s.add_filament(std::vector<acto::Vec3>{{0, 0.15, 0}, {0.1, 0.15, 0}});
  // filament 2: its end points are 0.05 from filament 0's, its segment centre 0.25 away
  s.add_filament(std::vector<acto::Vec3>{{0.15, 0, 0}, {0.45, 0, 0}});
  const auto g = acto::proximity_graph(s, 0.2);
  CHECK(g.edge_count() == 1);
  CHECK(g.neighbors(0).size() == 1);
  CHECK(acto::proximity_graph(s, 0.15).edge_count() == 0);  // d = 0.15 is not < 0.15
  CHECK_THROWS_WITH(acto::proximity_graph(s, -1.0), Catch::Contains("cutoff = -1"));
  s.points[1].x() = std::nan("");
  CHECK_THROWS_AS(acto::proximity_graph(s, 0.2), acto::error);
}

}  // namespace graph_proximity_graph
