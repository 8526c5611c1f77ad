/* table.c - evaluation of a built track and look-ups in its arc-length table. */
#include <math.h>
#include "internal.h"

#define LAST (COASTER_STEPS - 1)

void coaster_priv_fill_point(const coaster_track *tr, int seg, float t, coaster_point *out)
{
    vec3 p, d1, d2, tan, up;
    float run;
    coaster_priv_eval_raw(tr, seg, t, &p, &d1, &d2);
    tan = coaster_priv_unit_tangent(tr, seg, t);
    if (v_dot(tan, tan) == 0.0f) { /* a segment that is a single point: borrow a neighbour's */
        int s, k;
        for (k = 1; k <= tr->count && v_dot(tan, tan) == 0.0f; k++) {
            s = (seg + tr->count - k) % tr->count;
            tan = coaster_priv_unit_tangent(tr, s, 1.0f);
        }
        if (v_dot(tan, tan) == 0.0f) tan = v3(1, 0, 0);
    }
    out->segment = seg;
    out->t = t;
    coaster_track_distance_of(tr, seg, t, &out->distance);
    up = coaster_priv_frame_up(tr, seg, t, tan);
    out->pos = p;
    out->tangent = tan;
    out->up = up;
    out->lateral = coaster_priv_normalize(v_cross(tan, up), v3(0, 0, 1));
    out->curvature = coaster_priv_curvature(d1, d2, tan);
    run = sqrtf(tan.x * tan.x + tan.z * tan.z);
    out->pitch = coaster_priv_atan2(tan.y, run);
    out->slope_k = coaster_priv_slope(tan);
}

static int check(const coaster_track *tr, int seg) { return coaster_priv_caps_ok(tr) && tr->built_ && seg >= 0 && seg < tr->count; }

coaster_result coaster_track_eval(const coaster_track *track, int segment, float t, coaster_point *out)
{
    if (!check(track, segment) || !out || !(t >= 0.0f && t <= 1.0f)) return COASTER_EINVAL;
    coaster_priv_fill_point(track, segment, t, out);
    return COASTER_OK;
}

coaster_result coaster_track_sample(const coaster_track *track, int segment, int i, coaster_point *out)
{
    if (!check(track, segment) || !out || i < 0 || i > LAST) return COASTER_EINVAL;
    coaster_priv_fill_point(track, segment, (float)i / (float)LAST, out);
    out->distance = track->seg_start_[segment] + track->arc_[segment][i];
    return COASTER_OK;
}

coaster_result coaster_track_distance_of(const coaster_track *track, int segment, float t, float *distance)
{
    float f, fr;
    int i;
    if (!check(track, segment) || !distance || !(t >= 0.0f && t <= 1.0f)) return COASTER_EINVAL;
    f = t * (float)LAST;
    i = (int)f;
    if (i >= LAST) i = LAST - 1;
    fr = f - (float)i;
    *distance = track->seg_start_[segment] + track->arc_[segment][i] +
                (track->arc_[segment][i + 1] - track->arc_[segment][i]) * fr;
    return COASTER_OK;
}

/* t for a segment-local arc length; *hint is a sample index to walk from
 * (-1: binary search). */
static float local_t(const coaster_track *tr, int seg, float local, int *hint)
{
    const float *arc = tr->arc_[seg];
    int i;
    if (local <= 0.0f) { if (hint) *hint = 0; return 0.0f; }
    if (local >= arc[LAST]) { if (hint) *hint = LAST - 1; return 1.0f; }
    if (hint && *hint >= 0 && *hint < LAST) {
        i = *hint;
        while (i < LAST - 1 && arc[i + 1] <= local) i++;
        while (i > 0 && arc[i] > local) i--;
    } else {
        int lo = 0, hi = LAST; /* arc[lo] <= local < arc[hi] */
        while (hi - lo > 1) {
            int mid = (lo + hi) / 2;
            if (arc[mid] <= local) lo = mid; else hi = mid;
        }
        i = lo;
    }
    if (hint) *hint = i;
    return coaster_priv_span_t(arc, i, local);
}

static float wrap(const coaster_track *tr, float d)
{
    if (d >= 0.0f && d < tr->length_) return d;
    d = fmodf(d, tr->length_);
    if (d < 0.0f) d += tr->length_;
    if (!(d < tr->length_)) d = 0.0f;
    return d;
}

static int find_segment(const coaster_track *tr, float d)
{
    int lo = 0, hi = tr->count; /* seg_start[lo] <= d < seg_start[hi] */
    while (hi - lo > 1) {
        int mid = (lo + hi) / 2;
        if (tr->seg_start_[mid] <= d) lo = mid; else hi = mid;
    }
    return lo;
}

coaster_result coaster_track_at_distance(const coaster_track *track, float distance, coaster_point *out)
{
    int seg;
    float t, d;
    if (!coaster_priv_caps_ok(track) || !track->built_ || !out || !f_finite(distance)) return COASTER_EINVAL;
    d = wrap(track, distance);
    seg = find_segment(track, d);
    t = local_t(track, seg, d - track->seg_start_[seg], NULL);
    coaster_priv_fill_point(track, seg, t, out);
    out->distance = d;
    return COASTER_OK;
}

coaster_result coaster_cursor_find(const coaster_track *track, coaster_cursor *cur, float distance,
                                   int *segment, float *t)
{
    int seg, guard;
    float d;
    if (!coaster_priv_caps_ok(track) || !track->built_ || !cur || !f_finite(distance)) return COASTER_EINVAL;
    d = wrap(track, distance);
    seg = cur->segment;
    if (seg < 0 || seg >= track->count) { seg = 0; cur->sample = 0; }
    /* walk to the segment holding d; normally zero or one step */
    for (guard = 0; guard <= track->count; guard++) {
        if (d < track->seg_start_[seg]) seg = seg > 0 ? seg - 1 : track->count - 1;
        else if (d >= track->seg_start_[seg + 1] && seg + 1 < track->count) seg++;
        else break;
    }
    if (guard > track->count) seg = find_segment(track, d);
    if (seg != cur->segment) cur->sample = d >= track->seg_start_[seg] + track->arc_[seg][LAST] * 0.5f ? LAST - 1 : 0;
    cur->segment = seg;
    {
        float tt = local_t(track, seg, d - track->seg_start_[seg], &cur->sample);
        if (segment) *segment = seg;
        if (t) *t = tt;
    }
    return COASTER_OK;
}
