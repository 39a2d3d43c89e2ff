// Placing an experiment's robots for one seed: given positions as they are, random ones drawn
// from the seed without overlapping bodies.
#pragma once

#include "experiment/binding.h"

#include <cstdint>
#include <stdexcept>
#include <vector>

namespace devo::experiment {

// A seed whose random placement could not be drawn without overlapping bodies (a region too
// crowded for the sampler, though the loader's area check passed): what, for which seed.
struct PlacementError : std::runtime_error {
    using std::runtime_error::runtime_error;
};

// Every robot of the experiment, group by group, placed for `seed`; throws PlacementError when a
// random region is too crowded to draw a seed's robots in.
std::vector<sim::AgentSetup> place_robots(const PreparedExperiment& prepared, std::uint64_t seed);

} // namespace devo::experiment
