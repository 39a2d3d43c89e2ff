// The semihosted run for QEMU's lm3s6965evb: the same scene as the size probe, for a fixed
// number of steps, printing one trace line per step (compared with host_trace's), then the
// stack's high-water mark, and exiting with 0 (QEMU's exit code) when all went well.
#include "targets/cortex-m3/probe_scenario.h"
#include "targets/cortex-m3/semihosting.h"

#include <stdint.h>

#ifndef DEVO_PROBE_STEPS
#define DEVO_PROBE_STEPS 64
#endif

extern "C" uint32_t devo_stack_used(void);
extern "C" uint32_t devo_stack_size(void);

namespace {

void print_number_line(const char* label, uint32_t value) {
    char line[48];
    char* out = line;
    while (*label != 0) {
        *out++ = *label++;
    }
    char digits[10];
    int count = 0;
    do {
        digits[count++] = static_cast<char>('0' + value % 10u);
        value /= 10u;
    } while (value != 0);
    while (count > 0) {
        *out++ = digits[--count];
    }
    *out++ = '\n';
    *out = 0;
    devo_semihosting::write(line);
}

} // namespace

// A fault (bad pointer, stack overflow into unmapped memory, undefined instruction) ends the
// run with a failure instead of hanging QEMU.
extern "C" void HardFault_Handler(void) {
    devo_semihosting::write("cortex-m3: hard fault\n");
    devo_semihosting::exit(false);
}

int main() {
    if (const char* reason = devo_probe::setup()) {
        devo_semihosting::write("cortex-m3: image refused: ");
        devo_semihosting::write(reason);
        devo_semihosting::write("\n");
        devo_semihosting::exit(false);
    }
    char line[128];
    for (uint32_t n = 0; n < DEVO_PROBE_STEPS; ++n) {
        devo_probe::step(n);
        devo_probe::trace_line(n, line);
        devo_semihosting::write(line);
    }
    print_number_line("stack used: ", devo_stack_used());
    print_number_line("stack size: ", devo_stack_size());
    devo_semihosting::exit(devo_stack_used() < devo_stack_size());
}
