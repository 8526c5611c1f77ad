/* board_host.c - the board interface on the host: stdout, exit, no counter (the check then
 * prints no instruction lines), no stack measure. */
#include <stdio.h>
#include <stdlib.h>
#include "board.h"

void board_init(void) {}
void board_puts(const char *s) { fputs(s, stdout); }
void board_exit(int code) { exit(code); }
uint32_t board_counter(void) { return 0; }
uint32_t board_counter_scale(void) { return 0; }
uint32_t board_stack_used(void) { return 0; }
void board_led(int on) { (void)on; }
const char *board_name(void) { return "host"; }
