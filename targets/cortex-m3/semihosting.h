// ARM semihosting, the few calls the QEMU run needs (a debugger or QEMU with
// -semihosting-config enable=on services them; on real hardware without one, bkpt faults).
#pragma once

#include <stdint.h>

namespace devo_semihosting {

inline int call(int operation, const void* argument) {
    register int r0 __asm__("r0") = operation;
    register const void* r1 __asm__("r1") = argument;
    __asm__ volatile("bkpt 0xAB" : "+r"(r0) : "r"(r1) : "memory");
    return r0;
}

// SYS_WRITE0: a zero-terminated string to the host's console.
inline void write(const char* text) {
    call(0x04, text);
}

// SYS_EXIT: ADP_Stopped_ApplicationExit makes QEMU exit with 0, any other reason with 1.
[[noreturn]] inline void exit(bool success) {
    constexpr uintptr_t application_exit = 0x20026;
    constexpr uintptr_t run_time_error = 0x20023;
    call(0x18, reinterpret_cast<const void*>(success ? application_exit : run_time_error));
    for (;;) {
    }
}

} // namespace devo_semihosting
