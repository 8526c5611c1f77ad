/* trackmem.c - the programs' tracks in allocated memory (see trackmem.h). */
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "trackmem.h"

/* A new track of `segments` in fresh memory, into *t only on success. */
static int fresh(coaster_track *t, int segments)
{
    coaster_track_desc d;
    coaster_track n;
    size_t bytes;
    void *mem;
    memset(&d, 0, sizeof d);
    d.segments = segments < 1 ? 1 : segments;
    bytes = coaster_track_bytes(&d);
    if (!bytes || !(mem = malloc(bytes))) return -1;
    if (coaster_track_init(&n, mem, bytes, &d, NULL) != COASTER_OK) {
        free(mem);
        return -1;
    }
    *t = n;
    return 0;
}

int trackmem_init(coaster_track *t, int segments)
{
    void *old = coaster_track_memory(t);
    if (fresh(t, segments) != 0) return -1;
    free(old);
    return 0;
}

void trackmem_free(coaster_track *t)
{
    free(coaster_track_memory(t));
    memset(t, 0, sizeof *t);
}

/* dst <- src in memory of `segments`. */
static int copy_sized(coaster_track *dst, const coaster_track *src, int segments)
{
    coaster_track n;
    void *old = coaster_track_memory(dst);
    if (fresh(&n, segments) != 0) return -1;
    if (coaster_track_copy(&n, src, NULL) != COASTER_OK) {
        free(coaster_track_memory(&n));
        return -1;
    }
    *dst = n;
    free(old);
    return 0;
}

int trackmem_grow(coaster_track *t, int segments)
{
    int have = coaster_track_sizes(t).segments;
    if (have >= segments) return 0;
    return copy_sized(t, t, segments > 2 * have ? segments : 2 * have);
}

int trackmem_assign(coaster_track *dst, const coaster_track *src)
{
    if (dst == src) return 0;
    return copy_sized(dst, src, src->count);
}

void trackmem_init_or_die(coaster_track *t, int segments)
{
    if (trackmem_init(t, segments) != 0) cli_die(EXIT_RUNTIME, "out of memory for a track of %d segments", segments);
}

void trackmem_assign_or_die(coaster_track *dst, const coaster_track *src)
{
    if (trackmem_assign(dst, src) != 0) cli_die(EXIT_RUNTIME, "out of memory for a track of %d segments", src->count);
}
