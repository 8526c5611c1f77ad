/* load.h - the default track from data/ (or $COASTER_DATA), parsed and closed, not built: shared
 * by the bench and by bench/big-*, which size their tracks differently and link nothing else.
 * The track's memory comes from malloc, once, and is kept (so a timed coaster_track_init reuses it). */
#ifndef COASTER_BENCH_LOAD_H
#define COASTER_BENCH_LOAD_H
#include <stdio.h>
#include <stdlib.h>
#include "coaster.h"

/* Set tr up empty for `segments` segments at `steps` steps (default frame keys), in memory
 * allocated on the first call and kept: every call must ask for the same sizes. */
static void bench_track_init(coaster_track *tr, int segments, int steps)
{
    static void *mem;
    static size_t bytes;
    coaster_track_desc d;
    coaster_status st;
    d.segments = segments, d.steps = steps, d.frame_keys = 0;
    if (!mem) {
        bytes = coaster_track_bytes(&d);
        if (!bytes || !(mem = malloc(bytes))) { fprintf(stderr, "bench: no memory for a track\n"); exit(1); }
    }
    if (coaster_track_init(tr, mem, bytes, &d, &st) != COASTER_OK) { fprintf(stderr, "bench: init: %s\n", st.message); exit(1); }
}

static void bench_load_default(coaster_track *tr, int segments, int steps)
{
    static char buf[4096];
    char path[256];
    int i;
    const char *dir = getenv("COASTER_DATA") ? getenv("COASTER_DATA") : "data";
    bench_track_init(tr, segments, steps);
    for (i = 1; i <= 3; i++) {
        FILE *f;
        size_t n;
        snprintf(path, sizeof path, "%s/track-%d.txt", dir, i);
        f = fopen(path, "rb");
        if (!f) { perror(path); exit(1); }
        n = fread(buf, 1, sizeof buf, f);
        fclose(f);
        if (coaster_track_parse(tr, path, buf, n, NULL) != COASTER_OK) { fprintf(stderr, "%s: bad track\n", path); exit(1); }
    }
    coaster_track_close(tr, NULL);
}
#endif
