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

/* up made perpendicular to t and unit; any perpendicular only if up was parallel to t */
static vec3 ortho_or_any(vec3 up, vec3 t)
{
    vec3 r = v_sub(up, v_scale(t, v_dot(up, t)));
    float l2 = v_dot(r, r);
    if (l2 > 1e-20f) return v_scale(r, 1.0f / sqrtf(l2));
    return any_perpendicular(t);
}

/* Position and unit tangent at key j; the slow, careful tangent only where d1 vanishes. */
static vec3 key_eval(const coaster_track *tr, int s, int j, vec3 prev, vec3 *pos)
{
    float t = (float)j / (float)(KEYS - 1), l2;
    vec3 d1;
    coaster_priv_eval_raw(tr, s, t, pos, &d1, NULL);
    l2 = v_dot(d1, d1);
    if (l2 > 1e-20f) return v_scale(d1, 1.0f / sqrtf(l2));
    d1 = coaster_priv_unit_tangent(tr, s, t);
    return v_dot(d1, d1) > 0.0f ? d1 : prev;
}


coaster_result coaster_priv_build_frames(coaster_track *tr)
{
    int s, j;
    vec3 x0, t0, r0, xp, tp, rp, r_end, t_first;
    float phi;
    t0 = key_eval(tr, 0, 0, v3(1, 0, 0), &x0);
    t_first = t0;
    r0 = fabsf(t0.y) < 0.999f ? ortho_or_any(v3(0, 1, 0), t0) : any_perpendicular(t0);
    xp = x0; tp = t0; rp = r0;
    for (s = 0; s < tr->count; s++) {
        for (j = 0; j < KEYS; j++) {
            vec3 x, t, r;
            float c1;
            if (s == 0 && j == 0) { tr->up_key[0][0] = r0; continue; }
            t = key_eval(tr, s, j, tp, &x);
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
            /* reflections keep r unit and normal to t up to rounding: tidy it every 4th key */
            if ((j & 3) == 0 || j == KEYS - 1 || c1 <= 1e-12f) r = ortho_or_any(r, t);
            tr->up_key[s][j] = r;
            xp = x; tp = t; rp = r;
        }
    }
    /* carry the last frame across the seam and measure the twist left over; frame_up
     * spreads it evenly by distance, so the loop's end meets its start */
    r_end = orthonormal_up(rotate_between(rp, tp, t_first), t_first, r0);
    phi = atan2f(v_dot(v_cross(r0, r_end), t_first), v_dot(r0, r_end));
    tr->twist = f_finite(phi) ? phi : 0.0f;
    return COASTER_OK;
}

vec3 coaster_priv_frame_up(const coaster_track *tr, int seg, float t, vec3 tangent, float distance)
{
    float f = t * (float)(KEYS - 1);
    int j = (int)f;
    vec3 up;
    if (j >= KEYS - 1) j = KEYS - 2;
    if (j < 0) j = 0;
    up = v_lerp(tr->up_key[seg][j], tr->up_key[seg][j + 1], f - (float)j);
    up = ortho_or_any(v_dot(up, up) > 1e-12f ? up : tr->up_key[seg][j], tangent);
    if (tr->twist != 0.0f && tr->length > 0.0f) {
        float a = -tr->twist * distance / tr->length, ca = cosf(a), sa = sinf(a);
        up = orthonormal_up(v_add(v_scale(up, ca), v_scale(v_cross(tangent, up), sa)), tangent, up);
    }
    return up;
}
