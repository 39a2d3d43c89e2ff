// Running one seed of an experiment: placement, the steps with the overseer's timers, the
// phenotype checked as the run goes (settling) and at its end.
#pragma once

#include "experiment/binding.h"
#include "experiment/phenotype.h"
#include "experiment/placement.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace devo::experiment {

// What the overseer did in a run: the step of each phase change, and why the run ended.
struct OverseerLog {
    std::vector<std::pair<std::string, std::int64_t>> phase_changes; // phase, step
    bool ended_by_timer = false; // the end timer fired (else `steps` ended the run)
};

struct RunResult {
    std::uint64_t seed;
    std::int64_t steps;
    OverseerLog overseer;
    std::vector<CheckResult> checks;       // the expectations at the end of the run
    std::vector<bool> expectations_passed; // per expectation block: all its checks
    bool passed;                           // every check of every expectation
    // Per expectation block, the settle time: the first step checked from which all of the
    // block's checks held to the end; and the run's, from which every block's did (the latest
    // of them, if every block settled).
    std::vector<std::optional<std::int64_t>> settled_at_block;
    std::optional<std::int64_t> settled_at;
    double seconds; // wall time of the run
    // Wall time in each stage of the step (World::stage_nanoseconds), when the run was timed.
    std::array<double, static_cast<int>(Stage::Count)> stage_seconds{};
};

// What a run reports as it goes. `observe`, if set, sees the world before the first step, after
// every `every` steps (0: at neither), and after the last step, however the run ended (the
// step count, or the overseer's end timer); `progress`, if set, is told the step every
// `progress_every` steps.
struct RunObserver {
    std::int64_t every = 0;
    std::function<void(const World& world, std::int64_t step)> observe;
    std::int64_t progress_every = 1000;
    std::function<void(std::int64_t step)> progress;
    bool timed = false; // time the stages of every step (RunResult::stage_seconds)
};

// Runs `prepared` for one seed; the final world is left in `world` for the outputs. Throws
// PlacementError when the seed's robots cannot be placed.
RunResult run_experiment(const PreparedExperiment& prepared, std::uint64_t seed,
                         std::unique_ptr<World>& world, const RunObserver& observer = {});

} // namespace devo::experiment
