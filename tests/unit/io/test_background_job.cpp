// BackgroundJob: jobs in the order given, one at a time, off the caller's thread unless told
// otherwise, and a job's exception rethrown to the caller.
#include <catch2/catch.hpp>

#include <chrono>
#include <stdexcept>
#include <thread>
#include <vector>

#include "acto/io/background_job.hpp"

namespace unit_background_job {  // each file its own namespace: a folder's files compile as one unit

TEST_CASE("BackgroundJob runs its jobs in order, one at a time, on another thread", "[io]") {
  for (bool background : {true, false}) {
    acto::io::BackgroundJob jobs(background);
    std::vector<int> done;
    int running = 0, most_running = 0;
    bool elsewhere = false;
    const auto caller = std::this_thread::get_id();
    for (int i = 0; i < 20; ++i)
      jobs.run([&, i] {
        most_running = std::max(most_running, ++running);
        std::this_thread::sleep_for(std::chrono::microseconds(200 * (i % 3)));  // later jobs not held back by earlier ones' length
        elsewhere = elsewhere || std::this_thread::get_id() != caller;
        done.push_back(i);
        --running;
      });
    jobs.wait();
    REQUIRE(done.size() == 20);
    for (int i = 0; i < 20; ++i) CHECK(done[std::size_t(i)] == i);
    CHECK(most_running == 1);
    CHECK(elsewhere == background);
  }
}

TEST_CASE("BackgroundJob rethrows a job's exception at the next run or wait", "[io]") {
  acto::io::BackgroundJob jobs;
  jobs.run([] { throw std::runtime_error("disk full"); });
  CHECK_THROWS_WITH(jobs.wait(), "disk full");
  jobs.wait();  // reported once
  jobs.run([] { throw std::runtime_error("again"); });
  bool ran = false;
  CHECK_THROWS_WITH(jobs.run([&] { ran = true; }), "again");
  jobs.wait();
  CHECK_FALSE(ran);  // the job after a failed one is not started
}

}  // namespace unit_background_job
