#include "runtime/sim/workers.h"

namespace devo::sim {

namespace {

// A step of a thousand agents takes a fraction of a millisecond, and the stages that run on one
// thread (physics, the neighbourhood) a good part of it: while there is a core for each thread,
// they wait for the next stage spinning (about half a millisecond) before they sleep, since
// waking a sleeping thread costs about as much as a stage's part. With more threads than cores
// a spinning thread would take the core of one with work: they sleep at once.
constexpr int most_spins = 25000;

void relax() {
#if defined(__x86_64__) || defined(__i386__)
    __builtin_ia32_pause();
#endif
}

// Waits until `value` is no longer `old`.
template <class T>
void wait_change(const std::atomic<T>& value, T old, int spins) {
    for (int i = 0; i < spins; ++i) {
        if (value.load(std::memory_order_acquire) != old) {
            return;
        }
        relax();
    }
    while (value.load(std::memory_order_acquire) == old) {
        value.wait(old, std::memory_order_acquire);
    }
}

} // namespace

Workers::Workers(int threads)
    : spins_(threads <= static_cast<int>(std::thread::hardware_concurrency()) ? most_spins : 0) {
    for (int p = 1; p < threads; ++p) {
        pool_.emplace_back([this, p] { work(p); });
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
    const auto parts = static_cast<std::size_t>(threads());
    const auto index = static_cast<std::size_t>(p);
    (*part_)(p, count_ * index / parts, count_ * (index + 1) / parts);
}

void Workers::run(std::size_t count,
                  const std::function<void(int, std::size_t, std::size_t)>& part) {
    part_ = &part;
    count_ = count;
    if (pool_.empty()) {
        run_part(0);
        return;
    }
    pending_.store(static_cast<int>(pool_.size()), std::memory_order_release);
    generation_.fetch_add(1, std::memory_order_acq_rel); // publishes part_ and count_
    generation_.notify_all();
    run_part(0);
    for (int left = pending_.load(std::memory_order_acquire); left != 0;
         left = pending_.load(std::memory_order_acquire)) {
        wait_change(pending_, left, spins_);
    }
}

void Workers::work(int p) {
    std::uint32_t seen = 0;
    for (;;) {
        wait_change(generation_, seen, spins_);
        seen = generation_.load(std::memory_order_acquire);
        if (stop_.load(std::memory_order_acquire)) {
            return;
        }
        run_part(p);
        if (pending_.fetch_sub(1, std::memory_order_acq_rel) == 1) {
            pending_.notify_one();
        }
    }
}

} // namespace devo::sim
