// Binding an experiment to its genome: the genome compiled through the pipeline, the experiment's
// names (params, roles, phases, states, overseer events) resolved against it, the world set up.
#pragma once

#include "compiler/cpp_engine.h"
#include "compiler/ir.h"
#include "experiment/experiment.h"
#include "runtime/core/vm.h"
#include "runtime/sim/world.h"
#include "support/diagnostics.h"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace devo::experiment {

// The world an experiment runs in.
using sim::Stage;
using sim::World;
using sim::WorldConfig;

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

// The index of `name` in `names`, or -1.
int find_index(const std::vector<std::string>& names, const std::string& name);

// The value a state count asks for: an enum member by name, true/false or a whole number; nullopt
// with the reason in `why` otherwise.
std::optional<std::int32_t> state_value(const ir::Slot& slot, const std::string& text,
                                        std::string& why);

// The slot a state count (or a group's state) names and the value it asks for, in a prepared
// experiment (prepare_experiment refused the experiment if either did not resolve).
std::pair<int, std::int32_t> resolve_state(const ir::Module& module, const StateCount& state);

} // namespace devo::experiment
