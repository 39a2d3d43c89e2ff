// Running experiments: bind an experiment to its compiled genome, run one seed in the world,
// check the phenotype expectations, and write the summary (JSON) and picture (SVG).
#pragma once

#include "compiler/cpp_engine.h"
#include "compiler/diagnostics.h"
#include "compiler/ir.h"
#include "runtime/core/vm.h"
#include "runtime/sim/experiment.h"
#include "runtime/sim/world.h"

#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace devo::sim {

// An overseer event with its names resolved against the genome.
struct EventWatch {
    OverseerEvent event;
    std::vector<int> indices; // gradients, messages or ports it is limited to; empty: any
    int role = -1;            // only agents of this role; -1: any
};

// A quiet timer with its events resolved: fires after `after_quiet` steps without any of them.
struct OverseerTimer {
    std::int64_t after_quiet = 0;
    std::vector<EventWatch> watches;
    int phase = -1; // the phase it enters; -1 for the end timer
};

// An experiment whose genome compiled and whose names (params, roles, ports, phases, states)
// resolved against it.
struct PreparedExperiment {
    Experiment experiment;
    std::vector<std::uint8_t> image;
    std::unique_ptr<core::Program> program;
    std::unique_ptr<core::Interpreter> vm;
    std::unique_ptr<CppEngine> cpp;         // loaded by use_engine(Engine::Cpp)
    const core::GenomeCode* code = nullptr; // the engine runs use: vm or cpp
    ir::Module module;
    std::vector<std::int32_t> params;      // every genome param, defaults overridden
    std::vector<std::uint8_t> group_roles; // per robot group
    WorldConfig world;
    std::vector<OverseerTimer> phase_timers; // in order: each starts when the previous fires
    std::optional<OverseerTimer> end_timer;  // starts when the last phase timer has fired
};

// `overrides` are "name=value" pairs from the command line (after the file's params).
// Genome diagnostics go to `genome_report` (rendered), experiment ones to `diagnostics`.
std::optional<PreparedExperiment> prepare_experiment(const Experiment& experiment,
                                                     const std::vector<std::string>& overrides,
                                                     Diagnostics& diagnostics,
                                                     std::string& genome_report);

// The engines a genome can run on: the bytecode VM, or its generated C++ compiled on the host.
enum class Engine { Vm, Cpp };
// Switches `prepared` to `engine`; false with a one-line reason if the engine cannot be had.
bool use_engine(PreparedExperiment& prepared, Engine engine, std::string& error);

struct CheckResult {
    std::string what; // e.g. "structure: chain of 7 over X with legs of 2 at 1, 3, 5"
    bool passed;
    std::string detail; // what was found
};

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

// A seed whose random placement could not be drawn without overlapping bodies (a region too
// crowded for the sampler, though the loader's area check passed): what, for which seed.
struct PlacementError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Runs `prepared` for one seed; the final world is left in `world` for the outputs. Throws
// PlacementError when the seed's robots cannot be placed.
RunResult run_experiment(const PreparedExperiment& prepared, std::uint64_t seed,
                         std::unique_ptr<World>& world, const RunObserver& observer = {});

// The trace's first line: the experiment, seed, genome, and the names of the slots.
std::string trace_header(const PreparedExperiment& prepared, std::uint64_t seed);

// One line of the JSON Lines trace: the step, and every agent's position, heading, phase,
// link count and slot values (null for an undefined gradient value).
std::string trace_line(const PreparedExperiment& prepared, const World& world, std::int64_t step);

// The JSON summary of a finished run and the SVG picture of its final state.
std::string summary_json(const PreparedExperiment& prepared, const World& world,
                         const RunResult& run);
// Robots are filled by role, or with `colour_slot` >= 0 by the value of that state slot (see
// colour_slot).
std::string picture_svg(const PreparedExperiment& prepared, const World& world,
                        int colour_slot = -1);

// The state slot named `name` for picture_svg to colour robots by: a state (enum, bool or int)
// of at most 10 values. -1 with the reason in `error` otherwise.
int colour_slot(const PreparedExperiment& prepared, const std::string& name, std::string& error);

} // namespace devo::sim
