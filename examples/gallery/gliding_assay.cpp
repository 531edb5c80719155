// A gliding (motility) assay (docs/gallery/gliding_assay.md): a carpet of motors grafted at a
// surface density on the bottom of a thin box moves the filaments lying on it, minus end first.
// Filament i carries loads[i mod n]: a constant force on its plus end against its motion. Measures
// each filament's gliding speed and the motors bound to it, against the force–velocity law of the
// motors sharing load and drag (hand/motor.hpp; speed_law below).
//
//   acto_gliding_assay [--density 400] [--loads 0,5,10,20,40] [--time 10] [--out DIR]     (--help: every flag)
#include <acto/effect/clamps.hpp>
#include <acto/effect/grafted_singles.hpp>
#include <acto/io/json.hpp>
#include <acto/mechanics.hpp>
#include <acto/space/grafting.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "acto_app/flags.hpp"
#include "acto_app/gallery.hpp"
#include "acto_app/program.hpp"

namespace {

using Carpet = acto::GraftedSingles<3, acto::Hand<acto::Motor>>;
using List = std::vector<double>;

struct Options : acto::app::GalleryRun {
  Options() : GalleryRun(/*time*/ 10, /*dt*/ 0.01, "gliding-assay-run") {}
  std::size_t filaments = 20;
  List loads{0, 5, 10, 20, 40};
  double density = 400, range = 0.005, stiffness = 100, length = 2, side = 10, speed = 0.2, stall = 6;
  double landing = 1;
};

// The law's speed for n motors against `load` and the drag ξ v. A motor's link loads up as it walks,
// de/dt = (v0 − v) − λe with λ = k v0/f_stall, towards f = f_stall (1 − v/v0); bound for a time of
// mean T_d (taken exponential) it carries on average φ = λT_d/(1 + λT_d) of f; φ n f = load + ξ v.
double speed_law(const Options& o, double n, double load, double drag, double dwell) {
  const double rate = o.stiffness * o.speed / o.stall * dwell, held = rate / (1 + rate) * n * o.stall;
  return held > load ? o.speed * (1 - load / held) / (1 + drag * o.speed / held) : 0.0;
}

// Per filament, sampled every 0.1 s: the distance its centroid glided along its end-to-end axis
// (minus end first) times L/|end-to-end| (exact for a filament bent into an arc; a finer sampling
// would add the Brownian jitter's bias ⟨δx⊥²⟩/ℓ per sample), and the motors holding it. Every step:
// the motors that let go of it, for their mean time bound T_d = motor-time / releases.
struct Glide {
  List glided, released;
  std::vector<List> bound;
  std::vector<acto::Vec3> centre, axis;
  std::vector<std::uint32_t> held;  // the fiber each motor holds
  bool started = false;

