/* table.c - evaluation of a built track and look-ups in its arc-length table. */
#include <math.h>
#include "curve.h"


/* What was wrong with a query's arguments, once the inline check below found something. */
static coaster_result check_fail(const coaster_track *tr, int seg, int need, int ok, const char *bad, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(tr, need, st);
    if (r != COASTER_OK) return r;
    if (seg < 0 || seg >= tr->count) return coaster_priv_fail(st, COASTER_EINVAL, coaster_priv_at(0, seg), "no such segment");
    return ok ? COASTER_OK : coaster_priv_fail(st, COASTER_EINVAL, coaster_priv_at(0, seg), bad);
}

/* The entry check of a query: the track (built as far as `need`), the segment, then the call's
 * own arguments (`ok`, else `bad` says what was wrong). Inline, and a handful of compares when
 * all is well: a query is often a table read, which costs less than a call. */
COASTER_HOT_INLINE coaster_result check(const coaster_track *tr, int seg, int need, int ok, const char *bad, coaster_status *st)
{
    /* the capacities first: nothing else of a struct of other capacities may be read */
    if (tr && tr->magic_ == COASTER_PRIV_MAGIC &&
        ((tr->built_ >= need) & (tr->count <= tr->cap_) & (seg >= 0) & (seg < tr->count) & (ok != 0)))
        return COASTER_OK;
    return check_fail(tr, seg, need, ok, bad, st);
}
#define FRAMES COASTER_BUILT_FRAMES
#define TABLE COASTER_BUILT_TABLE
#define BAD_T COASTER_TEXT("NULL output, t outside [0, 1] or unknown parts")
#define BAD_D COASTER_TEXT("NULL output, a distance that is not finite or unknown parts")
#define PARTS (COASTER_POINT_ALL | COASTER_POINT_FAST)
typedef char frame_is_table_and_one[FRAMES == TABLE + 1 && COASTER_POINT_FRAME == 1 ? 1 : -1];

/* The cascade's tangent, or where the derivative vanishes the limit's direction; a segment
 * that is a single point borrows the one before it. */
static vec3 point_at(const coaster_track *tr, int seg, float t, vec3 *pos)
{
    vec3 tan;
    int k;
    coaster_priv_point(tr, seg, t, pos, &tan);
    if (v_dot(tan, tan) != 0.0f) return tan;
    tan = coaster_priv_unit_tangent(tr, seg, t);
    for (k = 1; k <= tr->count && v_dot(tan, tan) == 0.0f; k++)
        tan = coaster_priv_unit_tangent(tr, (seg + tr->count - k) % tr->count, 1.0f);
    return v_dot(tan, tan) != 0.0f ? tan : v3(1, 0, 0);
}

/* The parts of a point beyond position and tangent, only those asked for. */
static void fill_parts(const coaster_track *tr, int seg, float t, unsigned parts, coaster_point *out)
{
    const vec3 zero = v3(0, 0, 0), tan = out->tangent;
    out->up = out->lateral = out->curvature = zero;
    out->pitch = out->slope_k = 0.0f;
    if (parts & COASTER_POINT_FRAME) {
        out->up = coaster_priv_frame_up(tr, seg, t, tan);
        out->lateral = coaster_priv_normalize(v_cross(tan, out->up), v3(0, 0, 1));
    }
    if (parts & COASTER_POINT_CURVATURE) {
        vec3 d1, d2;
        coaster_priv_eval_raw(tr, seg, t, NULL, &d1, &d2);
        out->curvature = coaster_priv_curvature(d1, d2, tan);
    }
    if (parts & COASTER_POINT_PITCH) {
        out->pitch = coaster_priv_atan2(tan.y, COASTER_SQRTF(tan.x * tan.x + tan.z * tan.z));
        out->slope_k = coaster_priv_slope(tan);
    }
}

/* Position and tangent by the power basis (Horner), the tangent as point_at's where it vanishes. */
COASTER_HOT_INLINE vec3 horner(const coaster_track *tr, int seg, float t, vec3 *pos)
{
    vec3 d1;
    float l2;
    coaster_priv_eval_raw(tr, seg, t, pos, &d1, NULL);
    l2 = v_dot(d1, d1);
    if (l2 > 1e-30f) return v_scale(d1, 1.0f / COASTER_SQRTF(l2));
    return point_at(tr, seg, t, &d1);
}

