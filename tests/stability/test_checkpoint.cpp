// Checkpoints round-trip exactly: 2T in one run and T, restart, T give byte-identical final
// checkpoints; truncated, altered or mismatched files, and hands or points a step could not use,
// give a clear acto::error.
#include <catch2/catch.hpp>

#include <array>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <optional>
#include <string>

#include <acto/abp.hpp>
#include <acto/io/checkpoint.hpp>
#include <acto/mechanics.hpp>

namespace stability_checkpoint {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;
using Catch::Matchers::Contains;

namespace {
using Crosslinkers = Couples<Hand<Binder>>;
using Motors = Couples<Hand<Motor>>;
using PaperLike = Scene<3, Bending, Confinement<Box<3>>, Brownian, Crosslinkers, Motors, Multilinkers<3>, Steric>;

PaperLike make_scene(std::size_t filaments = 60) {
  const Box<3> box(1.0);  // small and dense: binding happens within the test's short run
  PaperLike scene({.medium = {}, .seed = 17}, Bending{}, Confinement<Box<3>>(box, 100.0), Brownian{},
                  Crosslinkers(60, box, {.stiffness = 250}, paper_binder(), paper_binder()),
                  Motors(60, box, {.stiffness = 250}, paper_motor(), paper_motor()), Multilinkers<3>{}, Steric{});
  place_fibers(scene.objects(), filaments, FiberParameters{}, box, 17);
  scene.effect<Multilinkers<3>>().place(scene.objects(), 60, box, 17);
  return scene;
}
// A run: the scene and the integrator that steps it, which a checkpoint saves together.
struct Run {
  explicit Run(std::size_t filaments = 60, IntegratorParameters parameters = {.dt = 0.004})
      : scene(make_scene(filaments)), integrate(parameters) {}
  explicit Run(IntegratorParameters parameters) : Run(60, parameters) {}
  PaperLike scene;
  ImplicitEuler integrate;
  std::string bytes() const { return checkpoint_bytes(scene, integrate); }
  void restore(std::string_view bytes) { restore_checkpoint(scene, integrate, bytes); }
};
void advance(Run& run, int steps) {
  for (int i = 0; i < steps; ++i) run.integrate.step(run.scene);
}
std::filesystem::path temp(const char* name) { return std::filesystem::temp_directory_path() / name; }
}  // namespace

TEST_CASE("2T in one run equals T, checkpoint, restart, T, byte for byte", "[stability][checkpoint]") {
#ifdef ACTO_SANITIZED
  const int steps = 40;
#else
  const int steps = 150;
#endif
  Run straight;
  advance(straight, 2 * steps);

  Run first;
  advance(first, steps);
  const auto path = temp("acto_test_checkpoint.bin");
  save_checkpoint(first.scene, first.integrate, path);
  Run second;  // rebuilt from the same parameters, then restored
  load_checkpoint(second.scene, second.integrate, path);
  CHECK(second.scene.step_count() == static_cast<std::uint64_t>(steps));
  advance(second, steps);

  // Something happened: hands bound, so the check covers the effects' state too.
  CHECK(straight.scene.effect<Motors>().counts().free < 60);
  CHECK(straight.scene.effect<Multilinkers<3>>().num_bound_hands() + straight.scene.effect<Crosslinkers>().num_bound_hands(0) > 0);
  CHECK(straight.bytes() == second.bytes());
  std::filesystem::remove(path);
}

TEST_CASE("CG's automatic elimination: restarts inside a trial and after the verdict continue byte for byte",
          "[stability][checkpoint]") {
  // Periods of 16 steps open with 3 trial steps of each of CG's four paths: a split at step 2
  // falls inside the trials, one at step 29 after the second period's verdict (its iteration
  // counts are in the file).
  const IntegratorParameters cg{.dt = 0.004, .solver = Solver::conjugate_gradient,
                                .cost_model = {.trial_period = 16, .trial_steps = 3}};
  for (const int split : {2, 29}) {
    CAPTURE(split);
    const int steps = 40;
    Run straight(cg);
    advance(straight, steps);
    Run first(cg);
    advance(first, split);
    Run second(cg);
    second.restore(first.bytes());
    CHECK(second.integrate.state() == first.integrate.state());
    advance(second, steps - split);
    CHECK(straight.bytes() == second.bytes());
    if (split < 12) continue;
    // The verdict matters: a restart that took the other path would not match.
    Run other(cg);
    other.restore(first.bytes());
    const auto chosen = first.integrate.state().paths.choice;
    other.integrate.state().paths.choice = chosen == PathTrials::every_body ? PathTrials::eliminated : PathTrials::every_body;
    advance(other, 32 - split);  // to the next period's trials
    Run same(cg);
    same.restore(first.bytes());
    advance(same, 32 - split);
    CHECK(same.scene.objects().positions() != other.scene.objects().positions());
  }
}

TEST_CASE("a truncated, altered or mismatched checkpoint gives acto::error and changes nothing", "[stability][checkpoint]") {
  Run run;
  advance(run, 20);
  const std::string bytes = run.bytes();
  Run target;
  const std::string before = target.bytes();

  CHECK_THROWS_WITH(target.restore(std::string_view(bytes).substr(0, bytes.size() / 2)), Contains("checksum"));
  CHECK_THROWS_WITH(target.restore(std::string_view(bytes).substr(0, 5)), Contains("not an acto checkpoint"));
  std::string altered = bytes;
  altered[altered.size() / 3] ^= 0x10;
  CHECK_THROWS_WITH(target.restore(altered), Contains("corrupt"));
  Run other(59);
  CHECK_THROWS_WITH(other.restore(bytes), Contains("fiber count") && Contains("60") && Contains("59"));
  // Another time step would mislabel every later time: refused, naming both.
  Run finer(60, {.dt = 0.002});
  CHECK_THROWS_WITH(finer.restore(bytes), Contains("dt = 0.004") && Contains("dt = 0.002"));
  CHECK(finer.scene.step_count() == 0);
  CHECK_THROWS_WITH(load_checkpoint(target.scene, target.integrate, temp("acto_no_such_checkpoint.bin")), Contains("cannot open"));
  CHECK(target.bytes() == before);  // untouched by every failure

  target.restore(bytes);
  CHECK(target.bytes() == bytes);
}

// Bytes of a checkpoint body with its checksum appended.
static std::string with_checksum(std::string bytes) {
  const std::uint64_t sum = detail::fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), 8);
  return bytes;
}

