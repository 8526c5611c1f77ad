/* trackmesh.c - see trackmesh.h. The order of the calls is the renderer's (its golden
 * image depends on it): each tube side a strip, sample by sample; then ties, columns and
 * arms, footings. */
#include <math.h>
#include "trackmesh.h"
#include "supports.h"
#include "vec.h"

static void face(const trackmesh_sink *s, coaster_vec3 c, coaster_vec3 a, coaster_vec3 b, coaster_vec3 n) /* quad centred at c spanning +-a, +-b, facing n */
{
    s->normal(s->ctx, n);
    s->vertex(s->ctx, vec_sub(vec_sub(c, a), b));
    s->vertex(s->ctx, vec_sub(vec_add(c, a), b));
    s->vertex(s->ctx, vec_add(vec_add(c, a), b));
    s->vertex(s->ctx, vec_add(vec_sub(c, a), b));
}

void trackmesh_box(const trackmesh_sink *s, coaster_vec3 c, coaster_vec3 ax, coaster_vec3 ay, coaster_vec3 az)
{
    face(s, vec_add(c, ax), ay, az, vec_unit(ax)); face(s, vec_sub(c, ax), az, ay, vec_unit(vec_scale(ax, -1)));
    face(s, vec_add(c, ay), az, ax, vec_unit(ay)); face(s, vec_sub(c, ay), ax, az, vec_unit(vec_scale(ay, -1)));
    face(s, vec_add(c, az), ax, ay, vec_unit(az)); face(s, vec_sub(c, az), ay, ax, vec_unit(vec_scale(az, -1)));
}

/* Samples along the track: one per `step` metres, but never more than `cap`, so any valid
 * track (up to 1e6 m across) draws in bounded time and memory; a huge track is drawn
 * coarser, which at its size no screen can tell. */
static int samples(const coaster_track *tr, float step, int cap)
{
    float n = ceilf(coaster_track_length(tr) / step);
    return n < 1.0f ? 1 : n > (float)cap ? cap : (int)n;
}

static void rails(const coaster_track *tr, const trackmesh_sink *s)
{
    int n = samples(tr, TRACKMESH_SAMPLE_STEP, TRACKMESH_RAIL_SAMPLES_MAX), i, side, k;
    for (side = -1; side <= 1; side += 2) {
        /* a square tube: four strips, each following the track frame */
        for (k = 0; k < 4; k++) {
            s->begin(s->ctx, TRACKMESH_STRIP);
            for (i = 0; i <= n; i++) { /* the last sample is the first again: the loop closes */
                coaster_point p;
                coaster_vec3 c, d1, d2;
                float a0 = (float)k * 1.5707963f + 0.7853982f, a1 = a0 + 1.5707963f;
                coaster_track_point(tr, COASTER_BY_DISTANCE, (float)(i % n) * coaster_track_length(tr) / (float)n, COASTER_POINT_ALL, &p, NULL);
                c = vec_add(vec_add(p.pos, vec_scale(p.lateral, side * TRACKMESH_RAIL_HALF)), vec_scale(p.up, TRACKMESH_RAIL_RISE));
                d1 = vec_add(vec_scale(p.up, cosf(a0) * TRACKMESH_RAIL_SIZE), vec_scale(p.lateral, sinf(a0) * TRACKMESH_RAIL_SIZE));
                d2 = vec_add(vec_scale(p.up, cosf(a1) * TRACKMESH_RAIL_SIZE), vec_scale(p.lateral, sinf(a1) * TRACKMESH_RAIL_SIZE));
                s->normal(s->ctx, vec_unit(vec_add(d1, d2)));
                s->vertex(s->ctx, vec_add(c, d1));
                s->vertex(s->ctx, vec_add(c, d2));
            }
            s->end(s->ctx);
        }
    }
}

static void ties(const coaster_track *tr, const trackmesh_sink *s)
{
    float len = coaster_track_length(tr);
    int nties = len > (float)TRACKMESH_TIES_MAX ? TRACKMESH_TIES_MAX : (int)floorf(len), i; /* a tie a metre */
    s->part(s->ctx, TRACKMESH_TIES);
    for (i = 0; i < nties; i++) {
        coaster_point p;
        coaster_track_point(tr, COASTER_BY_DISTANCE, (float)i * len / (float)nties, COASTER_POINT_ALL, &p, NULL);
        trackmesh_box(s, vec_add(p.pos, vec_scale(p.up, TRACKMESH_TIE_RISE)), vec_scale(p.lateral, TRACKMESH_TIE_HALF_LONG),
                      vec_scale(p.up, TRACKMESH_TIE_HALF_THICK), vec_scale(p.tangent, TRACKMESH_TIE_HALF_WIDE));
    }
}

/* An offset support's arm: a beam under the track from the column's top to the carried point. */
static void arm(const trackmesh_sink *s, const support *sp)
{
    float y = sp->top_y - TRACKMESH_ARM_HALF_HIGH;
    coaster_vec3 a = vec_make(sp->foot_x, y, sp->foot_z), b = vec_make(sp->carried.x, y, sp->carried.z);
    coaster_vec3 run = vec_sub(b, a), dir = vec_unit(run);
    float half = 0.5f * vec_len(run) + TRACKMESH_COLUMN_HALF; /* into the column and past the centre */
    trackmesh_box(s, vec_scale(vec_add(a, b), 0.5f), vec_scale(dir, half), vec_make(0, TRACKMESH_ARM_HALF_HIGH, 0),
                  vec_make(-dir.z * TRACKMESH_ARM_HALF_WIDE, 0, dir.x * TRACKMESH_ARM_HALF_WIDE));
}

/* The supports (supports.c says where they stand): columns, arms and concrete footings. */
static void posts(const coaster_track *tr, const trackmesh_sink *s)
{
    static support sup[SUPPORTS_MAX];
    int n = supports_place(tr, sup, SUPPORTS_MAX, NULL), i;
    s->part(s->ctx, TRACKMESH_POSTS);
    for (i = 0; i < n; i++) {
        const support *sp = &sup[i];
        float half = 0.5f * (sp->top_y - sp->ground_y);
        trackmesh_box(s, vec_make(sp->foot_x, sp->ground_y + half, sp->foot_z), vec_make(TRACKMESH_COLUMN_HALF, 0, 0),
                      vec_make(0, half, 0), vec_make(0, 0, TRACKMESH_COLUMN_HALF));
        if (sp->offset) arm(s, sp);
    }
    s->part(s->ctx, TRACKMESH_FOOTINGS);
    for (i = 0; i < n; i++)
        trackmesh_box(s, vec_make(sup[i].foot_x, sup[i].ground_y + TRACKMESH_FOOTING_HALF_HIGH, sup[i].foot_z),
                      vec_make(TRACKMESH_FOOTING_HALF, 0, 0), vec_make(0, TRACKMESH_FOOTING_HALF_HIGH, 0),
                      vec_make(0, 0, TRACKMESH_FOOTING_HALF));
}

void trackmesh_track(const coaster_track *tr, const trackmesh_sink *s)
{
    s->part(s->ctx, TRACKMESH_RAILS);
    rails(tr, s);
    s->begin(s->ctx, TRACKMESH_QUADS);
    ties(tr, s);
    posts(tr, s);
    s->end(s->ctx);
}
