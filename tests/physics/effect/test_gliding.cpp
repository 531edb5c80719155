// The gliding (motility) assay's core (effect/grafted_singles.hpp, hand/motor.hpp): a dense carpet
// of grafted motors moves a filament towards its minus end at the motors' unloaded speed v0, and
// under a load F that opposes the motion the speed falls as the force–velocity law says.
//
// N bound motors share the load: their links' forces on the filament sum to F + ξV (ξ its drag),
// so a motor bears f = (F + ξV)/N and walks at v0 (1 − f/f_stall); at steady state its hand stays
// put in the lab and the filament moves at that speed: V = v0 (1 − (F + ξV)⟨1/N⟩/f_stall), N the
// bound count step by step. Unloaded that is v0 within 10⁻⁴; the issue asks for 2 %. What the law
// leaves out, within the 2 % of v0 allowed under load too: a motor binds unstretched and walks
// faster until its link bears its share, for f_stall/(k v0) = 0.06 s of a life of ≥ 5 s (koff =
// 0.1 /s, or the plus end): ≤ 1.2 % of the load's effect; a motor bound off the axis pulls the
// filament sideways by ≤ k × range = 2.5 pN, which bends it and slows the carpet a little (0.3 %
// here unloaded; 12 % with a 50 nm range at 500 pN/µm, hence the short range); the Brownian
// motion and the motors' turnover, which average out (under load their spread between filaments
// is added to the tolerance). The load is ramped up once the motors hold the filament (loaded
// before, it would be pulled away) and pulls its plus end: the filament trails under tension,
// which the linearised step treats explicitly (the constraints' geometric stiffness), so τμT/ℓ
// must stay below ~2: 0.5 µm segments and τ = 1 ms. (A load spread over every vertex instead
// compresses the filament between sparse motors, and it buckles.)
#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <vector>

#include <acto/effect/clamps.hpp>
#include <acto/effect/grafted_singles.hpp>
#include <acto/mechanics.hpp>
#include <acto/space/grafting.hpp>

#include "../../support/statistics.hpp"

