// ThreadTeam (core/thread_team.hpp), on members of its own: every chunk of every job runs once,
// own() on the owner, members asleep wake for the next job, exceptions reach the owner and leave
// the team working, stop() ends the members.
#include <catch2/catch.hpp>

#include <atomic>
#include <chrono>
#include <cstddef>
#include <stdexcept>
#include <thread>
#include <vector>

#include <acto/core/thread_team.hpp>

namespace unit_thread_team {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

namespace {
// A team of `threads` with its members on threads of their own, stopped and joined at the end.
class Members {
 public:
  explicit Members(ThreadTeam& team) : team_(team) {
    for (std::size_t m = 1; m < team.threads(); ++m) threads_.emplace_back([this, m] { team_.serve(m); });
  }
  Members(const Members&) = delete;
  Members& operator=(const Members&) = delete;
  ~Members() {
    team_.stop();
    for (auto& t : threads_) t.join();
  }

 private:
  ThreadTeam& team_;
  std::vector<std::thread> threads_;
};

template <class Body, class Own>
void run(ThreadTeam& team, std::size_t count, const Body& body, Own&& own) {
  team.run(count, [](const void* context, std::size_t index) { (*static_cast<const Body*>(context))(index); }, &body, own);
}
}  // namespace

TEST_CASE("a thread team runs every chunk of every job once, own() on the owner", "[core][threads]") {
  for (std::size_t threads : {1, 2, 3}) {
    CAPTURE(threads);
    ThreadTeam team(threads);
    const Members members(team);
    const auto owner = std::this_thread::get_id();
    // Jobs of many sizes, back to back, as a step's loops: fewer chunks than threads, equal, more.
    for (std::size_t count : {1, 2, 3, 5, 64, 1000, 0, 7}) {
      CAPTURE(count);
      std::vector<std::atomic<int>> hits(count);
      bool own_here = false;
      run(team, count, [&](std::size_t i) { hits[i].fetch_add(1); }, [&] { own_here = std::this_thread::get_id() == owner; });
      CHECK(own_here);
      std::size_t once = 0;
      for (const auto& h : hits) once += h.load() == 1;
      CHECK(once == count);
    }
  }
}

TEST_CASE("a thread team's members asleep wake for the next job and run their share", "[core][threads]") {
  // Three chunks that each wait for all three to have started: the job ends only if every
  // thread took its own share, the members after sleeping past their spin.
  ThreadTeam team(3);
  const Members members(team);
  for (int round = 0; round < 3; ++round) {
    std::this_thread::sleep_for(std::chrono::milliseconds(100));  // past the spin and the yields
    std::atomic<int> started{0};
    std::atomic<bool> all{true};
    run(team, 3,
        [&](std::size_t) {
          started.fetch_add(1);
          const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(20);
          while (started.load() < 3)
            if (std::chrono::steady_clock::now() > deadline) {
              all = false;
              return;
            }
        },
        [] {});
    CHECK(all.load());
  }
}

TEST_CASE("an exception in a team's chunk or own() reaches the owner, and the team goes on", "[core][threads]") {
  ThreadTeam team(2);
  const Members members(team);
  std::vector<int> hits(8, 0);
  auto body = [&](std::size_t i) {
    ++hits[i];
    if (i == 6) throw std::runtime_error("chunk 6 failed");  // in the member's share
  };
  CHECK_THROWS_WITH(run(team, 8, body, [] {}), "chunk 6 failed");
  CHECK(hits == std::vector<int>(8, 1));  // the others ran all the same
  CHECK_THROWS_WITH(run(team, 8, [&](std::size_t i) { ++hits[i]; }, [] { throw std::runtime_error("own failed"); }), "own failed");
  CHECK(hits == std::vector<int>(8, 2));
  run(team, 8, [&](std::size_t i) { ++hits[i]; }, [] {});
  CHECK(hits == std::vector<int>(8, 3));
}

}  // namespace unit_thread_team
