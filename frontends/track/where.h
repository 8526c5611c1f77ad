/* where.h - where a segment of a loaded track is written: "file:line" of its first point, or
 * "--random SEED, segment S" for a random track, as messages name places. */
#ifndef COASTER_TRACK_WHERE_H
#define COASTER_TRACK_WHERE_H
#include "cli.h"

/* The place of `segment` (static buffer, valid until the next call). */
const char *where_segment(const cli_track_opts *o, const coaster_track *t, int segment);
#endif
