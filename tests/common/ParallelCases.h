#pragma once
// Runs a test's independent cases on every hardware thread. The oracle tests check thousands of
// random problems one by one; on the README's serial `ctest` they are most of the suite's time, and
// each problem is independent of the others (its own grid, sensor, knowledge and markers).
#include <gtest/gtest.h>

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <cstdlib>
#include <string>
#include <thread>
#include <vector>

namespace sensorplan::testing {

/// Worker threads for forEachCase: SENSORPLAN_TEST_THREADS if set to a positive number (1 runs
/// the cases in order on the calling thread, for a debugger), else the hardware's thread count.
inline unsigned caseThreads() {
    if (const char* env = std::getenv("SENSORPLAN_TEST_THREADS")) {
        const long n = std::strtol(env, nullptr, 10);
        if (n > 0) return static_cast<unsigned>(std::min<long>(n, 64));
    }
    return std::max(1u, std::thread::hardware_concurrency());
}

/// Calls @p fn(i) once for every i in [0, count), spread over caseThreads() threads, each taking
/// the next unclaimed index. @p fn must touch nothing shared but const inputs and atomics.
/// googletest's assertions are thread-safe where pthreads are (Linux): a failure in any thread is
/// recorded against the running test; a fatal one (ASSERT_*) returns from that call of @p fn and
/// stops every thread from claiming further cases.
template <class Fn>
void forEachCase(std::size_t count, Fn&& fn) {
    const unsigned threads =
        static_cast<unsigned>(std::min<std::size_t>(caseThreads(), std::max<std::size_t>(count, 1)));
    std::atomic<std::size_t> next{0};
    std::atomic<bool> fatal{false};
    auto work = [&] {
        for (;;) {
            if (fatal.load()) return;
            const std::size_t i = next.fetch_add(1);
            if (i >= count) return;
            fn(i);
            if (::testing::Test::HasFatalFailure()) fatal.store(true);
        }
    };
    std::vector<std::thread> pool;
    for (unsigned t = 1; t < threads; ++t) pool.emplace_back(work);
    work();
    for (std::thread& t : pool) t.join();
}

}  // namespace sensorplan::testing
