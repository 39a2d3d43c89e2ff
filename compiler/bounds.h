// Static bounds of a compiled genome (invariant 5) and the target profiles that limit them.
#pragma once

#include "runtime/core/program.h"

#include <cstdint>
#include <string>
#include <vector>

namespace devo {

// What a target can afford for one agent.
struct TargetProfile {
    std::string name;
    int neighbours; // neighbour table capacity the bounds assume
    int inbox;      // messages handled per step
    std::uint64_t instructions_per_step;
    int stack;           // bytecode stack entries
    int state_bytes;     // the agent's slots in RAM
    int broadcast_bytes; // one broadcast record (sent every step)
    int message_bytes;   // one directed message
    int image_bytes;
    // Table capacities of the target's agent core (its ProgramLimits).
    int params, slots, classes, gradients, relays, message_kinds, fields, rules, handlers,
        functions, locals;
};

// The host's profile: generous, and the agent core's own capacities (core::ProgramLimits). A
// robot's profile is its target's data (targets/psiswarm/profile.h), given by the caller.
const TargetProfile& host_profile();

struct StaticBounds {
    std::uint64_t instructions_per_step; // worst case, every stage, given the profile's capacities
    int stack;                           // deepest bytecode stack of one call
    int query_nesting;                   // deepest query inside a query
    int state_bytes;
    int broadcast_bytes;
    int message_bytes;
    int image_bytes;
    int params, slots, classes, gradients, relays, message_kinds, fields, rules, handlers,
        functions, locals;
};

StaticBounds compute_bounds(const core::Program& program, const TargetProfile& profile);

// One line per bound, marking those over the profile's limit.
std::string describe_bounds(const StaticBounds& bounds, const TargetProfile& profile);

// The bounds over the profile's limits, each as "what is over and by how much".
std::vector<std::string> over_limits(const StaticBounds& bounds, const TargetProfile& profile);

} // namespace devo
