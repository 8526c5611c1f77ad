/* eval.c - evaluation of a built segment beyond the inline power basis: the direction of
 * travel where the derivative vanishes. The bottom layer: frames, tables and rides use it. */
#include "curve.h"

/* Unit direction of travel, defined even where the derivative vanishes
 * (coincident control points): the first non-zero higher derivative gives the
 * direction of the limit, with the sign that points forwards. */
vec3 coaster_priv_unit_tangent(const coaster_track *tr, int seg, float t)
{
    vec3 d1, d2, d3, zero = v3(0, 0, 0);
    const float tiny = 1e-20f, *c3 = tr->coef_[seg][3];
    coaster_priv_eval_raw(tr, seg, t, NULL, &d1, &d2);
    if (v_dot(d1, d1) > tiny) return coaster_priv_normalize(d1, zero);
    if (v_dot(d2, d2) > tiny) return coaster_priv_normalize(v_scale(d2, t < 0.5f ? 1.0f : -1.0f), zero);
    d3 = v3(c3[0], c3[1], c3[2]);
    if (v_dot(d3, d3) > tiny) return coaster_priv_normalize(d3, zero);
    return coaster_priv_normalize(v_sub(tr->cp[seg][3], tr->cp[seg][0]), zero);
}
