// The seed paper's scene (Eliaz et al., "Insights from Graph Theory on the Morphologies of
// Actomyosin Networks with Multilinkers"): semiflexible actin filaments, myosin-like motors,
// α-actinin-like crosslinkers and CaMKII-like multilinkers of valency V in a confining cube.
//
//   acto_paper_scene [--filaments N] [--motors N] [--crosslinkers N] [--multilinkers N]
//                    [--valency V] [--box SIDE] [--time T] [--dt DT] [--seed S]
//                    [--steric on|off] [--frame-interval T] [--out DIR]
//                    [--record-interval T] [--vtk] [--graphml-at t1,t2,...]
//                    [--checkpoint FILE] [--restart FILE]
//                    [--preconditioner none|block|isotropic|solids|schur] [--solver bicgstab|cg]
//                    [--eliminate-solids auto|on|off|coarse] [--output-thread on|off]
//
// Defaults: the paper's high-motor composition 1000:1000:1000:1000, V = 6, a 2 µm cube (the
// paper's configuration; SPEC §3 explains why not the 1 µm of its text: --box 1), dt = 4 ms,
// conjugate gradients choosing their path by trials (--solver bicgstab: Cytosim's solver).
// Writes DIR/frames/NNNNNN.csv (filament,vertex,x,y,z in µm) every frame interval and appends
// to DIR/links.csv (time,filament_a,filament_b,kind), each file written to a temporary, then
// renamed (links.csv copied by the file system, then appended: io::append_atomically). A
// restart keeps the rows up to its checkpoint's time and drops any later ones (a run that went
// on past its last checkpoint).
// Every record interval it appends the order parameters (the columns acto_order_parameters
// prints) to DIR/order_parameters.csv; --vtk adds DIR/vtk/NNNNNN.vtk frames for ParaView;
// --graphml-at writes DIR/graphs/t_<time>.graphml. --checkpoint FILE saves the whole state at
// the end; --restart FILE continues from one for --time more seconds (same other flags).
// All of this output is written on a second thread while the scene steps on (after 450 s of the
// paper scene it cost 0.15 s a frame, ~100 s of a 600 s run): --output-thread off writes it
// between the steps instead, the same files byte for byte.
#include <acto/abp.hpp>
#include <acto/graph.hpp>
#include <acto/graph/order_parameter_record.hpp>
#include <acto/io/atomic_file.hpp>
#include <acto/io/background_job.hpp>
#include <acto/io/checkpoint.hpp>
#include <acto/io/vtk.hpp>
#include <acto/mechanics.hpp>
#include <acto/observe/snapshot.hpp>

#include <algorithm>
#include <chrono>
#include <fstream>
#include <iterator>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace {

struct Options {
  std::size_t filaments = 1000, motors = 1000, crosslinkers = 1000, multilinkers = 1000;
  int valency = 6;
  double box = 2.0, time = 600, dt = 0.004, frame_interval = 1.0;
  std::uint64_t seed = 1;
  bool steric = true;
  std::string out = "paper-run";
  double record_interval = 1.0;
  bool vtk = false;
  bool output_thread = true;  // frames, links and order parameters written beside the steps
  std::vector<double> graphml_at;
  std::string checkpoint, restart;
  acto::Preconditioner preconditioner = acto::Preconditioner::none;
  // Conjugate gradients by default: level with or ahead of BiCGStab in every scene measured, 1.7×
  // ahead on this one once the multilinkers bind (README, "Step cost"); same tolerance and test.
  acto::Solver solver = acto::Solver::conjugate_gradient;
  bool solver_given = false;
  acto::Elimination eliminate_solids = acto::Elimination::automatic;  // with --solver cg
};

struct UsageError {
  std::string message;
};

double parse_number(const std::string& flag, const std::string& text) {
  std::size_t used = 0;
  double v = 0;
  try {
    v = std::stod(text, &used);
  } catch (...) {
    used = 0;
  }
  if (used != text.size() || !std::isfinite(v)) throw UsageError{flag + ": '" + text + "' is not a number"};
  return v;
}
std::size_t parse_count(const std::string& flag, const std::string& text) {
  const double v = parse_number(flag, text);
  if (v < 0 || v != std::floor(v) || v > 1e7) throw UsageError{flag + " = " + text + ": expected an integer in [0, 1e7]"};
  return static_cast<std::size_t>(v);
}
double parse_positive(const std::string& flag, const std::string& text) {
  const double v = parse_number(flag, text);
  if (!(v > 0)) throw UsageError{flag + " = " + text + ": expected a value > 0"};
  return v;
}

