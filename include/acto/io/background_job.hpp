#pragma once
// BackgroundJob: a simulation's output (frames, analysis, files) on a second thread, one job at
// a time, so that it overlaps the next steps instead of pausing them. Jobs run in the order they
// are given: run() first waits for the job before it, and rethrows what that job threw. A job
// reads only what it was given (a copy of the state it reports), never the live scene.
#include <future>
#include <utility>

namespace acto::io {

class BackgroundJob {
 public:
  /// `background` false runs each job at once on the caller's thread (same output, same order).
  explicit BackgroundJob(bool background = true) : background_(background) {}
  BackgroundJob(const BackgroundJob&) = delete;
  BackgroundJob& operator=(const BackgroundJob&) = delete;
  /// Waits for the job in flight; what it threw is lost here: call wait() to see it.
  ~BackgroundJob() {
    if (pending_.valid()) pending_.wait();
  }

  /// Runs job() after the previous one has finished, in the background unless constructed so.
  template <class Job>
  void run(Job&& job) {
    wait();
    if (background_) pending_ = std::async(std::launch::async, std::forward<Job>(job));
    else std::forward<Job>(job)();
  }
  /// Waits for the job in flight, if any, and rethrows its exception.
  void wait() {
    if (pending_.valid()) pending_.get();
  }
  bool background() const { return background_; }

 private:
  bool background_;
  std::future<void> pending_;
};

}  // namespace acto::io
