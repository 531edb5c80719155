// A 2D contractile actomyosin network (docs/gallery/contractile_network_2d.md), as Cytosim's classic
// contractile examples (Belmonte, Leptin & Nédélec, Mol. Syst. Biol. 13, 941, 2017): filaments,
// myosin couples (two motors that dwell at the plus ends they reach) and crosslinkers in a square.
// Measures the radius of gyration Rg of all filament vertices over time and the contraction rate
// −d ln Rg/dt; `--motor-speed 0` makes the myosins' hands passive binders (the control).
//
//   acto_contractile_network_2d [--time 30] [--motor-speed 1] [--out DIR]     (--help: every flag)
#include <acto/effect/couples.hpp>
#include <acto/io/json.hpp>
#include <acto/mechanics.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "acto_app/flags.hpp"
#include "acto_app/gallery.hpp"
#include "acto_app/program.hpp"

namespace {

struct Options : acto::app::GalleryRun {
  Options() : GalleryRun(/*time*/ 30, /*dt*/ 0.01, "contractile-network-run") {}
  std::size_t filaments = 250, motors = 250, crosslinkers = 250;
  double length = 2, box = 7, motor_speed = 1, stall_force = 4;
  bool end_dwelling = true;
};

// Rg of every filament vertex about their centroid (µm).
double gyration_radius(const acto::Objects<2>& objects) {
  acto::Vec2 sum = acto::Vec2::Zero();
  double squares = 0;
  const auto n = static_cast<double>(objects.num_points());
  for (std::size_t i = 0; i < objects.num_points(); ++i) {
    sum += objects.point(i);
    squares += objects.point(i).squaredNorm();
  }
  return std::sqrt(std::max(0.0, squares / n - (sum / n).squaredNorm()));
}

// The time at which Rg has made half of its fall, linearly interpolated between samples (s); NaN
// (null in the JSON) if it did not fall.
double half_time(const std::vector<double>& rg, double interval) {
  const double half = 0.5 * (rg.front() + rg.back());
  for (std::size_t i = 1; rg.back() < rg.front() && i < rg.size(); ++i)
    if (rg[i] <= half && rg[i] < rg[i - 1]) return interval * (static_cast<double>(i) - (half - rg[i]) / (rg[i - 1] - rg[i]));
  return std::nan("");
}

// The myosins' hands are Motor hands, or passive binders with the same rates (`--motor-speed 0`).
template <class MyosinHand>
int simulate(const Options& o, const MyosinHand& myosin_hand, acto::app::Run& run) {
  using namespace acto;
  using Crosslinkers = Couples<Hand<Binder>>;
  using Myosins = Couples<MyosinHand>;
  const Box<2> box(o.box);
  const Hand<Binder> binder{.binding_rate = 10, .binding_range = 0.1, .unbinding = {.rate = 1}, .activity = {}};
  Scene<2, Bending, Confinement<Box<2>>, Brownian, Crosslinkers, Myosins> scene(
      {.seed = o.seed}, Bending{}, Confinement<Box<2>>(box, 100), Brownian{},
      Crosslinkers(o.crosslinkers, box, {.stiffness = 100, .rest_length = 0.1}, binder, binder),
      Myosins(o.motors, box, {.stiffness = 100, .rest_length = 0.1}, myosin_hand, myosin_hand));
  const FiberParameters actin{.length = o.length, .segmentation = 0.1, .rigidity = 0.075, .radius = 0.0125};
  place_fibers(scene.objects(), o.filaments, actin, box, o.seed);

  const Schedule sample(o.interval, o.dt);
  std::vector<double> rg{gyration_radius(scene.objects())};
  const std::uint64_t steps = app::step_recorded(o, scene, run, [&](std::uint64_t s) {
    if (sample.due(s)) rg.push_back(gyration_radius(scene.objects()));
  });
  const CoupleCounts myosins = scene.template effect<4>().counts();  // by index: passive, both types are one
  io::JsonObject result;
  result.add("motor_speed", o.motor_speed).add("time", static_cast<double>(steps) * o.dt);
  result.add("rg_start", rg.front()).add("rg_end", rg.back());
  // The contraction rate: the mean −d ln Rg/dt over the first half of the fall (0 without a fall).
  const double t_half = half_time(rg, static_cast<double>(sample.every()) * o.dt);
  result.add("rg_ratio", rg.back() / rg.front()).add("half_time", t_half);
  result.add("contraction_rate", std::isnan(t_half) ? 0.0 : std::log(2 * rg.front() / (rg.front() + rg.back())) / t_half);
  result.add("myosins_bridging", static_cast<double>(myosins.bridging) / static_cast<double>(std::max<std::size_t>(1, o.motors)));
  app::print_result(result);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"A 2D contractile actomyosin network: filaments, myosins (end-dwelling motor couples) and crosslinkers in a\n"
               "square; prints the radius of gyration of the network at the start and the end and its contraction rate (JSON).",
               "acto_contractile_network_2d"};
  Options o;
  using namespace acto::app;
  add_count(cli, "--filaments", o.filaments, "actin filaments", std::size_t(1), std::size_t(1'000'000));
  add_positive(cli, "--length", o.length, "filament length (µm)", 1e3);
  add_count(cli, "--motors", o.motors, "myosin couples (two motor hands)", std::size_t(0), std::size_t(10'000'000));
  add_count(cli, "--crosslinkers", o.crosslinkers, "crosslinker couples (two binders)", std::size_t(0), std::size_t(10'000'000));
  add_positive(cli, "--box", o.box, "side of the square (µm)", 1e3);
  add_real(cli, "--motor-speed", o.motor_speed, "motors' unloaded speed v0 (µm/s); 0: passive hands, the control", 0, 1e3);
  add_positive(cli, "--stall-force", o.stall_force, "motors' stall force (pN)", 1e3);
  add_switch(cli, "--end-dwelling", o.end_dwelling, "motors stay at the plus ends they reach (off: they detach there)");
  add_positive(cli, "--time", o.time, "simulated time (s)", 1e6);
  add_run_flags(cli, o, "frames, links, order parameters and Rg samples every T s", "random seed (placement and every draw)");
  return run(argc, argv, cli, [&](Run& stage) {
    if (o.dt > o.time) throw usage_error("--dt: expected at most --time");
    const acto::Motor walk{.unloaded_speed = o.motor_speed > 0 ? o.motor_speed : 1, .stall_force = o.stall_force,
                           .at_plus_end = o.end_dwelling ? acto::PlusEnd::stay : acto::PlusEnd::detach};
    const acto::Hand<acto::Motor> motor{.binding_rate = 10, .binding_range = 0.1, .unbinding = {.rate = 0.1}, .activity = walk};
    return with_motor_or_passive(o.motor_speed, motor, [&](const auto& hand) { return simulate(o, hand, stage); });
  });
}
