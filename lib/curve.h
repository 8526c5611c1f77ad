/* curve.h - evaluating a segment, inline (the table build, the queries, the frames and the ride
 * all sample curves in their inner loops); not installed. */
#ifndef COASTER_CURVE_H
#define COASTER_CURVE_H
#include "internal.h"

/* The report's ComputeBezier for one coordinate, in its own order: Lerp(a, b, t) is
 * a + (b - a) t, which is not exact at t = 1, and the table keeps the report's points. *d is
 * bccd - abbc, a third of the derivative (scaling it would round the tangent differently). */
static inline float coaster_priv_cascade(float a, float b, float c, float d, float t, float *d3)
{
    float ab = a + (b - a) * t, bc = b + (c - b) * t, cd = c + (d - c) * t;
    float abbc = ab + (bc - ab) * t, bccd = bc + (cd - bc) * t;
    *d3 = bccd - abbc;
    return abbc + (bccd - abbc) * t;
}

/* Point and unit tangent of a built segment by that cascade; the tangent is zero where the
 * derivative vanishes (the caller then takes coaster_priv_unit_tangent). */
static inline void coaster_priv_point(const coaster_track *tr, int seg, float t, vec3 *p, vec3 *tan)
{
    const vec3 *c = tr->cp[seg];
    vec3 d;
    float l2;
    p->x = coaster_priv_cascade(c[0].x, c[1].x, c[2].x, c[3].x, t, &d.x);
    p->y = coaster_priv_cascade(c[0].y, c[1].y, c[2].y, c[3].y, t, &d.y);
    p->z = coaster_priv_cascade(c[0].z, c[1].z, c[2].z, c[3].z, t, &d.z);
    l2 = v_dot(d, d);
    *tan = l2 > 1e-30f ? v_scale(d, 1.0f / COASTER_SQRTF(l2)) : v3(0, 0, 0);
}

/* The lanes of a power-major row to work: all four where a vector unit does them in one step
 * (the fourth is 0), the three coordinates on a scalar core (the fourth would cost its work). */
#if defined(__SSE2__) || defined(__ARM_NEON) || defined(__ALTIVEC__) || defined(__VSX__)
#define COASTER_LANES 4
#else
#define COASTER_LANES 3
#endif

/* Power-basis evaluation of a built segment (Horner); inline, so a NULL output costs nothing.
 * Written per lane over the power-major rows, which a vectorising compiler makes one step for
 * the three coordinates; each lane's arithmetic is the scalar one, so every target agrees. */
static inline void coaster_priv_eval_raw(const coaster_track *tr, int seg, float t, vec3 *p, vec3 *d1, vec3 *d2)
{
    const float(*c)[4] = (const float(*)[4])tr->coef_[seg], (*e)[4] = (const float(*)[4])tr->dcoef_[seg];
    float a[4], b[4], q[4];
#define COASTER_LANE(k)                                                    \
    a[k] = c[0][k] + t * (c[1][k] + t * (c[2][k] + t * c[3][k])), \
    b[k] = e[0][k] + t * (e[1][k] + t * e[2][k]), q[k] = e[1][k] + t * e[3][k]
#if COASTER_LANES == 4
    int k;
    for (k = 0; k < 4; k++) COASTER_LANE(k); /* the loop is what the vectoriser makes one step of */
#else
    COASTER_LANE(0), COASTER_LANE(1), COASTER_LANE(2); /* written out: -Os keeps a loop a loop */
#endif
#undef COASTER_LANE
    if (p) *p = v3(a[0], a[1], a[2]);
    if (d1) *d1 = v3(b[0], b[1], b[2]);
    if (d2) *d2 = v3(q[0], q[1], q[2]);
}

