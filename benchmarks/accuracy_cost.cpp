// What accuracy costs in time (issue 6). Sweeps the integrator's settings — time step τ, solver
// tolerance, segmentation, implicitness θ (1 = Cytosim's backward Euler, ½ = trapezoidal) and
// the solver (preconditioners, conjugate gradients) — over reference scenes whose answer is exact or computed once at the
// finest setting, and prints one CSV row per setting and observable: the error with its
// statistical uncertainty, the mean solver iterations per step and the wall and processor time
// per simulated second (stepping only; setup and measurement excluded).
//
//   accuracy_cost [--quick] [--out FILE.csv]
//                 [--scene thermal_fiber|crosslinker|motor|motor_stiff_cargo|paper]
//
// CSV on stdout (and in FILE.csv): one row per setting and observable; `sweep` says which
// parameter the row varies from the paper's setting. Tolerance rows are also compared, paired
// (same random numbers), with the tightest tolerance at the same τ, and preconditioner rows (CG's
// too) with plain BiCGStab: `paired_difference` isolates the effect of that one setting.
//
// `noise` names the step's noise scheme: cytosim (Cytosim's, every sweep) or compensated
// (integrate/noise_scheme.hpp; τ rows at θ = 1), so that the two compare row by row. The last
// column, `solid_motion`, names how solids are restored after the step: best_fit (every row but
// the paper scene's last τ rows) or held (integrate/solid_motion.hpp; compensated noise). Only
// the paper scene has solids.
//
// Scenes (paper's filaments: L = 0.5 µm, κ = 0.075 pN·µm², η = 0.5 pN·s/µm², kT = 0.0042 pN·µm):
//  thermal_fiber  free fibers in 3D; ⟨cos θ⟩ of consecutive segments. The bending energy
//                 (κ/2ℓ³)Σ|xᵢ₊₁ − 2xᵢ + xᵢ₋₁|² = (κ/ℓ)Σ(1 − cos θᵢ), so the angles are independent
//                 with weight exp(a cos θ): ⟨cos θ⟩ = coth a − 1/a, a = κ/(ℓ kT). The observable
//                 is the fluctuation 1 − ⟨cos θ⟩ (≈ 1/a = ℓ/Lp): its relative error is minus the
//                 relative error of the measured persistence length, to first order.
//  crosslinker    pairs of free fibers joined at their centres by one doubly bound paper
//                 crosslinker (k = 250 pN/µm); equipartition ⟨d²⟩/3 = kT/k per axis.
//  motor          a paper motor hand walking on a held track, its other hand (a binder) on a
//                 free cargo fiber pulled back by a constant F = 3 pN. In steady state the
//                 link carries F + ξu (cargo drag ξ), so u = v0(1 − (F + ξu)/Fs), i.e.
//                 u = v0(1 − F/Fs)/(1 + ξv0/Fs) (docs/validation.md, motor under load).
//  motor_stiff_cargo  the same with a cargo ten times as rigid, which does not fold: the error
//                 of the motor's own kinetics (docs/numerics.md, "kinetics"). τ sweeps only.
//  paper          the seed paper's scene at 250 filaments (1:1:1:1, V = 6, steric, 2 µm box):
//                 crosslinker and motor bridging fractions, multilinker hands bound, proximity
//                 graph density (cutoff 0.2 µm), each averaged over 16 snapshots 0.256 s apart
//                 up to T = 8 s (every τ divides both), 8 seeds, against the same run at the
//                 finest setting (τ = 0.25 ms, tolerance 1e-4). One snapshot of 250 filaments
//                 varies by 10–15% from seed to seed: the average over the second half and the
//                 seeds resolves a 5% error. --quick: 0.512 s, one snapshot, 1 seed, τ = 2 ms.
//
// A setting whose step throws acto::error (non-finite state, solver not converging) gives a row
// with status "error" and the message: where a setting stops being stable is a result.
#include <acto/graph/degree.hpp>
#include <acto/graph/filament_snapshot.hpp>
#include <acto/graph/proximity_graph.hpp>
#include <acto/io/atomic_file.hpp>
#include <acto/mechanics.hpp>
#include <acto/observe/snapshot.hpp>
#include <acto/scenes/paper.hpp>

#include <CLI/CLI.hpp>

#include "acto_app/flags.hpp"
#include "acto_app/output.hpp"
#include "acto_app/program.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <ctime>
#include <functional>
#include <iostream>
#include <sstream>
#include <string>
#include <string_view>
#include <vector>

