/* Minimal Cortex-M3 start-up for the devo firmware builds (LPC1768 size probe, QEMU
 * lm3s6965evb run): the vector table, and a reset handler that copies .data from flash,
 * zeroes .bss, runs the static constructors and calls main. Written in C because C++ may
 * not call main. No C library: the symbols come from sections.ld. */
#include <stdint.h>

extern uint32_t __stack_limit[];
extern uint32_t __stack_top[];
extern uint32_t __data_start[];
extern uint32_t __data_end[];
extern const uint32_t __data_load[];
extern uint32_t __bss_start[];
extern uint32_t __bss_end[];

typedef void (*devo_init_function)(void);
extern const devo_init_function __preinit_array_start[];
extern const devo_init_function __preinit_array_end[];
extern const devo_init_function __init_array_start[];
extern const devo_init_function __init_array_end[];

int main(void);

void Reset_Handler(void);
void Default_Handler(void);

/* Every exception and interrupt not defined elsewhere stops in Default_Handler. */
#define DEVO_WEAK_HANDLER(name) void name(void) __attribute__((weak, alias("Default_Handler")))
DEVO_WEAK_HANDLER(NMI_Handler);
DEVO_WEAK_HANDLER(HardFault_Handler);
DEVO_WEAK_HANDLER(MemManage_Handler);
DEVO_WEAK_HANDLER(BusFault_Handler);
DEVO_WEAK_HANDLER(UsageFault_Handler);
DEVO_WEAK_HANDLER(SVC_Handler);
DEVO_WEAK_HANDLER(DebugMon_Handler);
DEVO_WEAK_HANDLER(PendSV_Handler);
DEVO_WEAK_HANDLER(SysTick_Handler);
DEVO_WEAK_HANDLER(IRQ_Handler);

/* The LPC1768 has 35 external interrupts (WDT .. CANActivity); the lm3s6965 build uses the
 * same count, it enables none. */
#ifndef DEVO_M3_IRQS
#define DEVO_M3_IRQS 35
#endif

typedef void (*devo_vector)(void);

/* Word 7 is reserved by the architecture; the LPC1768 boot ROM wants it to hold minus the sum
 * of words 0..6 (patched after linking by the flashing tools, not needed to measure size). */
__attribute__((section(".isr_vector"), used)) const devo_vector devo_vectors[16 + DEVO_M3_IRQS] = {
    [0] = (devo_vector)__stack_top,
    [1] = Reset_Handler,
    [2] = NMI_Handler,
    [3] = HardFault_Handler,
    [4] = MemManage_Handler,
    [5] = BusFault_Handler,
    [6] = UsageFault_Handler,
    [11] = SVC_Handler,
    [12] = DebugMon_Handler,
    [14] = PendSV_Handler,
    [15] = SysTick_Handler,
    [16 ... 16 + DEVO_M3_IRQS - 1] = IRQ_Handler,
};

void Default_Handler(void) {
    for (;;) {
    }
}

#ifdef DEVO_M3_PAINT_STACK
/* Fills the unused stack with a pattern so that the program can measure its high-water mark
 * (devo_stack_used below). */
#define DEVO_STACK_PAINT 0x57ACC0DEu
static void paint_stack(void) {
    uint32_t here;
    __asm__ volatile("mov %0, sp" : "=r"(here));
    for (volatile uint32_t* p = __stack_limit; (uint32_t)p < here - 64u; ++p) {
        *p = DEVO_STACK_PAINT;
    }
}

uint32_t devo_stack_used(void) {
    const uint32_t* p = __stack_limit;
    while (p < __stack_top && *p == DEVO_STACK_PAINT) {
        ++p;
    }
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)p);
}

uint32_t devo_stack_size(void) {
    return (uint32_t)((uintptr_t)__stack_top - (uintptr_t)__stack_limit);
}
#endif

void Reset_Handler(void) {
#ifdef DEVO_M3_PAINT_STACK
    paint_stack();
#endif
    const uint32_t* from = __data_load;
    for (uint32_t* to = __data_start; to < __data_end;) {
        *to++ = *from++;
    }
    for (uint32_t* to = __bss_start; to < __bss_end;) {
        *to++ = 0;
    }
    for (const devo_init_function* f = __preinit_array_start; f < __preinit_array_end; ++f) {
        (*f)();
    }
    for (const devo_init_function* f = __init_array_start; f < __init_array_end; ++f) {
        (*f)();
    }
    main();
    for (;;) { /* firmware does not return */
    }
}
