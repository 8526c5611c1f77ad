/* trackmem.h - the programs' tracks in memory they allocate (the library allocates none): each
 * sized to what it holds, grown when an edit or a load needs more room. */
#ifndef COASTER_TRACKMEM_H
#define COASTER_TRACKMEM_H
#include "coaster.h"

/* Set t up empty, holding `segments` (default steps and keys); t's old memory, if any, is freed.
 * 0, or -1 (out of memory, t untouched). */
int trackmem_init(coaster_track *t, int segments);
/* Free t's memory (nothing for a track never set up); t is then not set up. */
void trackmem_free(coaster_track *t);
/* Room for at least `segments`, the contents kept (doubling, so a run of edits costs little). */
int trackmem_grow(coaster_track *t, int segments);
/* dst a copy of src holding exactly src's segments (dst's old memory freed); 0 or -1. */
int trackmem_assign(coaster_track *dst, const coaster_track *src);
/* The same, or exit 1 with "out of memory". */
void trackmem_init_or_die(coaster_track *t, int segments);
void trackmem_assign_or_die(coaster_track *dst, const coaster_track *src);

#endif
