/* load.h - the default track from data/ (or $COASTER_DATA), parsed and closed, not built: shared
 * by the bench and by bench/big-*, which are built at other capacities and link nothing else. */
#ifndef COASTER_BENCH_LOAD_H
#define COASTER_BENCH_LOAD_H
#include <stdio.h>
#include <stdlib.h>
#include "coaster.h"

static void bench_load_default(coaster_track *tr)
{
    static char buf[4096];
    char path[256];
    int i;
    const char *dir = getenv("COASTER_DATA") ? getenv("COASTER_DATA") : "data";
    coaster_track_init(tr);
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