namespace {

using namespace acto;
using Clock = std::chrono::steady_clock;

struct Setting {
  double dt = 0.004;
  double tolerance = 0.05;
  double segmentation = 0.1;
  double theta = 1.0;
  Preconditioner preconditioner = Preconditioner::none;
  Solver solver = Solver::bicgstab;
  NoiseScheme noise = NoiseScheme::cytosim;  // compensated: the new scheme's own rows
  SolidMotion solid_motion = SolidMotion::best_fit;  // held: the solids' restoration for held anchors
};

const char* name_of(Preconditioner p) {
  switch (p) {
    case Preconditioner::block: return "block";
    case Preconditioner::isotropic: return "isotropic";
    case Preconditioner::solids: return "solids";
    case Preconditioner::schur: return "schur";
    default: return "none";
  }
}
const char* name_of(Solver s) { return s == Solver::conjugate_gradient ? "cg" : "bicgstab"; }

/// The solver settings the preconditioner sweep compares with plain BiCGStab (Cytosim's).
std::vector<Setting> solver_settings() {
  return {{.preconditioner = Preconditioner::block}, {.preconditioner = Preconditioner::isotropic},
          {.preconditioner = Preconditioner::schur}, {.solver = Solver::conjugate_gradient}};
}

/// Sizes of the runs: the full sweep, or the CI smoke test (--quick).
struct Sizes {
  int fibers;              // thermal fiber scene
  int pairs;               // crosslinker scene
  int motors;              // motor scene: independent track–motor–cargo systems
  double thermal_time;     // simulated time of the thermal and crosslinker scenes (s)
  int min_samples;         // at least this many sampled steps, however large τ
  double motor_time;       // measured walking time (s), after a transient
  double paper_time;       // time of the paper scene's last snapshot (s)
  int paper_snapshots;     // snapshots averaged, paper_interval apart, the last at paper_time
  double paper_interval;   // s; a multiple of every τ swept
  int paper_seeds;
};
// The paper scene: 8 s (a multiple of every τ swept, where 10 s is not), 8 seeds.
constexpr Sizes full_sizes{256, 128, 32, 0.5, 200, 2.0, 8.0, 16, 0.256, 8};
constexpr Sizes quick_sizes{48, 24, 8, 0.1, 40, 0.4, 0.512, 1, 0.256, 1};

/// Wall time, processor time and solver iterations of the steps taken (steps only, nothing
/// measured between). The program is single-threaded, so processor time is the time of the
/// step itself even when other jobs share the cores (wall time then is not).
struct Cost {
  long steps = 0;
  long iterations = 0;
  double wall = 0;       // s
  double cpu = 0;        // s
  double simulated = 0;  // s

