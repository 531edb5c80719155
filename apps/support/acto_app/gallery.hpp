#pragma once
// What the gallery's programs (examples/gallery, docs/gallery.md) share, so that each of them
// reads as its experiment: the run's flags (--dt, --threads, --noise, --interval, --seed, --out,
// --overwrite), stepping with the recorder, passive hands for the control (--motor-speed 0), and
// the one JSON line each prints.
//
//   struct Options : acto::app::GalleryRun {
//     Options() : GalleryRun(/*time*/ 40, /*dt*/ 0.01, "aster-run") {}
//   };
//   add_positive(cli, "--time", o.time, "simulated time (s)", 1e6);
//   add_run_flags(cli, o, "frames, links and order parameters every T s", "random seed");
//   ...
//   const std::uint64_t steps = step_recorded(o, scene, run, [&](std::uint64_t s) { measure(s); });
//   print_result(scalars, {{"extension", json_list(extension)}});
#include <CLI/CLI.hpp>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <initializer_list>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acto/core/schedule.hpp"
#include "acto/hand/binder.hpp"
#include "acto/hand/hand.hpp"
#include "acto/hand/motor.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/integrate/integrator_parameters.hpp"
#include "acto/integrate/noise_scheme.hpp"
#include "acto/io/json.hpp"
#include "acto/record/recorder.hpp"
#include "acto/record/recorder_settings.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/program.hpp"

namespace acto::app {

/// The settings of a gallery program's run; a program's Options derive from it with its own
/// default time, step and output directory.
struct GalleryRun {
  int threads = 1;  // inside each step (--threads)
  double time = 0, dt = 0, interval = 1;
  std::uint64_t seed = 1;
  std::string out;
  RecorderSettings record;  // --overwrite; the rest from the flags above (recording())
  NoiseScheme noise = NoiseScheme::cytosim;

  GalleryRun(double default_time, double default_dt, std::string default_out)
      : time(default_time), dt(default_dt), out(std::move(default_out)) {}

  /// The recorder's settings: into --out, frames and records every --interval.
  RecorderSettings recording() const {
    RecorderSettings s = record;
    s.out = out;
    s.frame_interval = s.record_interval = interval;
    return s;
  }
  IntegratorParameters integration() const { return {.dt = dt, .threads = threads, .noise = noise}; }
};

/// The flags that end every gallery program's list, after --time and its own: --dt, --threads,
/// --noise, --interval (`sampled`: what is written every T s), --seed (`seed`: its help line),
/// --out and --overwrite.
inline void add_run_flags(CLI::App& cli, GalleryRun& r, const std::string& sampled, const std::string& seed) {
  add_positive(cli, "--dt", r.dt, "time step (s)", 1);
  add_threads(cli, r.threads);
  add_noise(cli, r.noise);
  add_positive(cli, "--interval", r.interval, sampled, 1e6);
  add_count(cli, "--seed", r.seed, seed, std::uint64_t(0), std::uint64_t(10'000'000));
  add_text(cli, "--out", r.out, "output directory")->type_name("DIR");
  cli.add_flag("--overwrite", r.record.overwrite, "replace an earlier run's output in --out");
}

/// Steps `scene` for --time with the flags' integrator and recorder, calling each_step(s) after
/// step s is recorded; the run is under way (run.begin_stepping()) from the first step. Returns
/// the number of steps.
template <class Scene, class EachStep>
std::uint64_t step_recorded(const GalleryRun& r, Scene& scene, Run& run, EachStep&& each_step) {
  ImplicitEuler integrate(r.integration());
  Recorder<Scene::dimension> record(r.recording());
  record.start(scene, integrate);
  run.begin_stepping();
  const std::uint64_t steps = steps_in(r.time, r.dt);
  for (std::uint64_t s = 1; s <= steps; ++s) {
    integrate.step(scene);
    record.after_step(scene, integrate);
    each_step(s);
  }
  record.finish(scene, integrate);
  return steps;
}

/// simulate(hand) with `motor`, or, when `motor_speed` is 0 (the control), with passive binders
/// of the same binding rate, reach and unbinding.
template <class Simulate>
int with_motor_or_passive(double motor_speed, const Hand<Motor>& motor, Simulate&& simulate) {
  if (motor_speed > 0) return simulate(motor);
  return simulate(Hand<Binder>{.binding_rate = motor.binding_rate, .binding_range = motor.binding_range,
                               .unbinding = motor.unbinding, .activity = {}});
}

/// A JSON list of reals, each with `digits` significant digits, non-finite ones as null (as
/// io::JsonObject writes them): "[0.5, 1, null]".
inline std::string json_list(const std::vector<double>& values, int digits = 6) {
  std::string s;
  char item[40];
  for (double v : values) {
    std::snprintf(item, sizeof item, "%.*g", digits, v);
    s += (s.empty() ? "" : ", ") + std::string(std::isfinite(v) ? item : "null");
  }
  return "[" + s + "]";
}

/// Prints `scalars` and then `lists` (key, JSON text) as one JSON object, one line on stdout.
inline void print_result(const io::JsonObject& scalars, std::initializer_list<std::pair<std::string_view, std::string>> lists = {}) {
  std::string line = scalars.str();
  line.pop_back();  // the closing brace, written after the lists
  for (const auto& [key, text] : lists) line += ", \"" + std::string(key) + "\": " + text;
  std::printf("%s}\n", line.c_str());
}

}  // namespace acto::app
