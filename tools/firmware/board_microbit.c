/* board_microbit.c - BBC micro:bit (nRF51822, Cortex-M0) under QEMU: TIMER0 in 32-bit timer
 * mode at 16 MHz; with -icount shift=0 an instruction is 1 ns of virtual time, so a count is
 * 62.5 instructions (operations are timed over many repetitions). The LED is P0.13 (row 1). */
#include "board.h"

#define REG(a) (*(volatile uint32_t *)(a))
#define TIMER0_START REG(0x40008000)
#define TIMER0_CAPTURE0 REG(0x40008040)
#define TIMER0_MODE REG(0x40008504)
#define TIMER0_BITMODE REG(0x40008508)
#define TIMER0_PRESCALER REG(0x40008510)
#define TIMER0_CC0 REG(0x40008540)
#define GPIO_OUTSET REG(0x50000508)
#define GPIO_OUTCLR REG(0x5000050c)
#define GPIO_DIRSET REG(0x50000518)

void board_init(void)
{
    TIMER0_MODE = 0;
    TIMER0_BITMODE = 3; /* 32 bit */
    TIMER0_PRESCALER = 0;
    TIMER0_START = 1;
    GPIO_DIRSET = 1u << 13;
}

uint32_t board_counter(void)
{
    TIMER0_CAPTURE0 = 1;
    return TIMER0_CC0;
}
uint32_t board_counter_scale(void) { return 62500; }
void board_led(int on) { if (on) GPIO_OUTSET = 1u << 13; else GPIO_OUTCLR = 1u << 13; }
const char *board_name(void) { return "m0"; }
