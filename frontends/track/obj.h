/* obj.h - the track's rails, ties and supports as a Wavefront OBJ mesh (y up, metres, with
 * normals): the geometry the renderer draws (trackmesh.c), as quads "f v//vn", wound
 * counter-clockwise seen from outside, in groups "o rails", "o ties", "o supports". The same
 * track gives the same bytes. */
#ifndef COASTER_OBJ_H
#define COASTER_OBJ_H
#include <stddef.h>
#include "coaster.h"
#include "outfile.h"

typedef struct obj_counts { long vertices, normals, faces; } obj_counts;

/* Write the built track's mesh into o (the caller opens and commits it). 0, or -1 with a
 * message in err (not built; a write error). counts (what the file holds) may be NULL. */
int obj_export(const coaster_track *tr, outfile *o, obj_counts *counts, char *err, size_t errlen);
#endif
