/* frame.c - rotation-minimizing frames by double reflection (Wang et al. 2008),
 * closed at the loop's seam by spreading the leftover twist evenly. */
#include <math.h>
#include "internal.h"

#define KEYS COASTER_FRAME_KEYS

/* Smallest rotation taking unit a to unit b, applied to v. */
static vec3 rotate_between(vec3 v, vec3 a, vec3 b)
{
    vec3 k = v_cross(a, b);
    float c = v_dot(a, b);
    if (c < -0.9999f) return v_sub(v, v_scale(a, 2.0f * v_dot(v, a))); /* reversal: mirror */
    return v_add(v_add(v_scale(v, c), v_cross(k, v)), v_scale(k, v_dot(k, v) / (1.0f + c)));
}

static vec3 orthonormal_up(vec3 up, vec3 t, vec3 fallback)
{
    vec3 r = v_sub(up, v_scale(t, v_dot(up, t)));
    return coaster_priv_normalize(r, fallback);
}

static vec3 any_perpendicular(vec3 t)
{
    vec3 a = fabsf(t.y) < 0.9f ? v3(0, 1, 0) : v3(1, 0, 0);
    return orthonormal_up(a, t, v3(0, 0, 1));
}

static vec3 key_tangent(const coaster_track *tr, int s, int j, vec3 prev)
{
    vec3 t = coaster_priv_unit_tangent(tr, s, (float)j / (float)(KEYS - 1));
    return v_dot(t, t) > 0.0f ? t : prev;
}

coaster_result coaster_priv_build_frames(coaster_track *tr)
{
    int s, j;
    vec3 x0, t0, r0, xp, tp, rp, r_end, t_first;
    float phi;
    coaster_priv_eval_raw(tr, 0, 0.0f, &x0, NULL, NULL);
    t0 = key_tangent(tr, 0, 0, v3(1, 0, 0));
    t_first = t0;
    r0 = fabsf(t0.y) < 0.999f ? orthonormal_up(v3(0, 1, 0), t0, v3(0, 0, 1)) : any_perpendicular(t0);
    xp = x0; tp = t0; rp = r0;
    for (s = 0; s < tr->count; s++) {
        for (j = 0; j < KEYS; j++) {
            vec3 x, t, r;
            float c1;
            if (s == 0 && j == 0) { tr->up_key[0][0] = r0; continue; }
            coaster_priv_eval_raw(tr, s, (float)j / (float)(KEYS - 1), &x, NULL, NULL);
            t = key_tangent(tr, s, j, tp);
            {
                vec3 v1 = v_sub(x, xp);
                c1 = v_dot(v1, v1);
                if (c1 > 1e-12f) {
                    vec3 rl = v_sub(rp, v_scale(v1, 2.0f * v_dot(v1, rp) / c1));
                    vec3 tl = v_sub(tp, v_scale(v1, 2.0f * v_dot(v1, tp) / c1));
                    vec3 v2 = v_sub(t, tl);
                    float c2 = v_dot(v2, v2);
                    r = c2 > 1e-20f ? v_sub(rl, v_scale(v2, 2.0f * v_dot(v2, rl) / c2)) : rl;
                } else {
                    r = rotate_between(rp, tp, t); /* joint or degenerate: no chord to reflect in */
                }
            }
            r = orthonormal_up(r, t, any_perpendicular(t));
            tr->up_key[s][j] = r;
            xp = x; tp = t; rp = r;
        }
    }
    /* carry the last frame across the seam and measure the twist left over */
    r_end = orthonormal_up(rotate_between(rp, tp, t_first), t_first, r0);
    phi = atan2f(v_dot(v_cross(r0, r_end), t_first), v_dot(r0, r_end));
    if (phi != 0.0f && tr->length > 0.0f) {
        tp = t_first;
        for (s = 0; s < tr->count; s++)
            for (j = 0; j < KEYS; j++) {
                float d, a, ca, sa;
                vec3 t, u;
                coaster_track_distance_of(tr, s, (float)j / (float)(KEYS - 1), &d);
                a = -phi * d / tr->length;
                t = key_tangent(tr, s, j, tp);
                tp = t;
                u = tr->up_key[s][j];
                ca = cosf(a);
                sa = sinf(a);
                tr->up_key[s][j] = orthonormal_up(v_add(v_scale(u, ca), v_scale(v_cross(t, u), sa)), t, u);
            }
    }
    return COASTER_OK;
}

vec3 coaster_priv_frame_up(const coaster_track *tr, int seg, float t, vec3 tangent)
{
    float f = t * (float)(KEYS - 1);
    int j = (int)f;
    vec3 up;
    if (j >= KEYS - 1) j = KEYS - 2;
    if (j < 0) j = 0;
    up = v_lerp(tr->up_key[seg][j], tr->up_key[seg][j + 1], f - (float)j);
    return orthonormal_up(up, tangent, orthonormal_up(tr->up_key[seg][j], tangent, any_perpendicular(tangent)));
}