namespace physics_gliding {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
constexpr int scale = acto::testing::sanitizer_scale(3);

using Assay = Scene<3, Bending, Brownian, Clamps<3>, GraftedSingles<3>>;
const Hand<Motor> myosin{.binding_rate = 10, .binding_range = 0.005, .unbinding = {.rate = 0.1},
                         .activity = {.unloaded_speed = 0.2, .stall_force = 6}};
const FiberParameters actin{.length = 2.0, .segmentation = 0.5, .rigidity = 0.075, .radius = 0.0125};

struct Glide {
  double speed = 0, error = 0;  // along the filaments' axes, towards their minus ends (µm/s)
  double inverse_bound = 0;     // ⟨1/N⟩ per filament
  double drag = 0;              // a filament's ξ
};

// `filaments` filaments along +x, 5 nm above their own strip of carpet (2800 motors/µm²); after 1 s
// the load F along +x on each plus end is ramped up over 0.5 s, then held; their mean speed over
// `time` from 2 s on, each step's displacement of a filament's centre along its axis.
Glide glide(double load, int filaments, double time, std::uint64_t seed) {
  const Box<3> strip(Vec3(6.0, 0.2, 1.0));
  std::vector<Vec3> anchors;
  for (int f = 0; f < filaments; ++f)
    for (Vec3 p : carpet_points(strip, 0.0, 2800.0, seed + static_cast<std::uint64_t>(f))) anchors.push_back(p + Vec3(0, 2.0 * f, 0));
  Assay scene({.medium = {}, .seed = seed}, Bending{}, Brownian{}, Clamps<3>{},
              GraftedSingles<3>(anchors, myosin, {.stiffness = 500}));
  auto& o = scene.objects();
  auto& clamps = scene.effect<Clamps<3>>();
  auto& motors = scene.effect<GraftedSingles<3>>();
  for (int f = 0; f < filaments; ++f) {
    o.add_fiber(actin, Vec3(-1.0, 2.0 * f, 0.005), Vec3(1, 0, 0));
    clamps.pull(o, ScenePoint::plus_end(static_cast<std::size_t>(f)), Vec3::Zero());
  }
  const double dt = 0.001;
  ImplicitEuler integrate({.dt = dt});
  const int before = static_cast<int>(2.0 / dt), steps = static_cast<int>(time / dt);
  for (int s = 0; s < before; ++s) {
    // Loaded at once, a filament not yet held would be pulled away: the load rises with the motors bound.
    const double ramp = std::clamp((s * dt - 1.0) / 0.5, 0.0, 1.0);
    for (std::size_t f = 0; f < clamps.num_pulls(); ++f) clamps.set_force(f, Vec3(ramp * load, 0, 0));
    integrate.step(scene);
  }
  std::vector<double> path(static_cast<std::size_t>(filaments), 0.0), inverse(path.size(), 0.0);
  std::vector<std::size_t> bound(path.size());
  std::vector<Vec3> centre(path.size());
  for (std::size_t f = 0; f < path.size(); ++f) centre[f] = o.fiber(f).position(actin.length / 2);
  Glide g;
  for (int s = 0; s < steps; ++s) {
    integrate.step(scene);
    std::fill(bound.begin(), bound.end(), 0);
    for (const auto& m : motors.states())
      if (m.bound()) ++bound[m.hand.fiber];
    for (std::size_t f = 0; f < path.size(); ++f) {
      REQUIRE(bound[f] > 0);
      inverse[f] += 1.0 / static_cast<double>(bound[f]) / steps;
      const Vec3 now = o.fiber(f).position(actin.length / 2);
      path[f] -= (now - centre[f]).dot(o.fiber(f).end_to_end().normalized());
      centre[f] = now;
    }
  }
  g.drag = o.fiber(0).drag();
  for (std::size_t f = 0; f < path.size(); ++f) {
    g.speed += path[f] / time / filaments;
    g.inverse_bound += inverse[f] / filaments;
  }
  for (double x : path) g.error += (x / time - g.speed) * (x / time - g.speed);
  g.error = std::sqrt(g.error / (filaments - 1) / filaments);
  return g;
}
}  // namespace

TEST_CASE("gliding assay: a dense motor carpet moves a filament at v0, slower under load as f–v says", "[physics][gliding]") {
  const double v0 = myosin.activity.unloaded_speed, stall = myosin.activity.stall_force;
  const int filaments = 4;
  const double time = 3.0 / scale;
  const Glide free = glide(0, filaments, time, 3);
  const double bound = 1 / free.inverse_bound;
  INFO("unloaded: " << free.speed << " ± " << free.error << " µm/s, v0 = " << v0 << ", ~" << bound << " motors bound");
  CHECK(std::abs(free.speed / v0 - 1) < 0.02);
  CHECK(bound > 50);  // dense: the filament's drag is nothing to them
  for (double share : {0.25, 0.5}) {
    const double load = share * stall * bound;  // a quarter, a half of the carpet's stall force
    const Glide g = glide(load, filaments, time, 5);
    // V = v0 (1 − (F + ξV)⟨1/N⟩/f_stall), solved for V.
    const double expected = v0 * (1 - load * g.inverse_bound / stall) / (1 + v0 * g.drag * g.inverse_bound / stall);
    INFO("load " << load << " pN (" << share << " of the stall): " << g.speed << " ± " << g.error << " µm/s, the law "
                 << expected << " (1/⟨1/N⟩ = " << 1 / g.inverse_bound << ")");
    CHECK(std::abs(g.speed - expected) < 0.02 * v0 + 3 * g.error);  // the law's 2 %, and the filaments' spread
    CHECK(g.speed < free.speed - 0.1 * v0);  // it did slow down
  }
}

}  // namespace physics_gliding