  template <class Scene>
  void step(ImplicitEuler& integrate, Scene& scene) {
    const auto start = Clock::now();
    const std::clock_t cpu_start = std::clock();
    const StepReport r = integrate.step(scene);
    cpu += double(std::clock() - cpu_start) / CLOCKS_PER_SEC;
    wall += std::chrono::duration<double>(Clock::now() - start).count();
    iterations += r.iterations;
    ++steps;
    simulated += integrate.parameters().dt;
  }
  void add(const Cost& o) {
    steps += o.steps;
    iterations += o.iterations;
    wall += o.wall;
    cpu += o.cpu;
    simulated += o.simulated;
  }
};

/// What one setting produced: for each observable, independent samples (per fiber, per pair,
/// per motor, or per seed); or the acto::error that stopped it.
struct Outcome {
  std::vector<std::vector<double>> samples;
  Cost cost;
  std::string failure;  // empty: ran to the end
};

struct Estimate {
  double mean = NAN, error = NAN;  // error: standard error of the mean
};

Estimate estimate(const std::vector<double>& x) {
  Estimate e;
  const auto n = static_cast<double>(x.size());
  if (x.empty()) return e;
  double sum = 0;
  for (double v : x) sum += v;
  e.mean = sum / n;
  if (x.size() < 2) return e;
  double ss = 0;
  for (double v : x) ss += (v - e.mean) * (v - e.mean);
  e.error = std::sqrt(ss / (n - 1) / n);
  return e;
}

IntegratorParameters integrator(const Setting& s) {
  return {.dt = s.dt, .tolerance = s.tolerance, .preconditioner = s.preconditioner, .solver = s.solver, .theta = s.theta,
          .noise = s.noise, .solid_motion = s.solid_motion};
}

/// Steps to reach `time` (τ divides the times used here); sampling starts after `burn_in` (s),
/// and at least `min_samples` steps are sampled so that large τ still gives a sample.
struct Schedule {
  long burn_in_steps, steps;
};
Schedule schedule(double dt, double time, double burn_in, int min_samples) {
  const long burn = std::max(5L, std::lround(burn_in / dt));
  return {burn, burn + std::max<long>(min_samples, std::lround(time / dt))};
}

/// Steps `scene` through `when`; after the burn-in each step calls add(sums), which adds its
/// measurement to the sums of `units` independent units (fibers, pairs), and their time averages
/// are the outcome's samples. An acto::error stops the run: the outcome's failure.
template <class Scene, class Add>
Outcome time_averages(ImplicitEuler& integrate, Scene& scene, Schedule when, int units, Add&& add) {
  std::vector<double> sums(static_cast<std::size_t>(units), 0.0);
  Outcome out;
  try {
    for (long step = 0; step < when.steps; ++step) {
      out.cost.step(integrate, scene);
      if (step >= when.burn_in_steps) add(sums);
    }
  } catch (const acto::error& e) {
    out.failure = e.what();
    return out;
  }
  for (double& v : sums) v /= static_cast<double>(when.steps - when.burn_in_steps);
  out.samples.push_back(std::move(sums));
  return out;
}

// ---------------------------------------------------------------------------------------------
// thermal_fiber: ⟨cos θ⟩ between consecutive segments of free fibers.

double thermal_exact(double segmentation) {
  const FiberParameters p{.segmentation = segmentation};
  const double a = p.rigidity / ((p.length / p.segments()) * units::kT_default);
  return 1 - (1 / std::tanh(a) - 1 / a);  // 1 − ⟨cos θ⟩
}

Outcome thermal_fiber(const Setting& s, const Sizes& z, std::uint64_t seed) {
  Scene<3, Bending, Brownian> scene({.medium = {}, .seed = seed}, Bending{}, Brownian{});
  const FiberParameters p{.segmentation = s.segmentation};
  for (int f = 0; f < z.fibers; ++f) scene.objects().add_fiber(p, Vec3(2.0 * f, 0, 0), Vec3(0, 1, 0));
  ImplicitEuler integrate(integrator(s));
  const int n = p.segments();
  // The slowest bending mode relaxes at κ(4.73/L)⁴/(ξ/L) ≈ 420 /s: 20 ms is ~8 relaxation times.
  const Schedule when = schedule(s.dt, z.thermal_time, 0.02, z.min_samples);
  // Per-fiber time averages are independent samples.
  return time_averages(integrate, scene, when, z.fibers, [&](std::vector<double>& sum) {
    for (int f = 0; f < z.fibers; ++f) {
      const auto fiber = scene.objects().fiber(static_cast<std::size_t>(f));
      double c = 0;
      for (int i = 0; i + 1 < n; ++i)
        c += (fiber.point(i + 1) - fiber.point(i)).normalized().dot((fiber.point(i + 2) - fiber.point(i + 1)).normalized());
      sum[static_cast<std::size_t>(f)] += 1 - c / (n - 1);
    }
  });
}

// ---------------------------------------------------------------------------------------------
// crosslinker: link equipartition.

Outcome crosslinker(const Setting& s, const Sizes& z, std::uint64_t seed) {
  const Hand<Binder> hand{.binding_rate = 0, .binding_range = 0.02, .unbinding = {.rate = 0}};  // stays bound
  const double k = 250;  // the paper's crosslinker
  Scene<3, Bending, Brownian, Crosslinkers> scene({.medium = {}, .seed = seed}, Bending{}, Brownian{},
                                                  Crosslinkers(static_cast<std::size_t>(z.pairs), Box<3>(1000.0),
                                                               {.stiffness = k}, hand, hand));
  auto& o = scene.objects();
  auto& xl = scene.effect<Crosslinkers>();
  const FiberParameters p{.segmentation = s.segmentation};
  // Two perpendicular fibers crossing at their centres, 10 nm apart: translating one changes only
  // the link's extension d, so its marginal is exactly exp(−k d²/2kT).
  for (int i = 0; i < z.pairs; ++i) {
    const Vec3 base(3.0 * i, 0, 0);
    o.add_fiber(p, base + Vec3(0, -0.25, 0), Vec3(0, 1, 0));
    o.add_fiber(p, base + Vec3(-0.25, 0, 0.01), Vec3(1, 0, 0));
    xl.attach(o, static_cast<std::size_t>(i), 0, static_cast<std::size_t>(2 * i), 0.25, 1.0);
    xl.attach(o, static_cast<std::size_t>(i), 1, static_cast<std::size_t>(2 * i + 1), 0.25, 1.0);
  }
  ImplicitEuler integrate(integrator(s));
  // Relative translation relaxes at 2k/ξ ≈ 700 /s: 20 ms is 14 relaxation times.
  const Schedule when = schedule(s.dt, z.thermal_time, 0.02, z.min_samples);
  return time_averages(integrate, scene, when, z.pairs, [&](std::vector<double>& sum) {
    for (int i = 0; i < z.pairs; ++i)
      sum[static_cast<std::size_t>(i)] += xl.force_on_hand_a(o, static_cast<std::size_t>(i)).squaredNorm() / (3 * k * k);
  });
}

// ---------------------------------------------------------------------------------------------
// motor: speed under a constant load.

/// The motor scene's fixtures, not part of the paper's model: stiff springs holding chosen
/// points at fixed positions (the track) and a constant force on others (the load). One effect
/// of the effect interface (effect/effect.hpp), implicit like confinement.
struct TrackAndLoad {
  static constexpr std::string_view name = "TrackAndLoad";
  double hold_stiffness = 1000;     // pN/µm
  std::vector<std::size_t> held;    // point indices
  std::vector<Vec3> anchor;         // where each held point is held (µm)
  std::vector<std::size_t> loaded;  // point indices
  Vec3 load_per_point = Vec3::Zero();  // pN

