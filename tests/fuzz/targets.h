/* targets.h - the fuzz targets' bodies, shared by the libFuzzer entry points and the
 * regression runner that replays tests/fuzz/regressions/ in `make check`. */
#ifndef COASTER_FUZZ_TARGETS_H
#define COASTER_FUZZ_TARGETS_H
#include <stdlib.h>
#include <string.h>
#include "coaster.h"

static coaster_track fuzz_a, fuzz_b, fuzz_before;
static char fuzz_text[1 << 17];

/* Set t up empty (default sizes) in memory of its own, allocated once. */
static void fuzz_track(coaster_track *t, void **mem)
{
    size_t n = coaster_track_bytes(NULL);
    if (!*mem && !(*mem = malloc(n))) abort();
    if (coaster_track_init(t, *mem, n, NULL, NULL) != COASTER_OK) abort();
}
static void *fuzz_mem_a, *fuzz_mem_b, *fuzz_mem_before, *fuzz_snapshot;

/* a and b hold the same segments (every public field, bit for bit) and are built alike. */
static int fuzz_same(const coaster_track *a, const coaster_track *b)
{
    int s, k;
    if (a->count != b->count || coaster_track_length(a) != coaster_track_length(b)) return 0;
    for (s = 0; s < a->count; s++) {
        if (memcmp(a->cp[s], b->cp[s], sizeof a->cp[0]) != 0 || a->lift[s] != b->lift[s] ||
            memcmp(&a->lift_speed[s], &b->lift_speed[s], sizeof(float)) != 0 || a->src_line[s] != b->src_line[s] ||
            a->bank_fixed[s] != b->bank_fixed[s] || memcmp(&a->bank_deg[s], &b->bank_deg[s], sizeof(float)) != 0)
            return 0;
        for (k = 0; k < COASTER_SECTIONS; k++) {
            const coaster_section *x = &a->section[s][k], *y = &b->section[s][k];
            if (x->kind != y->kind || memcmp(&x->speed, &y->speed, 4) || memcmp(&x->from, &y->from, 4) ||
                memcmp(&x->to, &y->to, 4))
                return 0;
        }
    }
    return 1;
}

/* Any input: the parser returns a status, never crashes, and a failed parse changes nothing. */
static void fuzz_parse_one(const char *data, size_t n)
{
    coaster_status st;
    coaster_result r;
    static const char three[] = "0 1 0\n10 1 0\n20 1 10\n30 1 10\n";
    fuzz_track(&fuzz_a, &fuzz_mem_a);
    fuzz_track(&fuzz_before, &fuzz_mem_before);
    /* a track already holding a segment, so that "untouched" has something to keep */
    if (coaster_track_parse(&fuzz_a, "three", three, sizeof three - 1, NULL) != COASTER_OK) abort();
    if (coaster_track_copy(&fuzz_before, &fuzz_a, NULL) != COASTER_OK || !fuzz_same(&fuzz_before, &fuzz_a)) abort();
    if (!fuzz_snapshot && !(fuzz_snapshot = malloc(coaster_track_bytes(NULL)))) abort();
    memcpy(fuzz_snapshot, fuzz_mem_a, coaster_track_bytes(NULL)); /* and every byte of its memory */
    r = coaster_track_parse(&fuzz_a, "fuzz", data, n, &st);
    if (r != COASTER_OK) {
        if (!fuzz_same(&fuzz_before, &fuzz_a)) abort(); /* must be untouched */
        if (memcmp(fuzz_snapshot, fuzz_mem_a, coaster_track_bytes(NULL)) != 0) abort();
        if (memchr(st.message, '\0', sizeof st.message) == NULL || st.line < 0) abort();
        return;
    }
    coaster_track_close(&fuzz_a, NULL);
    if (coaster_track_build(&fuzz_a, &st) == COASTER_OK) {
        coaster_point p;
        if (coaster_track_point(&fuzz_a, COASTER_BY_DISTANCE, coaster_track_length(&fuzz_a) * 0.37f, COASTER_POINT_ALL, &p,
                                NULL) != COASTER_OK)
            abort();
        if (!(p.pos.x == p.pos.x) || !(p.up.y == p.up.y) || !(p.slope_k == p.slope_k)) abort();
    }
}

/* parse -> format -> parse gives the same track. */
static void fuzz_roundtrip_one(const char *data, size_t n)
{
    size_t len;
    int s, i;
    fuzz_track(&fuzz_a, &fuzz_mem_a);
    if (coaster_track_parse(&fuzz_a, "fuzz", data, n, NULL) != COASTER_OK) return;
    if (coaster_track_format(&fuzz_a, fuzz_text, sizeof fuzz_text, &len, NULL) != COASTER_OK) abort();
    fuzz_track(&fuzz_b, &fuzz_mem_b);
    if (coaster_track_parse(&fuzz_b, "fmt", fuzz_text, len, NULL) != COASTER_OK) abort();
    if (fuzz_a.count != fuzz_b.count) abort();
    for (s = 0; s < fuzz_a.count; s++) {
        if (fuzz_a.lift[s] != fuzz_b.lift[s] || fuzz_a.lift_speed[s] != fuzz_b.lift_speed[s]) abort();
        for (i = 0; i < 4; i++)
            if (fuzz_a.cp[s][i].x != fuzz_b.cp[s][i].x || fuzz_a.cp[s][i].y != fuzz_b.cp[s][i].y ||
                fuzz_a.cp[s][i].z != fuzz_b.cp[s][i].z)
                abort();
    }
}
#endif
