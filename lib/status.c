/* status.c - the library's one error convention: a failing call returns its code and, given a
 * status, fills it through coaster_priv_fail (no stdio); the one entry check of a track. */
#include "internal.h"

static size_t put(char *buf, size_t at, size_t cap, const char *s)
{
    while (s && *s && at + 1 < cap) buf[at++] = *s++;
    buf[at < cap ? at : cap - 1] = '\0';
    return at;
}

/* The status filled with the message; returns the message's length. */
static size_t fill(coaster_status *st, coaster_result code, coaster_where where, const char *message)
{
    st->code = code;
    st->line = where.line;
    st->segment = where.segment;
    st->what = 0;
    st->message[0] = '\0';
    return put(st->message, 0, sizeof st->message, message);
}

coaster_result coaster_priv_fail_text(coaster_status *st, coaster_result code, coaster_where where, const char *message)
{
    if (st) fill(st, code, where, message);
    return code;
}

coaster_result coaster_priv_failn_text(coaster_status *st, coaster_result code, coaster_where where, const char *before,
                                       long n, const char *after)
{
    if (st) {
        char num[25];
        size_t at = fill(st, code, where, before);
        num[coaster_priv_digits(num, (unsigned long)(n < 0 ? 0 : n), 1)] = '\0';
        at = put(st->message, at, sizeof st->message, num);
        put(st->message, at, sizeof st->message, after);
    }
    return code;
}

coaster_result coaster_priv_track_fail(const coaster_track *t, int need, coaster_status *st)
{
    if (!t) return coaster_priv_error(st, COASTER_EINVAL, "NULL track");
    if (t->magic_ != COASTER_PRIV_MAGIC) return coaster_priv_error(st, COASTER_EINVAL, "track not set up by coaster_track_init");
    if (t->count < 0 || t->count > t->cap_) /* a caller may have written anything there */
        return coaster_priv_error(st, COASTER_EINVAL, "track count outside 0..its capacity (written by the caller?)");
    if (need >= COASTER_BUILT_TABLE && (t->built_ < need || t->count < 1))
        return coaster_priv_error(st, COASTER_EINVAL, need == COASTER_BUILT_FRAMES
                                  ? "track not built with its frames (coaster_track_build)"
                                  : "track not built (coaster_track_build or coaster_track_build_table)");
    return COASTER_OK; /* not reached from coaster_priv_check_track */
}
