// A clamped filament pulled by a constant force (docs/gallery/clamped_filament.md): its minus end
// fixed exactly, a force F along x on its plus end. Measures its mean extension ⟨x⟩ along F for
// each force of `--forces` (`--per-force` filaments each, independent samples) against the
// discrete worm-like chain acto simulates: n bonds of length ℓ, bending energy (κ/ℓ) Σ (1 − tᵢ·tᵢ₊₁)
// (effect/bending.hpp), load −F ℓ Σ tᵢ·x̂, free to turn about the fixed end; its exact ⟨x⟩ from the
// transfer matrix over each bond's polar angle. acto differs from it by its fixed bonds' measure
// (⟨x⟩ 0.1–0.7% of L lower) and a time-step bias (+1% of L at τ = 1 ms, +0.3% at 0.25 ms).
//
//   acto_clamped_filament [--forces 0.084,0.21,0.42,0.84] [--time 60] [--out DIR]     (--help: every flag)
#include <acto/effect/clamps.hpp>
#include <acto/io/json.hpp>
#include <acto/mechanics.hpp>

#include <cmath>
#include <cstdint>
#include <vector>

#include "acto_app/flags.hpp"
#include "acto_app/gallery.hpp"
#include "acto_app/program.hpp"

namespace {

using List = std::vector<double>;

struct Options : acto::app::GalleryRun {
  Options() : GalleryRun(/*time*/ 60, /*dt*/ 0.001, "clamped-filament-run") {}
  List forces{0.084, 0.21, 0.42, 0.84};
  std::size_t per_force = 8;
  double length = 1, rigidity = 0.0042, segmentation = 0.1, equilibration = 5;
};

// e^{−x} I₀(x), Abramowitz & Stegun 9.8.1–9.8.2 (relative error below 2·10⁻⁷).
double bessel_i0_scaled(double x) {
  if (x < 3.75) {
    const double t = (x / 3.75) * (x / 3.75);
    return std::exp(-x) * (1 + t * (3.5156229 + t * (3.0899424 + t * (1.2067492 + t * (0.2659732 + t * (0.0360768 + t * 0.0045813))))));
  }
  const double t = 3.75 / x;
  return (0.39894228 + t * (0.01328592 + t * (0.00225319 + t * (-0.00157565 + t * (0.00916281 + t * (-0.02057706 +
         t * (0.02635537 + t * (-0.01647633 + t * 0.00392377)))))))) / std::sqrt(x);
}

// ⟨x⟩/L of the chain: bonds tᵢ of weight exp(a Σ tᵢ·tᵢ₊₁ + b Σ tᵢ·x̂), a = κ/(ℓ kT), b = Fℓ/kT.
// Integrating out the azimuths leaves the kernel 2π e^{a cos θ cos θ'} I₀(a sin θ sin θ') between
// neighbours' polar angles θ; forward and backward products give each bond's angle distribution.
double chain_extension(int bonds, double a, double b, int grid = 1000) {
  const double h = acto::units::pi / grid;
  List theta(grid), w(grid), kernel(static_cast<std::size_t>(grid) * grid);
  for (int i = 0; i < grid; ++i) {
    theta[i] = (i + 0.5) * h;
    w[i] = std::sin(theta[i]) * std::exp(b * (std::cos(theta[i]) - 1));  // scaled: the largest weight 1
  }
  for (int i = 0; i < grid; ++i)
    for (int j = 0; j < grid; ++j)
      kernel[i * grid + j] =  // e^{a cos θ cos θ'} I₀(a sin θ sin θ'), scaled by e^{−a}
          std::exp(a * (std::cos(theta[i] - theta[j]) - 1)) * bessel_i0_scaled(a * std::sin(theta[i]) * std::sin(theta[j]));
  auto apply = [&](const List& v) {  // K v, normalised (only ratios matter)
    List out(grid, 0.0);
    double sum = 0;
    for (int i = 0; i < grid; ++i) {
      for (int j = 0; j < grid; ++j) out[i] += kernel[i * grid + j] * v[j];
      sum += out[i];
    }
    for (double& x : out) x /= sum;
    return out;
  };
  std::vector<List> forward{w}, backward(bonds, List(grid, 1.0));
  for (int k = 1; k < bonds; ++k) {
    forward.push_back(apply(forward.back()));
    for (int i = 0; i < grid; ++i) forward.back()[i] *= w[i];
  }
  for (int k = bonds - 2; k >= 0; --k) {
    List next = backward[k + 1];
    for (int i = 0; i < grid; ++i) next[i] *= w[i];
    backward[k] = apply(next);
  }
  double extension = 0;
  for (int k = 0; k < bonds; ++k) {
    double z = 0, c = 0;
    for (int i = 0; i < grid; ++i) {
      z += forward[k][i] * backward[k][i];
      c += forward[k][i] * backward[k][i] * std::cos(theta[i]);
    }
    extension += c / z / bonds;
  }
  return extension;
}

int simulate(const Options& o, acto::app::Run& run) {
  using namespace acto;
  Scene<3, Bending, Brownian, Clamps<3>> scene({.seed = o.seed}, Bending{}, Brownian{}, Clamps<3>{});
  const FiberParameters filament{.length = o.length, .segmentation = o.segmentation, .rigidity = o.rigidity, .radius = 0.0125};
  auto& clamps = scene.effect<Clamps<3>>();
  const std::size_t filaments = o.forces.size() * o.per_force;
  for (std::size_t f = 0; f < filaments; ++f) {  // side by side along y, the same force in a row
    scene.objects().add_fiber(filament, Vec3(0, 0.25 * static_cast<double>(f), 0), Vec3::UnitX());
    clamps.fix(scene.objects(), ScenePoint::minus_end(f));
    clamps.pull(scene.objects(), ScenePoint::plus_end(f), Vec3(o.forces[f / o.per_force], 0, 0));
  }
  List extension(filaments, 0.0);
  const std::uint64_t steps = steps_in(o.time, o.dt), first = steps_in(o.equilibration, o.dt);
  app::step_recorded(o, scene, run, [&](std::uint64_t s) {
    if (s <= first) return;
    for (std::size_t f = 0; f < filaments; ++f)
      extension[f] += scene.objects().fiber(f).end_to_end()[0] / o.length / static_cast<double>(steps - first);
  });

  // Per force: the mean over its filaments' time averages and its standard error; the chain's value.
  const double kT = scene.objects().medium().kT, bond = o.length / filament.segments();
  List mean(o.forces.size(), 0.0), error(o.forces.size(), 0.0), chain(o.forces.size());
  const auto n = static_cast<double>(o.per_force);
  for (std::size_t f = 0; f < filaments; ++f) mean[f / o.per_force] += extension[f] / n;
  for (std::size_t f = 0; f < filaments; ++f) error[f / o.per_force] += std::pow(extension[f] - mean[f / o.per_force], 2) / (n - 1) / n;
  for (std::size_t k = 0; k < o.forces.size(); ++k) {
    error[k] = std::sqrt(error[k]);
    chain[k] = chain_extension(filament.segments(), o.rigidity / bond / kT, o.forces[k] * bond / kT);
  }
  io::JsonObject result;
  result.add("length", o.length).add("persistence_length", o.rigidity / kT).add("bonds", static_cast<std::size_t>(filament.segments()));
  result.add("dt", o.dt).add("time", static_cast<double>(steps - first) * o.dt);
  app::print_result(result, {{"forces", app::json_list(o.forces)}, {"extension", app::json_list(mean)},
                             {"error", app::json_list(error)}, {"chain", app::json_list(chain)}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"A filament, minus end fixed, pulled by a constant force on its plus end: its mean extension along the\n"
               "force for each force, against the discrete worm-like chain's exact value (JSON).",
               "acto_clamped_filament"};
  Options o;
  using namespace acto::app;
  add_reals(cli, "--forces", o.forces, "forces on the plus end (pN), each on --per-force filaments", 1e-9, 1e3);
  add_count(cli, "--per-force", o.per_force, "filaments per force (independent samples)", std::size_t(2), std::size_t(10'000));
  add_positive(cli, "--length", o.length, "filament length L (µm)", 1e3);
  add_positive(cli, "--rigidity", o.rigidity, "bending rigidity κ (pN·µm²); persistence length κ/kT", 1e3);
  add_positive(cli, "--segmentation", o.segmentation, "segment length asked for (µm)", 1e3);
  add_positive(cli, "--time", o.time, "simulated time (s)", 1e6);
  add_positive(cli, "--equilibration", o.equilibration, "time before the extension is averaged (s)", 1e6);
  add_run_flags(cli, o, "frames and order parameters every T s", "random seed");
  return run(argc, argv, cli, [&](Run& stage) {
    if (o.equilibration + o.dt > o.time) throw usage_error("--equilibration: expected at least a step less than --time");
    return simulate(o, stage);
  });
}
