// A pool of threads for work cut into independent parts (the world's sense and genome stages,
// `devo test`'s seeds), that never waits for a thread another process keeps off its core.
//
// A run cuts 0 .. count - 1 into parts() contiguous parts, the same parts whichever thread runs
// them, so that a caller keeping each part's output apart and joining them in part order gets
// the same result on any number of threads. Each thread has a home range of parts, taken from
// its front; a thread whose range is done takes parts from the back of the others' (with one
// part per thread, the part of a worker that has not woken yet). The calling
// thread is one of them: it does not wait for a worker to wake, it takes the parts no worker
// has begun, and waits only for parts that one has. When the workers do not help (their cores
// are busy with other processes), the caller runs alone for a while (Workers::judge).
#pragma once

#include <atomic>
#include <chrono>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <thread>
#include <vector>

namespace devo::sim {

class Workers {
  public:
    using Part = std::function<void(int, std::size_t, std::size_t)>;

    // `threads` >= 1 in all, counting the caller's: threads - 1 are started here.
    // `parts_per_thread` >= 1: how finely a run is cut. Finer balances better, but moves agents
    // between cores from run to run: the world's stages, whose parts take about as long, keep
    // one part per thread (measured: 8 lose 3-4% of two threads' gain at a thousand agents).
    explicit Workers(int threads, int parts_per_thread = default_parts_per_thread);
    ~Workers();
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;

    static constexpr int default_parts_per_thread = 1;

    int threads() const { return static_cast<int>(pool_.size()) + 1; }
    // How many parts every run is cut into: 1 on one thread.
    int parts() const { return parts_; }

    // Calls part(p, begin, end) once for each p = 0 .. parts() - 1, [begin, end) the p-th of
    // parts() contiguous runs of 0 .. count - 1, on any of the threads, and returns when all
    // have returned. A part runs on one thread at a time; `part` must not throw.
    void run(std::size_t count, const Part& part);

  private:
    struct Range; // a thread's home range of parts (workers.cpp)

    void work(int thread);
    int take_parts(int thread, std::uint32_t generation);
    void run_part(int p) const;
    std::chrono::nanoseconds wait_done();
    void judge(bool stalled, int worker_parts);

    int parts_;
    int parts_per_thread_;
    bool spin_; // whether a waiting thread may spin at all (not with more threads than cores)
    std::unique_ptr<Range[]> ranges_;
    std::vector<std::thread> pool_;
    // A new run is published by bumping `generation_`; each worker waits for the next value.
    std::atomic<std::uint32_t> generation_{0};
    std::atomic<int> done_{0}; // parts of the current run that have returned
    std::atomic<bool> stop_{false};
    // Runs are the caller's alone until `solo_until_`; the next bad verdict adds `solo_time_`
    // (judge).
    std::chrono::steady_clock::time_point solo_until_{};
    std::chrono::nanoseconds solo_time_ = std::chrono::milliseconds(2);
    int window_runs_ = 0;         // runs judged since the last verdict
    int window_worker_parts_ = 0; // the parts workers took in them
    const Part* part_ = nullptr;
    std::size_t count_ = 0;
};

} // namespace devo::sim
