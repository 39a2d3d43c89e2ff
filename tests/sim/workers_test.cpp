// The thread pool (runtime/sim/workers.h): every part once, with its range, whichever thread
// takes it; and a caller that runs alone after a worker stalled.
#include "runtime/sim/workers.h"

#include <gtest/gtest.h>

#include <chrono>
#include <mutex>
#include <thread>
#include <vector>

namespace {

using devo::sim::Workers;

// Runs `runs` runs of `count` on `threads` threads; each part must come once, as the p-th of
// parts() contiguous runs of 0 .. count - 1.
void expect_every_part_once(int threads, std::size_t count, int runs) {
    Workers workers(threads);
    const auto parts = static_cast<std::size_t>(workers.parts());
    for (int r = 0; r < runs; ++r) {
        std::vector<int> calls(parts, 0);
        std::vector<std::pair<std::size_t, std::size_t>> ranges(parts);
        workers.run(count, [&](int p, std::size_t begin, std::size_t end) {
            const auto index = static_cast<std::size_t>(p);
            ++calls[index]; // a part runs once, so no two threads write one entry
            ranges[index] = {begin, end};
        });
        std::size_t next = 0;
        for (std::size_t p = 0; p < parts; ++p) {
            ASSERT_EQ(calls[p], 1) << "part " << p << " of run " << r;
            EXPECT_EQ(ranges[p].first, next);
            EXPECT_EQ(ranges[p].first, count * p / parts);
            next = ranges[p].second;
        }
        EXPECT_EQ(next, count);
    }
}

TEST(Workers, EveryPartOnceWithItsRange) {
    for (int threads : {1, 2, 3, 5}) {
        for (std::size_t count :
             {std::size_t{0}, std::size_t{1}, std::size_t{7}, std::size_t{1000}}) {
            SCOPED_TRACE(testing::Message() << threads << " threads, " << count << " items");
            expect_every_part_once(threads, count, 300);
        }
    }
}

TEST(Workers, OnePartOnOneThread) {
    EXPECT_EQ(Workers(1).parts(), 1);
    EXPECT_EQ(Workers(2).parts(), 2);
    EXPECT_EQ(Workers(2, 8).parts(), 16);
}

// Whether any part of a run of `workers` ran off the calling thread; a part run off it sleeps
// `nap` (a worker that lost its core).
bool ran_off_caller(Workers& workers, std::chrono::microseconds nap) {
    const auto caller = std::this_thread::get_id();
    std::mutex mutex;
    bool off = false;
    workers.run(1000, [&](int, std::size_t, std::size_t) {
        if (std::this_thread::get_id() != caller) {
            std::this_thread::sleep_for(nap);
            std::lock_guard lock(mutex);
            off = true;
            return;
        }
        const auto until = std::chrono::steady_clock::now() + std::chrono::microseconds(20);
        while (std::chrono::steady_clock::now() < until) {
        }
    });
    return off;
}

// Whether the `runs` runs after a stall of 30 ms (a worker took a part and lost its core) ran
// on the caller alone; false also if no worker ever took a part.
bool alone_after_a_stall(Workers& workers, int runs) {
    bool stalled = false; // a worker may be slow to wake: until one takes a part
    for (int r = 0; r < 2000 && !stalled; ++r) {
        stalled = ran_off_caller(workers, std::chrono::milliseconds(30));
    }
    bool alone = stalled;
    for (int r = 0; r < runs && alone; ++r) {
        alone = !ran_off_caller(workers, std::chrono::microseconds(0));
    }
    return alone;
}

TEST(Workers, CallerRunsAloneAfterAStall) {
    Workers workers(2, 8);
    // Not judged when the caller's own parts took a millisecond each (it lost its core too, on
    // a loaded machine): a few tries.
    bool alone = false;
    for (int attempt = 0; attempt < 5 && !alone; ++attempt) {
        alone = alone_after_a_stall(workers, 4); // 4 runs: about 1.3 ms, under the 2 ms alone
    }
    EXPECT_TRUE(alone);
}

} // namespace
