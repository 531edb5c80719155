// acto_campaign run and status: --jobs 2 and one array task at a time give the same bytes (and the
// bytes of acto_paper_scene run by hand); a run killed mid-way, acto_campaign or its child, resumes
// and ends byte-identical to an uninterrupted one; a corrupt checkpoint, a checkpoint the program
// refuses and a failed run are reported, rerun, and the finished runs are not touched.
#include <catch2/catch.hpp>

#include <signal.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <sstream>
#include <string>
#include <thread>

#include "campaign_support.hpp"

namespace run_test {

using namespace campaign_test;

// Four runs of 30 filaments for 1 s (a tenth of a second each), checkpoints every 0.25 s.
const std::string small_campaign = R"({
  "base": {"filaments": 30, "motors": 30, "crosslinkers": 30, "multilinkers": 30, "box": 1, "time": 1},
  "grid": {"valency": [2, 5]},
  "seeds": 2,
  "record": {"frame-interval": 0.5, "record-interval": 0.1, "checkpoint-interval": 0.25, "graphml-at": [0.5]}
})";

fs::path planned(const fs::path& dir, const std::string& name, const std::string& text) {
  write(dir / (name + ".json"), text);
  const Campaign campaign{dir, "plan_" + name};
  REQUIRE(campaign("plan " + (dir / (name + ".json")).string() + " --out " + (dir / name).string()) == 0);
  return dir / name;
}

TEST_CASE("campaign run: --jobs 2, --task I for each I and SLURM_ARRAY_TASK_ID give byte-identical runs and summaries", "[campaign]") {
  const auto dir = work_dir("jobs_tasks");
  const Campaign campaign{dir};
  const auto jobs = planned(dir, "J", small_campaign), tasks = planned(dir, "T", small_campaign);
  REQUIRE(campaign("run " + jobs.string() + " --jobs 2") == 0);
  for (int task = 0; task < 4; ++task) {
    if (task == 1) REQUIRE(campaign("run " + tasks.string(), "SLURM_ARRAY_TASK_ID=1") == 0);
    else REQUIRE(campaign("run " + tasks.string() + " --task " + std::to_string(task)) == 0);
    CHECK(fs::exists(tasks / "runs" / ("00000" + std::to_string(task)) / "done"));
    for (int later = task + 1; later < 4; ++later) CHECK_FALSE(fs::exists(tasks / "runs" / ("00000" + std::to_string(later)) / "done"));
  }
  const auto a = run_files(jobs / "runs"), b = run_files(tasks / "runs");
  CHECK(a.size() == 4 * 7);  // checkpoint, links, order parameters, frames 0-2, one GraphML
  CHECK(a.count("000003/graphs/t_0.500.graphml") == 1);
  CHECK(a.count("000003/frames/000002.csv") == 1);
  for (const auto& [name, content] : a) {
    INFO(name);
    CHECK(name.find(".tmp") == std::string::npos);
    REQUIRE(b.count(name) == 1);
    CHECK(b.at(name) == content);
  }
  CHECK(read(jobs / "runs/000002/done").rfind("elapsed_s=", 0) == 0);
  // The flags reach the program unchanged: run 2 (V = 5, seed 1) by hand gives the same bytes.
  const auto hand = dir / "hand";
  const std::string command = std::string(ACTO_PAPER_SCENE_EXE) +
                              " --filaments 30 --motors 30 --crosslinkers 30 --multilinkers 30 --box 1 --time 1 --valency 5 --seed 1"
                              " --frame-interval 0.5 --record-interval 0.1 --checkpoint-interval 0.25 --graphml-at 0.5 --out " +
                              hand.string() + " --checkpoint " + (hand / "checkpoint.ckpt").string() + " > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  for (const char* file : {"checkpoint.ckpt", "links.csv", "order_parameters.csv", "frames/000002.csv", "graphs/t_0.500.graphml"})
    CHECK(read(hand / file) == a.at(std::string("000002/") + file));
  // The summaries, however the runs ran.
  REQUIRE(campaign("collect " + jobs.string()) == 0);
  REQUIRE(campaign("collect " + tasks.string()) == 0);
  CHECK(campaign.err().find("valency=5: 2 of 2 runs") != std::string::npos);
  for (const char* file : {"timeseries.csv", "state.csv", "correlation.csv", "pmf.csv", "groups.csv"}) {
    INFO(file);
    CHECK(read(jobs / "summary" / file).size() > 100);
    CHECK(read(jobs / "summary" / file) == read(tasks / "summary" / file));
  }
  // Again: nothing left to run, nothing touched.
  const auto before = stamped_files(jobs / "runs");
  REQUIRE(campaign("run " + jobs.string()) == 0);
  CHECK(campaign.err().find("0 runs finished, 0 failed; 4 were done already") != std::string::npos);
  CHECK(stamped_files(jobs / "runs") == before);
  REQUIRE(campaign("status " + jobs.string()) == 0);
  CHECK(campaign.out().find("done     4\nrunning  0\nfailed   0\npending  0\n") != std::string::npos);
  double spent = 0;  // the cost: the done markers' seconds summed
  for (const char* run : {"000000", "000001", "000002", "000003"}) spent += std::stod(read(jobs / "runs" / run / "done").substr(10));
  char cost[96];
  std::snprintf(cost, sizeof cost, "cost so far: %.4g s = %.3g core-hours (4 done runs)\n", spent, spent / 3600);
  CHECK(campaign.out().find(cost) != std::string::npos);
  CHECK(campaign.out().find("expected for the rest: nothing") != std::string::npos);
}

