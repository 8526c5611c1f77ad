/* board.h - what the firmware needs of a board: text out and exit through semihosting,
 * an instruction counter, the painted stack's high-water mark, an LED line. One board file
 * (board_microbit.c, board_netduino.c) implements it; board_host.c does the same on the host
 * so the same check program runs on both and their outputs can be compared. */
#ifndef COASTER_BOARD_H
#define COASTER_BOARD_H
#include <stdint.h>

void board_init(void);                     /* before main: clocks, counter, LED pin */
void board_puts(const char *s);            /* no newline added */
void board_exit(int code);                 /* 0: success */
uint32_t board_counter(void);              /* counts instructions (see the board's file) */
uint32_t board_counter_scale(void);        /* instructions per count x 1000 (1000: exact) */
uint32_t board_stack_used(void);           /* bytes of stack touched since reset */
void board_led(int on);                    /* the LED line */
const char *board_name(void);
#endif