  Glide(std::size_t filaments, std::size_t motors)
      : glided(filaments), released(filaments), bound(filaments), centre(filaments), axis(filaments),
        held(motors, acto::HandState::no_fiber) {}
  void each_step(const Carpet& carpet) {
    for (std::size_t i = 0; i < held.size(); ++i) {
      const std::uint32_t now = carpet.states()[i].hand.fiber;
      if (started && held[i] != now && held[i] != acto::HandState::no_fiber) released[held[i]] += 1;
      held[i] = now;
    }
  }
  void sample(const acto::Objects<3>& objects) {
    for (std::size_t f = 0; f < glided.size(); ++f) {
      const auto fiber = objects.fiber(f);
      acto::Vec3 c = acto::Vec3::Zero();
      for (int i = 0; i < fiber.num_points(); ++i) c += fiber.point(i) / fiber.num_points();
      if (started) glided[f] -= (c - centre[f]).dot(axis[f]);
      centre[f] = c;
      axis[f] = fiber.end_to_end() * (fiber.length() / fiber.end_to_end().squaredNorm());
      bound[f].push_back(0);
    }
    for (std::uint32_t f : held)
      if (f != acto::HandState::no_fiber) bound[f].back() += 1;
    started = true;
  }
};

// Per load: the mean speed and its standard error over the filaments, motors bound, T_d and the
// law's speed (averaged over the samples' n).
void report(const Options& o, const Glide& g, double duration, double drag) {
  const std::size_t loads = o.loads.size();
  List speed(loads), error(loads), motors(loads), dwell(loads), releases(loads), predicted(loads), count(loads);
  const double samples = static_cast<double>(g.bound[0].size());
  for (std::size_t f = 0; f < o.filaments; ++f) {
    count[f % loads] += 1;
    speed[f % loads] += g.glided[f] / duration;
    error[f % loads] += std::pow(g.glided[f] / duration, 2);
    for (double n : g.bound[f]) motors[f % loads] += n / samples;
    releases[f % loads] += g.released[f];
  }
  for (std::size_t l = 0; l < loads; ++l) dwell[l] = motors[l] * duration / std::max(1.0, releases[l]);
  for (std::size_t f = 0; f < o.filaments; ++f)
    for (double n : g.bound[f]) predicted[f % loads] += speed_law(o, n, o.loads[f % loads], drag, dwell[f % loads]) / samples;
  for (List* column : {&speed, &motors, &predicted})
    for (std::size_t l = 0; l < loads; ++l) (*column)[l] /= count[l];
  for (std::size_t l = 0; l < loads; ++l)
    error[l] = count[l] > 1 ? std::sqrt(std::max(0.0, error[l] / count[l] - speed[l] * speed[l]) / (count[l] - 1)) : std::nan("");
  acto::io::JsonObject result;
  result.add("density", o.density).add("v0", o.speed).add("stall_force", o.stall).add("drag", drag).add("time", duration);
  using acto::app::json_list;
  acto::app::print_result(result, {{"loads", json_list(o.loads)}, {"speed", json_list(speed)}, {"speed_error", json_list(error)},
                                   {"motors", json_list(motors)}, {"dwell", json_list(dwell)}, {"predicted", json_list(predicted)}});
}

int simulate(const Options& o, acto::app::Run& run) {
  using namespace acto;
  const double height = 2.5 * o.range;  // the filaments lie within the motors' reach of the carpet
  const Box<3> box(Vec3(o.side, o.side, height));
  const Hand<Motor> motor{.binding_rate = 10, .binding_range = o.range, .unbinding = {.rate = 0.1},
                          .activity = {.unloaded_speed = o.speed, .stall_force = o.stall, .at_plus_end = PlusEnd::detach}};
  Scene<3, Bending, Confinement<Box<3>>, Brownian, Carpet, Clamps<3>> scene(
      {.seed = o.seed}, Bending{}, Confinement<Box<3>>(box, 100), Brownian{},
      Carpet(carpet_points(box, -height / 2, o.density, o.seed), motor, {.stiffness = o.stiffness}), Clamps<3>{});
  // Flat filaments on the carpet, centred where they cannot glide into a wall within --time.
  const double reach = o.side / 2 - o.length / 2 - o.speed * o.time - 0.2;
  if (reach <= 0) throw app::usage_error("--side: too small for filaments of --length gliding at v0 for --time");
  const FiberParameters actin{.length = o.length, .segmentation = 0.1, .rigidity = 0.075, .radius = 0.0125};
  RandomStream random(o.seed, 0, channel::setup, 0);
  for (std::size_t f = 0; f < o.filaments; ++f) {
    const double angle = 2 * units::pi * random.uniform(), x = (2 * random.uniform() - 1) * reach, y = (2 * random.uniform() - 1) * reach;
    const Vec3 axis(std::cos(angle), std::sin(angle), 0), minus = Vec3(x, y, o.range / 4 - height / 2) - 0.5 * o.length * axis;
    scene.objects().add_fiber(actin, minus, axis);
    scene.effect<Clamps<3>>().pull(scene.objects(), ScenePoint::plus_end(f), o.loads[f % o.loads.size()] * axis);
  }
  Glide glide(o.filaments, scene.effect<Carpet>().size());
  const std::uint64_t landed = steps_in(o.landing, o.dt);
  const Schedule sample(0.1, o.dt);
  std::uint64_t first = 0, last = 0;
  app::step_recorded(o, scene, run, [&](std::uint64_t s) {
    if (s < landed) return;
    glide.each_step(scene.effect<Carpet>());
    if (!sample.due(s)) return;
    glide.sample(scene.objects());
    first = first ? first : s;
    last = s;
  });
  report(o, glide, static_cast<double>(last - first) * o.dt, scene.objects().fiber(0).drag());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"A gliding assay: a carpet of grafted motors moves filaments, each against one of the loads; prints per load\n"
               "the gliding speed, the motors bound, their time bound and the force-velocity law's speed (JSON).",
               "acto_gliding_assay"};
  Options o;
  using namespace acto::app;
  add_positive(cli, "--density", o.density, "motors grafted per µm² of the carpet", 1e5);
  add_count(cli, "--filaments", o.filaments, "filaments (filament i carries loads[i mod n])", std::size_t(1), std::size_t(100'000));
  add_reals(cli, "--loads", o.loads, "forces on the filaments' plus ends, against their motion (pN)", 0.0, 1e3);
  add_positive(cli, "--length", o.length, "filament length (µm)", 1e3);
  add_positive(cli, "--side", o.side, "side of the square carpet (µm)", 1e3);
  add_positive(cli, "--motor-speed", o.speed, "motors' unloaded speed v0 (µm/s)", 1e3);
  add_positive(cli, "--stall-force", o.stall, "motors' stall force (pN)", 1e3);
  add_positive(cli, "--binding-range", o.range, "motors' reach (µm); the filaments lie in a slab 2.5 times as high", 1);
  add_positive(cli, "--link-stiffness", o.stiffness, "stiffness of the motors' links to the carpet (pN/µm)", 1e6);
  add_positive(cli, "--time", o.time, "simulated time (s)", 1e6);
  add_positive(cli, "--landing", o.landing, "time before the speeds are measured (s)", 1e6);
  add_run_flags(cli, o, "frames, links and order parameters every T s", "random seed (carpet, placement and every draw)");
  return run(argc, argv, cli, [&](Run& stage) {
    if (o.filaments < o.loads.size()) throw usage_error("--filaments: expected at least one filament per load of --loads");
    if (o.landing + 0.2 > o.time) throw usage_error("--landing: expected at least 0.2 s less than --time");
    return simulate(o, stage);
  });
}
