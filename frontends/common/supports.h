/* supports.h - where the track's supports (posts) stand, GL-free: the viewer, the renderer
 * and coaster-render --print-supports all take them from here, so they agree. */
#ifndef COASTER_SUPPORTS_H
#define COASTER_SUPPORTS_H
#include "coaster.h"

#define SUPPORTS_TIES_MAX 10000 /* ties drawn at most, a metre apart (trackmesh.c); a candidate at every 6th */
#define SUPPORTS_MAX 1700       /* a candidate every 6 m of at most SUPPORTS_TIES_MAX m drawn */
#define SUPPORT_SPACING 6       /* metres of track between candidates */
#define SUPPORT_CLEAR 1.5f      /* no column or arm nearer than this to another part's centreline */
#define SUPPORT_OWN 4.0f        /* track within this along the loop of the carried point is its own */

/* One support: a vertical column from (foot_x, ground_y, foot_z) up to top_y; when offset,
 * a horizontal arm at top_y from the column's top to the carried point (carried.x, carried.z). */
typedef struct support {
    float distance;             /* loop distance of the carried point */
    coaster_vec3 carried;       /* that point on the centreline */
    float foot_x, foot_z;       /* the column's foot */
    float ground_y, top_y;      /* the column's bottom (the ground, 0) and top (just under the track) */
    int offset;                 /* 1: the column stands beside the track, with an arm */
    float shift;                /* metres moved along the track from its candidate (0: not moved) */
} support;

typedef struct supports_stats {
    int candidates;             /* high, upward-facing points a candidate spacing apart */
    int placed, moved, offset;  /* placed; of them, moved along straight down; standing beside */
    int dropped;                /* candidates where nothing fitted */
} supports_stats;

/* Fill out[0..max) with the supports of a built track, in loop order; returns how many.
 * stats may be NULL. Uses a static sample buffer: not reentrant. */
int supports_place(const coaster_track *tr, support *out, int max, supports_stats *stats);
#endif
