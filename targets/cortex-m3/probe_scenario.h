// A fixed, deterministic scene for one robot's agent core, shared by the firmware-shaped
// builds (size_probe.cpp for the LPC1768, qemu_probe.cpp for QEMU's lm3s6965evb) and the host
// build of the same scene (host_trace.cpp), whose traces must match line for line.
//
// One statically allocated Program (the embedded genome image, loaded and verified), one
// Interpreter and one Agent; three neighbours that drift around the robot, a link request
// from the first one, and link accepts for every request the agent sends. Freestanding.
#pragma once

#include "runtime/core/agent.h"
#include "runtime/core/vm.h"

#include <stdint.h>

namespace devo_probe {

// The genome image, generated at build time from a .genome by the host devo tool.
extern const uint8_t genome_image[];
extern const uint32_t genome_image_size;

// The robot's state: statically allocated, nothing on a heap.
extern devo::core::Program program;
extern devo::core::Agent agent;

// Loads and verifies the image and starts the agent (role 1, "free" in branched). Returns
// null, or the verifier's reason for refusing the image.
const char* setup();

// Feeds step `n`'s neighbour table and messages, runs one agent step and folds its outputs
// (motion, broadcast record, outbox) into the digest.
void step(uint32_t n);

// FNV-1a over every step's outputs so far.
uint32_t digest();

// Writes one trace line for the step just run into `out` (at least 128 bytes), with a newline
// and a terminating zero. Integer formatting of our own: no printf on the target.
void trace_line(uint32_t n, char* out);

} // namespace devo_probe
