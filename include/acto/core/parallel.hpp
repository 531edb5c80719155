#pragma once
// Loops on a runtime number of threads (oneTBB), whose results never depend on that number
// (docs/threads.md): each task writes only its own entries, and what is summed across tasks is
// summed afterwards in task order, over tasks whose bounds are fixed by the data, not the threads.
//
// A step runs inside with_threads(n, ...): its loops run on a team of n threads held for the
// scope (core/thread_team.hpp), the members oneTBB tasks of an arena of n slots; a loop called
// anywhere else runs on the calling thread. oneTBB rather than OpenMP: one pool for the process,
// so an analysis on the output thread shares the cores with the steps instead of competing with
// a second pool, and an exception in a task reaches the caller. Built without ACTO_WITH_TBB (the
// acto::acto target defines it and links TBB::tbb), every loop runs on the calling thread, with
// the same values.
#include <algorithm>
#include <cstddef>
#include <memory>

#include "acto/core/thread_team.hpp"

#ifdef ACTO_WITH_TBB
#include <map>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#include <tbb/task_group.h>
#endif

namespace acto {

namespace detail {
// The threads of the with_threads scope this thread runs in (1 outside any, and on the workers).
inline thread_local std::size_t scope_threads = 1;
// The team of that scope, on its owner (null on the members, outside a scope and inside a job).
inline thread_local ThreadTeam* scope_team = nullptr;

// While alive, the loops this thread calls run on it alone: inside a job of the team.
class SerialHere {
 public:
  SerialHere() : threads_(scope_threads), team_(scope_team) {
    scope_threads = 1;
    scope_team = nullptr;
  }
  SerialHere(const SerialHere&) = delete;
  SerialHere& operator=(const SerialHere&) = delete;
  ~SerialHere() {
    scope_threads = threads_;
    scope_team = team_;
  }

