/* QEMU's lm3s6965evb (Stellaris, Cortex-M3): 256 KB flash at 0x0, 64 KB RAM at 0x20000000.
 * Used for the semihosted run that proves the core runs on an (emulated) Cortex-M3. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 256K
    RAM   (rwx) : ORIGIN = 0x20000000, LENGTH = 64K
}

/* The same stack as on the robot, so a run that fits here fits there. */
DEVO_STACK_SIZE = DEFINED(DEVO_STACK_SIZE) ? DEVO_STACK_SIZE : 1024;

INCLUDE sections.ld
