// The PsiSwarm's target profile: the limits `devo build --profile psiswarm` holds a genome to.
#include "targets/psiswarm/profile.h"

#include "runtime/core/agent.h"
#include "targets/psiswarm/capacities.h"

namespace devo::psiswarm {

namespace {

using Limits = core::ProgramLimits;

// 96 MHz Cortex-M3 without FPU; a step every 100 ms at ~60 cycles per VM instruction; the station
// relays every robot's record at 115200 baud, so records and messages stay small. Capacities:
// capacities.h, the same numbers the firmware is built with.
const TargetProfile psiswarm = {"psiswarm",
                                DEVO_PSISWARM_NEIGHBOURS,
                                DEVO_PSISWARM_MESSAGES,
                                150'000,
                                Limits::stack,
                                4 * DEVO_PSISWARM_SLOTS,
                                DEVO_PSISWARM_BROADCAST_BYTES,
                                28,
                                6144,
                                DEVO_PSISWARM_PARAMS,
                                DEVO_PSISWARM_SLOTS,
                                DEVO_PSISWARM_CLASSES,
                                DEVO_PSISWARM_GRADIENTS,
                                DEVO_PSISWARM_RELAYS,
                                DEVO_PSISWARM_MESSAGE_KINDS,
                                DEVO_PSISWARM_FIELDS,
                                DEVO_PSISWARM_RULES,
                                DEVO_PSISWARM_HANDLERS,
                                DEVO_PSISWARM_FUNCTIONS,
                                DEVO_PSISWARM_LOCALS};

} // namespace

const TargetProfile& profile() {
    return psiswarm;
}

} // namespace devo::psiswarm
