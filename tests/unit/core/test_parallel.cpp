// core/parallel.hpp: the loops cover their ranges once, their sums' bits do not depend on the
// threads, parallel_invoke runs both halves, and an exception in a task reaches the caller.
#include <catch2/catch.hpp>

#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstddef>
#include <stdexcept>
#include <vector>

#include <acto/core/parallel.hpp>

namespace unit_parallel {  // each file its own namespace: a folder's files compile as one unit

using namespace acto;

TEST_CASE("parallel_chunks covers indices 0 to n - 1 once, in chunks of the grain, on any threads", "[core][threads]") {
  const AllowThreads allow(3);  // three threads even on a machine of two cores
  for (std::size_t threads : {1, 2, 3})
    for (std::size_t n : {0, 1, 63, 64, 65, 1000}) {
      CAPTURE(threads, n);
      std::vector<int> hits(n, 0);
      std::atomic<std::size_t> calls{0};
      with_threads(threads, [&] {
        parallel_chunks(n, 64, [&](std::size_t begin, std::size_t end) {
          ++calls;
          // Chunks start on the grain and are full but for the last (one chunk outside threads).
          if (threads > 1 && parallel_loops_available()) CHECK((begin % 64 == 0 && (end - begin == 64 || end == n)));
          for (std::size_t i = begin; i < end; ++i) ++hits[i];
        });
      });
      CHECK(std::count(hits.begin(), hits.end(), 1) == static_cast<std::ptrdiff_t>(n));
      if (threads == 1 || !parallel_loops_available()) CHECK(calls == (n ? 1u : 0u));
      else CHECK(calls == (n + 63) / 64);
    }
}

TEST_CASE("ordered_sum: the same bits for 1, 2 and 3 threads, chunk partials in order", "[core][threads]") {
  const std::size_t n = 5 * reduction_chunk + 17;
  std::vector<double> x(n);
  for (std::size_t i = 0; i < n; ++i) x[i] = std::sin(0.37 * static_cast<double>(i)) * std::pow(10.0, double(i % 13) - 6);
  auto partial = [&](std::size_t begin, std::size_t end) {
    double s = 0;
    for (std::size_t i = begin; i < end; ++i) s += x[i];
    return s;
  };
  // The reference: each chunk summed alone, the six partials added left to right.
  double expected = 0;
  for (std::size_t b = 0; b < n; b += reduction_chunk) expected += partial(b, std::min(n, b + reduction_chunk));
  const AllowThreads allow(3);
  for (std::size_t threads : {1, 2, 3}) {
    CAPTURE(threads);
    double got = 0;
    with_threads(threads, [&] { got = ordered_sum(n, partial); });
    CHECK(got == expected);  // bit for bit
  }
  CHECK(ordered_sum(reduction_chunk, partial) == partial(0, reduction_chunk));  // one chunk: one pass
}

TEST_CASE("parallel_invoke runs both halves, with the serial order's values", "[core][threads]") {
  auto fill = [](std::vector<double>& v, double p) {
    for (std::size_t i = 0; i < v.size(); ++i) v[i] = std::pow(double(i), p);
  };
  std::vector<double> a_serial(10000), b_serial(10000);
  fill(a_serial, 0.5);
  fill(b_serial, 1.0 / 3);
  const AllowThreads allow(2);
  for (std::size_t threads : {1, 2}) {
    CAPTURE(threads);
    std::vector<double> a(10000), b(10000);
    with_threads(threads, [&] {
      parallel_invoke([&] { fill(a, 0.5); },
                      [&] {
                        // A loop inside the second half: serial on a worker, chunked on the caller.
                        parallel_chunks(b.size(), 100, [&](std::size_t begin, std::size_t end) {
                          for (std::size_t i = begin; i < end; ++i) b[i] = std::pow(double(i), 1.0 / 3);
                        });
                      });
    });
    CHECK(a == a_serial);
    CHECK(b == b_serial);
  }
}

TEST_CASE("an exception in either half of parallel_invoke reaches the caller", "[core][threads]") {
  const AllowThreads allow(2);
  for (std::size_t threads : {1, 2}) {
    CAPTURE(threads);
    bool other_ran = false;
    auto fail = [] { throw std::runtime_error("half failed"); };
    auto other = [&] { other_ran = true; };
    CHECK_THROWS_WITH(with_threads(threads, [&] { parallel_invoke(fail, other); }), "half failed");
    CHECK_THROWS_WITH(with_threads(threads, [&] { parallel_invoke(other, fail); }), "half failed");
    CHECK(other_ran);
  }
}

TEST_CASE("a loop inside a loop's body runs on its thread alone, in one chunk", "[core][threads]") {
  const AllowThreads allow(3);
  for (std::size_t threads : {1, 2, 3}) {
    CAPTURE(threads);
    std::vector<int> inner_calls(10, 0), inner_threads(10, 0);
    with_threads(threads, [&] {
      CHECK(current_threads() == (parallel_loops_available() ? threads : 1));
      parallel_chunks(10, 1, [&](std::size_t begin, std::size_t end) {
        for (std::size_t i = begin; i < end; ++i) {
          inner_threads[i] = int(current_threads());
          parallel_chunks(1000, 10, [&](std::size_t, std::size_t) { ++inner_calls[i]; });
        }
      });
    });
    CHECK(inner_calls == std::vector<int>(10, 1));
    CHECK(inner_threads == std::vector<int>(10, 1));
  }
}

}  // namespace unit_parallel
