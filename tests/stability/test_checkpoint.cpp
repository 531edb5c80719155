// Checkpoints round-trip exactly: 2T in one run and T, restart, T give byte-identical final
// checkpoints; truncated, altered or mismatched files give a clear acto::error.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>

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
void advance(PaperLike& scene, int steps, IntegratorParameters parameters = {.dt = 0.004}) {
  ImplicitEuler integrate(parameters);
  for (int i = 0; i < steps; ++i) integrate.step(scene);
}
std::filesystem::path temp(const char* name) { return std::filesystem::temp_directory_path() / name; }
}  // namespace

TEST_CASE("2T in one run equals T, checkpoint, restart, T, byte for byte", "[stability][checkpoint]") {
#ifdef ACTO_SANITIZED
  const int steps = 40;
#else
  const int steps = 150;
#endif
  PaperLike straight = make_scene();
  advance(straight, 2 * steps);

  PaperLike first = make_scene();
  advance(first, steps);
  const auto path = temp("acto_test_checkpoint.bin");
  save_checkpoint(first, path);
  PaperLike second = make_scene();  // rebuilt from the same parameters, then restored
  load_checkpoint(second, path);
  CHECK(second.step_count() == static_cast<std::uint64_t>(steps));
  advance(second, steps);

  // Something happened: hands bound, so the check covers the effects' state too.
  CHECK(straight.effect<Motors>().counts().free < 60);
  CHECK(straight.effect<Multilinkers<3>>().num_bound_hands() + straight.effect<Crosslinkers>().num_bound_hands(0) > 0);
  CHECK(checkpoint_bytes(straight) == checkpoint_bytes(second));
  std::filesystem::remove(path);
}

TEST_CASE("CG's automatic elimination: restarts inside a trial and after the verdict continue byte for byte",
          "[stability][checkpoint]") {
  // Periods of 16 steps open with 3 trial steps of each of CG's four paths: a split at step 2
  // falls inside the trials, one at step 29 after the second period's verdict (its iteration
  // counts are in the file).
  const IntegratorParameters cg{.dt = 0.004, .solver = Solver::conjugate_gradient, .trial_period = 16,
                                .trial_steps = 3};
  for (const int split : {2, 29}) {
    CAPTURE(split);
    const int steps = 40;
    PaperLike straight = make_scene();
    advance(straight, steps, cg);
    PaperLike first = make_scene();
    advance(first, split, cg);
    PaperLike second = make_scene();
    restore_checkpoint(second, checkpoint_bytes(first));
    CHECK(second.solver_state() == first.solver_state());
    advance(second, steps - split, cg);
    CHECK(checkpoint_bytes(straight) == checkpoint_bytes(second));
    if (split < 12) continue;
    // The verdict matters: a restart that took the other path would not match.
    PaperLike other = make_scene();
    restore_checkpoint(other, checkpoint_bytes(first));
    const auto chosen = first.solver_state().paths.choice;
    other.solver_state().paths.choice = chosen == PathTrials::every_body ? PathTrials::eliminated : PathTrials::every_body;
    advance(other, 32 - split, cg);  // to the next period's trials
    PaperLike same = make_scene();
    restore_checkpoint(same, checkpoint_bytes(first));
    advance(same, 32 - split, cg);
    CHECK(same.objects().positions() != other.objects().positions());
  }
}

TEST_CASE("a truncated, altered or mismatched checkpoint gives acto::error and changes nothing", "[stability][checkpoint]") {
  PaperLike scene = make_scene();
  advance(scene, 20);
  const std::string bytes = checkpoint_bytes(scene);
  PaperLike target = make_scene();
  const std::string before = checkpoint_bytes(target);

  CHECK_THROWS_WITH(restore_checkpoint(target, std::string_view(bytes).substr(0, bytes.size() / 2)), Contains("checksum"));
  CHECK_THROWS_WITH(restore_checkpoint(target, std::string_view(bytes).substr(0, 5)), Contains("not an acto checkpoint"));
  std::string altered = bytes;
  altered[altered.size() / 3] ^= 0x10;
  CHECK_THROWS_WITH(restore_checkpoint(target, altered), Contains("corrupt"));
  PaperLike other = make_scene(59);
  CHECK_THROWS_WITH(restore_checkpoint(other, bytes), Contains("fiber count") && Contains("60") && Contains("59"));
  CHECK_THROWS_WITH(load_checkpoint(target, temp("acto_no_such_checkpoint.bin")), Contains("cannot open"));
  CHECK(checkpoint_bytes(target) == before);  // untouched by every failure

  restore_checkpoint(target, bytes);
  CHECK(checkpoint_bytes(target) == bytes);
}