// The bytes up to the clock's end: "ACTOCKPT", version, dimension, seed, step, time.
constexpr std::size_t clock_end = 8 + 4 + 4 + 8 + 8 + 8;

// Before version 5 there was no dt after the clock: the bytes of a version-5 checkpoint without
// it (and without its checksum).
static std::string without_dt(const std::string& bytes) {
  return bytes.substr(0, clock_end) + bytes.substr(clock_end + 8, bytes.size() - clock_end - 8 - 8);
}

TEST_CASE("a version-4 checkpoint (no dt) loads with the run's dt", "[stability][checkpoint]") {
  Run run;
  advance(run, 5);
  const std::string bytes = run.bytes();
  REQUIRE(bytes[8] == 5);
  std::string old = without_dt(bytes);
  old[8] = 4;
  Run target;
  target.restore(with_checksum(old));
  CHECK(target.bytes() == bytes);
}

TEST_CASE("a version-1 checkpoint (no solver state) loads, with a new integrator's state", "[stability][checkpoint]") {
  Run run;
  advance(run, 5);
  run.integrate.state().paths.choice = PathTrials::body_blocks;
  const std::string bytes = without_dt(run.bytes());
  // Version 1 had no solver state: 1 + 4 × (4 + 8) bytes after the header and the clock.
  const std::size_t state = 1 + 4 * (4 + 8);
  auto as_version = [&](char version) {
    std::string old = bytes.substr(0, clock_end) + bytes.substr(clock_end + state);
    old[8] = version;
    return with_checksum(old);
  };
  Run target;
  target.restore(as_version(1));
  CHECK(target.scene.step_count() == 5);
  CHECK(target.scene.objects().positions() == run.scene.objects().positions());
  CHECK(target.integrate.state() == SolverState{});
  CHECK_THROWS_WITH(target.restore(as_version(6)), Contains("version"));
}

// Before version 4 the solver state held three paths, without the coarse one: the bytes of a
// version-5 checkpoint less its dt and the fourth path's, as version `version`.
static std::string three_paths(const std::string& bytes, char version) {
  const std::string body = without_dt(bytes);
  const std::size_t fourth = clock_end + 1 + 3 * (4 + 8);
  std::string old = body.substr(0, fourth) + body.substr(fourth + 12);
  old[8] = version;
  return old;
}

// The version-5 bytes of `run` five steps in, with these trials of the paths (the body blocks chosen).
static std::string with_trials(Run& run, const std::array<std::uint32_t, 4>& steps, const std::array<double, 4>& cost) {
  advance(run, 5);
  PathTrials& trials = run.integrate.state().paths;
  trials.choice = PathTrials::body_blocks;
  trials.steps = steps;
  trials.cost = cost;
  const std::string bytes = run.bytes();
  REQUIRE(bytes[8] == 5);
  return bytes;
}