/* Smallest rotation taking unit a to unit b, applied to v. */
static inline vec3 coaster_priv_rotate_between(vec3 v, vec3 a, vec3 b)
{
    vec3 k = v_cross(a, b);
    float c = v_dot(a, b);
    if (c < -0.9999f) return v_sub(v, v_scale(a, 2.0f * v_dot(v, a))); /* reversal: mirror */
    return v_add(v_add(v_scale(v, c), v_cross(k, v)), v_scale(k, v_dot(k, v) / (1.0f + c)));
}

/* The roll (radians, about tb) from frame (ua, ta) to (ub, tb): ua carried along the tangent's
 * turn without twist, against ub. Pitching round a loop is not roll. */
static inline float coaster_priv_roll_between(vec3 ua, vec3 ta, vec3 ub, vec3 tb)
{
    vec3 carried = coaster_priv_rotate_between(ua, ta, tb);
    return coaster_priv_atan2(v_dot(v_cross(carried, ub), tb), v_dot(carried, ub));
}

/* Curvature vector (towards the centre, 1/radius) from the second derivative, the unit
 * tangent and 1/|d1|^2; a cusp is held to a 1 mm radius. */
static inline vec3 coaster_priv_curvature_inv(vec3 d2, vec3 tan, float inv_s2)
{
    vec3 k = v_scale(v_sub(d2, v_scale(tan, v_dot(d2, tan))), inv_s2);
    float km = v_dot(k, k);
    return km > 1e6f ? v_scale(k, 1000.0f / COASTER_SQRTF(km)) : k;
}
static inline vec3 coaster_priv_curvature(vec3 d1, vec3 d2, vec3 tan)
{
    float s2 = v_dot(d1, d1);
    if (!(s2 > 1e-12f)) return v3(0, 0, 0);
    return coaster_priv_curvature_inv(d2, tan, 1.0f / s2);
}

/* Slope k = rise over horizontal run of a direction d, held to +-1e6 where d is vertical. */
static inline float coaster_priv_slope(vec3 d)
{
    float run = COASTER_SQRTF(d.x * d.x + d.z * d.z);
    return fabsf(d.y) < run * 1e6f ? d.y / run : (d.y >= 0.0f ? 1e6f : -1e6f);
}

/* t of a segment-local arc length within table span i (arc[i] <= local < arc[i + 1]). */
static inline float coaster_priv_span_t(const coaster_track *tr, const float *arc, int i, float local)
{
    float span = arc[i + 1] - arc[i];
    return ((float)i + (span > 0.0f ? (local - arc[i]) / span : 0.0f)) * tr->inv_last_;
}

/* Loop distance of (seg, t), linear between the table's samples. */
static inline float coaster_priv_distance_of(const coaster_track *tr, int seg, float t)
{
    const float *arc = coaster_priv_arc(tr, seg);
    float f = t * tr->last_, fr;
    int i = (int)f;
    if (i >= tr->steps_ - 1) i = tr->steps_ - 2;
    fr = f - (float)i;
    return tr->seg_start_[seg] + arc[i] + (arc[i + 1] - arc[i]) * fr;
}

/* The span holding a segment-local arc length (arc[i] <= local < arc[i + 1], 0 <= local < the
 * segment's length) from a guess j, bracketed by doubling steps from it and halved (table.c). */
int coaster_priv_span_near(const float *arc, int last, int j, float local);

/* The guess: where local would be if the arc length grew at the rate it does over span i. */
static inline int coaster_priv_span_guess(const float *arc, int last, int i, float local)
{
    float span = arc[i + 1] - arc[i], f = span > 0.0f ? (local - arc[i]) / span : 0.0f;
    if (!(f > (float)-i)) return 0; /* also where span is 0 and local below it: NaN-free */
    return f < (float)(last - 1 - i) ? i + (int)f : last - 1;
}

/* The same from a sample at or before it (arc[from] <= local < arc[LAST]), as a moving car has (table.c):
 * a car moves a sample or two a tick at the default steps, but hundreds on a fine table, where
 * the guess from the spacing is nearly always right; so the cost does not grow with the samples
 * crossed. */
int coaster_priv_span_from(const float *arc, int last, int from, float local);

#endif