Options parse(int argc, char** argv) {
  Options o;
  for (int i = 1; i < argc; ++i) {
    const std::string flag = argv[i];
    if (flag == "--help" || flag == "-h") throw UsageError{""};
    if (flag == "--vtk") {
      o.vtk = true;
      continue;
    }
    if (i + 1 >= argc) throw UsageError{flag + ": missing value"};
    const std::string value = argv[++i];
    if (flag == "--filaments") o.filaments = parse_count(flag, value);
    else if (flag == "--motors") o.motors = parse_count(flag, value);
    else if (flag == "--crosslinkers") o.crosslinkers = parse_count(flag, value);
    else if (flag == "--multilinkers") o.multilinkers = parse_count(flag, value);
    else if (flag == "--valency") {
      const double v = parse_number(flag, value);
      if (v != std::floor(v) || v < 2 || v > 7) throw UsageError{"--valency = " + value + ": expected an integer in [2, 7]"};
      o.valency = static_cast<int>(v);
    } else if (flag == "--box") o.box = parse_positive(flag, value);
    else if (flag == "--time") o.time = parse_positive(flag, value);
    else if (flag == "--dt") o.dt = parse_positive(flag, value);
    else if (flag == "--frame-interval") o.frame_interval = parse_positive(flag, value);
    else if (flag == "--seed") o.seed = parse_count(flag, value);
    else if (flag == "--steric") {
      if (value != "on" && value != "off") throw UsageError{"--steric = " + value + ": expected on or off"};
      o.steric = value == "on";
    } else if (flag == "--output-thread") {
      if (value != "on" && value != "off") throw UsageError{"--output-thread = " + value + ": expected on or off"};
      o.output_thread = value == "on";
    } else if (flag == "--out") {
      if (value.empty()) throw UsageError{"--out: expected a directory"};
      o.out = value;
    } else if (flag == "--preconditioner") {
      const std::map<std::string, acto::Preconditioner> names{{"none", acto::Preconditioner::none},
                                                              {"block", acto::Preconditioner::block},
                                                              {"isotropic", acto::Preconditioner::isotropic},
                                                              {"solids", acto::Preconditioner::solids},
                                                              {"schur", acto::Preconditioner::schur}};
      const auto found = names.find(value);
      if (found == names.end()) throw UsageError{"--preconditioner = " + value + ": expected none, block, isotropic, solids or schur"};
      o.preconditioner = found->second;
    } else if (flag == "--solver") {
      if (value != "bicgstab" && value != "cg") throw UsageError{"--solver = " + value + ": expected bicgstab or cg"};
      o.solver = value == "cg" ? acto::Solver::conjugate_gradient : acto::Solver::bicgstab;
      o.solver_given = true;
    } else if (flag == "--eliminate-solids") {
      if (value != "auto" && value != "on" && value != "off" && value != "coarse")
        throw UsageError{"--eliminate-solids = " + value + ": expected auto, on, off or coarse"};
      o.eliminate_solids = value == "auto"     ? acto::Elimination::automatic
                           : value == "on"     ? acto::Elimination::always
                           : value == "coarse" ? acto::Elimination::coarse
                                               : acto::Elimination::never;
    } else if (flag == "--record-interval") o.record_interval = parse_positive(flag, value);
    else if (flag == "--graphml-at") {
      std::stringstream list(value);
      std::string item;
      while (std::getline(list, item, ',')) {
        const double t = parse_number(flag, item);
        if (t < 0) throw UsageError{"--graphml-at: time " + item + " is negative"};
        o.graphml_at.push_back(t);
      }
      if (o.graphml_at.empty()) throw UsageError{"--graphml-at: expected t1,t2,..."};
    } else if (flag == "--checkpoint") o.checkpoint = value;
    else if (flag == "--restart") {
      if (!std::filesystem::exists(value)) throw UsageError{"--restart: no such file " + value};
      o.restart = value;
    } else throw UsageError{"unknown flag " + flag};
  }
  // --preconditioner names BiCGStab's preconditioners: alone it chooses BiCGStab, as when that was
  // the default; with --solver cg only block (the body blocks' path) means something.
  if (o.preconditioner != acto::Preconditioner::none && !o.solver_given) o.solver = acto::Solver::bicgstab;
  if (o.solver == acto::Solver::conjugate_gradient && o.preconditioner != acto::Preconditioner::none &&
      o.preconditioner != acto::Preconditioner::block)
    throw UsageError{"--preconditioner: with --solver cg expected none or block (isotropic, solids, schur are BiCGStab's)"};
  if (o.filaments == 0) throw UsageError{"--filaments = 0: expected at least 1"};
  if (o.dt > o.time) throw UsageError{"--dt = " + std::to_string(o.dt) + ": expected at most --time"};
  return o;
}

