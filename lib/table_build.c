/* table_build.c - a segment's power-basis coefficients and its fixed-step table: the report's
 * de Casteljau points, their unit tangents and the arc length at every sample. */
#include <math.h>
#include "curve.h"

/* Power-major (each power's x, y, z and a zero), so the three coordinates' Horner steps are one
 * four-wide step where the core has one. */
static void build_coefficients(coaster_track *tr, int s)
{
    const vec3 *p = tr->cp[s];
    const float *a = &p[0].x, *b = &p[1].x, *c = &p[2].x, *d = &p[3].x;
    float(*o)[4] = tr->coef_[s], (*e)[4] = tr->dcoef_[s];
    int k;
    for (k = 0; k < 3; k++) {
        o[0][k] = a[k];
        o[1][k] = 3.0f * (b[k] - a[k]);
        o[2][k] = 3.0f * (c[k] - 2.0f * b[k] + a[k]);
        o[3][k] = d[k] - a[k] + 3.0f * (b[k] - c[k]);
        e[0][k] = o[1][k];
        e[1][k] = 2.0f * o[2][k];
        e[2][k] = 3.0f * o[3][k];
        e[3][k] = 6.0f * o[3][k];
    }
    o[0][3] = o[1][3] = o[2][3] = o[3][3] = e[0][3] = e[1][3] = e[2][3] = e[3][3] = 0.0f;
}

/* Points and tangents by the cascade of coaster_priv_point, written out per coordinate so the
 * loop has no branch and no carried dependency and vectorises (the outputs are parameters
 * because compilers honour restrict there). For the arc length it leaves in arc[] half a step
 * times the speed |p'| and in g[] its rate d|p'|/dt = p'' . tangent, with p''/6 = e0 + (e1 - e0) t.
 * Returns 1 if some sample's derivative vanished. */
/* The coefficients points() derives from the control points once, for every sample. */
typedef struct cubic { float a[3], b[3], c[3], d[3], e[3], f[3], half; } cubic;

/* Samples i0 .. i0 + count - 1 (count a constant where it is called: a loop of a known count is one
 * that gcc's default -O2 vectorises; over the run-time step count it would not). */
static inline int point_run(const cubic *q, int i0, int count, const float *restrict tt, float *restrict x,
                            float *restrict y, float *restrict z, float *restrict tx, float *restrict ty,
                            float *restrict tz, float *restrict arc, float *restrict g)
{
    int k, bad = 0;
    for (k = i0; k < i0 + count; k++) {
        float t = tt[k], dx, dy, dz, l2, inv;
        x[k] = coaster_priv_cascade(q->a[0], q->b[0], q->c[0], q->d[0], t, &dx);
        y[k] = coaster_priv_cascade(q->a[1], q->b[1], q->c[1], q->d[1], t, &dy);
        z[k] = coaster_priv_cascade(q->a[2], q->b[2], q->c[2], q->d[2], t, &dz);
        l2 = dx * dx + dy * dy + dz * dz;
        inv = 1.0f / COASTER_SQRTF(l2);
        tx[k] = dx * inv;
        ty[k] = dy * inv;
        tz[k] = dz * inv;
        arc[k] = (l2 * inv) * q->half;
        g[k] = 6.0f * (((q->e[0] + q->f[0] * t) * dx + (q->e[1] + q->f[1] * t) * dy + (q->e[2] + q->f[2] * t) * dz) * inv);
        bad |= !(l2 > 1e-30f);
    }
    return bad;
}

static int points(const vec3 *c, int n, const float *restrict tt, float *restrict x, float *restrict y, float *restrict z,
                  float *restrict tx, float *restrict ty, float *restrict tz, float *restrict arc, float *restrict g)
{
    cubic q;
    int k, i, bad = 0;
    q.half = 1.5f / (float)(n - 1); /* h/2 times the 3 of |p'| = 3 |bccd - abbc| */
    for (k = 0; k < 3; k++) {
        q.a[k] = (&c[0].x)[k], q.b[k] = (&c[1].x)[k], q.c[k] = (&c[2].x)[k], q.d[k] = (&c[3].x)[k];
        q.e[k] = q.a[k] - 2.0f * q.b[k] + q.c[k];
        q.f[k] = q.b[k] - 2.0f * q.c[k] + q.d[k] - q.e[k];
    }
    i = 0;
#ifndef __OPTIMIZE_SIZE__ /* -Os (a firmware): one loop, the smallest code; the same values */
    for (; i + 200 <= n; i += 200) bad |= point_run(&q, i, 200, tt, x, y, z, tx, ty, tz, arc, g); /* 1000 = 5 x 200 */
    for (; i + 8 <= n; i += 8) bad |= point_run(&q, i, 8, tt, x, y, z, tx, ty, tz, arc, g);
#endif
    return bad | point_run(&q, i, n - i, tt, x, y, z, tx, ty, tz, arc, g);
}

