/* Mbed LPC1768 (the PsiSwarm's board): 512 KB flash at 0x0; 32 KB main RAM at 0x10000000,
 * of which the top 32 bytes belong to the boot ROM's flash-programming (IAP) calls.
 * The two 16 KB AHB banks at 0x2007C000 and 0x20080000 are left to the Mbed library. */
MEMORY
{
    FLASH (rx)  : ORIGIN = 0x00000000, LENGTH = 512K
    RAM   (rwx) : ORIGIN = 0x10000000, LENGTH = 32K - 32
}

/* Mbed's default boot stack. */
DEVO_STACK_SIZE = DEFINED(DEVO_STACK_SIZE) ? DEVO_STACK_SIZE : 1024;

INCLUDE sections.ld