using Crosslinkers = acto::Couples<acto::Hand<acto::Binder>>;
using Motors = acto::Couples<acto::Hand<acto::Motor>>;

void write_frame(const acto::FilamentSnapshot<3>& snapshot, const std::filesystem::path& dir, std::size_t frame) {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.csv", frame);
  acto::io::write_atomically(dir / "frames" / name, [&](std::ostream& out) {
    out << "filament,vertex,x,y,z\n";
    out.precision(9);
    for (std::size_t f = 0; f < snapshot.filaments(); ++f) {
      const auto vertices = snapshot.filament(f);
      for (std::size_t i = 0; i < vertices.size(); ++i)
        out << f << ',' << i << ',' << vertices[i][0] << ',' << vertices[i][1] << ',' << vertices[i][2] << '\n';
    }
  });
}

// The rows of a CSV file whose first field (the time) is at most `time`, the header kept.
std::string rows_until(const std::string& text, double time) {
  std::size_t end = text.find('\n');
  if (end == std::string::npos) return text;
  for (std::size_t at = end + 1; at < text.size();) {
    const std::size_t next = text.find('\n', at);
    if (next == std::string::npos || std::strtod(text.c_str() + at, nullptr) > time + 1e-9) break;  // a row not ended: dropped too
    end = next;
    at = next + 1;
  }
  return text.substr(0, end + 1);
}

template <class Pairs>
void append_links(std::string& text, double time, const Pairs& pairs, const char* kind) {
  std::ostringstream rows;
  rows.precision(9);
  for (const auto& [a, b] : pairs) rows << time << ',' << a << ',' << b << ',' << kind << '\n';
  text += rows.str();
}

// What one step's output needs, copied from the scene: the job that writes it (on the output
// thread) reads this alone while the scene steps on.
struct Capture {
  double time = 0;
  std::size_t frame = 0;                  // the frame's number, when frame_due
  bool frame_due = false, record_due = false;
  acto::FilamentSnapshot<3> snapshot;
  acto::FilamentPairs crosslinked, motored, multilinked;
  std::vector<acto::Vec3> centres;         // the multilinkers', for --vtk
  std::vector<std::string> graphml_names;  // of the graphs due now
};

