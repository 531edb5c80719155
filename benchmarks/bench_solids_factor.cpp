// The solids' factor on a condensate (integrate/block_sparse_ldlt.hpp): spheres of the paper's
// multilinkers packed into a ball, joined by steric contacts, as after 450 s of the paper scene
// (929 spheres in contact there, 3059 contacts, L 9120 blocks). The matrix is that of the
// eliminated step's contact points: ξ I + c Σ K per sphere, −c K between spheres in contact, K
// the contact's stiffness (k along the line of centres, a tenth of it across). Factor (order,
// pattern and numbers) and solve timed apart; counters: contacts, L's blocks.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <vector>

#include <Eigen/Dense>

#include "acto/core/random.hpp"
#include "acto/core/vector.hpp"
#include "acto/integrate/block_sparse_ldlt.hpp"

namespace {
using namespace acto;
using Factor = BlockSparseLDLT<3>;

struct Condensate {
  std::size_t spheres = 0, contacts = 0;
  Factor factor;
};

// n sphere centres on a face-centred cubic lattice (neighbours 11.8 nm apart) within a ball,
// each moved by up to 0.6 nm along each axis: about half of a sphere's twelve neighbours are
// then within the 12 nm of a contact, as in the paper scene's condensate (6.6 per sphere).
void build(Condensate& out, std::size_t n, std::uint64_t seed) {
  constexpr double spacing = 0.0118, jitter = 0.0006, contact = 0.012, drag = 0.113, c = 0.004, k = 500;
  const double cube = spacing * std::sqrt(2.0);  // the FCC cell's side
  RandomStream random(seed, 0, channel::setup, 0);
  std::vector<Vec3> lattice;
  for (int a = -4; a <= 4; ++a)
    for (int b = -4; b <= 4; ++b)
      for (int d = -100; d <= 100; ++d)
        for (const Vec3& basis : {Vec3(0, 0, 0), Vec3(0.5, 0.5, 0), Vec3(0.5, 0, 0.5), Vec3(0, 0.5, 0.5)})
          lattice.push_back(cube * (Vec3(a, b, d) + basis));
  // The n sites of a rod along z (the condensates line the filaments' bundles), nearest its middle.
  constexpr double rod = 2.4;  // in lattice spacings: the rod's radius
  std::erase_if(lattice, [&](const Vec3& x) { return x.head<2>().norm() > rod * spacing; });
  std::stable_sort(lattice.begin(), lattice.end(), [](const Vec3& x, const Vec3& y) { return std::abs(x.z()) < std::abs(y.z()); });
  lattice.resize(n);
  std::vector<Vec3> centres;
  for (const Vec3& x : lattice)
    centres.push_back(x + jitter * Vec3(2 * random.uniform() - 1, 2 * random.uniform() - 1, 2 * random.uniform() - 1));
  out.spheres = n;
  out.contacts = 0;
  out.factor.reset(n);
  std::vector<Eigen::Matrix3d> diagonal(n, drag * Eigen::Matrix3d::Identity());
  for (std::size_t i = 0; i < n; ++i)
    for (std::size_t j = 0; j < i; ++j) {
      const Vec3 d = centres[i] - centres[j];
      if (d.norm() > contact) continue;
      const Vec3 e = d.normalized();
      const Eigen::Matrix3d stiffness = k * (e * e.transpose()) + 0.1 * k * (Eigen::Matrix3d::Identity() - e * e.transpose());
      out.factor.add(i, j, -c * stiffness);
      out.factor.add(j, i, -c * stiffness);
      diagonal[i] += c * stiffness;
      diagonal[j] += c * stiffness;
      ++out.contacts;
    }
  for (std::size_t i = 0; i < n; ++i) out.factor.add(i, i, diagonal[i]);
}

void solids_factor(benchmark::State& state) {
  Condensate s;
  build(s, static_cast<std::size_t>(state.range(0)), 7);
  for (auto _ : state) {
    const bool ok = s.factor.factor();
    benchmark::DoNotOptimize(ok);
  }
  state.counters["contacts"] = static_cast<double>(s.contacts);
  state.counters["L_blocks"] = static_cast<double>(s.factor.lower_blocks());
}
BENCHMARK(solids_factor)->Arg(250)->Arg(1000)->Unit(benchmark::kMicrosecond);

void solids_solve(benchmark::State& state) {
  Condensate s;
  build(s, static_cast<std::size_t>(state.range(0)), 7);
  if (!s.factor.factor()) state.SkipWithError("not positive definite");
  Eigen::VectorXd h = Eigen::VectorXd::LinSpaced(static_cast<Eigen::Index>(3 * s.spheres), -1, 1), x;
  for (auto _ : state) {
    s.factor.solve(h, x);
    benchmark::DoNotOptimize(x.data());
    benchmark::ClobberMemory();
  }
  state.counters["contacts"] = static_cast<double>(s.contacts);
  state.counters["L_blocks"] = static_cast<double>(s.factor.lower_blocks());
}
BENCHMARK(solids_solve)->Arg(250)->Arg(1000)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