TEST_CASE("campaign run: record's betweenness, epsilon and delta reach the program and its columns", "[campaign]") {
  const auto dir = work_dir("betweenness");
  const Campaign campaign{dir};
  const std::string scene = R"("filaments": 20, "motors": 20, "crosslinkers": 20, "multilinkers": 20, "box": 1, "time": 0.04)";
  const auto c = planned(dir, "B", R"({"base": {)" + scene + R"(}, "grid": {"valency": [2]}, "seeds": 1,
    "record": {"betweenness": "sampled", "epsilon": 0.25, "delta": 0.5, "record-interval": 0.02}})");
  REQUIRE(campaign("run " + c.string() + " --jobs 1") == 0);
  // In the child's command line (the record's keys in name order), then in order_parameters.csv.
  CHECK(read(c / "runs/000000/log.txt").find(" --betweenness sampled --delta 0.5 --epsilon 0.25 --record-interval 0.02 ") !=
        std::string::npos);
  const std::string table = read(c / "runs/000000/order_parameters.csv");
  const std::string header = table.substr(0, table.find('\n'));
  CHECK(header.find(",betweenness_max,betweenness_epsilon,betweenness_delta,") != std::string::npos);
  // The same bytes as acto_paper_scene given those flags by hand.
  const auto hand = dir / "hand";
  const std::string command = std::string(ACTO_PAPER_SCENE_EXE) +
                              " --filaments 20 --motors 20 --crosslinkers 20 --multilinkers 20 --box 1 --time 0.04 --valency 2 --seed 1"
                              " --betweenness sampled --epsilon 0.25 --delta 0.5 --record-interval 0.02 --out " +
                              hand.string() + " > /dev/null 2>&1";
  REQUIRE(std::system(command.c_str()) == 0);
  CHECK(read(hand / "order_parameters.csv") == table);
  REQUIRE(campaign("collect " + c.string()) == 0);  // every run's columns alike
}

