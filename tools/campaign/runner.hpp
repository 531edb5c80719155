#pragma once
// Runner: runs a planned campaign's runs as child processes of acto_paper_scene, `jobs` at a time
// on this machine (one trajectory per core), or exactly one task of a scheduler's array job. Each
// run is taken under its lock and started as run_start.hpp chooses; a resumed child that refuses
// its checkpoint (exit 2 naming it) is started once more afresh. `done` is written after the child's success, `failed` (the cause
// and the log's last lines) after its failure; a run killed with acto_campaign writes neither and
// resumes next time.
#include <fcntl.h>
#include <sys/stat.h>
#include <sys/types.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstddef>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <optional>
#include <string>
#include <thread>
#include <utility>
#include <vector>

#include "acto/core/error.hpp"
#include "acto_app/progress.hpp"
#include "child_process.hpp"
#include "plan.hpp"
#include "run_files.hpp"
#include "run_lock.hpp"
#include "run_start.hpp"
#include "text_files.hpp"

namespace acto::campaign {

struct RunnerOptions {
  std::filesystem::path dir;      ///< the planned campaign
  std::filesystem::path program;  ///< acto_paper_scene
  std::size_t jobs = 1;
  bool output_thread = false;  ///< the child's --output-thread: off keeps a trajectory on one core
};

class Runner {
 public:
  Runner(const Plan& plan, RunnerOptions options) : plan_(plan), o_(std::move(options)) {}

  /// Every run without `done` and not locked elsewhere, `jobs` at a time; 1 if any failed.
  int run_all() {
    for (std::size_t next = 0;;) {
      while (active_.size() < o_.jobs && next < plan_.runs.size()) try_start(next++);
      if (active_.empty()) break;
      wait_one();
    }
    progress_.finish();
    std::fprintf(stderr, "acto_campaign: %zu runs finished, %zu failed; %zu were done already, %zu running elsewhere\n", finished_,
                 failed_, already_done_, elsewhere_);
    return failed_ ? 1 : 0;
  }

  /// Exactly run `task`: 0 when it is done (now or before), 1 when it failed or runs elsewhere.
  int run_task(std::size_t task) {
    try_start(task);
    while (!active_.empty()) wait_one();
    progress_.finish();
    const std::string name = label(task);
    if (already_done_) std::fprintf(stderr, "acto_campaign: %s is done already\n", name.c_str());
    if (elsewhere_) std::fprintf(stderr, "acto_campaign: %s is being run by another process (its lock is held)\n", name.c_str());
    return failed_ || elsewhere_ ? 1 : 0;
  }

 private:
  struct Attempt {
    std::size_t task;
    RunLock lock;
    pid_t pid;
    std::chrono::steady_clock::time_point start;
    double earlier_seconds;  ///< this session's earlier attempts of the run
    std::uintmax_t log_offset;
    bool restart, retried;
  };

  RunFiles files(std::size_t task) const { return {std::filesystem::absolute(o_.dir / plan_.runs[task].dir)}; }
  std::string label(std::size_t task) const { return plan_.runs[task].dir + " (task " + std::to_string(task) + ")"; }

  // A `status` probing the lock holds it for an instant: a few tries tell it from a run.
  static std::optional<RunLock> lock_with_retries(const std::filesystem::path& path) {
    for (int attempt = 0;; ++attempt) {
      if (auto lock = RunLock::try_lock(path)) return lock;
      if (attempt == 2) return std::nullopt;
      std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
  }

  void try_start(std::size_t task) {
    const RunFiles f = files(task);
    if (f.is_done()) {
      ++already_done_;
      return;
    }
    auto lock = lock_with_retries(f.lock());
    if (!lock) {
      ++elsewhere_;
      return;
    }
    if (f.is_done()) {  // finished by another process between the two looks
      ++already_done_;
      return;
    }
    launch(task, std::move(*lock), 0.0, false);
  }

  void launch(std::size_t task, RunLock lock, double earlier_seconds, bool retried) {
    const RunFiles f = files(task);
    f.clear_failed();
    f.remove_temporaries();
    const RunStart start = choose_start(f, plan_.runs[task]);
    const auto argv = child_argv(o_.program, o_.output_thread, plan_, plan_.runs[task], f, start);
    const int log = ::open(f.log().c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
    if (log < 0) throw error("cannot open " + f.log().string() + ": " + std::strerror(errno));
    struct stat info {};
    const std::uintmax_t offset = ::fstat(log, &info) == 0 ? static_cast<std::uintmax_t>(info.st_size) : 0;
    std::string head = "== acto_campaign: " + start.note + "\n==";
    for (const auto& a : argv) head += " " + a;
    head += "\n";
    [[maybe_unused]] const auto written = ::write(log, head.data(), head.size());
    pid_t pid = -1;
    try {
      pid = spawn_child(argv, log, lock.fd());
    } catch (...) {
      ::close(log);
      throw;
    }
    ::close(log);
    active_.push_back({task, std::move(lock), pid, std::chrono::steady_clock::now(), earlier_seconds, offset, start.restart, retried});
  }

  void wait_one() {
    int status = 0;
    pid_t pid;
    do pid = ::waitpid(-1, &status, 0);
    while (pid < 0 && errno == EINTR);
    if (pid < 0) throw error(std::string("waiting for the runs: ") + std::strerror(errno));
    for (std::size_t i = 0; i < active_.size(); ++i)
      if (active_[i].pid == pid) {
        Attempt a = std::move(active_[i]);
        active_.erase(active_.begin() + static_cast<std::ptrdiff_t>(i));
        finish(std::move(a), child_exit(status));
        return;
      }
  }

  void finish(Attempt a, ChildExit exit) {
    const RunFiles f = files(a.task);
    const double seconds = a.earlier_seconds + std::chrono::duration<double>(std::chrono::steady_clock::now() - a.start).count();
    if (exit.success()) {
      f.mark_done(seconds);
      ++finished_;
      progress_.update("%s done in %.1f s: %zu finished, %zu running, %zu failed", label(a.task).c_str(), seconds, finished_,
                       active_.size(), failed_);
      return;
    }
    const auto log = read_text(f.log()).value_or("");
    const std::string tail = a.log_offset < log.size() ? log.substr(a.log_offset) : std::string();
    if (!exit.signalled && exit.code == 2 && a.restart && !a.retried && tail.find("checkpoint") != std::string::npos) {
      std::error_code ec;  // a checkpoint the child refuses: the run starts again from its beginning
      std::filesystem::remove(f.checkpoint(), ec);
      append_text(f.log(), "== acto_campaign: the program refused the checkpoint (exit status 2): removed\n");
      launch(a.task, std::move(a.lock), seconds, true);
      return;
    }
    const std::string cause = exit.describe() + "\n" + last_lines(tail, 10);
    f.mark_failed(cause);
    ++failed_;
    progress_.finish();
    std::fprintf(stderr, "acto_campaign: %s failed: %s: %s\n", label(a.task).c_str(), exit.describe().c_str(), last_lines(tail, 1).c_str());
  }

  const Plan& plan_;
  RunnerOptions o_;
  std::vector<Attempt> active_;
  app::Progress progress_;
  std::size_t finished_ = 0, failed_ = 0, already_done_ = 0, elsewhere_ = 0;
};

}  // namespace acto::campaign
