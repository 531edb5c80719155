#pragma once
// How a run's next attempt starts, from what its directory holds: from its checkpoint when that is
// whole, of this run's seed and before the run's end (acto_paper_scene --restart, --time the time
// left: after --restart it is the time added), otherwise afresh with --overwrite, the unusable
// checkpoint removed. And the child's command line: the run's flags, the campaign's recording
// flags, its directory and checkpoint.
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <system_error>
#include <vector>

#include "checkpoint_state.hpp"
#include "plan.hpp"
#include "run_files.hpp"
#include "text_files.hpp"

namespace acto::campaign {

/// How a run's next attempt starts: from its checkpoint with the time left, or afresh.
struct RunStart {
  bool restart = false;
  std::string time;  ///< the child's --time
  std::string note;  ///< for the log and status
};

/// A time for people to read: 6 significant digits (the clock sums its steps: 0.9999999999999999).
inline std::string seconds_text(double t) {
  char text[32];
  std::snprintf(text, sizeof text, "%.6g", t);
  return text;
}

/// The start of `run` from what its directory holds; an unusable checkpoint is removed.
inline RunStart choose_start(const RunFiles& files, const PlannedRun& run, bool remove_unusable = true) {
  const std::string total_text = run.params.at("time");
  const double total = number_value(total_text);
  const CheckpointState c = inspect_checkpoint(files.checkpoint());
  if (!c.present) return {false, total_text, "starts afresh"};
  std::string why;
  if (!c.readable) {
    why = "checkpoint " + c.problem;
  } else if (std::to_string(c.seed) != run.params.at("seed")) {
    why = "checkpoint of seed " + std::to_string(c.seed) + ", not this run's";
  } else if (!(c.dt > 0) || std::llround(total / c.dt) <= static_cast<long long>(c.step)) {
    // The final checkpoint without `done`: a frame after it may be missing; the run is redone.
    why = "checkpoint at t = " + seconds_text(c.time) + " s, the run's end, without a done marker";
  } else {
    // The time left as its steps times dt (the program rounds --time / dt to steps): total − time
    // itself, one step before the end, can fall a rounding error short of dt, which is refused.
    const long long left = std::llround(total / c.dt) - static_cast<long long>(c.step);
    return {true, number_text(static_cast<double>(left) * c.dt), "resumes from its checkpoint at t = " + seconds_text(c.time) + " s"};
  }
  if (remove_unusable) {
    std::error_code ec;
    std::filesystem::remove(files.checkpoint(), ec);
  }
  return {false, total_text, why + ": starts afresh"};
}

/// The child's command line for `run`.
inline std::vector<std::string> child_argv(const std::filesystem::path& program, bool output_thread, const Plan& plan,
                                           const PlannedRun& run, const RunFiles& files, const RunStart& start) {
  std::vector<std::string> argv = {program.string()};
  for (const auto& [flag, value] : run.params) argv.insert(argv.end(), {"--" + flag, flag == "time" ? start.time : value});
  argv.insert(argv.end(), plan.record_args.begin(), plan.record_args.end());
  argv.insert(argv.end(), {"--output-thread", output_thread ? "on" : "off", "--out", files.dir.string(), "--checkpoint",
                           files.checkpoint().string()});
  if (start.restart) argv.insert(argv.end(), {"--restart", files.checkpoint().string()});
  else argv.push_back("--overwrite");
  return argv;
}

}  // namespace acto::campaign
