// The host build of the probe's scene: the same agent core sources compiled by the host
// compiler, printing the trace lines that the emulated Cortex-M3 must reproduce exactly.
#include "targets/cortex-m3/probe_scenario.h"

#include <cstdio>
#include <cstdlib>

int main(int argc, char** argv) {
    unsigned long steps = argc > 1 ? std::strtoul(argv[1], nullptr, 10) : 64;
    if (const char* reason = devo_probe::setup()) {
        std::fprintf(stderr, "host_trace: image refused: %s\n", reason);
        return 1;
    }
    char line[128];
    for (uint32_t n = 0; n < steps; ++n) {
        devo_probe::step(n);
        devo_probe::trace_line(n, line);
        std::fputs(line, stdout);
    }
    return 0;
}
