/* board_common.c - semihosting text and exit, shared by the boards. */
#include "board.h"
#include "semihost.h"

void board_puts(const char *s) { semihost(SEMIHOST_WRITE0, s); }

void board_exit(int code)
{
    semihost(SEMIHOST_EXIT, (const void *)(uintptr_t)(code == 0 ? SEMIHOST_EXIT_OK : SEMIHOST_EXIT_ERROR));
    for (;;) {
    }
}