template <int V, class... Extra>
int run(const Options& o) {
  using namespace acto;
  const Box<3> box(o.box);
  using ML = Multilinkers<V>;
  Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, Motors, ML, Extra...> scene(
      {.medium = {}, .seed = o.seed}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
      Crosslinkers(o.crosslinkers, box, CouplesParameters{.stiffness = 250}, paper_binder(), paper_binder()),
      Motors(o.motors, box, CouplesParameters{.stiffness = 250}, paper_motor(), paper_motor()), ML{}, Extra{}...);
  place_fibers(scene.objects(), o.filaments, FiberParameters{}, box, o.seed);
  scene.template effect<ML>().place(scene.objects(), o.multilinkers, box, o.seed);
  ImplicitEuler integrate({.dt = o.dt, .tolerance = 0.05, .preconditioner = o.preconditioner, .solver = o.solver,
                          .eliminate_solids = o.eliminate_solids});
  if (!o.restart.empty()) load_checkpoint(scene, o.restart);

  const std::filesystem::path dir(o.out);
  std::filesystem::create_directories(dir / "frames");
  if (o.vtk) std::filesystem::create_directories(dir / "vtk");
  if (!o.graphml_at.empty()) std::filesystem::create_directories(dir / "graphs");
  // A restart appends to the run's files (their rows up to its time); a new run starts them afresh.
  auto existing = [&](const char* name, const std::string& header) {
    if (o.restart.empty() || !std::filesystem::exists(dir / name)) return header;
    std::ifstream in(dir / name, std::ios::binary);
    return rows_until(std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>()), scene.time());
  };
  {
    const std::string links = existing("links.csv", "time,filament_a,filament_b,kind\n");
    io::write_atomically(dir / "links.csv", [&](std::ostream& out) { out << links; });
  }
  std::string records = existing("order_parameters.csv", "");  // before any step: up to the restart's time
  auto frame_of = [&](double interval) { return static_cast<std::size_t>(std::llround(scene.time() / interval)); };
  auto capture = [&](bool frame, bool record) {
    Capture c;
    c.time = scene.time();
    c.frame = frame_of(o.frame_interval);
    c.frame_due = frame;
    c.record_due = record;
    c.snapshot = filament_snapshot(scene.objects());
    c.crosslinked = scene.template effect<Crosslinkers>().linked_pairs();
    c.motored = scene.template effect<Motors>().linked_pairs();
    c.multilinked = scene.template effect<ML>().linked_pairs();
    if (frame && o.vtk) {
      const auto& ml = scene.template effect<ML>();
      for (std::size_t m = 0; m < ml.size(); ++m) c.centres.push_back(scene.objects().point(ml.solid(m).centre_point()));
    }
    if (record)
      for (double t : o.graphml_at)
        if (std::llround(t / o.dt) == static_cast<long long>(scene.step_count())) {
          char name[48];
          std::snprintf(name, sizeof name, "t_%.3f.graphml", t);
          c.graphml_names.emplace_back(name);
        }
    return c;
  };
  auto write_frame_files = [&](const Capture& c) {
    write_frame(c.snapshot, dir, c.frame);
    std::string links;
    append_links(links, c.time, c.crosslinked, "crosslinker");
    append_links(links, c.time, c.motored, "motor");
    append_links(links, c.time, c.multilinked, "multilinker");
    io::append_atomically(dir / "links.csv", links);
    if (o.vtk) {
      char name[32];
      std::snprintf(name, sizeof name, "%06zu.vtk", c.frame);
      io::write_vtk(dir / "vtk" / name, c.snapshot, c.centres);
    }
  };
  auto write_order_parameters = [&](const Capture& c) {
    const auto graph = proximity_graph(c.snapshot);
    const auto p = order_parameters(graph);
    const auto polymer = polymer_shape(c.snapshot);
    const auto pairs = merge_pairs({c.crosslinked, c.motored, c.multilinked});
    const auto gel = gelation(binding_graph(c.snapshot.filaments(), pairs));
    const auto row = order_parameter_record(p, &polymer, &gel);
    if (records.empty()) {
      records = "time";
      for (const auto& [key, value] : row) records += "," + key;
      records += "\n";
    }
    std::ostringstream line;
    line.precision(10);
    line << c.time;
    for (const auto& [key, value] : row) {
      line << ',';
      if (std::isfinite(value)) line << value;  // undefined: empty field
    }
    records += line.str() + "\n";
    io::write_atomically(dir / "order_parameters.csv", [&](std::ostream& out) { out << records; });
    for (const auto& name : c.graphml_names) io::write_graphml(dir / "graphs" / name, graph, graphml_attributes(graph, p));
  };
  // The output of a step, on the output thread (or at once with --output-thread off): the jobs
  // run one after another, so `records` and the files are only ever touched by one of them.
  io::BackgroundJob output(o.output_thread);
  auto write_output = [&](bool frame, bool record) {
    if (!frame && !record) return;
    output.run([&, c = capture(frame, record)] {
      if (c.frame_due) write_frame_files(c);
      if (c.record_due) write_order_parameters(c);
    });
  };
  auto fractions = [&] {
    const auto c = scene.template effect<Crosslinkers>().counts();
    const auto m = scene.template effect<Motors>().counts();
    const auto ml = scene.template effect<ML>().counts();
    auto frac = [](std::size_t a, std::size_t n) { return n ? double(a) / double(n) : 0.0; };
    char text[200];
    std::snprintf(text, sizeof text, "bridging: crosslinkers %.2f motors %.2f; multilinker hands bound %.3f",
                  frac(c.bridging, c.total()), frac(m.bridging, m.total()), frac(ml.bound_hands, ml.bound_hands + ml.free_hands));
    return std::string(text);
  };

  const auto steps = static_cast<std::uint64_t>(std::llround(o.time / o.dt));
  const auto frame_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.frame_interval / o.dt)));
  const auto record_every = std::max<std::uint64_t>(1, static_cast<std::uint64_t>(std::llround(o.record_interval / o.dt)));
  std::vector<std::uint64_t> graphml_steps;
  for (double t : o.graphml_at) graphml_steps.push_back(static_cast<std::uint64_t>(std::llround(t / o.dt)));
  auto due = [&](std::uint64_t step) {
    return step % record_every == 0 || std::find(graphml_steps.begin(), graphml_steps.end(), step) != graphml_steps.end();
  };
  std::fprintf(stderr, "paper scene: %zu filaments, %zu crosslinkers, %zu motors, %zu multilinkers (V = %d), %.3g um box, steric %s, %llu steps%s\n",
               o.filaments, o.crosslinkers, o.motors, o.multilinkers, V, o.box, o.steric ? "on" : "off",
               static_cast<unsigned long long>(steps), o.restart.empty() ? "" : (", restarted from " + o.restart).c_str());
  if (o.restart.empty()) write_output(true, true);
  const auto start = std::chrono::steady_clock::now();
  // Progress over the last interval, not since the start: the step cost grows as the
  // multilinkers bind (2.3× between 1 s and 20 s on the paper scene), so the ETA uses it.
  auto interval_start = start;
  long iterations = 0, interval_iterations = 0;
  std::uint64_t interval_steps = 0, fallbacks = 0, eliminated = 0, coarse = 0, blocked = 0;
  for (std::uint64_t s = 1; s <= steps; ++s) {
    const acto::StepReport report = integrate.step(scene);
    const int solve_iterations = report.iterations;
    fallbacks += report.fell_back;
    eliminated += report.eliminated;
    coarse += report.coarse;
    blocked += report.body_blocks;
    iterations += solve_iterations;
    interval_iterations += solve_iterations;
    ++interval_steps;
    const std::uint64_t step = scene.step_count();
    write_output(step % frame_every == 0 || s == steps, due(step));
    if (s % 250 == 0 || s == steps) {
      const auto now = std::chrono::steady_clock::now();
      const double elapsed = std::chrono::duration<double>(now - interval_start).count();
      const double rate = elapsed > 0 ? double(interval_steps) / elapsed : 0.0;
      std::fprintf(stderr, "\r  t = %7.2f s  %6.0f steps/s  %4.1f iter/step  ETA %6.0f s  %s ", scene.time(), rate,
                   double(interval_iterations) / double(interval_steps), rate > 0 ? double(steps - s) / rate : 0.0,
                   fractions().c_str());
      interval_start = now;
      interval_iterations = 0;
      interval_steps = 0;
    }
  }
  output.wait();
  if (!o.checkpoint.empty()) save_checkpoint(scene, o.checkpoint);
  const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::fprintf(stderr, "\n");
  if (fallbacks > 0)  // CG met a Jacobian it cannot take (never with acto's own effects)
    std::fprintf(stderr, "conjugate gradients gave %llu of %llu steps to BiCGStab\n", static_cast<unsigned long long>(fallbacks),
                 static_cast<unsigned long long>(steps));
  if (o.solver == acto::Solver::conjugate_gradient)
    std::fprintf(stderr, "conjugate gradients: solids eliminated in %llu, body blocks in %llu, the fibers' coarse space in %llu of %llu steps\n",
                 static_cast<unsigned long long>(eliminated), static_cast<unsigned long long>(blocked), static_cast<unsigned long long>(coarse),
                 static_cast<unsigned long long>(steps));
  std::printf("simulated %.2f s in %.1f s (%.2f ms/step, %.1f solver iterations/step); output in %s\n%s\n",
              scene.time(), elapsed, 1e3 * elapsed / double(steps), double(iterations) / double(steps), dir.string().c_str(),
              fractions().c_str());
  return 0;
}

