// Robot-steps per second of the whole simulator step (neighbourhood, genome, motion,
// collisions) on the branched genome (and on Kilombo's hop-count gradient), at N = 100 .. 100,000
// robots, with the neighbourhood refreshed every step and every 10 steps. Robots at the thesis's
// density (a 13-robot flock in 4 x 4 MU), so structures form as in the experiments.
#include "harness/static_world.h"
#include "runtime/sim/world.h"

#include <benchmark/benchmark.h>

#include <map>
#include <optional>
#include <random>

#include <sched.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

namespace {

// The genomes timed: the branched genome (the workload), and Kilombo's gradient
// example (a hop count from one source per 13 robots, every robot random-walking) for a
// comparison with that simulator on its own workload: on the trimmed Delaunay graph, and on
// Kilombo's own neighbourhood model, a disc (the Kilobot's infrared range) of the same cutoff.
enum class Workload { Branched, HopCount, HopCountDisk };

const devo::testing::CompiledGenome& compiled(Workload workload, devo::testing::Engine engine) {
    static std::map<std::pair<Workload, devo::testing::Engine>, devo::testing::CompiledGenome>
        cache;
    auto key = std::pair{workload, engine};
    auto it = cache.find(key);
    if (it == cache.end()) {
        std::string path = workload == Workload::Branched
                               ? std::string(DEVO_SOURCE_DIR) + "/genomes/branched.genome"
                               : std::string(DEVO_SOURCE_DIR) + "/bench/hop_count.genome";
        it = cache.emplace(key, devo::testing::compile_file(path, engine)).first;
    }
    return it->second;
}

void whole_step(benchmark::State& state, Workload workload, devo::testing::Engine engine,
                int threads) {
    const auto& genome = compiled(workload, engine);
    const int robots = static_cast<int>(state.range(0));
    const int refresh = static_cast<int>(state.range(1));
    double half = std::sqrt(robots / 13.0) * 2.0;
    devo::sim::WorldConfig config;
    config.robot = *devo::sim::find_robot_model("thesis");
    config.arena_width = config.arena_height = 2 * half + 4;
    config.cutoff = 1.78;
    config.refresh_period = refresh;
    config.threads = threads;
    if (workload == Workload::HopCountDisk) {
        config.neighbourhood = devo::sim::NeighbourhoodModel::UnitDisk;
    }
    std::mt19937 random(1);
    std::uniform_real_distribution<double> coordinate(-half, half), angle(-3.14159, 3.14159);
    std::vector<devo::sim::AgentSetup> agents;
    for (int i = 0; i < robots; ++i) {
        // One seed per 13 robots: many structures grow at once.
        agents.push_back({static_cast<std::uint8_t>(i % 13 == 0 ? 0 : 1), coordinate(random),
                          coordinate(random), angle(random)});
    }
    devo::sim::World world(*genome.program, *genome.code, config, agents);
    for (int i = 0; i < 20; ++i) {
        world.step();
    }
    std::int64_t steps = 0;
    world.set_profiling(true);
    auto before = world.stage_nanoseconds();
    auto replayed = [&] {
        std::uint64_t total = 0;
#if DEVO_STEP_MEMO
        for (int i = 0; i < world.size(); ++i) {
            total += world.agent(i).replayed_steps();
        }
#endif
        return total;
    };
    const std::uint64_t replayed_before = replayed();
    const std::uint64_t unchanged_before = world.unchanged_steps();
    for (auto _ : state) {
        world.step();
        steps += robots;
    }
    state.counters["robot_steps_per_s"] =
        benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
    // The share of agent steps replayed at rest (DEVO_STEP_MEMO).
    state.counters["replayed"] = static_cast<double>(replayed() - replayed_before) /
                                 static_cast<double>(std::max<std::int64_t>(steps, 1));
    // Of which replayed as known unchanged, without their inputs compared (World::unchanged_steps).
    state.counters["unchanged"] = static_cast<double>(world.unchanged_steps() - unchanged_before) /
                                  static_cast<double>(std::max<std::int64_t>(steps, 1));
    // Where the time goes: nanoseconds per robot-step in each stage of World::step.
    const auto& after = world.stage_nanoseconds();
    for (int s = 0; s < static_cast<int>(devo::sim::Stage::Count); ++s) {
        state.counters[std::string("ns_") +
                       devo::sim::stage_name(static_cast<devo::sim::Stage>(s))] =
            static_cast<double>(after[static_cast<std::size_t>(s)] -
                                before[static_cast<std::size_t>(s)]) /
            static_cast<double>(std::max<std::int64_t>(steps, 1));
    }
}

// Names: whole_step/ENGINE/robots:N/refresh:K (branched), hop_count/ENGINE/robots:N/refresh:K,
// hop_count_disk/ENGINE/robots:N/refresh:K.
void register_all() {
    for (auto [workload, workload_name] : {std::pair{Workload::Branched, "whole_step"},
                                           {Workload::HopCount, "hop_count"},
                                           {Workload::HopCountDisk, "hop_count_disk"}}) {
        for (auto [engine, name] :
             {std::pair{devo::testing::Engine::Vm, "vm"}, {devo::testing::Engine::Cpp, "cpp"}}) {
            auto run = [workload = workload, engine = engine](benchmark::State& state) {
                whole_step(state, workload, engine, 1);
            };
            std::string base = std::string(workload_name) + "/" + name;
            benchmark::RegisterBenchmark(base.c_str(), run)
                ->ArgNames({"robots", "refresh"})
                ->ArgsProduct({{100, 1000, 10000}, {1, 10}})
                ->Unit(benchmark::kMillisecond);
            benchmark::RegisterBenchmark(base.c_str(), run)
                ->ArgNames({"robots", "refresh"})
                ->ArgsProduct({{100000}, {1, 10}})
                ->Iterations(10)
                ->Unit(benchmark::kMillisecond);
        }
    }
}

// The branched genome with the sense and genome stages on two threads (WorldConfig::threads;
// the run is the same): whole_step_2_threads/ENGINE/robots:N/refresh:K. Not the issue's
// one-core figure; what a second core adds.
void register_two_threads() {
    for (auto [engine, name] :
         {std::pair{devo::testing::Engine::Vm, "vm"}, {devo::testing::Engine::Cpp, "cpp"}}) {
        auto run = [engine = engine](benchmark::State& state) {
            whole_step(state, Workload::Branched, engine, 2);
        };
        std::string base = std::string("whole_step_2_threads/") + name;
        benchmark::RegisterBenchmark(base.c_str(), run)
            ->ArgNames({"robots", "refresh"})
            ->ArgsProduct({{1000, 10000}, {1, 10}})
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
}

// A child process that keeps one core busy while it lives (a busy loop pinned to the last
// core this process may use), as another program would: the two-thread rows with the other
// core busy.
class BusyCore {
  public:
    BusyCore() {
        cpu_set_t allowed;
        CPU_ZERO(&allowed);
        sched_getaffinity(0, sizeof allowed, &allowed);
        int last = 0;
        for (int cpu = 0; cpu < CPU_SETSIZE; ++cpu) {
            last = CPU_ISSET(cpu, &allowed) ? cpu : last;
        }
        child_ = fork();
        if (child_ == 0) { // only async-signal-safe calls here: the parent has threads
            cpu_set_t one;
            CPU_ZERO(&one);
            CPU_SET(last, &one);
            sched_setaffinity(0, sizeof one, &one);
            volatile unsigned spin = 0;
            for (;;) {
                spin = spin + 1;
            }
        }
    }
    ~BusyCore() {
        if (child_ > 0) {
            kill(child_, SIGKILL);
            waitpid(child_, nullptr, 0);
        }
    }
    BusyCore(const BusyCore&) = delete;
    BusyCore& operator=(const BusyCore&) = delete;

  private:
    pid_t child_;
};

// One thread against two, with the other core idle and busy (BusyCore), side by side in one
// run: threads/ENGINE/robots:N/refresh:K/threads:T/busy:B, wall-clock time (a busy core slows
// a run without charging its threads). Run it unpinned: the busy loop takes the last core.
void register_threads() {
    for (auto [engine, name] :
         {std::pair{devo::testing::Engine::Vm, "vm"}, {devo::testing::Engine::Cpp, "cpp"}}) {
        auto run = [engine = engine](benchmark::State& state) {
            std::optional<BusyCore> busy;
            if (state.range(3) != 0) {
                busy.emplace();
            }
            whole_step(state, Workload::Branched, engine, static_cast<int>(state.range(2)));
        };
        std::string base = std::string("threads/") + name;
        benchmark::RegisterBenchmark(base.c_str(), run)
            ->ArgNames({"robots", "refresh", "threads", "busy"})
            ->ArgsProduct({{1000, 10000}, {10}, {1, 2}, {0, 1}})
            ->Unit(benchmark::kMillisecond)
            ->UseRealTime();
    }
}

// Registered before main runs, so BENCHMARK_MAIN sees them.
const bool registered = (register_all(), register_two_threads(), register_threads(), true);

} // namespace

BENCHMARK_MAIN();