// `old` (a body without its checksum) restores the state and the positions of `run`.
static void check_restores(const std::string& old, const Run& run) {
  Run target;
  target.restore(with_checksum(old));
  CHECK(target.integrate.state() == run.integrate.state());
  CHECK(target.scene.objects().positions() == run.scene.objects().positions());
}

TEST_CASE("a version-3 checkpoint (three paths) loads, the coarse path's trials empty", "[stability][checkpoint]") {
  Run run;
  const std::string bytes = with_trials(run, {2, 1, 3, 0}, {61.5, 40, 70.25, 0});
  check_restores(three_paths(bytes, 3), run);
  // A version-3 file cannot name the coarse path.
  Run target;
  run.integrate.state().paths.choice = PathTrials::coarse;
  CHECK_THROWS_WITH(target.restore(with_checksum(three_paths(run.bytes(), 3))), Contains("path 3") && Contains("0 to 2"));
}

TEST_CASE("a version-2 checkpoint (unweighed trial iterations) loads them as costs", "[stability][checkpoint]") {
  Run run;
  const std::array<double, 4> cost{61, 40, 0, 0};
  std::string old = three_paths(with_trials(run, {2, 1, 0, 0}, cost), 2);
  // Version 2 stored each of three paths' iterations as a 64-bit integer where version 3 stores a double.
  for (int path = 0; path < 3; ++path) {
    const auto iterations = static_cast<std::uint64_t>(cost[static_cast<std::size_t>(path)]);
    std::memcpy(old.data() + clock_end + 1 + 12 * path + 4, &iterations, 8);
  }
  check_restores(old, run);
}

// Found by fuzzing (tests/fuzz/regressions/checkpoint/): the checksum guards against damage, not
// against a file made so; a bound hand pointing past the scene's points made the next step read
// outside them. A restore refuses such a hand, or a point that is not finite, and changes nothing.
TEST_CASE("a checkpoint whose hands or points a step cannot use is refused", "[stability][checkpoint]") {
  Run run;
  const auto bound_couple = [&]() -> std::optional<std::size_t> {
    const auto& states = run.scene.effect<Crosslinkers>().states();
    for (std::size_t i = 0; i < states.size(); ++i)
      if (states[i].hands[0].bound()) return i;
    return std::nullopt;
  };
  for (int i = 0; i < 500 && !bound_couple(); ++i) run.integrate.step(run.scene);
  REQUIRE(bound_couple());
  const std::string good = run.bytes();
  const std::string body = good.substr(0, good.size() - 8);
  // The crosslinkers' section: its name, its byte count, the couple count, then 96 bytes a couple:
  // two hands of fiber (4 bytes), abscissa, counter, point (8), weight, then the position (3 x 8).
  const std::size_t first = body.find("Couples") + 7 + 8 + 8, hand = first + 96 * *bound_couple();
  const auto altered = [&](std::size_t at, auto value) {
    std::string bytes = body;
    std::memcpy(bytes.data() + at, &value, sizeof value);
    return with_checksum(bytes);
  };
  const auto& h = run.scene.effect<Crosslinkers>().states()[*bound_couple()].hands[0];
  Run target;
  const std::string before = target.bytes();
  CHECK_THROWS_WITH(target.restore(altered(hand + 20, std::uint64_t(h.at.point + 1))),
                    Contains("Couples " + std::to_string(*bound_couple()) + ", hand 0: point") && Contains("is not fiber"));
  CHECK_THROWS_WITH(target.restore(altered(hand + 20, std::uint64_t(1) << 60)), Contains("is not fiber"));
  CHECK_THROWS_WITH(target.restore(altered(hand, std::uint32_t(60))), Contains("hand 0: fiber 60 (expected < 60)"));
  CHECK_THROWS_WITH(target.restore(altered(hand + 4, 0.75)), Contains("hand 0: abscissa 0.75 µm (expected [0, 0.5])"));
  CHECK_THROWS_WITH(target.restore(altered(hand + 4, std::nan(""))), Contains("abscissa nan"));
  // The first coordinate: after the header (48 bytes), the solver state (49), the two counts and
  // the positions' count (24).
  CHECK_THROWS_WITH(target.restore(altered(48 + 49 + 24, std::numeric_limits<double>::infinity())),
                    Contains("positions: coordinate 0 is inf (expected finite)"));
  CHECK(target.bytes() == before);
  target.restore(good);
  CHECK(target.bytes() == good);
}

}  // namespace stability_checkpoint