template <int V>
int run_valency(const Options& o) {
  return o.steric ? run<V, acto::Steric>(o) : run<V>(o);
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  try {
    o = parse(argc, argv);
  } catch (const UsageError& e) {
    if (!e.message.empty()) std::fprintf(stderr, "acto_paper_scene: %s\n", e.message.c_str());
    std::fprintf(stderr,
                 "usage: acto_paper_scene [--filaments N] [--motors N] [--crosslinkers N] [--multilinkers N]\n"
                 "       [--valency 2..7] [--box SIDE_um] [--time T_s] [--dt DT_s] [--seed S] [--steric on|off]\n"
                 "       [--frame-interval T_s] [--out DIR] [--record-interval T_s] [--vtk] [--graphml-at t1,t2,...]\n"
                 "       [--checkpoint FILE] [--restart FILE] [--preconditioner none|block|isotropic|solids|schur]\n"
                 "       [--solver bicgstab|cg] [--eliminate-solids auto|on|off|coarse] [--output-thread on|off]\n");
    return e.message.empty() ? 0 : 2;
  }
  try {
    switch (o.valency) {
      case 2: return run_valency<2>(o);
      case 3: return run_valency<3>(o);
      case 4: return run_valency<4>(o);
      case 5: return run_valency<5>(o);
      case 6: return run_valency<6>(o);
      default: return run_valency<7>(o);
    }
  } catch (const acto::error& e) {
    std::fprintf(stderr, "\nacto_paper_scene: %s\n", e.what());
    return 1;
  }
}
