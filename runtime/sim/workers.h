// Threads for the stages of a step whose agents are independent of one another (World::sense,
// World::run_genomes): the agents are cut into as many contiguous parts as there are threads,
// the calling thread takes the first, and the stage ends when every part has. Which thread runs
// which agent changes nothing an agent computes, so a run is the same on any number of threads.
#pragma once

#include <atomic>
#include <cstddef>
#include <cstdint>
#include <functional>
#include <thread>
#include <vector>

namespace devo::sim {

class Workers {
  public:
    // `threads` >= 1 in all, counting the caller's: threads - 1 are started here.
    explicit Workers(int threads);
    ~Workers();
    Workers(const Workers&) = delete;
    Workers& operator=(const Workers&) = delete;

    int threads() const { return static_cast<int>(pool_.size()) + 1; }

    // Calls part(p, begin, end) for p = 0 .. threads() - 1, [begin, end) the p-th of threads()
    // contiguous runs of 0 .. count - 1 (part 0 on the calling thread), and returns when all
    // have returned. `part` must not throw.
    void run(std::size_t count, const std::function<void(int, std::size_t, std::size_t)>& part);

  private:
    void work(int p);
    void run_part(int p) const;

    int spins_; // how long a thread spins before it sleeps (workers.cpp)
    std::vector<std::thread> pool_;
    // A new run is published by bumping `generation_`; each worker waits for the next value.
    std::atomic<std::uint32_t> generation_{0};
    std::atomic<int> pending_{0}; // workers still in the current run
    std::atomic<bool> stop_{false};
    const std::function<void(int, std::size_t, std::size_t)>* part_ = nullptr;
    std::size_t count_ = 0;
};

} // namespace devo::sim
