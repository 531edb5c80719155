// acto_compare_cytosim: acto and Cytosim side by side on one scene (docs/cytosim.md).
//   acto_compare_cytosim --cym config.cym --cytosim DIR [--seeds 8] [--first-seed 1]
//                        [--anchors random|tammes] [--frame K]
// Runs acto on the .cym file for several seeds up to the time of Cytosim's frame K (the last one
// by default) and prints, as a Markdown table, what both hold then: hands bound per species,
// bridging fractions, linked pairs per kind, the mean end-to-end distance and the largest cluster.
// DIR holds Cytosim's reports (fiber_points.txt, couple_state.txt, couple_link.txt,
// couple_anatomy.txt, single_link.txt, solid_hand.txt, simul_time.txt).
#include <algorithm>
#include <array>
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <set>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "acto/graph/binding_graph.hpp"
#include "acto/graph/components.hpp"
#include "acto/core/schedule.hpp"
#include "acto/integrate/implicit_euler.hpp"
#include "acto/io/cytosim_report.hpp"
#include "acto/io/cytosim_run.hpp"
#include "acto/observe/snapshot.hpp"
#include "acto/record/capture.hpp"
#include "acto/scenes/paper.hpp"
#include "acto/scenes/paper_cym.hpp"
#include "acto_app/flags.hpp"
#include "acto_app/program.hpp"
#include "acto_app/usage_error.hpp"

namespace {

// The quantities compared, in the table's order.
constexpr const char* names[] = {"crosslinker hands bound",     "motor hands bound",          "multilinker hands bound",
                                 "crosslinkers bridging (fraction)", "motors bridging (fraction)", "multilinkers on >= 2 filaments (fraction)",
                                 "crosslinker linked pairs",    "motor linked pairs",         "multilinker linked pairs",
                                 "mean end-to-end distance (um)", "largest cluster (filaments)", "largest cluster, couples only (filaments)"};
constexpr std::size_t quantities = std::size(names);
using Measures = std::array<double, quantities>;

// Per couple species: hands bound and couples bridging two filaments; per multilinker: how many
// distinct filaments its hands hold.
struct Species {
  double crosslinker_hands = 0, motor_hands = 0, multilinker_hands = 0;
  double crosslinker_bridging = 0, motor_bridging = 0, multilinkers_bridging = 0;
};

const acto::FilamentPairs& pairs_of(const std::vector<std::pair<std::string_view, acto::FilamentPairs>>& links, std::string_view kind) {
  static const acto::FilamentPairs none;
  for (const auto& [k, p] : links)
    if (k == kind) return p;
  return none;
}

std::size_t largest_cluster(std::size_t filaments, const acto::FilamentPairs& pairs) {
  return acto::detail::summarize_components(acto::binding_graph(filaments, pairs)).largest;
}

// What the snapshot and the links say, whoever made them.
Measures measure(const acto::FilamentSnapshot<3>& snapshot, const std::vector<std::pair<std::string_view, acto::FilamentPairs>>& links,
                 const Species& s) {
  double ree = 0;
  for (std::size_t f = 0; f < snapshot.filaments(); ++f) {
    const auto v = snapshot.filament(f);
    ree += (v.back() - v.front()).norm();
  }
  const auto& xl = pairs_of(links, "crosslinker");
  const auto& mo = pairs_of(links, "motor");
  const auto& ml = pairs_of(links, "multilinker");
  const std::size_t n = snapshot.filaments();
  return {s.crosslinker_hands, s.motor_hands, s.multilinker_hands, s.crosslinker_bridging, s.motor_bridging, s.multilinkers_bridging,
          double(xl.size()), double(mo.size()), double(ml.size()), ree / double(n),
          double(largest_cluster(n, acto::merge_pairs(links))), double(largest_cluster(n, acto::merge_pairs({xl, mo})))};
}

// ---- Cytosim's side ------------------------------------------------------------------------------

const acto::io::CytosimBlock& frame_block(const acto::io::CytosimReport& r, std::int64_t frame) {
  for (const auto& b : r.frames)
    if (b.frame == frame) return b;
  throw acto::error(r.file + ": no frame " + std::to_string(frame));
}

// Hands bound and bridging couples per class, from couple_state.txt; classes named by couple_anatomy.txt.
void couple_species(const std::filesystem::path& dir, std::int64_t frame, Species& s) {
  const auto anatomy = acto::io::read_cytosim_report(dir / "couple_anatomy.txt");
  const auto& kinds = anatomy.frames.at(0).tables.at(1);
  std::map<std::int64_t, bool> motor;  // class -> whether it is a motor (a hand named motor)
  for (std::size_t r = 0; r < kinds.rows(); ++r)
    motor[kinds.integer(r, kinds.column("couple_id"))] =
        kinds.text(r, kinds.column("hand1")) == "motor" || kinds.text(r, kinds.column("hand2")) == "motor";
  const auto state = acto::io::read_cytosim_report(dir / "couple_state.txt");
  const auto& t = frame_block(state, frame).tables.at(0);
  std::map<std::int64_t, std::size_t> count;
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const std::int64_t f1 = t.integer(r, t.column("fiber1")), f2 = t.integer(r, t.column("fiber2"));
    const bool is_motor = motor.at(t.integer(r, t.column("class")));
    const double hands = double((f1 != 0) + (f2 != 0)), bridging = f1 != 0 && f2 != 0 && f1 != f2 ? 1 : 0;
    (is_motor ? s.motor_hands : s.crosslinker_hands) += hands;
    (is_motor ? s.motor_bridging : s.crosslinker_bridging) += bridging;
    ++count[is_motor];
  }
  s.motor_bridging /= double(std::max<std::size_t>(1, count[1]));
  s.crosslinker_bridging /= double(std::max<std::size_t>(1, count[0]));
}

