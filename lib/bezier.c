/* bezier.c - de Casteljau evaluation of cubic curves and bicubic patches. */
#include <math.h>
#include "internal.h"

/* (1-t)a + t b rather than the report's a + (b-a)t: exact at both ends, so a
 * segment ends exactly where the next begins. */
static vec3 lerp2(vec3 a, vec3 b, float t)
{
    float s = 1.0f - t;
    return v3(s * a.x + t * b.x, s * a.y + t * b.y, s * a.z + t * b.z);
}

/* The report's ComputeBezier cascade; the derivatives fall out of its levels. */
static void casteljau(const vec3 cp[4], float t, vec3 *p, vec3 *d1, vec3 *d2)
{
    vec3 ab = lerp2(cp[0], cp[1], t), bc = lerp2(cp[1], cp[2], t), cd = lerp2(cp[2], cp[3], t);
    vec3 abbc = lerp2(ab, bc, t), bccd = lerp2(bc, cd, t);
    if (p) *p = lerp2(abbc, bccd, t);
    if (d1) *d1 = v_scale(v_sub(bccd, abbc), 3.0f);
    if (d2) *d2 = v_scale(v_add(v_sub(ab, v_scale(bc, 2.0f)), cd), 6.0f);
}

coaster_result coaster_bezier_eval(const coaster_vec3 cp[4], float t, coaster_vec3 *p,
                                   coaster_vec3 *d1, coaster_vec3 *d2)
{
    if (!cp || !(t >= 0.0f && t <= 1.0f)) return COASTER_EINVAL;
    casteljau(cp, t, p, d1, d2);
    return COASTER_OK;
}

coaster_result coaster_bezier_split(const coaster_vec3 cp[4], float t, coaster_vec3 left[4],
                                    coaster_vec3 right[4])
{
    vec3 ab, bc, cd, abbc, bccd, mid, c0, c3;
    if (!cp || !left || !right || !(t >= 0.0f && t <= 1.0f)) return COASTER_EINVAL;
    c0 = cp[0];
    c3 = cp[3];
    ab = lerp2(cp[0], cp[1], t);
    bc = lerp2(cp[1], cp[2], t);
    cd = lerp2(cp[2], cp[3], t);
    abbc = lerp2(ab, bc, t);
    bccd = lerp2(bc, cd, t);
    mid = lerp2(abbc, bccd, t);
    left[0] = c0; left[1] = ab; left[2] = abbc; left[3] = mid;
    right[0] = mid; right[1] = bccd; right[2] = cd; right[3] = c3;
    return COASTER_OK;
}

coaster_result coaster_patch_eval(const coaster_vec3 cp[16], float u, float v, coaster_vec3 *p,
                                  coaster_vec3 *du, coaster_vec3 *dv)
{
    vec3 rowp[4], rowd[4];
    int r;
    if (!cp || !(u >= 0.0f && u <= 1.0f) || !(v >= 0.0f && v <= 1.0f)) return COASTER_EINVAL;
    /* Each row along u, then the resulting column along v. */
    for (r = 0; r < 4; r++) casteljau(&cp[4 * r], u, &rowp[r], &rowd[r], NULL);
    casteljau(rowp, v, p, dv, NULL);
    if (du) casteljau(rowd, v, du, NULL, NULL);
    return COASTER_OK;
}
