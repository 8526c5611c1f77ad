/* trackmesh.h - the track's solid geometry (rails, ties, supports), GL-free: the renderer
 * draws it (scene_mesh.c) and coaster-track export --obj writes it (obj.c) from the same
 * calls, so the file is what the picture shows. y up, metres. */
#ifndef COASTER_TRACKMESH_H
#define COASTER_TRACKMESH_H
#include "coaster.h"
#include "supports.h"

/* The rails: two square tubes beside the centreline, raised along the track's up. */
#define TRACKMESH_RAIL_HALF 0.55f      /* centreline to a rail's centre, along lateral */
#define TRACKMESH_RAIL_RISE 0.2f       /* centreline to a rail's centre, along up */
#define TRACKMESH_RAIL_SIZE 0.07f      /* a rail's centre to its edges (the square's corners) */
#define TRACKMESH_SAMPLE_STEP 0.5f     /* metres between a rail's cross-sections */
#define TRACKMESH_RAIL_SAMPLES_MAX 20000 /* per rail strip: 160k vertices at most */
/* The ties: a box a metre, under and past both rails. */
#define TRACKMESH_TIES_MAX SUPPORTS_TIES_MAX /* supports.h: its candidates are the ties */
#define TRACKMESH_TIE_RISE 0.1f        /* centreline to a tie's centre, along up */
#define TRACKMESH_TIE_HALF_LONG (TRACKMESH_RAIL_HALF + 0.15f) /* along lateral */
#define TRACKMESH_TIE_HALF_THICK 0.05f /* along up */
#define TRACKMESH_TIE_HALF_WIDE 0.12f  /* along tangent */
/* The supports (supports.c places them): columns, arms, footings; half-extents. */
#define TRACKMESH_COLUMN_HALF 0.14f    /* a column's half-width (x and z); an arm runs this far past its ends */
#define TRACKMESH_ARM_HALF_HIGH 0.1f   /* an arm's half-height; its top is the column's top */
#define TRACKMESH_ARM_HALF_WIDE 0.12f
#define TRACKMESH_FOOTING_HALF 0.4f    /* a footing's half-width (x and z) */
#define TRACKMESH_FOOTING_HALF_HIGH 0.15f /* on the ground: 0.3 m high */

/* What the following primitives are: a colour to the renderer, a group to a file. */
typedef enum trackmesh_part { TRACKMESH_RAILS, TRACKMESH_TIES, TRACKMESH_POSTS, TRACKMESH_FOOTINGS } trackmesh_part;
/* STRIP: vertex pairs, consecutive pairs making a quad (GL_QUAD_STRIP);
 * QUADS: four vertices a quad (GL_QUADS). A normal holds for the vertices after it. */
typedef enum trackmesh_prim { TRACKMESH_STRIP, TRACKMESH_QUADS } trackmesh_prim;

typedef struct trackmesh_sink {
    void *ctx;
    void (*part)(void *ctx, trackmesh_part part);
    void (*begin)(void *ctx, trackmesh_prim prim);
    void (*normal)(void *ctx, coaster_vec3 n);
    void (*vertex)(void *ctx, coaster_vec3 p);
    void (*end)(void *ctx);
} trackmesh_sink;

/* The built track's rails (one STRIP per tube side), then one QUADS list of the ties, the
 * columns and arms, the footings; part() before each. Not reentrant (supports_place). */
void trackmesh_track(const coaster_track *tr, const trackmesh_sink *s);
/* A box of half-extent axes ax, ay, az about c: six faces of normal + four vertices, for a
 * QUADS list already begun; wound counter-clockwise from outside when (ax, ay, az) is
 * right-handed. */
void trackmesh_box(const trackmesh_sink *s, coaster_vec3 c, coaster_vec3 ax, coaster_vec3 ay, coaster_vec3 az);
#endif
