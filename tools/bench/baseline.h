/* baseline.h - the hand-written baseline of `make bench`: what a competent engineer writes in
 * half an hour from the control points, without the library for the measured work. A plain
 * struct-of-arrays table (copied once from the library's), power-basis Horner evaluation, a
 * binary search by distance and a straightforward physics tick with the library's model. */
#ifndef COASTER_BENCH_BASELINE_H
#define COASTER_BENCH_BASELINE_H
#include "coaster.h"

/* The benchmarked track's sizes: the library's default capacity and steps. */
#define BASE_SEGMENTS 32
#define BASE_STEPS COASTER_STEPS
#define BASE_LAST (BASE_STEPS - 1)
#ifndef BENCH_NOINLINE
#if defined(__GNUC__)
#define BENCH_NOINLINE __attribute__((noinline))
#else
#define BENCH_NOINLINE
#endif
#endif

/* The table: position, unit tangent and loop distance at each sample, one array each. */
extern float base_x[BASE_SEGMENTS][BASE_STEPS], base_y[BASE_SEGMENTS][BASE_STEPS], base_z[BASE_SEGMENTS][BASE_STEPS];
extern float base_tx[BASE_SEGMENTS][BASE_STEPS], base_ty[BASE_SEGMENTS][BASE_STEPS], base_tz[BASE_SEGMENTS][BASE_STEPS];
extern float base_dist[BASE_SEGMENTS][BASE_STEPS];

/* The plain indexed read, inline as anyone would write it. */
static inline void base_read(int seg, int i, coaster_point *out)
{
    out->pos.x = base_x[seg][i];
    out->pos.y = base_y[seg][i];
    out->pos.z = base_z[seg][i];
    out->tangent.x = base_tx[seg][i];
    out->tangent.y = base_ty[seg][i];
    out->tangent.z = base_tz[seg][i];
    out->distance = base_dist[seg][i];
}

/* Copy the built track's table and sections, derive the power-basis coefficients. */
void base_setup(const coaster_track *tr, const coaster_ride_desc *desc);
/* Position, unit tangent and loop distance at (seg, t): coaster_track_point's with parts 0 (the other fields left as they are). */
void base_eval(int seg, float t, coaster_point *out);
/* The same at a loop distance in [0, length): coaster_track_point's by distance. */
void base_at_distance(float d, coaster_point *out);

/* A physics ride: energy per unit mass in double, the distance in double, a (segment, sample)
 * cursor; the desc's min_speed is not modelled (the default ride has none). */
typedef struct base_ride {
    double dist, energy;
    float speed, t;
    int seg, i;
    coaster_vec3 tan, curv;
    int stalled; /* the car could not go on (turning round is not modelled) */
} base_ride;
void base_ride_start(base_ride *r);
void base_tick(base_ride *r);
#endif