 private:
  std::size_t threads_;
  ThreadTeam* team_;
};

// body(index) for index in [0, count) on the team, own() first on this thread.
template <class Body, class Own>
void team_run(ThreadTeam& team, std::size_t count, const Body& body, Own&& own) {
  const ThreadTeam::Chunk chunk = [](const void* context, std::size_t index) { (*static_cast<const Body*>(context))(index); };
  const SerialHere serial;
  team.run(count, chunk, &body, own);
}

#ifdef ACTO_WITH_TBB
// This thread's arena of `threads` slots (kept: an arena costs its setup once, not per loop).
inline tbb::task_arena& arena_of(std::size_t threads) {
  thread_local std::map<std::size_t, std::unique_ptr<tbb::task_arena>> arenas;
  auto& arena = arenas[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(int(threads));
  return *arena;
}
#endif
}  // namespace detail

/// Whether loops can use more than one thread in this build.
inline bool parallel_loops_available() {
#ifdef ACTO_WITH_TBB
  return true;
#else
  return false;
#endif
}

/// The threads a loop asked for `threads` gets: at most oneTBB's allowed parallelism (the cores,
/// unless raised: AllowThreads), 1 without oneTBB. Callers size per-worker scratch by it.
inline std::size_t usable_threads([[maybe_unused]] std::size_t threads) {
#ifdef ACTO_WITH_TBB
  const auto allowed = std::size_t(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  return threads < 1 ? 1 : std::min(threads, allowed);
#else
  return 1;
#endif
}

/// While alive, lets loops use `threads` threads even beyond the cores (tests of thread counts
/// on a small machine); nothing without oneTBB.
struct AllowThreads {
#ifdef ACTO_WITH_TBB
  explicit AllowThreads(std::size_t threads) : control(tbb::global_control::max_allowed_parallelism, threads) {}
  tbb::global_control control;
#else
  explicit AllowThreads(std::size_t) {}
#endif
};

/// Runs f() with the loops below on `threads` threads (the calling one among them).
template <class F>
void with_threads(std::size_t threads, F&& f) {
  threads = usable_threads(threads);
  if (threads <= 1 || detail::scope_threads > 1) {
    f();
    return;
  }
#ifdef ACTO_WITH_TBB
  struct Restore {
    ~Restore() { detail::scope_threads = 1; }
  } restore;
  detail::arena_of(threads).execute([&] {
    ThreadTeam team(threads);
    tbb::task_group members;
    for (std::size_t t = 1; t < threads; ++t) members.run([&team, t] { team.serve(t); });
    // Whatever f() does, the members end before the team goes (a member not yet started runs
    // here at the wait, sees the stop and returns).
    struct Stop {
      ThreadTeam& team;
      tbb::task_group& members;
      ~Stop() {
        detail::scope_team = nullptr;
        team.stop();
        members.wait();
      }
    } stop{team, members};
    detail::scope_threads = threads;
    detail::scope_team = &team;
    f();
  });
#endif
}

/// The threads the loops below use here: those of the enclosing with_threads, else 1.
inline std::size_t current_threads() { return detail::scope_threads; }

/// body(task, worker) for every task in [0, count), on at most `threads` threads; worker is in
/// [0, threads) and no two tasks run on one worker at once (per-worker scratch). Tasks are handed
/// out one by one (their costs differ). threads <= 1 runs them in order on the calling thread.
template <class Body>
void parallel_for([[maybe_unused]] std::size_t threads, std::size_t count, Body&& body) {
#ifdef ACTO_WITH_TBB
  if (threads > 1 && count > 1) {
    detail::arena_of(threads).execute([&] {
      tbb::parallel_for(
          tbb::blocked_range<std::size_t>(0, count, 1),
          [&](const tbb::blocked_range<std::size_t>& tasks) {
            const auto worker = std::size_t(tbb::this_task_arena::current_thread_index());
            for (std::size_t task = tasks.begin(); task != tasks.end(); ++task) body(task, worker);
          },
          tbb::simple_partitioner());
    });
    return;
  }
#endif
  for (std::size_t task = 0; task < count; ++task) body(task, std::size_t(0));
}

/// body(begin, end) over consecutive ranges that cover [0, n): chunks of `grain` (the last
/// shorter) spread over the threads of the enclosing with_threads, each thread the same share of
/// the chunks at every call (ThreadTeam), or [0, n) at once on the calling thread outside one
/// (and inside another loop's body). What body computes must not depend on the split (each index its
/// own entries); a sum whose bits must not depend on it goes through ordered_sum.
template <class Body>
void parallel_chunks(std::size_t n, [[maybe_unused]] std::size_t grain, Body&& body) {
#ifdef ACTO_WITH_TBB
  grain = std::max<std::size_t>(grain, 1);
  const std::size_t chunks = (n + grain - 1) / grain;
  if (detail::scope_team && chunks > 1) {
    const auto chunk = [&](std::size_t c) { body(c * grain, std::min(n, (c + 1) * grain)); };
    detail::team_run(*detail::scope_team, chunks, chunk, [] {});
    return;
  }
#endif
  if (n) body(std::size_t(0), n);
}

/// first() and second() at once on the threads of the enclosing with_threads (second() handed to
/// another thread if one is free, first() on the calling one), else one after the other. They
/// must not write what the other reads or writes: then the values are those of the serial order.
/// A loop inside either runs serially on its thread. An exception of either reaches the caller,
/// once both have ended.
template <class First, class Second>
void parallel_invoke(First&& first, Second&& second) {
#ifdef ACTO_WITH_TBB
  if (detail::scope_team) {
    const auto chunk = [&](std::size_t) { second(); };
    detail::team_run(*detail::scope_team, 1, chunk, first);
    return;
  }
#endif
  first();
  second();
}

/// The fixed chunk of a sum over a vector's entries: its bits depend on it, never on the threads.
/// A vector of at most this many entries is summed exactly as in one pass.
inline constexpr std::size_t reduction_chunk = 4096;

/// Σ partial(begin, end) over [0, n) in chunks of reduction_chunk, the partials added in chunk
/// order: the same value for any thread count.
template <class Partial>
double ordered_sum(std::size_t n, Partial&& partial) {
  const std::size_t chunks = (n + reduction_chunk - 1) / reduction_chunk;
  if (chunks <= 1) return n ? partial(std::size_t(0), n) : 0.0;
  constexpr std::size_t on_stack = 64;
  double local[on_stack];
  std::unique_ptr<double[]> heap;
  double* sums = local;
  if (chunks > on_stack) {
    heap = std::make_unique<double[]>(chunks);
    sums = heap.get();
  }
  parallel_chunks(chunks, 1, [&](std::size_t begin, std::size_t end) {
    for (std::size_t c = begin; c < end; ++c)
      sums[c] = partial(c * reduction_chunk, std::min(n, (c + 1) * reduction_chunk));
  });
  double total = sums[0];
  for (std::size_t c = 1; c < chunks; ++c) total += sums[c];
  return total;
}

}  // namespace acto
