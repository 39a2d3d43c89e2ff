// The firmware-shaped size probe for the PsiSwarm's Mbed LPC1768: the agent core, the VM and
// one embedded genome image (branched), statically allocated, stepping forever against a fixed
// scene of three neighbours (probe_scenario.cpp). It is linked with our own start-up code and
// no C or C++ library, so its flash and RAM are what devo itself costs on the robot. It is
// not meant to be flashed (no Mbed library, no checksum word).
#include "targets/cortex-m3/probe_scenario.h"

#include <stdint.h>

// Every step's motion ends up here, so that nothing of the step can be optimised away.
volatile int32_t devo_probe_motion[3];
volatile const char* devo_probe_refused;

int main() {
    if (const char* reason = devo_probe::setup()) {
        devo_probe_refused = reason;
        for (;;) {
        }
    }
    for (uint32_t n = 0;; ++n) {
        devo_probe::step(n);
        const devo::core::MotionCommand& m = devo_probe::agent.motion();
        devo_probe_motion[0] = static_cast<int32_t>(m.motion);
        devo_probe_motion[1] = m.turn;
        devo_probe_motion[2] = m.distance;
    }
}