  void add_force(const Objects<3>& o, Coordinates& f) const {
    for (std::size_t n = 0; n < held.size(); ++n)
      f.segment<3>(static_cast<Eigen::Index>(3 * held[n])) -= hold_stiffness * (Vec3(o.point(held[n])) - anchor[n]);
    for (std::size_t i : loaded) f.segment<3>(static_cast<Eigen::Index>(3 * i)) += load_per_point;
  }
  void add_stiffness(const Objects<3>&, const Coordinates& v, Coordinates& out) const {
    for (std::size_t i : held) out.segment<3>(static_cast<Eigen::Index>(3 * i)) -= hold_stiffness * v.segment<3>(static_cast<Eigen::Index>(3 * i));
  }
  void add_preconditioner(const Objects<3>&, BlockStiffness<3>& blocks) const {
    for (std::size_t i : held) blocks.add_isotropic(i, i, -hold_stiffness);
  }
  // The compensated noise's random force: √(kT k) η on each held point, of covariance kT(−K).
  void add_thermal_force(const Objects<3>& o, const StepContext<3>& context, Coordinates& g) const {
    for (std::size_t n = 0; n < held.size(); ++n) {
      RandomStream random = context.thermal_random(static_cast<std::uint32_t>(n));
      g.segment<3>(static_cast<Eigen::Index>(3 * held[n])) += std::sqrt(o.medium().kT * hold_stiffness) * gaussian_vector<3>(random);
    }
  }
};

constexpr double motor_load = 3.0;  // pN, half the stall force

double motor_exact() {
  const Hand<Motor> m = paper_motor();
  const double v0 = m.activity.unloaded_speed, fs = m.activity.stall_force;
  const FiberParameters p;
  const double xi = fiber_drag(p.length, p.radius, units::viscosity_paper);
  return v0 * (1 - motor_load / fs) / (1 + xi * v0 / fs);
}

// The cargo's rigidity: the paper's filament, or ten times it (motor_stiff_cargo). Pulled at its
// centre against a load spread over its points, the paper's cargo folds back into a V (its front
// half is compressed), and at large τ the fold, not the motor, sets most of the speed's error.
constexpr double stiff_cargo_rigidity = 10 * 0.075;  // pN·µm²

Outcome motor(const Setting& s, const Sizes& z, std::uint64_t seed, double cargo_rigidity = FiberParameters{}.rigidity) {
  using MotorBinder = Couples<Hand<Motor>, Hand<Binder>>;
  Hand<Motor> walker = paper_motor();
  walker.binding_rate = 0;  // attached by hand, never detaches: one motor walks the whole run
  walker.unbinding.rate = 0;
  const Hand<Binder> holder{.binding_rate = 0, .binding_range = 0.05, .unbinding = {.rate = 0}};
  const FiberParameters p{.segmentation = s.segmentation};
  Scene<3, Bending, Brownian, MotorBinder, TrackAndLoad> scene(
      {.medium = {}, .seed = seed}, Bending{}, Brownian{},
      MotorBinder(static_cast<std::size_t>(z.motors), Box<3>(1000.0), {.stiffness = 250}, walker, holder), TrackAndLoad{});
  auto& o = scene.objects();
  auto& couples = scene.effect<MotorBinder>();
  auto& fixture = scene.effect<TrackAndLoad>();
  const double start = 0.05;  // motor abscissa on the track (µm)
  for (int i = 0; i < z.motors; ++i) {
    const Vec3 base(3.0 * i, 0, 0);
    const std::size_t track = o.add_fiber(p, base, Vec3(1, 0, 0));
    // Cargo parallel to the track, 10 nm off it, its centre over the motor: the link starts
    // almost relaxed and the load acts through the cargo's centre (no torque).
    FiberParameters cargo_parameters = p;
    cargo_parameters.rigidity = cargo_rigidity;
    const std::size_t cargo = o.add_fiber(cargo_parameters, base + Vec3(start - 0.25, 0.01, 0), Vec3(1, 0, 0));
    const auto t = o.fiber(track), c = o.fiber(cargo);
    for (int j = 0; j < t.num_points(); ++j) {
      fixture.held.push_back(t.first_point() + static_cast<std::size_t>(j));
      fixture.anchor.push_back(t.point(j));
    }
    for (int j = 0; j < c.num_points(); ++j) fixture.loaded.push_back(c.first_point() + static_cast<std::size_t>(j));
    fixture.load_per_point = Vec3(-motor_load / c.num_points(), 0, 0);
    couples.attach(o, static_cast<std::size_t>(i), 0, track, start, 1.0);
    couples.attach(o, static_cast<std::size_t>(i), 1, cargo, 0.25, 1.0);
  }
  ImplicitEuler integrate(integrator(s));
  // The link's stretch relaxes at k(1/ξ + v0/Fs) ≈ 360 /s: 0.1 s is far past the transient.
  const long burn_in = std::max(3L, std::lround(0.1 / s.dt));
  const long steps = burn_in + std::max(20L, std::lround(z.motor_time / s.dt));
  std::vector<double> from(static_cast<std::size_t>(z.motors));
  Outcome out;
  double t0 = 0;
  try {
    for (long step = 0; step < steps; ++step) {
      if (step == burn_in) {
        t0 = scene.time();
        for (int i = 0; i < z.motors; ++i) from[static_cast<std::size_t>(i)] = couples.state(static_cast<std::size_t>(i)).hands[0].abscissa;
      }
      out.cost.step(integrate, scene);
    }
  } catch (const acto::error& e) {
    out.failure = e.what();
    return out;
  }
  std::vector<double> speed;
  for (int i = 0; i < z.motors; ++i) {
    const auto& h = couples.state(static_cast<std::size_t>(i)).hands[0];
    if (!h.bound()) {
      out.failure = "motor " + std::to_string(i) + " ran off its track";
      return out;
    }
    speed.push_back((h.abscissa - from[static_cast<std::size_t>(i)]) / (scene.time() - t0));
  }
  out.samples.push_back(std::move(speed));
  return out;
}

// ---------------------------------------------------------------------------------------------
// paper: the seed paper's scene at 250 filaments.

const std::vector<std::string> paper_observables = {"crosslinkers_bridging", "motors_bridging", "multilinker_hands_bound",
                                                    "graph_density"};

/// Adds one snapshot's observables, in the order of paper_observables.
template <class Scene>
void add_paper_snapshot(const Scene& scene, std::vector<double>& sums) {
  using ML = PaperMultilinkers<Scene>;
  const auto c = scene.template effect<Crosslinkers>().counts(), m = scene.template effect<Motors>().counts();
  const auto ml = scene.template effect<ML>().counts();
  sums[0] += double(c.bridging) / double(c.total());
  sums[1] += double(m.bridging) / double(m.total());
  sums[2] += double(ml.bound_hands) / double(ml.bound_hands + ml.free_hands);
  sums[3] += graph_density(proximity_graph(filament_snapshot(scene.objects()), 0.2));
}

Outcome paper(const Setting& s, const Sizes& z) {
  const std::size_t n = 250;
  Outcome out;
  out.samples.resize(paper_observables.size());
  for (int seed = 1; seed <= z.paper_seeds; ++seed) {
    auto scene = make_paper_scene<6, Steric>({.filaments = n, .motors = n, .crosslinkers = n, .multilinkers = n,
                                              .seed = static_cast<std::uint64_t>(seed),
                                              .fibers = {.segmentation = s.segmentation}});
    ImplicitEuler integrate(integrator(s));
    const long steps = std::lround(z.paper_time / s.dt), every = std::lround(z.paper_interval / s.dt);
    // Snapshots at multiples of the interval, the last at paper_time: τ must divide both.
    if (every < 1 || std::abs(double(every) * s.dt - z.paper_interval) > 1e-9 * z.paper_interval ||
        std::abs(double(steps) * s.dt - z.paper_time) > 1e-9 * z.paper_time)
      throw_parameter("paper scene dt (s)", s.dt, "a divisor of the snapshot interval and of the run's time");
    std::vector<double> sums(paper_observables.size(), 0.0);
    Cost cost;
    try {
      for (long step = 1; step <= steps; ++step) {
        cost.step(integrate, scene);
        if ((steps - step) % every == 0 && (steps - step) / every < z.paper_snapshots) add_paper_snapshot(scene, sums);
      }
    } catch (const acto::error& e) {
      out.failure = "seed " + std::to_string(seed) + ": " + e.what();
      out.cost.add(cost);
      return out;
    }
    out.cost.add(cost);
    for (std::size_t k = 0; k < sums.size(); ++k) out.samples[k].push_back(sums[k] / z.paper_snapshots);
  }
  return out;
}

// ---------------------------------------------------------------------------------------------
// Sweeps and output.

/// Which sweep a setting belongs to: each varies one parameter from the paper's setting
/// (τ = 4 ms, tolerance 0.05, segmentation 0.1 µm, θ = 1, no preconditioner).
enum class Sweep { reference, dt, tolerance, preconditioner, segmentation };
const char* name_of(Sweep s) {
  switch (s) {
    case Sweep::reference: return "reference";
    case Sweep::dt: return "dt";
    case Sweep::tolerance: return "tolerance";
    case Sweep::preconditioner: return "preconditioner";
    default: return "segmentation";
  }
}

struct Point {
  Sweep sweep;
  Setting setting;
};

struct Reference {
  std::vector<Estimate> values;  // per observable; error 0 for exact answers
};

struct Result {
  Point point;
  Outcome outcome;
  Reference reference;
  const Result* companion = nullptr;  // same random numbers, one setting changed
};

std::string number(double v, int digits) {
  if (std::isnan(v)) return "nan";
  if (std::isinf(v)) return v > 0 ? "inf" : "-inf";
  char text[32];
  std::snprintf(text, sizeof text, "%.*g", digits, v);
  return text;
}

std::string quoted(const std::string& s) {
  if (s.empty()) return "";
  std::string q = "\"";
  for (char c : s) {
    if (c == '"') q += '"';
    q += c == '\n' ? ' ' : c;
  }
  return q + "\"";
}

class Table {
 public:
  explicit Table(std::string path) : path_(std::move(path)) {
    add("scene,observable,sweep,dt_s,tolerance,segmentation_um,theta,preconditioner,solver,samples,status,value,value_error,"
        "reference,reference_error,relative_error,relative_error_uncertainty,paired_with,paired_difference,"
        "paired_difference_uncertainty,iterations_per_step,wall_s_per_simulated_s,cpu_s_per_simulated_s,message,noise,solid_motion\n");
  }
  void rows(const std::string& scene, const std::vector<std::string>& observables, const Result& r) {
    const Setting& s = r.point.setting;
    const Outcome& o = r.outcome;
    const bool ok = o.failure.empty();
    const double per_s = o.cost.simulated > 0 ? o.cost.wall / o.cost.simulated : NAN;
    const double cpu_per_s = o.cost.simulated > 0 ? o.cost.cpu / o.cost.simulated : NAN;
    const double iterations = o.cost.steps > 0 ? double(o.cost.iterations) / double(o.cost.steps) : NAN;
    for (std::size_t k = 0; k < observables.size(); ++k) {
      const Estimate e = ok ? estimate(o.samples[k]) : Estimate{};
      const Estimate ref = r.reference.values[k];
      // δ = m/r − 1, σδ² = (σm/r)² + (m σr/r²)² (independent runs: different τ or seeds).
      const double rel = e.mean / ref.mean - 1;
      const double unc = std::hypot(e.error / ref.mean, e.mean * ref.error / (ref.mean * ref.mean));
      // Paired: the same random numbers with one setting changed; per-sample differences cancel
      // the sampling noise the two runs share.
      std::string with;
      Estimate paired;
      if (ok && r.companion && r.companion->outcome.failure.empty()) {
        const auto& a = o.samples[k];
        const auto& b = r.companion->outcome.samples[k];
        const Estimate base = estimate(b);
        std::vector<double> d;
        for (std::size_t i = 0; i < a.size() && i < b.size(); ++i) d.push_back((a[i] - b[i]) / base.mean);
        paired = estimate(d);
        const Setting& c = r.companion->point.setting;
        with = r.point.sweep == Sweep::tolerance ? "tolerance " + number(c.tolerance, 3)
                                                  : std::string("preconditioner ") + name_of(c.preconditioner);
      }
      std::string line = scene + "," + observables[k] + "," + name_of(r.point.sweep) + "," + number(s.dt, 6) + "," +
                         number(s.tolerance, 3) + "," + number(s.segmentation, 4) + "," + number(s.theta, 3) + "," +
                         name_of(s.preconditioner) + "," + name_of(s.solver) + "," + std::to_string(ok ? o.samples[k].size() : 0) + "," +
                         (ok ? "ok" : "error") + "," + number(e.mean, 6) + "," + number(e.error, 3) + "," +
                         number(ref.mean, 6) + "," + number(ref.error, 3) + "," + number(rel, 4) + "," + number(unc, 3) +
                         "," + with + "," + number(paired.mean, 4) + "," + number(paired.error, 3) + "," +
                         number(iterations, 4) + "," + number(per_s, 4) + "," + number(cpu_per_s, 4) + "," + quoted(o.failure) + "," +
                         std::string(name_of(s.noise)) + "," + std::string(name_of(s.solid_motion)) + "\n";
      add(line);
    }
  }
  void save() const {
    if (!path_.empty()) io::write_atomically(path_, [&](std::ostream& out) { out << text_; });
  }

