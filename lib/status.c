/* status.c - one-line messages composed into the caller's status, no stdio. */
#include "internal.h"

static size_t put(char *buf, size_t at, size_t cap, const char *s)
{
    while (s && *s && at + 1 < cap) buf[at++] = *s++;
    buf[at < cap ? at : cap - 1] = '\0';
    return at;
}

coaster_result coaster_priv_fail(coaster_status *st, coaster_result code, int line, int segment,
                                 const char *a, const char *b, long n, const char *c)
{
    if (st) {
        size_t at = 0, cap = sizeof st->message;
        st->code = code;
        st->line = line;
        st->segment = segment;
        st->what = 0;
        st->message[0] = '\0';
        at = put(st->message, at, cap, a);
        at = put(st->message, at, cap, b);
        if (n >= 0) {
            char num[25];
            num[coaster_priv_digits(num, (unsigned long)n, 1)] = '\0';
            at = put(st->message, at, cap, num);
        }
        put(st->message, at, cap, c);
    }
    return code;
}
