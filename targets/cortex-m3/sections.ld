/* The sections of a devo Cortex-M3 image, shared by the board scripts (lpc1768.ld,
 * lm3s6965.ld), which define the FLASH and RAM regions and DEVO_STACK_SIZE first.
 *
 * Flash: vector table, code, read-only data (the embedded genome image), constructor tables,
 * then the load image of .data. RAM: the main stack, then .data and .bss.
 * There is no heap: the agent core allocates nothing after start-up. */

ENTRY(Reset_Handler)

SECTIONS
{
    .text :
    {
        KEEP(*(.isr_vector))
        *(.text .text.*)
        *(.rodata .rodata.*)
        . = ALIGN(4);
    } > FLASH

    /* Unwind tables: nothing in the core unwinds (-fno-exceptions), but libgcc's helpers
     * carry entries; keeping them costs a few bytes and keeps the linker quiet. */
    .ARM.exidx :
    {
        *(.ARM.exidx* .gnu.linkonce.armexidx.*)
    } > FLASH

    .init_array :
    {
        . = ALIGN(4);
        __preinit_array_start = .;
        KEEP(*(.preinit_array))
        __preinit_array_end = .;
        __init_array_start = .;
        KEEP(*(SORT(.init_array.*)))
        KEEP(*(.init_array))
        __init_array_end = .;
        . = ALIGN(4);
    } > FLASH

    /* The main stack comes first in RAM and grows down towards the region's start, so an
     * overflow faults on unmapped memory instead of overwriting .data or .bss; the linker
     * refuses an image whose stack and static RAM do not fit together. */
    .stack (NOLOAD) :
    {
        __stack_limit = .;
        . = . + DEVO_STACK_SIZE;
        . = ALIGN(8);
        __stack_top = .;
    } > RAM

    .data :
    {
        . = ALIGN(4);
        __data_start = .;
        *(.data .data.*)
        . = ALIGN(4);
        __data_end = .;
    } > RAM AT > FLASH
    __data_load = LOADADDR(.data);

    .bss (NOLOAD) :
    {
        . = ALIGN(4);
        __bss_start = .;
        *(.bss .bss.* COMMON)
        . = ALIGN(4);
        __bss_end = .;
    } > RAM

    /* Firmware never exits: no destructors, no atexit list. */
    /DISCARD/ :
    {
        *(.fini_array*)
    }
}

ASSERT(__stack_limit == ORIGIN(RAM), "the stack must start RAM")
