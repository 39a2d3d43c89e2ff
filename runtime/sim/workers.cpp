// The thread pool of workers.h: home ranges of parts, taken from the back by idle threads, and
// waits that spin a few microseconds, then sleep.
#include "runtime/sim/workers.h"

#include <algorithm>
#include <chrono>

#include <sched.h>

namespace devo::sim {

namespace {

// A step of a thousand agents takes about 200 microseconds, and the stages that run on one
// thread (physics, the neighbourhood) up to half of it: a worker that has done its parts waits
// this long for the next run, awake, before it sleeps (waking it would cost about a part).
// Awake but, after the first microseconds, yielding its core at each look (spin_change), so
// that a thread or a process that needs the core gets it; and once the core was taken away,
// the next waits sleep at once, so that the worker stays a thread that mostly sleeps (the
// scheduler then runs it as soon as it wakes, rather than taking the core from it in the
// middle of a part). Measured (docs/performance.md): shorter waits, or yielding sooner, lose
// a few percent of two threads' gain on an idle machine.
constexpr auto spin_time = std::chrono::microseconds(500);
constexpr auto pause_time = std::chrono::microseconds(20); // then sched_yield (spin_change)
// A gap this long between two looks at the clock while spinning means the scheduler took the
// core away: another process wants it, and the next waits sleep at once.
constexpr auto preempted_gap = std::chrono::microseconds(50);
constexpr int quiet_waits = 1000; // how many waits sleep at once after that
// A caller that waits this much longer than a part takes for the workers' last parts, one of
// them began a part and lost its core (Workers::judge).
constexpr auto stalled_wait = std::chrono::microseconds(50);
constexpr auto long_part = std::chrono::milliseconds(1);
constexpr int judged_window = 16; // runs whose workers' share of parts is judged together
// How long the caller runs alone after a bad verdict: from this, doubling to that.
constexpr auto shortest_solo = std::chrono::milliseconds(2);
constexpr auto longest_solo = std::chrono::seconds(1);

void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// Spins until `value` is no longer `old`, for at most spin_time; returns whether it changed.
// After the first microseconds each look yields the core, to a thread that may be what is
// waited for (a worker woken on the caller's core) or to another process. `preempted` is set
// if the core was taken away for long meanwhile.
template <class T>
bool spin_change(const std::atomic<T>& value, T old, bool& preempted) {
    using Clock = std::chrono::steady_clock;
    const auto start = Clock::now();
    auto last = start;
    bool yielding = false;
    for (int i = 1;; ++i) {
        if (value.load(std::memory_order_acquire) != old) {
            return true;
        }
        if (yielding) {
            sched_yield();
        } else {
            relax();
        }
        if (yielding || i % 64 == 0) {
            const auto now = Clock::now();
            preempted = now - last > preempted_gap;
            if (preempted || now - start > spin_time) {
                return false;
            }
            yielding = now - start > pause_time;
            last = now;
        }
    }
}

// Waits until `value` is no longer `old`: spins first if `spin`, then sleeps.
template <class T>
void wait_change(const std::atomic<T>& value, T old, bool spin, bool& preempted) {
    if (spin && spin_change(value, old, preempted)) {
        return;
    }
    while (value.load(std::memory_order_acquire) == old) {
        value.wait(old, std::memory_order_acquire);
    }
}

// A range of parts packed in one word, so that a thread claims a part in one compare-exchange:
// the run's generation (a claim in a later run than the claimer's fails), then [front, back).
constexpr std::uint64_t pack(std::uint32_t generation, std::uint32_t front, std::uint32_t back) {
    return std::uint64_t{generation} << 32 | std::uint64_t{front} << 16 | back;
}
constexpr std::uint32_t generation_of(std::uint64_t range) {
    return static_cast<std::uint32_t>(range >> 32);
}
constexpr std::uint32_t front_of(std::uint64_t range) {
    return (range >> 16) & 0xFFFF;
}
constexpr std::uint32_t back_of(std::uint64_t range) {
    return range & 0xFFFF;
}

} // namespace

// On a cache line of its own: the threads claim from different ranges at once.
struct alignas(64) Workers::Range {
    std::atomic<std::uint64_t> packed{0};