 private:
  void add(const std::string& line) {
    std::fputs(line.c_str(), stdout);
    std::fflush(stdout);
    text_ += line;
  }
  std::string path_, text_;
};

using Runner = std::function<Outcome(const Setting&, const Sizes&)>;

struct Study {
  std::string scene;
  std::vector<std::string> observables;
  Runner run;
  std::function<Reference(const Setting&)> exact;  // empty: the reference is the Sweep::reference point
};

void progress(const std::string& scene, const Point& p, const Outcome& o) {
  const Setting& s = p.setting;
  std::fprintf(stderr, "%-13s %-14s dt %-8g tol %-6g seg %-5g theta %-3g %-11s %-8s %-9s %-8s %7.2f s (cpu %.2f s), %5.1f iter/step%s%.160s\n",
               scene.c_str(), name_of(p.sweep), s.dt, s.tolerance, s.segmentation, s.theta, std::string(name_of(s.noise)).c_str(),
               std::string(name_of(s.solid_motion)).c_str(), name_of(s.preconditioner),
               name_of(s.solver), o.cost.wall, o.cost.cpu, o.cost.steps ? double(o.cost.iterations) / double(o.cost.steps) : 0.0,
               o.failure.empty() ? "" : "  ERROR: ", o.failure.c_str());
}

bool same_except_tolerance(const Setting& a, const Setting& b) {
  return a.dt == b.dt && a.segmentation == b.segmentation && a.theta == b.theta && a.preconditioner == b.preconditioner &&
         a.solver == b.solver && a.noise == b.noise && a.solid_motion == b.solid_motion;
}

/// Runs every point of `study` and prints its rows. Tolerance points are paired with the
/// tightest tolerance at the same τ, preconditioner points with no preconditioner.
bool sweep(const Study& study, const std::vector<Point>& points, const Sizes& z, Table& table) {
  std::vector<Result> results;
  results.reserve(points.size());
  for (const Point& p : points) {
    results.push_back({p, study.run(p.setting, z), {}, nullptr});
    progress(study.scene, p, results.back().outcome);
  }
  Reference measured;
  if (!study.exact) {
    const auto ref = std::find_if(results.begin(), results.end(), [](const Result& r) { return r.point.sweep == Sweep::reference; });
    if (ref == results.end() || !ref->outcome.failure.empty()) {
      std::fprintf(stderr, "accuracy_cost: the reference run of %s failed\n", study.scene.c_str());
      return false;
    }
    for (const auto& x : ref->outcome.samples) measured.values.push_back(estimate(x));
  }
  for (Result& r : results) {
    r.reference = study.exact ? study.exact(r.point.setting) : measured;
    const Setting& s = r.point.setting;
    for (const Result& c : results) {
      const Setting& t = c.point.setting;
      if (&c == &r) continue;
      if (r.point.sweep == Sweep::tolerance && c.point.sweep == Sweep::tolerance && same_except_tolerance(s, t) &&
          t.tolerance < s.tolerance && (!r.companion || t.tolerance < r.companion->point.setting.tolerance))
        r.companion = &c;
      if (r.point.sweep == Sweep::preconditioner && c.point.sweep == Sweep::dt && t.preconditioner == Preconditioner::none &&
          t.solver == Solver::bicgstab &&
          t.dt == s.dt && t.tolerance == s.tolerance && t.segmentation == s.segmentation && t.theta == s.theta && t.noise == s.noise &&
          t.solid_motion == s.solid_motion)
        r.companion = &c;
    }
  }
  for (const Result& r : results) table.rows(study.scene, study.observables, r);
  return true;
}

/// The points of one scene: τ for both θ; the tolerances at the paper's τ; the
/// preconditioners; segmentations for both θ; and, last (the earlier rows as they were), τ for
/// the compensated noise at θ = 1, and `finer` τ for Cytosim's noise where it needs them.
std::vector<Point> points_for(const std::vector<double>& dts, const std::vector<double>& thetas,
                              const std::vector<double>& tolerances, bool preconditioners,
                              const std::vector<double>& segmentations, const std::vector<double>& finer = {}) {
  std::vector<Point> out;
  for (double theta : thetas)
    for (double dt : dts) out.push_back({Sweep::dt, {.dt = dt, .theta = theta}});
  for (double tol : tolerances) out.push_back({Sweep::tolerance, {.tolerance = tol}});
  if (preconditioners)
    for (const Setting& s : solver_settings()) out.push_back({Sweep::preconditioner, s});
  for (double theta : thetas)
    for (double seg : segmentations) out.push_back({Sweep::segmentation, {.segmentation = seg, .theta = theta}});
  for (double dt : dts) out.push_back({Sweep::dt, {.dt = dt, .noise = NoiseScheme::compensated}});
  for (double dt : finer) out.push_back({Sweep::dt, {.dt = dt}});
  return out;
}

// Every scene's sweep (or `only` one's); false when a reference was not reached.
int sweep_all(bool quick, const std::string& out, const std::string& only) {
  const Sizes z = quick ? quick_sizes : full_sizes;
  const auto begin = Clock::now();
  Table table(out);
  auto wanted = [&](const char* name) { return only.empty() || only == name; };

  // Tolerances: the decades, and Cytosim's default 0.05 (the τ rows use it).
  // The small scenes are cheap: their τ range extends below 1 ms (where backward Euler reaches
  // 10% and 1%) and above 32 ms (where θ = ½ stops being usable).
  const std::vector<double> dts = quick ? std::vector<double>{0.004, 0.032}
                                        : std::vector<double>{0.000125, 0.00025, 0.0005, 0.001, 0.002, 0.004,
                                                              0.008, 0.016, 0.032, 0.064, 0.128};
  const std::vector<double> thetas = {1.0, 0.5};
  const std::vector<double> tolerances = quick ? std::vector<double>{1e-1, 1e-4}
                                               : std::vector<double>{1e-1, 5e-2, 1e-2, 1e-3, 1e-4, 1e-5, 1e-6};
  auto exact = [](double value) {
    return [value](const Setting&) { return Reference{{Estimate{value, 0}}}; };
  };
  const std::uint64_t seed = 1;

  bool ok = true;
  if (wanted("thermal_fiber"))
    ok &= sweep({"thermal_fiber", {"one_minus_cos"}, [&](const Setting& s, const Sizes& zz) { return thermal_fiber(s, zz, seed); },
                 [](const Setting& s) { return Reference{{Estimate{thermal_exact(s.segmentation), 0}}}; }},
                points_for(dts, thetas, tolerances, true, quick ? std::vector<double>{0.05} : std::vector<double>{0.025, 0.05, 0.25},
                           quick ? std::vector<double>{} : std::vector<double>{3.125e-5, 6.25e-5}),
                z, table);
  if (wanted("crosslinker"))
    ok &= sweep({"crosslinker", {"link_variance_per_axis"}, [&](const Setting& s, const Sizes& zz) { return crosslinker(s, zz, seed); },
                 exact(units::kT_default / 250)},
                points_for(dts, thetas, tolerances, true, {}), z, table);
  if (wanted("motor"))
    ok &= sweep({"motor", {"speed"}, [&](const Setting& s, const Sizes& zz) { return motor(s, zz, seed); }, exact(motor_exact())},
                points_for(dts, thetas, tolerances, !quick, {}), z, table);
  if (wanted("motor_stiff_cargo"))
    ok &= sweep({"motor_stiff_cargo", {"speed"},
                 [&](const Setting& s, const Sizes& zz) { return motor(s, zz, seed, stiff_cargo_rigidity); }, exact(motor_exact())},
                points_for(dts, thetas, {}, false, {}), z, table);
  if (wanted("paper")) {
    // The costly one: the reference (τ = 0.25 ms, tolerance 1e-4), the sweep's τ for backward
    // Euler and two τ for θ = ½, a few tolerances and the preconditioners at the paper's τ, two
    // segmentations (the graph density depends on it by definition: segment centres).
    std::vector<Point> points;
    if (quick) {
      points = {{Sweep::reference, {.dt = 0.002}}, {Sweep::dt, {.dt = 0.004}}, {Sweep::dt, {.dt = 0.032}}};
    } else {
      points.push_back({Sweep::reference, {.dt = 0.00025, .tolerance = 1e-4}});
      for (double dt : {0.001, 0.002, 0.004, 0.008, 0.016, 0.032}) points.push_back({Sweep::dt, {.dt = dt}});
      for (double dt : {0.004, 0.016}) points.push_back({Sweep::dt, {.dt = dt, .theta = 0.5}});
      for (double tol : {1e-1, 1e-2, 1e-3, 1e-4}) points.push_back({Sweep::tolerance, {.tolerance = tol}});
      for (const Setting& s : solver_settings()) points.push_back({Sweep::preconditioner, s});
      for (double seg : {0.05, 0.25}) points.push_back({Sweep::segmentation, {.segmentation = seg}});
    }
    // The compensated noise (θ = 1), last: the earlier rows stay as they were.
    for (double dt : quick ? std::vector<double>{0.004} : std::vector<double>{0.001, 0.002, 0.004, 0.008, 0.016, 0.032})
      points.push_back({Sweep::dt, {.dt = dt, .noise = NoiseScheme::compensated}});
    // And with the solids turned exactly about their held anchors (docs/numerics.md).
    for (double dt : quick ? std::vector<double>{0.004} : std::vector<double>{0.001, 0.002, 0.004, 0.008, 0.016, 0.032})
      points.push_back({Sweep::dt, {.dt = dt, .noise = NoiseScheme::compensated, .solid_motion = SolidMotion::held}});
    ok &= sweep({"paper", paper_observables, paper, {}}, points, z, table);
  }
  table.save();
  std::fprintf(stderr, "accuracy_cost: %.0f s\n", std::chrono::duration<double>(Clock::now() - begin).count());
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli("What accuracy costs in time: each scene's observables against their exact or reference values, "
               "over time steps, theta, tolerances and solvers.",
               "accuracy_cost");
  bool quick = false;
  std::string out, only;
  cli.add_flag("--quick", quick, "the reduced sweep CI runs (minutes, not hours)");
  acto::app::add_text(cli, "--out", out, "write the table as CSV to FILE")->type_name("FILE");
  acto::app::add_choice(cli, "--scene", only, "only this scene (all when absent)",
                        {{"thermal_fiber", "thermal_fiber"},
                         {"crosslinker", "crosslinker"},
                         {"motor", "motor"},
                         {"motor_stiff_cargo", "motor_stiff_cargo"},
                         {"paper", "paper"}});
  return acto::app::run(argc, argv, cli, [&](acto::app::Run& run) {
    if (!out.empty()) acto::app::require_writable_file("--out", out);
    run.begin_stepping();
    return sweep_all(quick, out, only);
  });
}

