/* startup.c - reset for a Cortex-M: copy .data, zero .bss, paint the stack so its high-water
 * mark can be read back, run main, report its result through semihosting. */
#include <stdint.h>
#include "board.h"

extern uint32_t _sidata, _sdata, _edata, _sbss, _ebss, _sstack, _estack;
int main(void);

#define PAINT 0x5a5a5a5aU

void reset_handler(void)
{
    volatile uint32_t *s = &_sstack, *d = &_sdata;
    const uint32_t *from = &_sidata;
    uint32_t here;
    /* word loops, not memcpy and memset: a firmware that calls neither links neither (newlib's
     * M4 memcpy is 308 bytes); volatile, so gcc does not turn them back into the calls */
    while (d < &_edata) *d++ = *from++;
    for (d = &_sbss; d < &_ebss; d++) *d = 0;
    /* paint up to just below this frame */
    for (; (uintptr_t)s < (uintptr_t)&here - 64; s++) *s = PAINT;
    board_init();
    board_exit(main());
}

uint32_t board_stack_used(void)
{
    const uint32_t *s = &_sstack;
    while (s < &_estack && *s == PAINT) s++;
    return (uint32_t)((const char *)&_estack - (const char *)s);
}

static void fault(void)
{
    board_puts("fault\n");
    board_exit(99);
}

/* The vector table: initial stack pointer, reset, then faults. */
__attribute__((section(".vectors"), used)) void (*const vectors[16])(void) = {
    (void (*)(void))(uintptr_t)&_estack, reset_handler, fault, fault, fault, fault, fault,
    0, 0, 0, 0, fault, fault, 0, fault, fault,
};
