/* smooth.c - C2 joints: the handles of a closed track moved so that, at every joint, the
 * curvature as well as the tangent carries on, the joint points kept (coaster-track smooth --c2).
 *
 * The segments are one cubic spline through the joint points in a global parameter u where
 * segment i spans an interval h_i of about its arc length (a uniform u would bend short
 * segments into loops). With m_i the spline's derivative in u at joint i, segment i's handles
 * are P_i + h_i m_i / 3 and P_(i+1) - h_i m_(i+1) / 3, and equal second derivatives at every
 * joint give, cyclically,
 *   h_i m_(i-1) + 2 (h_(i-1) + h_i) m_i + h_(i-1) m_(i+1)
 *       = 3 (h_i (P_i - P_(i-1)) / h_(i-1) + h_(i-1) (P_(i+1) - P_i) / h_i).
 * The system is strictly diagonally dominant (by 2 to 1), so Gauss-Seidel sweeps halve the
 * error at least each time: 80 of them leave it far below a float's resolution. In float, as
 * the rest of the library (a core without an FPU links no double arithmetic for it). Equal
 * derivatives in u make the tangent (C1) and the curvature vector (G2) continuous. */
#include <string.h>
#include "curve.h"

#define C2_SWEEPS 80

typedef struct c2_point { float v[3]; } c2_point;

static float dist3(vec3 a, vec3 b)
{
    vec3 d = v_sub(a, b);
    return COASTER_SQRTF(v_dot(d, d));
}

/* h_i: the mean of the chord and the control polygon, close to the arc length. 0 if none. */
static float interval(const vec3 *cp)
{
    float poly = dist3(cp[0], cp[1]) + dist3(cp[1], cp[2]) + dist3(cp[2], cp[3]);
    return 0.5f * (poly + dist3(cp[0], cp[3]));
}

/* Joint i's equation solved for m_i with its neighbours' current values. */
static void c2_sweep(const coaster_track *t, const float *h, c2_point *m)
{
    int i, k, n = t->count;
    for (i = 0; i < n; i++) {
        int p = (i + n - 1) % n, q = (i + 1) % n;
        const vec3 *a = &t->cp[p][0], *b = &t->cp[i][0], *c = &t->cp[q][0];
        for (k = 0; k < 3; k++) {
            float pa = k == 0 ? a->x : k == 1 ? a->y : a->z, pb = k == 0 ? b->x : k == 1 ? b->y : b->z;
            float pc = k == 0 ? c->x : k == 1 ? c->y : c->z;
            float rhs = 3.0f * (h[i] * (pb - pa) / h[p] + h[p] * (pc - pb) / h[i]);
            m[i].v[k] = (rhs - h[i] * m[p].v[k] - h[p] * m[q].v[k]) / (2.0f * (h[p] + h[i]));
        }
    }
}

static vec3 handle(vec3 p, const c2_point *m, float scale)
{
    return v3(p.x + scale * m->v[0], p.y + scale * m->v[1], p.z + scale * m->v[2]);
}

coaster_result coaster_track_make_c2(coaster_track *track, coaster_status *st)
{
    float *h;
    c2_point *m;
    int i, n;
    coaster_result r = coaster_track_close(track, st);
    if (r != COASTER_OK) return r;
    n = track->count;
    if (!track->work_) return coaster_priv_error(st, COASTER_EINVAL, "a prebuilt track cannot be written");
    h = track->work_; /* the build's working rows: 16 bytes a segment here, 96 at least are there */
    m = (c2_point *)(void *)(h + n);
    memset(m, 0, (size_t)n * sizeof *m);
    if (n < 2) return coaster_priv_error(st, COASTER_EINVAL, "C2 joints need two segments at least");
    for (i = 0; i < n; i++)
        if (!((h[i] = interval(track->cp[i])) > 1e-6f))
            return coaster_priv_fail(st, COASTER_EZEROLEN, coaster_priv_at(track->src_line[i], i), "segment has zero length");
    for (i = 0; i < C2_SWEEPS; i++) c2_sweep(track, h, m);
    for (i = 0; i < n; i++) {
        vec3 h1 = handle(track->cp[i][0], &m[i], h[i] / 3.0f), h2 = handle(track->cp[i][3], &m[(i + 1) % n], -h[i] / 3.0f);
        if (!coaster_priv_point_ok(h1) || !coaster_priv_point_ok(h2))
            return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(track->src_line[i], i),
                                     "a C2 handle would lie beyond 1e6");
    }
    for (i = 0; i < n; i++) {
        track->cp[i][1] = handle(track->cp[i][0], &m[i], h[i] / 3.0f);
        track->cp[i][2] = handle(track->cp[i][3], &m[(i + 1) % n], -h[i] / 3.0f);
    }
    track->built_ = 0;
    return COASTER_OK;
}
