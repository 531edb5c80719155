#pragma once
// Loops over independent tasks on a runtime number of threads (oneTBB). Callers make the result
// independent of the thread count: each task writes its own slots, and whatever is summed across
// tasks is summed afterwards in task order (docs/graphs.md, "Cost and scaling").
// oneTBB rather than OpenMP: its threads are one pool for the whole process, so a record computed
// on the recorder's output thread beside the steps shares the cores instead of spin-waiting for
// them, and an exception in a task reaches the caller. Built without ACTO_WITH_TBB (the acto::acto
// target defines it and links TBB::tbb), every loop runs on the calling thread, with the same values.
#include <cstddef>

#ifdef ACTO_WITH_TBB
#include <map>
#include <memory>

#include <tbb/blocked_range.h>
#include <tbb/global_control.h>
#include <tbb/parallel_for.h>
#include <tbb/partitioner.h>
#include <tbb/task_arena.h>
#endif

namespace acto::detail {

#ifdef ACTO_WITH_TBB
/// This thread's arena of `threads` slots (kept: an arena costs its setup once, not per loop).
inline tbb::task_arena& arena_of(std::size_t threads) {
  thread_local std::map<std::size_t, std::unique_ptr<tbb::task_arena>> arenas;
  auto& arena = arenas[threads];
  if (!arena) arena = std::make_unique<tbb::task_arena>(int(threads));
  return *arena;
}
#endif

/// body(task, worker) for every task in [0, count), on at most `threads` threads; worker is in
/// [0, threads) and no two tasks run on one worker at once (per-worker scratch). Tasks are handed
/// out one by one (their costs differ). threads <= 1 runs them in order on the calling thread.
template <class Body>
void parallel_for([[maybe_unused]] std::size_t threads, std::size_t count, Body&& body) {
#ifdef ACTO_WITH_TBB
  if (threads > 1 && count > 1) {
    arena_of(threads).execute([&] {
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

/// The threads a loop asked for `threads` gets: at most oneTBB's allowed parallelism (the cores,
/// unless raised: allow_threads), 1 without it. Callers size per-worker scratch and batches by it.
inline std::size_t usable_threads([[maybe_unused]] std::size_t threads) {
#ifdef ACTO_WITH_TBB
  const auto allowed = std::size_t(tbb::global_control::active_value(tbb::global_control::max_allowed_parallelism));
  return threads < 1 ? 1 : threads < allowed ? threads : allowed;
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

/// Whether the loops above can use more than one thread in this build.
inline bool parallel_loops_available() {
#ifdef ACTO_WITH_TBB
  return true;
#else
  return false;
#endif
}

}  // namespace acto::detail
