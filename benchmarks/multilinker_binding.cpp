// multilinker_binding: the fraction of multilinker hands bound in the paper's scene at 250
// filaments (1:1:1:1, V = 6, steric, 2 µm box; --motors 0 removes the contraction), each seed's
// mean over 16 snapshots 0.256 s apart up to 8 s, for one time step, noise and solid motion
// (docs/numerics.md, "kinetics"). One line per seed: dt, noise, solid motion, motors, seed, hands
// bound, crosslinkers bridging; then their means and standard errors (on stderr). It steps with
// the library's default solver (conjugate gradients), where accuracy_cost's rows use BiCGStab:
// the two agree within their errors, not bit for bit.
//
//   multilinker_binding --dt 0.004 --noise compensated --solid-motion held [--motors 0] [--seeds 8]
#include <acto/mechanics.hpp>
#include <acto/scenes/paper.hpp>

#include <CLI/CLI.hpp>

#include "acto_app/flags.hpp"
#include "acto_app/program.hpp"

#include <cmath>
#include <cstddef>
#include <cstdio>
#include <string>
#include <utility>
#include <vector>

namespace {

struct Options {
  double dt = 0.004;
  acto::NoiseScheme noise = acto::NoiseScheme::cytosim;
  acto::SolidMotion solid_motion = acto::SolidMotion::best_fit;
  std::size_t motors = 250;
  std::size_t first_seed = 1, seeds = 8;
};

constexpr std::size_t filaments = 250;
constexpr double end_time = 8.0, interval = 0.256;  // s; a multiple of every τ in 0.25–32 ms
constexpr long snapshots = 16;

// One seed's means of the hands bound and the crosslinkers bridging.
std::pair<double, double> one_seed(const Options& o, std::size_t seed) {
  using namespace acto;
  auto scene = make_paper_scene<6, Steric>({.filaments = filaments, .motors = o.motors, .crosslinkers = filaments,
                                            .multilinkers = filaments, .seed = seed});
  using ML = PaperMultilinkers<decltype(scene)>;
  ImplicitEuler integrate({.dt = o.dt, .noise = o.noise, .solid_motion = o.solid_motion});
  const long steps = std::lround(end_time / o.dt), every = std::lround(interval / o.dt);
  double bound = 0, bridging = 0;
  for (long step = 1; step <= steps; ++step) {
    integrate.step(scene);
    if ((steps - step) % every != 0 || (steps - step) / every >= snapshots) continue;
    const auto m = scene.effect<ML>().counts();
    const auto c = scene.effect<Crosslinkers>().counts();
    bound += double(m.bound_hands) / double(m.bound_hands + m.free_hands);
    bridging += double(c.bridging) / double(c.total());
  }
  return {bound / snapshots, bridging / snapshots};
}

// Whether dt divides `time` (s) to within rounding.
bool divides(double dt, double time) {
  const double n = std::round(time / dt);
  return n >= 1 && std::abs(n * dt - time) <= 1e-9 * time;
}

// Mean and standard error of the seeds' values.
std::pair<double, double> mean_and_error(const std::vector<double>& values) {
  const double n = static_cast<double>(values.size());
  double mean = 0, ss = 0;
  for (double v : values) mean += v / n;
  for (double v : values) ss += (v - mean) * (v - mean);
  return {mean, n > 1 ? std::sqrt(ss / (n - 1) / n) : NAN};
}

int run(const Options& o) {
  // Checked before any output: a refused --dt leaves nothing half-written.
  if (!divides(o.dt, interval) || !divides(o.dt, end_time)) acto::throw_parameter("--dt (s)", o.dt, "a divisor of 0.256 s and of 8 s");
  std::vector<double> bound, bridging;
  std::printf("dt_s,noise,solid_motion,motors,seed,hands_bound,crosslinkers_bridging\n");
  for (std::size_t seed = o.first_seed; seed < o.first_seed + o.seeds; ++seed) {
    const auto [b, x] = one_seed(o, seed);
    bound.push_back(b);
    bridging.push_back(x);
    std::printf("%g,%s,%s,%zu,%zu,%.6f,%.6f\n", o.dt, std::string(acto::name_of(o.noise)).c_str(),
                std::string(acto::name_of(o.solid_motion)).c_str(), o.motors, seed, b, x);
    std::fflush(stdout);
  }
  const auto [b, be] = mean_and_error(bound);
  const auto [x, xe] = mean_and_error(bridging);
  std::fprintf(stderr, "hands bound %.4f ± %.4f, crosslinkers bridging %.4f ± %.4f (standard errors, %zu seeds)\n", b, be, x, xe,
               bound.size());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli("Multilinker hands bound in the paper's scene at 250 filaments (mean over 4-8 s) for one dt, noise and "
               "solid motion, seed by seed.",
               "multilinker_binding");
  Options o;
  acto::app::add_positive(cli, "--dt", o.dt, "time step (s), a divisor of 0.256 s and of 8 s");
  acto::app::add_noise(cli, o.noise);
  acto::app::add_solid_motion(cli, o.solid_motion);
  acto::app::add_count(cli, "--motors", o.motors, "motors (0: no contraction)", std::size_t{0}, std::size_t{100000});
  acto::app::add_count(cli, "--first-seed", o.first_seed, "first seed", std::size_t{1}, std::size_t{1000000});
  acto::app::add_count(cli, "--seeds", o.seeds, "seeds", std::size_t{1}, std::size_t{10000});
  return acto::app::run(argc, argv, cli, [&] { return run(o); });
}
