// An aster in a sphere (docs/gallery/aster.md), as motor complexes make from a random array of
// filaments (Nédélec, Surrey, Maggs & Leibler, Nature 389, 305, 1997): couples of two motors that
// stay at the plus ends they reach gather the plus ends into one cluster, the filaments pointing
// out of it. Measures the plus ends' RMS distance from their centroid, the alignment ⟨cos⟩ of each
// filament (plus to minus end) with the radial direction from that centroid, and the radial
// profile of plus and minus ends; `--motor-speed 0` makes the hands passive binders (the control).
//
//   acto_aster [--time 40] [--motor-speed 0.5] [--out DIR]     (--help: every flag)
#include <acto/effect/couples.hpp>
#include <acto/io/json.hpp>
#include <acto/mechanics.hpp>

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <string>
#include <vector>

#include "acto_app/flags.hpp"
#include "acto_app/gallery.hpp"
#include "acto_app/program.hpp"

namespace {

struct Options : acto::app::GalleryRun {
  Options() : GalleryRun(/*time*/ 40, /*dt*/ 0.01, "aster-run") {}
  std::size_t filaments = 200, complexes = 400, bins = 8;
  double radius = 2.5, length = 2, motor_speed = 0.5;
};

// The aster's shape: plus ends' centroid c, their RMS distance from c, the minus ends', and ⟨cos⟩
// between each filament's plus-to-minus direction and the radial direction from c at its middle.
struct AsterShape {
  acto::Vec3 centre = acto::Vec3::Zero();
  double plus_rms = 0, minus_rms = 0, alignment = 0;
};

AsterShape aster_shape(const acto::Objects<3>& objects) {
  AsterShape a;
  const std::size_t n = objects.num_fibers();
  for (std::size_t f = 0; f < n; ++f) a.centre += objects.fiber(f).plus_end() / static_cast<double>(n);
  for (std::size_t f = 0; f < n; ++f) {
    const auto fiber = objects.fiber(f);
    a.plus_rms += (fiber.plus_end() - a.centre).squaredNorm() / static_cast<double>(n);
    a.minus_rms += (fiber.minus_end() - a.centre).squaredNorm() / static_cast<double>(n);
    const acto::Vec3 outward = (fiber.minus_end() - fiber.plus_end()).normalized();
    const acto::Vec3 radial = (fiber.position(0.5 * fiber.length()) - a.centre).normalized();
    a.alignment += outward.dot(radial) / static_cast<double>(n);
  }
  a.plus_rms = std::sqrt(a.plus_rms);
  a.minus_rms = std::sqrt(a.minus_rms);
  return a;
}

// Plus and minus ends per µm³ in `bins` shells of equal width out to 2R around the aster's centre.
struct Profile {
  std::vector<double> r, plus, minus;  // the shells' middles (µm), the ends' densities
};

Profile radial_profile(const acto::Objects<3>& objects, const AsterShape& a, double radius, std::size_t bins) {
  std::vector<double> r(bins), plus(bins, 0.0), minus(bins, 0.0);
  const double width = 2 * radius / static_cast<double>(bins);
  auto count = [&](std::vector<double>& h, const acto::Vec3& p) {
    const auto b = static_cast<std::size_t>((p - a.centre).norm() / width);
    if (b < bins) h[b] += 1;
  };
  for (std::size_t f = 0; f < objects.num_fibers(); ++f) {
    count(plus, objects.fiber(f).plus_end());
    count(minus, objects.fiber(f).minus_end());
  }
  for (std::size_t b = 0; b < bins; ++b) {
    const double r0 = width * static_cast<double>(b), r1 = r0 + width, shell = 4.0 / 3.0 * acto::units::pi * (r1 * r1 * r1 - r0 * r0 * r0);
    r[b] = 0.5 * (r0 + r1);
    plus[b] /= shell;
    minus[b] /= shell;
  }
  return {r, plus, minus};
}

// The complexes' hands are Motor hands that stay at the plus end, or passive binders with the same
// rates (`--motor-speed 0`).
template <class ComplexHand>
int simulate(const Options& o, const ComplexHand& hand, acto::app::Run& run) {
  using namespace acto;
  using Complexes = Couples<ComplexHand, ComplexHand, Sphere<3>>;
  const Sphere<3> cell(o.radius);
  Scene<3, Bending, Confinement<Sphere<3>>, Brownian, Complexes> scene(
      {.seed = o.seed}, Bending{}, Confinement<Sphere<3>>(cell, 100), Brownian{},
      Complexes(o.complexes, cell, {.stiffness = 100, .rest_length = 0.05}, hand, hand));
  const FiberParameters filament{.length = o.length, .segmentation = 0.25, .rigidity = 0.075, .radius = 0.0125};
  place_fibers(scene.objects(), o.filaments, filament, cell, o.seed);

  const AsterShape start = aster_shape(scene.objects());
  const std::uint64_t steps = app::step_recorded(o, scene, run, [](std::uint64_t) {});
  const AsterShape end = aster_shape(scene.objects());
  io::JsonObject result;
  result.add("motor_speed", o.motor_speed).add("time", static_cast<double>(steps) * o.dt);
  result.add("plus_rms_start", start.plus_rms).add("plus_rms_end", end.plus_rms).add("plus_rms_ratio", end.plus_rms / start.plus_rms);
  result.add("minus_rms_end", end.minus_rms).add("alignment_start", start.alignment).add("alignment_end", end.alignment);
  result.add("complexes_bridging", static_cast<double>(scene.template effect<Complexes>().counts().bridging) /
                                       static_cast<double>(std::max<std::size_t>(1, o.complexes)));
  const Profile profile = radial_profile(scene.objects(), end, o.radius, o.bins);
  app::print_result(result, {{"r", app::json_list(profile.r, 4)}, {"plus_density", app::json_list(profile.plus, 4)},
                             {"minus_density", app::json_list(profile.minus, 4)}});
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"An aster in a sphere: filaments and motor complexes that hold on at the plus ends they reach; prints the\n"
               "plus ends' RMS distance from their centroid, the filaments' radial alignment and the radial profile (JSON).",
               "acto_aster"};
  Options o;
  using namespace acto::app;
  add_count(cli, "--filaments", o.filaments, "filaments", std::size_t(1), std::size_t(1'000'000));
  add_positive(cli, "--length", o.length, "filament length (µm)", 1e3);
  add_count(cli, "--complexes", o.complexes, "motor complexes (couples of two motors)", std::size_t(0), std::size_t(10'000'000));
  add_positive(cli, "--radius", o.radius, "radius of the sphere (µm)", 1e3);
  add_real(cli, "--motor-speed", o.motor_speed, "motors' unloaded speed v0 (µm/s); 0: passive hands, the control", 0, 1e3);
  add_count(cli, "--bins", o.bins, "shells of the radial profile, out to twice the radius", std::size_t(1), std::size_t(1000));
  add_positive(cli, "--time", o.time, "simulated time (s)", 1e6);
  add_run_flags(cli, o, "frames, links and order parameters every T s", "random seed (placement and every draw)");
  return run(argc, argv, cli, [&](Run& stage) {
    if (o.dt > o.time) throw usage_error("--dt: expected at most --time");
    const acto::Motor walk{.unloaded_speed = o.motor_speed > 0 ? o.motor_speed : 1, .stall_force = 6, .at_plus_end = acto::PlusEnd::stay};
    const acto::Hand<acto::Motor> motor{.binding_rate = 10, .binding_range = 0.05, .unbinding = {.rate = 0.1}, .activity = walk};
    return with_motor_or_passive(o.motor_speed, motor, [&](const auto& hand) { return simulate(o, hand, stage); });
  });
}
