// What a run writes: the JSON summary, the JSON Lines trace and the SVG picture.
#pragma once

#include "experiment/run.h"

#include <cstdint>
#include <string>

namespace devo::experiment {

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

} // namespace devo::experiment
