// The seed paper's scene (Eliaz et al., "Insights from Graph Theory on the Morphologies of
// Actomyosin Networks with Multilinkers") as a program: the library's factory builds the scene
// (acto/scenes/paper.hpp), its recorder writes the run (acto/record/recorder.hpp, docs/recording.md).
// `acto_paper_scene --help` lists every flag with its meaning and default; `--cym FILE` runs a
// Cytosim configuration file instead, the flags given beside it overriding it (docs/cytosim.md).
#include <acto/integrate/implicit_euler.hpp>
#include <acto/io/checkpoint.hpp>
#include <acto/record/recorder.hpp>
#include <acto/scenes/paper.hpp>
#include <acto/scenes/paper_cym.hpp>
#include <acto/step_warnings.hpp>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "acto_app/analysis_flags.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/program.hpp"
#include "acto_app/progress.hpp"
#include "acto_app/usage_error.hpp"
#include "acto_app/warnings.hpp"

namespace {

struct Options {
  acto::PaperParameters scene;
  acto::RecorderSettings record;
  std::string out = "paper-run", checkpoint, restart, cym;
  double time = 600;
  acto::IntegratorParameters integrator{.dt = 0.004, .tolerance = 0.05};  // conjugate gradients, the default
};

// Every flag, its meaning and its default; the values land in `o`.
void add_flags(CLI::App& app, Options& o) {
  using namespace acto::app;
  constexpr std::size_t most = 10'000'000;
  add_count(app, "--filaments", o.scene.filaments, "actin filaments (0.5 µm, 6 points each)", std::size_t{1}, most);
  add_count(app, "--motors", o.scene.motors, "myosin-like motor couples", std::size_t{0}, most);
  add_count(app, "--crosslinkers", o.scene.crosslinkers, "α-actinin-like crosslinker couples", std::size_t{0}, most);
  add_count(app, "--multilinkers", o.scene.multilinkers, "CaMKII-like multilinkers", std::size_t{0}, most);
  add_count(app, "--valency", o.scene.valency, "hands per multilinker", acto::PaperParameters::min_valency, acto::PaperParameters::max_valency);
  add_positive(app, "--box", o.scene.box, "side of the confining cube (µm)");
  add_count(app, "--seed", o.scene.seed, "seed of the placement and of every random draw", std::uint64_t{0}, std::uint64_t{10'000'000});
  add_switch(app, "--steric", o.scene.steric, "steric repulsion between the multilinkers (filaments are phantom, as in the paper)");
  add_choice(app, "--anchors", o.scene.anchors, "multilinker anchors: at the Tammes positions (the paper's) or at random on the sphere (Cytosim's)",
             {{"tammes", acto::AnchorPlacement::tammes}, {"random", acto::AnchorPlacement::random}});
  add_text(app, "--cym", o.cym, "a Cytosim configuration file (.cym): its values replace the defaults, the flags given beside it override it")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  add_positive(app, "--time", o.time, "simulated time of this run (s); after --restart, the time added");
  add_positive(app, "--dt", o.integrator.dt, "time step (s)");
  add_threads(app, o.integrator.threads);
  add_noise(app, o.integrator.noise);
  add_solid_motion(app, o.integrator.solid_motion);
  add_text(app, "--out", o.out, "output directory")->type_name("DIR");
  app.add_flag("--overwrite", o.record.overwrite, "replace an earlier run's output in --out (refused otherwise)");
  add_positive(app, "--frame-interval", o.record.frame_interval, "frames/NNNNNN.csv and links.csv rows every T s");
  add_positive(app, "--record-interval", o.record.record_interval, "an order_parameters.csv row every T s");
  add_positive(app, "--cutoff", o.record.cutoff, "the proximity graph's cutoff between segment centres (µm)");
  add_betweenness_flags(app, o.record.analysis);
  app.add_flag("--vtk", o.record.vtk, "also vtk/NNNNNN.vtk beside every frame, for ParaView");
  add_reals(app, "--graphml-at", o.record.graphml_at, "graphs/t_<t>.graphml at these times (s)", 0.0);
  add_text(app, "--checkpoint", o.checkpoint, "write the run's complete state to FILE at the end")->type_name("FILE");
  add_real(app, "--checkpoint-interval", o.record.checkpoint_interval, "also write --checkpoint every T s (0: at the end only)", 0.0,
           1e300);
  add_text(app, "--restart", o.restart, "continue the run in --out from checkpoint FILE (the same other flags)")
      ->type_name("FILE")
      ->check(CLI::ExistingFile);
  add_switch(app, "--output-thread", o.record.output_thread, "write the output beside the steps, on a second thread (same bytes)");
  using acto::Preconditioner;
  add_choice(app, "--preconditioner", o.integrator.preconditioner,
             "BiCGStab's preconditioner (alone, it chooses --solver bicgstab); with cg: none or block",
             {{"none", Preconditioner::none}, {"block", Preconditioner::block}, {"isotropic", Preconditioner::isotropic},
              {"solids", Preconditioner::solids}, {"schur", Preconditioner::schur}});
  add_choice(app, "--solver", o.integrator.solver, "the linear solver: cg (conjugate gradients) or bicgstab (Cytosim's)",
             {{"cg", acto::Solver::conjugate_gradient}, {"bicgstab", acto::Solver::bicgstab}});
  using acto::Elimination;
  add_choice(app, "--eliminate-solids", o.integrator.eliminate_solids, "conjugate gradients' path: auto (by trials), on, off or coarse",
             {{"auto", Elimination::automatic}, {"on", Elimination::always}, {"off", Elimination::never}, {"coarse", Elimination::coarse}});
}

// A .cym file's scene, the flags given beside it overriding its values (--cym); its ignored keys
// and notes go to stderr, once. A key acto cannot represent is an acto::error "FILE:LINE: ...".
void apply_cym(const CLI::App& app, Options& o) {
  if (o.cym.empty()) return;
  const acto::CymScene file = acto::read_paper_cym(o.cym);
  const auto given = [&](const char* flag) { return app.count(flag) > 0; };
  acto::PaperParameters p = file.parameters;
  if (given("--filaments")) p.filaments = o.scene.filaments;
  if (given("--motors")) p.motors = o.scene.motors;
  if (given("--crosslinkers")) p.crosslinkers = o.scene.crosslinkers;
  if (given("--multilinkers")) p.multilinkers = o.scene.multilinkers;
  if (given("--valency")) p.valency = o.scene.valency;
  if (given("--box")) p.box = o.scene.box;
  if (given("--seed")) p.seed = o.scene.seed;
  if (given("--steric")) p.steric = o.scene.steric;
  if (given("--anchors")) p.anchors = o.scene.anchors;
  o.scene = p;
  if (!given("--dt")) o.integrator.dt = file.time_step;
  if (file.tolerance) o.integrator.tolerance = *file.tolerance;
  if (!given("--time") && file.duration) {
    if (!(*file.duration > 0)) throw acto::app::usage_error("--cym " + o.cym + ": its run has no steps (give --time)");
    o.time = *file.duration;
  }
  std::vector<std::string> ignored = file.ignored;
  if (given("--seed") && file.random_seed_line != 0)
    ignored.push_back(o.cym + ":" + std::to_string(file.random_seed_line) + ": key 'random_seed' ignored (--seed given)");
  for (const auto& line : ignored) std::fprintf(stderr, "%s\n", line.c_str());
  for (const auto& line : file.notes) std::fprintf(stderr, "%s\n", line.c_str());
}

// The flags' combinations that no single flag's check sees.
void check_combinations(const CLI::App& app, Options& o) {
  // --preconditioner names BiCGStab's preconditioners: alone it chooses BiCGStab.
  if (o.integrator.preconditioner != acto::Preconditioner::none && app.count("--solver") == 0) o.integrator.solver = acto::Solver::bicgstab;
  o.record.analysis.threads = static_cast<std::size_t>(o.integrator.threads);  // --threads: the step's and the analysis's
  if (o.integrator.solver == acto::Solver::conjugate_gradient && o.integrator.preconditioner != acto::Preconditioner::none &&
      o.integrator.preconditioner != acto::Preconditioner::block)
    throw acto::app::usage_error("--preconditioner: with --solver cg expected none or block (isotropic, solids, schur are BiCGStab's)");
  if (o.integrator.dt > o.time) throw acto::app::usage_error("--dt = " + acto::detail::to_text(o.integrator.dt) + ": expected at most --time");
  if (o.record.checkpoint_interval > 0 && o.checkpoint.empty()) throw acto::app::usage_error("--checkpoint-interval: expected a --checkpoint FILE");
  if (o.record.overwrite && !o.restart.empty()) throw acto::app::usage_error("--overwrite with --restart: a restart continues its run's output");
  o.record.out = o.out;
  o.record.checkpoint = o.checkpoint;
  o.record.restart = !o.restart.empty();
}

template <class Scene>
std::string fractions(const Scene& scene) {
  using Multilinkers = acto::PaperMultilinkers<Scene>;
  const auto c = scene.template effect<acto::Crosslinkers>().counts();
  const auto m = scene.template effect<acto::Motors>().counts();
  const auto ml = scene.template effect<Multilinkers>().counts();
  auto frac = [](std::size_t a, std::size_t n) { return n ? double(a) / double(n) : 0.0; };
  char text[200];
  std::snprintf(text, sizeof text, "bridging: crosslinkers %.2f motors %.2f; multilinker hands bound %.3f", frac(c.bridging, c.total()),
                frac(m.bridging, m.total()), frac(ml.bound_hands, ml.bound_hands + ml.free_hands));
  return text;
}

// Steps and records the scene; what the solver did is summed for the closing lines.
template <class Scene>
int simulate(Scene& scene, const Options& o, acto::app::Run& run) {
  acto::ImplicitEuler integrate(o.integrator);
  if (!o.restart.empty()) load_checkpoint(scene, integrate, o.restart);
  acto::Recorder<3> record(o.record);
  record.start(scene, integrate);
  const std::uint64_t steps = acto::steps_in(o.time, o.integrator.dt);
  std::fprintf(stderr, "paper scene: %zu filaments, %zu crosslinkers, %zu motors, %zu multilinkers (V = %d), %.3g um box, steric %s, %llu steps%s\n",
               o.scene.filaments, o.scene.crosslinkers, o.scene.motors, o.scene.multilinkers, o.scene.valency, o.scene.box,
               o.scene.steric ? "on" : "off", static_cast<unsigned long long>(steps),
               (std::string(o.scene.anchors == acto::AnchorPlacement::random ? ", random anchors" : "") +
                (o.restart.empty() ? "" : ", restarted from " + o.restart)).c_str());
  acto::app::print_step_warnings(std::cerr, acto::step_warnings(scene, integrate.parameters()));
  run.begin_stepping();  // from here an error is the run's failure (exit 1), not its input's
  acto::app::Progress progress;
  const auto start = std::chrono::steady_clock::now();
  // The rate over the last interval, not since the start: a step's cost grows as the multilinkers
  // bind, and the ETA should follow it.
  auto interval_start = start;
  long iterations = 0, interval_iterations = 0;
  std::uint64_t interval_steps = 0;
  std::uint64_t fallbacks = 0, eliminated = 0, coarse = 0, blocked = 0;
  for (std::uint64_t s = 1; s <= steps; ++s) {
    const acto::StepReport report = integrate.step(scene);
    fallbacks += report.fell_back;
    eliminated += report.eliminated;
    coarse += report.coarse;
    blocked += report.body_blocks;
    iterations += report.iterations;
    interval_iterations += report.iterations;
    ++interval_steps;
    record.after_step(scene, integrate);
    if (s % 250 == 0 || s == steps) {
      const auto now = std::chrono::steady_clock::now();
      const double elapsed = std::chrono::duration<double>(now - interval_start).count();
      const double rate = elapsed > 0 ? double(interval_steps) / elapsed : 0.0;
      progress.update("  t = %7.2f s  %6.0f steps/s  %4.1f iter/step  ETA %6.0f s  %s", scene.time(), rate,
                      double(interval_iterations) / double(interval_steps), rate > 0 ? double(steps - s) / rate : 0.0,
                      fractions(scene).c_str());
      interval_start = now;
      interval_iterations = 0;
      interval_steps = 0;
    }
  }
  record.finish(scene, integrate);
  progress.finish();
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  const auto total = static_cast<unsigned long long>(steps);
  if (fallbacks > 0)  // CG met a Jacobian it cannot take (never with acto's own effects)
    std::fprintf(stderr, "conjugate gradients gave %llu of %llu steps to BiCGStab\n", static_cast<unsigned long long>(fallbacks), total);
  if (o.integrator.solver == acto::Solver::conjugate_gradient)
    std::fprintf(stderr, "conjugate gradients: solids eliminated in %llu, body blocks in %llu, the fibers' coarse space in %llu of %llu steps\n",
                 static_cast<unsigned long long>(eliminated), static_cast<unsigned long long>(blocked), static_cast<unsigned long long>(coarse), total);
  std::printf("simulated %.2f s in %.1f s (%.2f ms/step, %.1f solver iterations/step); output in %s\n%s\n", scene.time(), elapsed,
              1e3 * elapsed / double(steps), double(iterations) / double(steps), o.record.out.string().c_str(), fractions(scene).c_str());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app("Simulates the seed paper's actomyosin scene with multilinkers and records its frames, links and order parameters.",
               "acto_paper_scene");
  Options o;
  add_flags(app, o);
  return acto::app::run(argc, argv, app, [&](acto::app::Run& run) {
    apply_cym(app, o);
    check_combinations(app, o);
    return acto::with_paper_scene(o.scene, [&](auto& scene) { return simulate(scene, o, run); });
  });
}