// Bound singles and the solids holding >= 2 filaments: single s is on solid (s-1)/nb_hand.
void single_species(const std::filesystem::path& dir, std::int64_t frame, Species& s) {
  const auto hands = acto::io::read_cytosim_report(dir / "solid_hand.txt");
  const auto& solids = frame_block(hands, frame).tables.at(0);
  const std::int64_t nb_hand = solids.integer(0, solids.column("nb_hand"));
  const auto link = acto::io::read_cytosim_report(dir / "single_link.txt");
  const auto& t = frame_block(link, frame).tables.at(0);
  std::map<std::int64_t, std::set<std::int64_t>> held;
  for (std::size_t r = 0; r < t.rows(); ++r)
    held[(t.integer(r, t.column("identity")) - 1) / nb_hand].insert(t.integer(r, t.column("fiber")));
  s.multilinker_hands = double(t.rows());
  for (const auto& [solid, fibers] : held) s.multilinkers_bridging += fibers.size() >= 2 ? 1 : 0;
  s.multilinkers_bridging /= double(solids.rows());
}

struct CytosimFrame {
  Measures measures;
  double time;
};

CytosimFrame cytosim_measures(const std::filesystem::path& dir, std::optional<std::int64_t> frame) {
  const auto frames = acto::io::read_cytosim_run(dir);
  if (frames.empty()) throw acto::error((dir / "fiber_points.txt").string() + ": no frame");
  auto f = frames.end() - 1;
  if (frame) f = std::find_if(frames.begin(), frames.end(), [&](const auto& x) { return x.frame == *frame; });
  if (f == frames.end()) throw acto::app::usage_error("--frame " + std::to_string(*frame) + ": not in " + dir.string());
  Species s;
  couple_species(dir, f->frame, s);
  single_species(dir, f->frame, s);
  return {measure(f->snapshot, f->links, s), f->time};
}

// ---- acto's side ------------------------------------------------------------------------------------

template <class Scene>
Species acto_species(const Scene& scene) {
  const auto c = scene.template effect<acto::Crosslinkers>().counts();
  const auto m = scene.template effect<acto::Motors>().counts();
  const auto ml = scene.template effect<acto::PaperMultilinkers<Scene>>().counts();
  Species s;
  s.crosslinker_hands = double(c.singly_bound + 2 * c.doubly_bound);
  s.motor_hands = double(m.singly_bound + 2 * m.doubly_bound);
  s.multilinker_hands = double(ml.bound_hands);
  s.crosslinker_bridging = double(c.bridging) / double(std::max<std::size_t>(1, c.total()));
  s.motor_bridging = double(m.bridging) / double(std::max<std::size_t>(1, m.total()));
  double on_two = 0;
  for (std::size_t k = 2; k < ml.by_filaments.size(); ++k) on_two += double(ml.by_filaments[k]);
  s.multilinkers_bridging = on_two / double(std::max<std::size_t>(1, ml.multilinkers));
  return s;
}