/* The point at (seg, t) whose loop distance is d; with no part asked for, the parts' fields zeroed
 * here (a few stores, not fill_parts' call and branches: the lean query's common case). */
COASTER_HOT_INLINE void fill(const coaster_track *tr, int seg, float t, float d, unsigned parts, coaster_point *out)
{
    const vec3 zero = v3(0, 0, 0);
    out->segment = seg;
    out->t = t;
    out->distance = d;
    out->tangent = parts & COASTER_POINT_FAST ? horner(tr, seg, t, &out->pos) : point_at(tr, seg, t, &out->pos);
    if (parts & COASTER_POINT_ALL) {
        fill_parts(tr, seg, t, parts, out);
        return;
    }
    out->up = out->lateral = out->curvature = zero;
    out->slope_k = out->pitch = 0.0f;
}

void coaster_priv_fill_point(const coaster_track *tr, int seg, float t, unsigned parts, coaster_point *out)
{
    fill(tr, seg, t, coaster_priv_distance_of(tr, seg, t), parts, out);
}

static float find(const coaster_track *tr, float distance, int *seg, float *t);

/* The query by loop distance (its own function: the common query by (segment, t) stays short). */
static coaster_result point_by_distance(const coaster_track *track, float distance, unsigned parts, coaster_point *out,
                                        coaster_status *st)
{
    int seg;
    float u, d;
    coaster_result r = check(track, 0, TABLE + (int)(parts & COASTER_POINT_FRAME),
                             out && f_finite(distance) && !(parts & ~PARTS), BAD_D, st);
    if (r != COASTER_OK) return r;
    d = find(track, distance, &seg, &u);
    fill(track, seg, u, d, parts, out);
    return COASTER_OK;
}

coaster_result coaster_track_point(const coaster_track *track, int segment, float t, unsigned parts, coaster_point *out,
                                   coaster_status *st)
{
    coaster_result r;
    if (segment == COASTER_BY_DISTANCE) return point_by_distance(track, t, parts, out, st);
    /* FRAMES is TABLE + 1 and COASTER_POINT_FRAME is 1: the build needed, without a branch */
    r = check(track, segment, TABLE + (int)(parts & COASTER_POINT_FRAME), out && t >= 0.0f && t <= 1.0f && !(parts & ~PARTS),
              BAD_T, st);
    if (r == COASTER_OK) fill(track, segment, t, coaster_priv_distance_of(track, segment, t), parts, out);
    return r;
}

coaster_result coaster_track_table(const coaster_track *track, int segment, coaster_table *out, coaster_status *st)
{
    coaster_result r = check(track, segment, TABLE, out != NULL, COASTER_TEXT("NULL output"), st);
    if (r != COASTER_OK) return r;
    out->x = coaster_priv_pos(track, segment, 0);
    out->y = coaster_priv_pos(track, segment, 1);
    out->z = coaster_priv_pos(track, segment, 2);
    out->tx = coaster_priv_tan(track, segment, 0);
    out->ty = coaster_priv_tan(track, segment, 1);
    out->tz = coaster_priv_tan(track, segment, 2);
    out->arc = coaster_priv_arc(track, segment);
    out->start = track->seg_start_[segment];
    out->count = track->steps_;
    return COASTER_OK;
}

/* The span i with arc[i] <= local < arc[i + 1], given 0 <= local < arc[LAST], from a guess j: the
 * guess bracketed by doubling steps from it, then halved, so the cost follows how wrong the guess
 * was, not how many samples lie between (a car crosses hundreds a tick on a fine table). */
int coaster_priv_span_near(const float *arc, int last, int j, float local)
{
    int lo = 0, hi = last, step; /* arc[lo] <= local < arc[hi] */
    for (step = 1; j > 0 && arc[j] > local; step *= 2) { /* the guess is past it */
        hi = j;
        j = j > step ? j - step : 0;
    }
    lo = j;
    for (step = 1; lo + step < hi && arc[lo + step] <= local; step *= 2) lo += step; /* short of it */
    if (lo + step < hi) hi = lo + step;
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (arc[mid] <= local) lo = mid; else hi = mid;
    }
    return lo;
}