// One run long enough (about 0.8 s of wall time; sanitized, 3 s of 10x slower steps) to be looked
// at and killed after its first checkpoint.
#ifdef ACTO_SANITIZED
const std::string long_time = "3";
#else
const std::string long_time = "12";
#endif
const std::string long_campaign = R"({
  "base": {"filaments": 50, "motors": 50, "crosslinkers": 50, "multilinkers": 50, "box": 1.2, "time": )" + long_time + R"(},
  "grid": {"valency": [4]},
  "seeds": [2],
  "record": {"frame-interval": 1, "record-interval": 0.2, "checkpoint-interval": 0.4}
})";

// Starts `acto_campaign run DIR <args>` in the background; its pid.
pid_t start_run(const fs::path& dir, const fs::path& log, const char* extra) {
  const pid_t pid = ::fork();
  if (pid == 0) {
    const std::string out = log.string();
    if (!std::freopen(out.c_str(), "w", stderr) || !std::freopen("/dev/null", "w", stdout)) ::_exit(126);
    ::execl(ACTO_CAMPAIGN_EXE, ACTO_CAMPAIGN_EXE, "run", dir.c_str(), extra, "0", static_cast<char*>(nullptr));
    ::_exit(127);
  }
  return pid;
}

// Waits (at most 60 s) for the run's first periodic checkpoint.
bool wait_for_checkpoint(const fs::path& run) {
  for (int i = 0; i < 60'000; ++i) {
    if (fs::exists(run / "checkpoint.ckpt")) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return false;
}

// The child of `parent` (its only one), from /proc; -1 if none.
pid_t child_of(pid_t parent) {
  const std::string p = std::to_string(parent);
  for (int i = 0; i < 5000; ++i) {
    std::istringstream children(read("/proc/" + p + "/task/" + p + "/children"));
    pid_t child = -1;
    if (children >> child) return child;
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  return -1;
}

// `status` until no process holds the run's lock (the killed campaign's child dies with it).
bool wait_not_running(const Campaign& campaign, const fs::path& dir) {
  for (int i = 0; i < 500; ++i) {
    if (campaign("status " + dir.string()) == 0 && campaign.out().find("running  0") != std::string::npos) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return false;
}

TEST_CASE("campaign run: a run killed mid-way (acto_campaign, or its child) resumes and ends byte-identical", "[campaign]") {
  const auto dir = work_dir("killed");
  const Campaign campaign{dir};
  const auto reference = planned(dir, "R", long_campaign);
  REQUIRE(campaign("run " + reference.string() + " --task 0") == 0);
  const auto expected = run_files(reference / "runs");
  REQUIRE(expected.count("000000/frames/0000" + (long_time.size() == 1 ? "0" + long_time : long_time) + ".csv") == 1);

  SECTION("SIGKILL to acto_campaign: its child dies with it, the run stays pending and resumes") {
    const auto killed = planned(dir, "K", long_campaign);
    const auto run = killed / "runs/000000";
    const pid_t pid = start_run(killed, dir / "K.err.txt", "--task");
    REQUIRE(wait_for_checkpoint(run));
    // While it runs: status says so, another `run` leaves it alone, `run --task 0` refuses it.
    REQUIRE(campaign("status " + killed.string()) == 0);
    CHECK(campaign.out().find("running  1\n") != std::string::npos);
    CHECK(campaign("run " + killed.string()) == 0);
    CHECK(campaign.err().find("0 runs finished, 0 failed; 0 were done already, 1 running elsewhere") != std::string::npos);
    CHECK(campaign("run " + killed.string() + " --task 0") == 1);
    CHECK(campaign.err().find("runs/000000 (task 0) is being run by another process") != std::string::npos);
    ::kill(pid, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    REQUIRE(WIFSIGNALED(status));
    REQUIRE(wait_not_running(campaign, killed));
    REQUIRE_FALSE(fs::exists(run / "done"));
    CHECK_FALSE(fs::exists(run / "failed"));  // killed, not failed
    const double at = checkpoint_time(run / "checkpoint.ckpt");
    REQUIRE(at > 0.3);
    REQUIRE(at < std::stod(long_time));  // killed mid-way
    CHECK(campaign.out().find("pending  1\n") != std::string::npos);
    CHECK(campaign.out().find("resumes from its checkpoint at t = ") != std::string::npos);
    REQUIRE(campaign("run " + killed.string() + " --task 0") == 0);
    CHECK(read(run / "log.txt").find("== acto_campaign: resumes from its checkpoint at t = ") != std::string::npos);
    CHECK(run_files(killed / "runs") == expected);
  }
  SECTION("SIGKILL to the child: the run is marked failed, status says so, and a rerun resumes it") {
    const auto killed = planned(dir, "C", long_campaign);
    const auto run = killed / "runs/000000";
    const pid_t pid = start_run(killed, dir / "C.err.txt", "--jobs");
    REQUIRE(wait_for_checkpoint(run));
    const pid_t child = child_of(pid);
    REQUIRE(child > 0);
    ::kill(child, SIGKILL);
    int status = 0;
    ::waitpid(pid, &status, 0);
    REQUIRE(WIFEXITED(status));
    CHECK(WEXITSTATUS(status) == 1);
    REQUIRE_FALSE(fs::exists(run / "done"));
    CHECK(read(run / "failed").rfind("killed by signal 9", 0) == 0);
    REQUIRE(campaign("status " + killed.string()) == 0);
    CHECK(campaign.out().find("failed   1\n  task 0 (runs/000000): killed by signal 9") != std::string::npos);
    REQUIRE(campaign("run " + killed.string()) == 0);
    CHECK_FALSE(fs::exists(run / "failed"));
    CHECK(read(run / "log.txt").find("== acto_campaign: resumes from its checkpoint at t = ") != std::string::npos);
    CHECK(run_files(killed / "runs") == expected);
  }
}

// FNV-1a, the checksum closing an acto checkpoint (acto/io/checkpoint.hpp).
std::uint64_t fnv1a(const std::string& bytes) {
  std::uint64_t h = 1469598103934665603ull;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 1099511628211ull;
  }
  return h;
}

// A whole checkpoint that the program refuses: the header's step and time moved back to the
// middle (125 steps, 0.5 s) and its dt changed, the checksum made good again.
void forge_checkpoint(const fs::path& path) {
  std::string bytes = read(path);
  bytes.resize(bytes.size() - 8);
  const std::uint64_t step = 125;
  const double time = 0.5, dt = 0.002;
  std::memcpy(bytes.data() + 24, &step, 8);  // little-endian, as this machine
  std::memcpy(bytes.data() + 32, &time, 8);
  std::memcpy(bytes.data() + 40, &dt, 8);
  const std::uint64_t sum = fnv1a(bytes);
  bytes.append(reinterpret_cast<const char*>(&sum), 8);
  write(path, bytes);
}

TEST_CASE("campaign status and run: corrupt checkpoints and a failed run are reported and rerun, the finished runs untouched",
          "[campaign]") {
  const auto dir = work_dir("corrupt_failed");
  const Campaign campaign{dir};
  const auto c = planned(dir, "S", small_campaign);
  REQUIRE(campaign("run " + c.string() + " --jobs 2") == 0);
  const auto reference = run_files(c / "runs");
  // Run 0: its checkpoint cut in half (the checksum fails); run 1: a whole checkpoint the program
  // refuses (another dt); run 3: its done marker lost after the end. Runs 0, 1 and 3 are redone.
  const std::string whole = read(c / "runs/000000/checkpoint.ckpt");
  write(c / "runs/000000/checkpoint.ckpt", whole.substr(0, whole.size() / 2));
  forge_checkpoint(c / "runs/000001/checkpoint.ckpt");
  for (const char* run : {"000000", "000001", "000003"}) fs::remove(c / "runs" / run / "done");
  REQUIRE(campaign("status " + c.string()) == 0);
  CHECK(campaign.out().find("done     1\nrunning  0\nfailed   0\npending  3\n") != std::string::npos);
  CHECK(campaign.out().find("task 0 (runs/000000): checkpoint corrupt (checksum mismatch): truncated or altered: starts afresh") !=
        std::string::npos);
  CHECK(campaign.out().find("task 1 (runs/000001): resumes from its checkpoint at t = 0.5 s") != std::string::npos);
  CHECK(campaign.out().find("task 3 (runs/000003): checkpoint at t = 1 s, the run's end, without a done marker: starts afresh") !=
        std::string::npos);
  const double one = std::stod(read(c / "runs/000002/done").substr(10));  // the one done run's cost
  char cost[96];
  std::snprintf(cost, sizeof cost, "expected for the rest (3 not done): %.4g s = %.3g core-hours", 3 * one, 3 * one / 3600);
  CHECK(campaign.out().find(cost) != std::string::npos);
  const auto untouched = stamped_files(c / "runs/000002");

  // A stand-in program that fails the runs of seed 2 (runs 1 and 3) and runs the others.
  const std::string failing = "--program " + std::string(ACTO_FIXTURES) + "/fail_seed_2.sh";
  const std::string env = std::string("ACTO_PAPER_SCENE=") + ACTO_PAPER_SCENE_EXE;
  REQUIRE(campaign("run " + c.string() + " --jobs 2 " + failing, env) == 1);
  CHECK(campaign.err().find("runs/000003 (task 3) failed: exit status 1: acto_paper_scene: a failure for the test") != std::string::npos);
  REQUIRE(campaign("status " + c.string()) == 0);
  CHECK(campaign.out().find("done     2\nrunning  0\nfailed   2\n") != std::string::npos);
  CHECK(campaign.out().find("  task 1 (runs/000001): exit status 1: acto_paper_scene: a failure for the test\n") != std::string::npos);
  CHECK(campaign.out().find("  task 3 (runs/000003): exit status 1: acto_paper_scene: a failure for the test\n") != std::string::npos);
  CHECK(read(c / "runs/000003/failed").find("acto_paper_scene: a failure for the test") != std::string::npos);
  CHECK(read(c / "runs/000000/log.txt").find("checkpoint corrupt (checksum mismatch): truncated or altered: starts afresh") !=
        std::string::npos);
  CHECK(stamped_files(c / "runs/000002") == untouched);
  const auto after_first = stamped_files(c / "runs/000000");

  // With the real program: runs 1 and 3 rerun; run 1 resumes from its forged checkpoint, which the
  // program refuses (exit 2 naming the checkpoint), so it starts again afresh.
  REQUIRE(campaign("run " + c.string() + " --jobs 2") == 0);
  CHECK(campaign.err().find("2 runs finished, 0 failed; 2 were done already") != std::string::npos);
  const std::string log1 = read(c / "runs/000001/log.txt");
  CHECK(log1.find("== acto_campaign: resumes from its checkpoint at t = 0.5 s") != std::string::npos);
  CHECK(log1.find("dt = 0.002 s, but this run's dt = 0.004 s") != std::string::npos);
  const auto refused = log1.find("dt = 0.002 s");
  const auto afresh = log1.find("== acto_campaign: the program refused the checkpoint (exit status 2): removed\n== acto_campaign: starts afresh");
  REQUIRE(refused != std::string::npos);
  REQUIRE(afresh != std::string::npos);
  CHECK(afresh > refused);
  CHECK_FALSE(fs::exists(c / "runs/000001/failed"));
  CHECK_FALSE(fs::exists(c / "runs/000003/failed"));
  CHECK(run_files(c / "runs") == reference);
  CHECK(stamped_files(c / "runs/000002") == untouched);
  CHECK(stamped_files(c / "runs/000000") == after_first);
  REQUIRE(campaign("status " + c.string()) == 0);
  CHECK(campaign.out().find("done     4\n") != std::string::npos);
}

}  // namespace run_test