// Bytes of a checkpoint body with its checksum appended.
static std::string with_checksum(std::string bytes) {
  const std::uint64_t sum = detail::fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), 8);
  return bytes;
}

TEST_CASE("a version-1 checkpoint (no solver state) loads, with a new scene's solver state", "[stability][checkpoint]") {
  PaperLike scene = make_scene();
  advance(scene, 5);
  scene.solver_state().paths.choice = PathTrials::body_blocks;
  std::string bytes = checkpoint_bytes(scene);
  // Version 1 had no solver state: 1 + 4 × (4 + 8) bytes after the header and the clock.
  const std::size_t header = 8 + 4 + 4 + 8 + 8 + 8, state = 1 + 4 * (4 + 8);
  REQUIRE(bytes[8] == 4);
  auto as_version = [&](char version) {
    std::string old = bytes.substr(0, header) + bytes.substr(header + state, bytes.size() - header - state - 8);
    old[8] = version;
    return with_checksum(old);
  };
  PaperLike target = make_scene();
  restore_checkpoint(target, as_version(1));
  CHECK(target.step_count() == 5);
  CHECK(target.objects().positions() == scene.objects().positions());
  CHECK(target.solver_state() == SolverState{});
  CHECK_THROWS_WITH(restore_checkpoint(target, as_version(5)), Contains("version"));
}

// Before version 4 the solver state held three paths, without the coarse one: the bytes of
// `bytes` less the fourth path's, as version `version`.
static std::string three_paths(const std::string& bytes, char version) {
  const std::size_t header = 8 + 4 + 4 + 8 + 8 + 8, fourth = header + 1 + 3 * (4 + 8);
  std::string old = bytes.substr(0, fourth) + bytes.substr(fourth + 12, bytes.size() - 8 - fourth - 12);
  old[8] = version;
  return old;
}

TEST_CASE("a version-3 checkpoint (three paths) loads, the coarse path's trials empty", "[stability][checkpoint]") {
  PaperLike scene = make_scene();
  advance(scene, 5);
  PathTrials& trials = scene.solver_state().paths;
  trials.choice = PathTrials::body_blocks;
  trials.steps = {2, 1, 3, 0};
  trials.cost = {61.5, 40, 70.25, 0};
  const std::string bytes = checkpoint_bytes(scene);
  REQUIRE(bytes[8] == 4);
  PaperLike target = make_scene();
  restore_checkpoint(target, with_checksum(three_paths(bytes, 3)));
  CHECK(target.solver_state() == scene.solver_state());
  CHECK(target.objects().positions() == scene.objects().positions());
  // A version-3 file cannot name the coarse path.
  trials.choice = PathTrials::coarse;
  CHECK_THROWS_WITH(restore_checkpoint(target, with_checksum(three_paths(checkpoint_bytes(scene), 3))),
                    Contains("path 3") && Contains("0 to 2"));
}

TEST_CASE("a version-2 checkpoint (unweighed trial iterations) loads them as costs", "[stability][checkpoint]") {
  PaperLike scene = make_scene();
  advance(scene, 5);
  PathTrials& trials = scene.solver_state().paths;
  trials.choice = PathTrials::body_blocks;
  trials.steps = {2, 1, 0, 0};
  trials.cost = {61, 40, 0, 0};
  std::string bytes = checkpoint_bytes(scene);
  // Version 2 stored each of three paths' iterations as a 64-bit integer where version 3 stores a double.
  const std::size_t header = 8 + 4 + 4 + 8 + 8 + 8;
  REQUIRE(bytes[8] == 4);
  std::string old = three_paths(bytes, 2);
  for (int path = 0; path < 3; ++path) {
    const auto iterations = static_cast<std::uint64_t>(trials.cost[static_cast<std::size_t>(path)]);
    std::memcpy(old.data() + header + 1 + 12 * path + 4, &iterations, 8);
  }
  PaperLike target = make_scene();
  restore_checkpoint(target, with_checksum(old));
  CHECK(target.solver_state() == scene.solver_state());
  CHECK(target.objects().positions() == scene.objects().positions());
}

}  // namespace stability_checkpoint
