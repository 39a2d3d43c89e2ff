// The springs' sum of the agent core (spring_sum, agent.h) on a host with AVX-512: the same
// numbers, the whole neighbour table at once. The robot's processor has no vector unit.
#pragma once

#include "runtime/core/agent.h"

namespace devo::core {

// Its entries and the sine table read by permutations of registers, no gather.
#if !defined(DEVO_TARGET_PSISWARM) && defined(__AVX512F__) && defined(__AVX512DQ__) &&             \
    defined(__AVX512BW__)
#define DEVO_SPRING_LANES 1
SpringSum spring_sum_lanes(const NeighbourEntry* table, int count, const SpringConstants* springs,
                           uint32_t classes);
#else
#define DEVO_SPRING_LANES 0
#endif

} // namespace devo::core
