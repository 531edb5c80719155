#pragma once
// `status`: where a campaign stands, from its runs' files alone (no process to ask): done (the
// marker), running (the lock held), failed (the marker, with its error), pending (the rest, each
// with a checkpoint listed: it resumes, or starts afresh when the checkpoint is unusable); the
// cost so far (the done runs' elapsed_s, one core each) and the expected cost of the rest.
#include <cstddef>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "plan.hpp"
#include "run_files.hpp"
#include "run_lock.hpp"
#include "run_start.hpp"
#include "text_files.hpp"

namespace acto::campaign {

enum class RunState { done, running, failed, pending };

inline RunState run_state(const RunFiles& f) {
  if (f.is_done()) return RunState::done;
  if (RunLock::held_elsewhere(f.lock())) return RunState::running;
  if (f.failure()) return RunState::failed;
  return RunState::pending;
}

/// "12.3 s = 0.00342 core-hours"
inline std::string cost_text(double seconds) {
  char text[96];
  std::snprintf(text, sizeof text, "%.4g s = %.3g core-hours", seconds, seconds / 3600.0);
  return text;
}

/// Prints the status of the campaign planned in `dir` on stdout.
inline void print_status(const std::filesystem::path& dir, const Plan& plan) {
  std::size_t counts[4] = {0, 0, 0, 0};
  std::vector<std::string> failures, partial;
  double spent = 0;
  std::size_t timed = 0;
  for (const auto& run : plan.runs) {
    const RunFiles f{dir / run.dir};
    const RunState s = run_state(f);
    ++counts[static_cast<int>(s)];
    const std::string name = "  task " + std::to_string(run.task) + " (" + run.dir + "): ";
    if (s == RunState::done) {
      if (const auto e = f.elapsed()) {
        spent += *e;
        ++timed;
      }
    } else if (s == RunState::failed) {
      const std::string error = f.failure().value_or("");
      const std::size_t eol = error.find('\n');
      const std::string cause = error.substr(0, eol);
      const std::string last = eol == std::string::npos ? std::string() : last_lines(error.substr(eol + 1), 1);
      failures.push_back(name + cause + (last.empty() ? "" : ": " + last));
    }
    if ((s == RunState::failed || s == RunState::pending) && std::filesystem::exists(f.checkpoint()))
      partial.push_back(name + choose_start(f, run, false).note);
  }
  const std::size_t others = plan.runs.size() - counts[0];
  std::printf("campaign %s: %zu runs\n", dir.string().c_str(), plan.runs.size());
  std::printf("done     %zu\nrunning  %zu\nfailed   %zu\n", counts[0], counts[1], counts[2]);
  for (const auto& line : failures) std::printf("%s\n", line.c_str());
  std::printf("pending  %zu\n", counts[3]);
  if (!partial.empty()) std::printf("checkpoints of the runs not done:\n");
  for (const auto& line : partial) std::printf("%s\n", line.c_str());
  std::printf("cost so far: %s (%zu done runs)\n", cost_text(spent).c_str(), timed);
  if (others == 0) std::printf("expected for the rest: nothing (every run is done)\n");
  else if (timed == 0) std::printf("expected for the rest (%zu not done): unknown (no run done yet)\n", others);
  else std::printf("expected for the rest (%zu not done): %s (%.3g s a run)\n", others, cost_text(spent / double(timed) * double(others)).c_str(), spent / double(timed));
}

}  // namespace acto::campaign