    // The next part of run `generation` from the front (the home thread) or the back (a thread
    // whose own range is done), or -1 if none is left.
    int claim(std::uint32_t generation, bool front) {
        std::uint64_t range = packed.load(std::memory_order_acquire);
        for (;;) {
            const std::uint32_t first = front_of(range), end = back_of(range);
            if (generation_of(range) != generation || first >= end) {
                return -1;
            }
            const std::uint64_t taken =
                front ? pack(generation, first + 1, end) : pack(generation, first, end - 1);
            if (packed.compare_exchange_weak(range, taken, std::memory_order_acq_rel,
                                             std::memory_order_acquire)) {
                return static_cast<int>(front ? first : end - 1);
            }
        }
    }
};

Workers::Workers(int threads, int parts_per_thread)
    : parts_(threads <= 1 ? 1 : threads * parts_per_thread), parts_per_thread_(parts_per_thread),
      spin_(threads <= static_cast<int>(std::thread::hardware_concurrency())),
      ranges_(std::make_unique<Range[]>(static_cast<std::size_t>(std::max(threads, 1)))) {
    for (int t = 1; t < threads; ++t) {
        pool_.emplace_back([this, t] { work(t); });
    }
}

Workers::~Workers() {
    stop_.store(true, std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel);
    generation_.notify_all();
    for (std::thread& thread : pool_) {
        thread.join();
    }
}

void Workers::run_part(int p) const {
    const auto parts = static_cast<std::size_t>(parts_);
    const auto index = static_cast<std::size_t>(p);
    (*part_)(p, count_ * index / parts, count_ * (index + 1) / parts);
}

void Workers::run(std::size_t count, const Part& part) {
    part_ = &part;
    count_ = count;
    if (pool_.empty() || std::chrono::steady_clock::now() < solo_until_) {
        for (int p = 0; p < parts_; ++p) {
            run_part(p);
        }
        return;
    }
    const std::uint32_t generation = generation_.load(std::memory_order_relaxed) + 1;
    done_.store(0, std::memory_order_relaxed);
    for (int t = 0; t < threads(); ++t) {
        const auto first = static_cast<std::uint32_t>(t * parts_per_thread_);
        ranges_[static_cast<std::size_t>(t)].packed.store(
            pack(generation, first, first + static_cast<std::uint32_t>(parts_per_thread_)),
            std::memory_order_release);
    }
    generation_.store(generation, std::memory_order_release); // publishes part_ and count_
    generation_.notify_all();
    const auto start = std::chrono::steady_clock::now();
    const int own = take_parts(0, generation);
    const auto part_time = (std::chrono::steady_clock::now() - start) / std::max(own, 1);
    // A worker's part takes about as long as one of the caller's. Parts of milliseconds or
    // more (`devo test`'s seeds) lose little to a lost core, and differ more: not judged.
    const auto waited = wait_done();
    if (part_time < long_part) {
        judge(waited > stalled_wait + 2 * part_time, parts_ - own);
    }
}

// After a run that a worker slowed (the caller waited for a part the worker began and could not
// finish, off its core), or a window of runs in which the workers took few parts (their cores,
// or this process's share of the machine, are taken by others: waking them only costs the
// caller time), the runs of the next milliseconds are the caller's alone, twice as long each
// time it happens again (up to a second); after a window in which they took near their share,
// half as long. So a pool whose
// cores are wanted elsewhere costs about one thread's time, and probes now and then whether
// they are free again.
void Workers::judge(bool stalled, int worker_parts) {
    window_runs_ += 1;
    window_worker_parts_ += worker_parts;
    const bool window_done = window_runs_ == judged_window;
    // A fair share is (threads - 1) / threads of the parts: under a quarter of it is too few,
    // three quarters of it is good.
    const int fair_quarters = (threads() - 1) * parts_ * judged_window;
    const int quarters = 4 * threads() * window_worker_parts_;
    if (stalled || (window_done && quarters < fair_quarters)) {
        solo_until_ = std::chrono::steady_clock::now() + solo_time_;
        solo_time_ = std::min<std::chrono::nanoseconds>(solo_time_ * 2, longest_solo);
    } else if (window_done && quarters >= 3 * fair_quarters) {
        solo_time_ = std::max<std::chrono::nanoseconds>(solo_time_ / 2, shortest_solo);
    }
    if (stalled || window_done) {
        window_runs_ = window_worker_parts_ = 0;
    }
}

// Runs parts of run `generation` until none is left unclaimed: the thread's own range first,
// then the others' from their backs.
int Workers::take_parts(int thread, std::uint32_t generation) {
    const int threads = this->threads();
    int taken = 0;
    for (int k = 0; k < threads; ++k) {
        Range& range = ranges_[static_cast<std::size_t>((thread + k) % threads)];
        for (int p = range.claim(generation, k == 0); p >= 0; p = range.claim(generation, k == 0)) {
            run_part(p);
            ++taken;
            if (done_.fetch_add(1, std::memory_order_acq_rel) + 1 == parts_) {
                done_.notify_one();
            }
        }
    }
    return taken;
}

// Waits for the parts that workers began (on a core of their own, about one part's time), and
// says how long it waited.
std::chrono::nanoseconds Workers::wait_done() {
    if (done_.load(std::memory_order_acquire) == parts_) {
        return {};
    }
    const auto start = std::chrono::steady_clock::now();
    bool preempted = false;
    for (int done = done_.load(std::memory_order_acquire); done != parts_;
         done = done_.load(std::memory_order_acquire)) {
        wait_change(done_, done, spin_, preempted);
    }
    return std::chrono::steady_clock::now() - start;
}

void Workers::work(int thread) {
    std::uint32_t seen = 0;
    int quiet = 0; // waits left that sleep at once, the core being wanted elsewhere
    for (;;) {
        bool preempted = false;
        wait_change(generation_, seen, spin_ && quiet == 0, preempted);
        quiet = preempted ? quiet_waits : std::max(quiet - 1, 0);
        seen = generation_.load(std::memory_order_acquire);
        if (stop_.load(std::memory_order_acquire)) {
            return;
        }
        take_parts(thread, seen);
    }
}

} // namespace devo::sim