/* Where the derivative vanishes (coincident control points) the direction of travel is the
 * limit's, as the point queries take it, and the speed is zero. */
static void mend_points(coaster_track *tr, int s, float *g)
{
    int i;
    float *tx = coaster_priv_tan(tr, s, 0), *arc = coaster_priv_arc(tr, s);
    for (i = 0; i < tr->steps_; i++) {
        vec3 p, tan;
        float t = (float)i / tr->last_;
        coaster_priv_point(tr, s, t, &p, &tan);
        if (v_dot(tan, tan) != 0.0f) continue;
        tan = coaster_priv_unit_tangent(tr, s, t);
        tx[i] = tan.x;
        tx[i + tr->steps_] = tan.y;
        tx[i + 2 * tr->steps_] = tan.z;
        arc[i] = g[i] = 0.0f;
    }
}

/* Arc length at every sample: the trapezoid rule on the speed with the Euler-Maclaurin end
 * correction -h^2/12 (g(t) - g(0)), which leaves an error of order h^4 (1e-10 m on the
 * default track). arc[] comes in holding h/2 |p'|; the running sum is a float pair (no double
 * code on a core without one), advanced eight samples at a time (one carried pair-add per
 * eight: 1.27 -> 1.10 ns a sample against four), so the float error is about the last rounding;
 * held non-decreasing. */
#define BLOCK 8
static inline void arc_block(float *restrict arc, const float *restrict g, int i, int n, float corr, float *hi, float *lo,
                             float *prev, float *last)
{
    float part[BLOCK], p = 0.0f;
    int k;
    for (k = 0; k < n; k++) {
        p += *prev + arc[i + k];
        *prev = arc[i + k];
        part[k] = p;
    }
    for (k = 0; k < n; k++) {
        float a = (*hi + (*lo + part[k])) - corr * (g[i + k] - g[0]);
        *last = arc[i + k] = a > *last ? a : *last;
    }
    coaster_priv_pair_add(hi, lo, p);
}

/* corr: h^2 / 12 in float (as the double's rounding below 2365 steps, and no double code linked) */
static void integrate_arc(float *restrict arc, const float *restrict g, int n)
{
    float hi = 0.0f, lo = 0.0f, prev = arc[0], last = 0.0f, l = (float)(n - 1), corr = 1.0f / (12.0f * l * l);
    int i;
    arc[0] = 0.0f;
    for (i = 1; i + BLOCK <= n; i += BLOCK) arc_block(arc, g, i, BLOCK, corr, &hi, &lo, &prev, &last);
    if (i < n) arc_block(arc, g, i, n - i, corr, &hi, &lo, &prev, &last);
}

void coaster_priv_sample_ts(float *tt, int steps)
{
    const float last = (float)(steps - 1);
    int i = 0;
#ifndef __OPTIMIZE_SIZE__
    int k;
    for (; i + 8 <= steps; i += 8) /* blocks of a known count: vectorised at -O2 */
        for (k = 0; k < 8; k++) tt[i + k] = (float)(i + k) / last; /* the report's t, exactly */
#endif
    for (; i < steps; i++) tt[i] = (float)i / last;
}

/* g: room for d|p'|/dt at each sample, for the arc length's end correction. */
void coaster_priv_build_segment(coaster_track *tr, int s, const float *tt, float *g)
{
    build_coefficients(tr, s);
    if (points(tr->cp[s], tr->steps_, tt, coaster_priv_pos(tr, s, 0), coaster_priv_pos(tr, s, 1), coaster_priv_pos(tr, s, 2),
               coaster_priv_tan(tr, s, 0), coaster_priv_tan(tr, s, 1), coaster_priv_tan(tr, s, 2), coaster_priv_arc(tr, s), g))
        mend_points(tr, s, g);
    integrate_arc(coaster_priv_arc(tr, s), g, tr->steps_);
}