int coaster_priv_span_from(const float *arc, int last, int from, float local)
{
    int j;
    if (arc[from + 1] > local) return from;
    j = coaster_priv_span_guess(arc, last, from + 1, local);
    return arc[j] <= local && local < arc[j + 1] ? j : coaster_priv_span_near(arc, last, j, local);
}

/* t for a segment-local arc length; *hint is a sample index to search from (-1: none, then the
 * first guess is as if the arc length grew evenly along the segment, refined by two secant steps). */
static float local_t(const coaster_track *tr, int seg, float local, int *hint)
{
    const float *arc = coaster_priv_arc(tr, seg);
    int i, last = tr->steps_ - 1;
    if (local <= 0.0f) { if (hint) *hint = 0; return 0.0f; }
    if (local >= arc[last]) { if (hint) *hint = last - 1; return 1.0f; }
    if (hint && *hint >= 0 && *hint < last && arc[*hint] <= local) i = coaster_priv_span_from(arc, last, *hint, local);
    else if (hint && *hint > 0 && *hint < last) i = coaster_priv_span_near(arc, last, *hint, local); /* behind it */
    else {
        float f = local * (tr->last_ / arc[last]);
        i = f < (float)(last - 1) ? (int)f : last - 1;
        i = coaster_priv_span_guess(arc, last, coaster_priv_span_guess(arc, last, i, local), local);
        i = coaster_priv_span_near(arc, last, i, local);
    }
    if (hint) *hint = i;
    return coaster_priv_span_t(tr, arc, i, local);
}

/* d wrapped into [0, len) by whole laps, exactly, as fmodf would but setting no errno (the
 * ride's start, the look-ups and the bank agree): len 2^k is subtracted for falling k, each
 * subtraction exact (Sterbenz) because the rest stays below twice the multiple. Not finite: 0. */
float coaster_priv_wrap_float(float d, float len)
{
    float r, m;
    if (d >= 0.0f && d < len) return d;
    if (!(d - d == 0.0f) || !(len > 0.0f)) return 0.0f;
    r = d < 0.0f ? -d : d;
    for (m = len; m <= r * 0.5f;) m *= 2.0f;
    for (; m >= len; m *= 0.5f)
        if (r >= m) r -= m;
    if (d < 0.0f && r > 0.0f) r = len - r;
    return r < len ? r : 0.0f;
}

static float wrap(const coaster_track *tr, float d)
{
    return d >= 0.0f && d < tr->length_ ? d : coaster_priv_wrap_float(d, tr->length_);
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

/* (segment, t) of a loop distance, wrapped into [0, length). */
static float find(const coaster_track *tr, float distance, int *seg, float *t)
{
    float d = wrap(tr, distance);
    *seg = find_segment(tr, d);
    *t = local_t(tr, *seg, d - tr->seg_start_[*seg], NULL);
    return d;
}

void coaster_priv_point_at_distance(const coaster_track *tr, float distance, unsigned parts, coaster_point *out)
{
    int seg;
    float t, d = find(tr, distance, &seg, &t);
    coaster_priv_fill_point(tr, seg, t, parts, out);
    out->distance = d;
}

/* The cursor's walk (the ride's look-up): from the segment and sample it was at, usually zero or
 * one segment along; the track is the ride's own, already checked. */
void coaster_priv_cursor_find(const coaster_track *track, int *cseg, int *csample, float distance, int *segment, float *t)
{
    int seg, guard;
    float d;
    if (!f_finite(distance)) return;
    d = wrap(track, distance);
    seg = *cseg;
    if (seg < 0 || seg >= track->count) { seg = 0; *csample = 0; }
    for (guard = 0; guard <= track->count; guard++) {
        if (d < track->seg_start_[seg]) seg = seg > 0 ? seg - 1 : track->count - 1;
        else if (d >= track->seg_start_[seg + 1] && seg + 1 < track->count) seg++;
        else break;
    }
    if (guard > track->count) seg = find_segment(track, d);
    if (seg != *cseg) *csample = d >= track->seg_start_[seg] + coaster_priv_arc(track, seg)[track->steps_ - 1] * 0.5f ? track->steps_ - 2 : 0;
    *cseg = seg;
    *t = local_t(track, seg, d - track->seg_start_[seg], csample);
    *segment = seg;
}
