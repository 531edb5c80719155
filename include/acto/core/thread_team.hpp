#pragma once
// ThreadTeam: the threads of one with_threads scope (core/parallel.hpp), held for its length and
// handed its short loops, as OpenMP's runtimes hold theirs between parallel regions. A step runs
// ~10 loops per Krylov iteration of a few microseconds each: a member that waits for the next by
// spinning starts it at once, where a pool's worker that fell asleep between them must be woken,
// and a work-stealing scheduler adds its own bookkeeping to every loop (a quarter of a two-thread
// step's samples). Each thread takes the same share of every loop of the same size, so its part
// of the vectors stays in its cache; what is left of a late thread's share the others take.
//
// One thread, the owner, posts jobs and takes part in them; the members call serve() until
// stop(). A job is `count` chunks, each run once by whichever thread claims it: the values do not
// depend on which (each chunk writes only its own entries). Waiting threads spin, then yield the
// core (more threads than cores: the one they wait for may need it), then sleep on the job
// counter (C++20 atomic wait), so a long serial part of a step does not keep a core busy.
#include <atomic>
#include <cstddef>
#include <cstdint>
#include <exception>
#include <memory>
#include <thread>

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace acto {

class ThreadTeam {
 public:
  /// A chunk of a job: chunk(context, index).
  using Chunk = void (*)(const void* context, std::size_t index);

  /// A team of `threads` threads: the owner (0) and members 1 to threads − 1.
  explicit ThreadTeam(std::size_t threads) : threads_(threads < 1 ? 1 : threads), shares_(std::make_unique<Share[]>(threads_)) {}
  ThreadTeam(const ThreadTeam&) = delete;
  ThreadTeam& operator=(const ThreadTeam&) = delete;

  std::size_t threads() const { return threads_; }

  /// Member `member`'s loop (0 < member < threads): runs the chunks it claims until stop().
  void serve(std::size_t member) {
    std::uint32_t seen = 0;
    for (;;) {
      seen = wait_for_post(seen);
      if (stopping_.load(std::memory_order_acquire)) return;
      // Inside, the owner does not rewrite the job (Dekker's pattern with posting_, every access
      // sequentially consistent): either the owner sees this member inside, or it sees posting_.
      inside_.fetch_add(1, std::memory_order_seq_cst);
      if (!posting_.load(std::memory_order_seq_cst)) work(member % threads_);
      inside_.fetch_sub(1, std::memory_order_seq_cst);
    }
  }
  /// Runs chunks 0 to count − 1 over the team and own() on the owner (this thread) first, while
  /// the members start; returns once all have run. An exception of own() or of a chunk reaches
  /// the caller then (the first one, if several).
  template <class Own>
  void run(std::size_t count, Chunk chunk, const void* context, Own&& own) {
    post(count, chunk, context);
    std::exception_ptr failure;
    try {
      own();
    } catch (...) {
      failure = std::current_exception();
    }
    work(0);
    for (int polls = 0; done_.load(std::memory_order_acquire) != count; ++polls) pause(polls);
    if (!failure) failure = failure_;
    failure_ = nullptr;
    failed_.store(false, std::memory_order_relaxed);
    if (failure) std::rethrow_exception(failure);
  }
  /// Ends serve() on every member; the owner calls it once its last run has returned.
  void stop() {
    stopping_.store(true, std::memory_order_seq_cst);
    announce();
  }

 private:
  static constexpr int spins = 1 << 8;   // polls that only pause
  static constexpr int yields = 1 << 12;  // then polls that yield the core, before a member sleeps

  static void pause(int polls) {
    if (polls < spins) {
#if defined(__x86_64__) || defined(__i386__)
      _mm_pause();
#endif
    } else {
      std::this_thread::yield();
    }
  }
  // Waits until the job counter differs from `seen` or the team stops; returns the counter.
  std::uint32_t wait_for_post(std::uint32_t seen) {
    for (int polls = 0;; ++polls) {
      const std::uint32_t now = epoch_.load(std::memory_order_acquire);
      if (now != seen || stopping_.load(std::memory_order_acquire)) return now;
      if (polls < spins + yields) {
        pause(polls);
        continue;
      }
      // The owner notifies when it sees a sleeper after posting (Dekker's pattern again).
      sleepers_.fetch_add(1, std::memory_order_seq_cst);
      if (epoch_.load(std::memory_order_seq_cst) == seen && !stopping_.load(std::memory_order_seq_cst))
        epoch_.wait(seen, std::memory_order_seq_cst);
      sleepers_.fetch_sub(1, std::memory_order_seq_cst);
      polls = 0;
    }
  }
  void post(std::size_t count, Chunk chunk, const void* context) {
    posting_.store(true, std::memory_order_seq_cst);
    for (int polls = 0; inside_.load(std::memory_order_seq_cst) != 0; ++polls) pause(polls);
    chunk_ = chunk;
    context_ = context;
    for (std::size_t t = 0; t < threads_; ++t) {
      shares_[t].next.store(t * count / threads_, std::memory_order_relaxed);
      shares_[t].end = (t + 1) * count / threads_;
    }
    done_.store(0, std::memory_order_relaxed);
    posting_.store(false, std::memory_order_seq_cst);
    announce();
  }
  void announce() {
    epoch_.fetch_add(1, std::memory_order_seq_cst);
    if (sleepers_.load(std::memory_order_seq_cst) != 0) epoch_.notify_all();
  }
  // Runs the chunks this thread claims: its own share first, then what is left of the others'.
  void work(std::size_t self) {
    for (std::size_t k = 0; k < threads_; ++k) {
      Share& share = shares_[(self + k) % threads_];
      for (;;) {
        const std::size_t index = share.next.fetch_add(1, std::memory_order_acq_rel);
        if (index >= share.end) break;
        try {
          chunk_(context_, index);
        } catch (...) {
          if (!failed_.exchange(true, std::memory_order_acq_rel)) failure_ = std::current_exception();
        }
        done_.fetch_add(1, std::memory_order_acq_rel);
      }
    }
  }

  struct alignas(64) Share {  // a thread's share of the job: its next chunk, and one past its last
    std::atomic<std::size_t> next{0};
    std::size_t end = 0;
  };
  std::size_t threads_;
  std::unique_ptr<Share[]> shares_;
  // The job, written by the owner only while no member is inside.
  Chunk chunk_ = nullptr;
  const void* context_ = nullptr;
  std::exception_ptr failure_;  // the first chunk's exception, read by the owner after done_
  std::atomic<bool> failed_{false};
  alignas(64) std::atomic<std::size_t> done_{0};     // chunks run
  alignas(64) std::atomic<std::uint32_t> epoch_{0};  // jobs posted (and the stop)
  std::atomic<bool> posting_{false}, stopping_{false};
  alignas(64) std::atomic<int> inside_{0};  // members reading the job
  std::atomic<int> sleepers_{0};
};

}  // namespace acto
