/* microbit.ld - nRF51822: 256 KiB flash at 0, 16 KiB RAM. */
MEMORY
{
    FLASH (rx) : ORIGIN = 0x00000000, LENGTH = 256K
    RAM (rwx)  : ORIGIN = 0x20000000, LENGTH = 16K
}
STACK_SIZE = 2K;
INCLUDE sections.ld
