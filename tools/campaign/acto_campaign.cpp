// acto_campaign: plans, runs, follows and summarises a campaign of acto_paper_scene trajectories
// (issue 36; the files: docs in campaign_formats.md). Subcommands:
//   acto_campaign plan CAMPAIGN.json --out DIR
//   acto_campaign run DIR [--jobs N | --task I] [--program PATH] [--output-thread on|off]
//   acto_campaign status DIR
//   acto_campaign collect DIR [--last 20]
// Exit status: 0 success; 1 a run failed (run), a task locked elsewhere, nothing to collect;
// 2 bad input (a bad campaign file names its key, a bad flag names itself).
#include <sched.h>
#include <unistd.h>

#include <cstddef>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>

#include <CLI/CLI.hpp>

#include "acto_app/flags.hpp"
#include "acto_app/program.hpp"
#include "acto_app/usage_error.hpp"
#include "collect.hpp"
#include "plan.hpp"
#include "runner.hpp"
#include "status.hpp"
#include "text_files.hpp"

namespace {

namespace fs = std::filesystem;
using namespace acto::campaign;

struct Options {
  std::string campaign, out, dir, program;
  std::size_t jobs = 0;  // 0: one per core this process may use
  std::optional<std::size_t> task;
  bool output_thread = false;
  double last = 20;
};

// The cores this process may run on (a scheduler's cpuset, taskset), at least one.
std::size_t usable_cores() {
  cpu_set_t set;
  if (::sched_getaffinity(0, sizeof set, &set) == 0 && CPU_COUNT(&set) > 0) return static_cast<std::size_t>(CPU_COUNT(&set));
  return std::max(1u, std::thread::hardware_concurrency());
}

// acto_paper_scene: --program, else beside this executable, else the one this build made.
fs::path find_program(const std::string& given) {
  const auto runnable = [](const fs::path& p) { return ::access(p.c_str(), X_OK) == 0 && !fs::is_directory(p); };
  if (!given.empty()) {
    if (!runnable(given)) throw acto::app::usage_error("--program = " + given + ": not an executable file");
    return fs::absolute(given);
  }
  std::error_code ec;
  const fs::path beside = fs::read_symlink("/proc/self/exe", ec).parent_path() / "acto_paper_scene";
  if (!ec && runnable(beside)) return beside;
#ifdef ACTO_CAMPAIGN_PAPER_SCENE
  if (runnable(ACTO_CAMPAIGN_PAPER_SCENE)) return ACTO_CAMPAIGN_PAPER_SCENE;
#endif
  throw acto::app::usage_error("--program: no acto_paper_scene beside acto_campaign (" + beside.string() + "): pass --program PATH");
}

int plan(const Options& o) {
  const auto bytes = read_text(o.campaign);
  if (!bytes) throw acto::app::usage_error("CAMPAIGN = " + o.campaign + ": cannot read the file");
  const Plan p = plan_campaign(*bytes, o.campaign);
  const bool unchanged = write_plan(o.out, *bytes, p);
  if (!p.periodic_checkpoints)
    std::fprintf(stderr, "acto_campaign: note: no record.checkpoint-interval: a killed run starts again from its beginning\n");
  std::printf("%s %zu runs in %s (runs.csv, runs/)\n", unchanged ? "already planned:" : "planned", p.runs.size(), o.out.c_str());
  return 0;
}

// The task of `run`: --task, else SLURM_ARRAY_TASK_ID when --jobs is not given; nothing: every run.
std::optional<std::size_t> chosen_task(const Options& o, const CLI::App& run, std::size_t runs) {
  if (o.task && run.count("--jobs")) throw acto::app::usage_error("--task with --jobs: a task is one run, on one core");
  std::optional<std::size_t> task = o.task;
  std::string from = "--task";
  if (!task && !run.count("--jobs"))
    if (const char* id = std::getenv("SLURM_ARRAY_TASK_ID"); id && *id) {
      from = "SLURM_ARRAY_TASK_ID";
      try {
        task = acto::app::parse_count(from, id, std::size_t{0}, runs - 1);
      } catch (const CLI::Error& e) {
        throw acto::app::usage_error(e.what());
      }
    }
  if (task && *task >= runs)
    throw acto::app::usage_error(from + " = " + std::to_string(*task) + " is out of range: expected an integer in [0, " + std::to_string(runs - 1) + "]");
  return task;
}

int run(const Options& o, const CLI::App& sub, acto::app::Run& stage) {
  const Plan p = load_plan(o.dir);
  const auto task = chosen_task(o, sub, p.runs.size());
  RunnerOptions r{o.dir, find_program(o.program), o.jobs ? o.jobs : usable_cores(), o.output_thread};
  Runner runner(p, r);
  stage.begin_stepping();  // from here a failure is the runs', exit 1
  return task ? runner.run_task(*task) : runner.run_all();
}

void add_subcommands(CLI::App& cli, Options& o) {
  using namespace acto::app;
  auto* plan = cli.add_subcommand("plan", "write DIR/campaign.json, DIR/runs.csv and a directory per run (again: no change)");
  add_text(*plan, "campaign", o.campaign, "the campaign file (JSON)")->type_name("CAMPAIGN.json")->required();
  add_text(*plan, "--out", o.out, "the campaign's directory")->type_name("DIR")->required();
  auto* run = cli.add_subcommand("run", "run every run not done, N at a time, or exactly one task; killed runs resume");
  add_text(*run, "dir", o.dir, "the planned campaign")->type_name("DIR")->required();
  add_count(*run, "--jobs", o.jobs, "runs at once, one core each (0: every core this process may use)", std::size_t{0}, std::size_t{4096});
  run->add_option_function<std::string>(
         "--task", [&o](const std::string& t) { o.task = parse_count("--task", t, std::size_t{0}, std::size_t{1} << 40); },
         "run exactly task I of runs.csv (default: SLURM_ARRAY_TASK_ID when set and --jobs is not given)")
      ->type_name("I");
  add_text(*run, "--program", o.program, "acto_paper_scene [default: the one beside acto_campaign, else the one built with it]")->type_name("PATH");
  add_switch(*run, "--output-thread", o.output_thread, "each run writes its output on a second thread (same bytes; off: one core a run)");
  auto* status = cli.add_subcommand("status", "done, running, failed (with the error) and pending runs; the cost so far and expected");
  add_text(*status, "dir", o.dir, "the planned campaign")->type_name("DIR")->required();
  auto* collect = cli.add_subcommand("collect", "DIR/summary/*.csv from the done runs: time series, state, correlation, PMFs");
  add_text(*collect, "dir", o.dir, "the planned campaign")->type_name("DIR")->required();
  add_positive(*collect, "--last", o.last, "state.csv averages each run over its last T seconds");
  cli.require_subcommand(1);
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App cli{"Plans, runs, follows and summarises a campaign of acto_paper_scene runs (a grid of flags x seeds).", "acto_campaign"};
  Options o;
  add_subcommands(cli, o);
  return acto::app::run(argc, argv, cli, [&](acto::app::Run& stage) {
    if (cli.got_subcommand("plan")) return plan(o);
    if (cli.got_subcommand("run")) return run(o, *cli.get_subcommand("run"), stage);
    const Plan p = load_plan(o.dir);
    if (cli.got_subcommand("status")) {
      print_status(o.dir, p);
      return 0;
    }
    return collect(o.dir, p, o.last);
  });
}