Measures acto_measures(const acto::CymScene& cym, std::uint64_t seed, double time, int threads) {
  acto::PaperParameters p = cym.parameters;
  p.seed = seed;
  acto::IntegratorParameters ip;
  ip.dt = cym.time_step;
  ip.threads = threads;
  return acto::with_paper_scene(p, [&](auto& scene) {
    acto::ImplicitEuler integrate(ip);
    for (std::uint64_t s = acto::steps_in(time, ip.dt); s > 0; --s) integrate.step(scene);
    const auto c = acto::record::capture(scene, true, true, false);
    return measure(c.snapshot, c.links, acto_species(scene));
  });
}

// ---- the table --------------------------------------------------------------------------------------

void print_table(const std::vector<Measures>& acto_runs, const CytosimFrame& cytosim, std::string_view anchors) {
  std::printf("| quantity at t = %g s | acto, mean ± sd (%zu seed%s, %s anchors) | Cytosim | (Cytosim − mean)/sd |\n", cytosim.time,
              acto_runs.size(), acto_runs.size() == 1 ? "" : "s", std::string(anchors).c_str());
  std::printf("|---|---|---|---|\n");
  for (std::size_t q = 0; q < quantities; ++q) {
    double mean = 0, var = 0;
    for (const auto& m : acto_runs) mean += m[q];
    mean /= double(acto_runs.size());
    for (const auto& m : acto_runs) var += (m[q] - mean) * (m[q] - mean);
    const double sd = acto_runs.size() > 1 ? std::sqrt(var / double(acto_runs.size() - 1)) : 0.0;
    char z[16] = "—";  // no spread, no distance in its units
    if (sd > 0) std::snprintf(z, sizeof z, "%+.1f", (cytosim.measures[q] - mean) / sd);
    std::printf("| %s | %.4g ± %.2g | %.4g | %s |\n", names[q], mean, sd, cytosim.measures[q], z);
  }
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Runs acto on a .cym file for several seeds and tabulates it beside a Cytosim run's reports.", "acto_compare_cytosim"};
  std::string cym_file, dir;
  std::size_t seeds = 8;
  std::uint64_t first_seed = 1;
  std::int64_t frame = -1;
  int threads = 1;
  acto::AnchorPlacement anchors = acto::AnchorPlacement::random;
  cli.add_option("--cym", cym_file, "the scene, as a Cytosim configuration file")->required()->check(CLI::ExistingFile);
  cli.add_option("--cytosim", dir, "the directory of Cytosim's reports of a run of that file")->required()->check(CLI::ExistingDirectory);
  acto::app::add_count(cli, "--seeds", seeds, "acto runs, seeds first-seed, first-seed + 1, ...", std::size_t(1), std::size_t(1000));
  acto::app::add_count(cli, "--first-seed", first_seed, "the first acto run's seed", std::uint64_t(1), std::uint64_t(1) << 62);
  acto::app::add_threads(cli, threads);
  cli.add_option("--frame", frame, "Cytosim's frame compared [default: the last]")->check(CLI::NonNegativeNumber);
  acto::app::add_choice(cli, "--anchors", anchors, "acto's multilinker anchors (Cytosim's are random)",
                        {{"random", acto::AnchorPlacement::random}, {"tammes", acto::AnchorPlacement::tammes}});
  return acto::app::run(argc, argv, cli, [&](acto::app::Run& run) {
    acto::CymScene cym = acto::read_paper_cym(cym_file);
    cym.parameters.anchors = anchors;
    const CytosimFrame cytosim = cytosim_measures(dir, frame >= 0 ? std::optional<std::int64_t>(frame) : std::nullopt);
    if (!std::isfinite(cytosim.time)) throw acto::app::usage_error("--cytosim: " + dir + " has no simul_time.txt to tell the frame's time");
    run.begin_stepping();
    std::vector<Measures> runs;
    for (std::size_t k = 0; k < seeds; ++k) {
      runs.push_back(acto_measures(cym, first_seed + k, cytosim.time, threads));
      std::fprintf(stderr, "seed %llu done\n", static_cast<unsigned long long>(first_seed + k));
    }
    print_table(runs, cytosim, anchors == acto::AnchorPlacement::random ? "random" : "tammes");
    return 0;
  });
}
