/* track.c - the track's control points: adding, closing, smoothing, splitting and joining segments;
 * joints, sections and the read-only views of a built track. The whole build is build.c. */
#include <math.h>
#include <string.h>
#include "curve.h"

coaster_result coaster_track_add_segment(coaster_track *track, const coaster_vec3 cp[4], int lift,
                                         float lift_speed, coaster_status *st)
{
    int i;
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (!cp) return coaster_priv_error(st, COASTER_EINVAL, "NULL control points");
    if (track->count >= track->cap_) return coaster_priv_full(track, track->count, st);
    for (i = 0; i < 4; i++)
        if (!coaster_priv_point_ok(cp[i]))
            return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(0, track->count),
                                     "control point not finite or beyond 1e6");
    if (!(lift_speed >= 0.0f && lift_speed <= 100.0f))
        return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(0, track->count), "lift speed outside 0..100 m/s");
    memcpy(track->cp[track->count], cp, 4 * sizeof cp[0]);
    track->lift[track->count] = (unsigned char)(lift != 0);
    track->lift_speed[track->count] = lift_speed;
    track->src_line[track->count] = 0;
    track->bank_fixed[track->count] = 0;
    track->bank_deg[track->count] = 0.0f;
    memset(track->section[track->count], 0, sizeof track->section[0]);
    track->count++;
    track->built_ = 0;
    return COASTER_OK;
}

coaster_result coaster_track_close(coaster_track *track, coaster_status *st)
{
    int i;
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (track->count < 1) return coaster_priv_error(st, COASTER_EEMPTY, "track has no segments");
    for (i = 0; i < track->count; i++) track->cp[i][3] = track->cp[i + 1 < track->count ? i + 1 : 0][0]; /* no division: the M0 has none */
    track->built_ = 0;
    return COASTER_OK;
}

/* The handle the C1 rule moves at `joint` (coaster.h), *to getting where it goes. */
static vec3 *c1_handle(coaster_track *track, int joint, int flags, vec3 *to)
{
    int prev = (joint + track->count - 1) % track->count;
    vec3 j = track->cp[joint][0], *in = &track->cp[prev][2], *out = &track->cp[joint][1];
    vec3 din = v_sub(*in, j), dout = v_sub(*out, j);
    if ((flags & COASTER_C1_LONGER) && v_dot(din, din) > v_dot(dout, dout)) {
        *to = coaster_priv_mirror(j, *in); /* no outgoing handle: it follows the incoming one */
        return out;
    }
    *to = coaster_priv_mirror(j, *out);
    return in;
}

/* Every joint's new handle checked before any is written: a failure leaves the handles as they were. */
static coaster_result c1_joints(coaster_track *track, int from, int to, int flags, coaster_status *st)
{
    vec3 h;
    int i;
    if (flags & ~COASTER_C1_LONGER) return coaster_priv_error(st, COASTER_EINVAL, "unknown C1 flags");
    for (i = from; i < to; i++) {
        c1_handle(track, i, flags, &h);
        if (!coaster_priv_point_ok(h))
            return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(track->src_line[i], i),
                                     "a mirrored handle would lie beyond 1e6");
    }
    for (i = from; i < to; i++) *c1_handle(track, i, flags, &h) = h; /* joints share no handle */
    track->built_ = 0;
    return COASTER_OK;
}

coaster_result coaster_track_make_c1(coaster_track *track, coaster_status *st)
{
    coaster_result r = coaster_track_close(track, st);
    return r != COASTER_OK ? r : c1_joints(track, 0, track->count, 0, st);
}

coaster_result coaster_track_make_joint_c1(coaster_track *track, int joint, int flags, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (joint < 0 || joint >= track->count)
        return coaster_priv_failn(st, COASTER_EINVAL, coaster_priv_at(0, joint), "no such joint: ", joint, "");
    return c1_joints(track, joint, joint + 1, flags, st);
}

float coaster_track_length(const coaster_track *track)
{
    return coaster_priv_check_track(track, COASTER_BUILT_TABLE, NULL) == COASTER_OK ? track->length_ : 0.0f;
}

void coaster_track_bounds(const coaster_track *track, coaster_vec3 *min, coaster_vec3 *max)
{
    int ok = coaster_priv_check_track(track, COASTER_BUILT_TABLE, NULL) == COASTER_OK;
    if (min) *min = ok ? track->bbox_min_ : v3(0, 0, 0);
    if (max) *max = ok ? track->bbox_max_ : v3(0, 0, 0);
}

coaster_bank coaster_track_bank(const coaster_track *track)
{
    return coaster_priv_check_track(track, 0, NULL) == COASTER_OK ? track->bank_mode_ : COASTER_BANK_AUTO;
}

coaster_result coaster_track_joint(const coaster_track *track, int joint, coaster_joint *out, coaster_status *st)
{
    int prev;
    vec3 ti, to, d1, d2, ki, ko;
    float c;
    coaster_result r = coaster_priv_check_track(track, COASTER_BUILT_TABLE, st);
    if (r != COASTER_OK) return r;
    if (!out || joint < 0 || joint >= track->count) return coaster_priv_error(st, COASTER_EINVAL, "no such joint, or NULL out");
    prev = (joint + track->count - 1) % track->count;
    ti = coaster_priv_unit_tangent(track, prev, 1.0f);
    to = coaster_priv_unit_tangent(track, joint, 0.0f);
    coaster_priv_eval_raw(track, prev, 1.0f, NULL, &d1, &d2);
    ki = coaster_priv_curvature(d1, d2, ti);
    coaster_priv_eval_raw(track, joint, 0.0f, NULL, &d1, &d2);
    ko = coaster_priv_curvature(d1, d2, to);
    c = v_dot(ti, to);
    out->kink_deg = coaster_priv_atan2(coaster_priv_len(v_cross(ti, to)), c) * (180.0f / 3.14159265358979f);
    out->curvature_jump = coaster_priv_len(v_sub(ko, ki));
    out->line = track->src_line[joint];
    return COASTER_OK;
}

const char *coaster_section_name(coaster_section_kind kind)
{
    switch (kind) {
    case COASTER_SECTION_NONE: return "none";
    case COASTER_SECTION_BRAKE: return "brake";
    case COASTER_SECTION_STATION: return "station";
    case COASTER_SECTION_LAUNCH: return "launch";
    }
    return "unknown";
}

coaster_section_kind coaster_track_section_at(const coaster_track *track, int segment, float t, float *speed)
{
    float sp = 0.0f;
    int kind;
    if (speed) *speed = 0.0f;
    if (coaster_priv_check_track(track, 0, NULL) != COASTER_OK || segment < 0 || segment >= track->count ||
        !(t >= 0.0f && t <= 1.0f))
        return COASTER_SECTION_NONE;
    kind = coaster_priv_section(track, segment, t, &sp);
    if (speed) *speed = sp;
    return (coaster_section_kind)kind;
}

/* ---- splitting and joining segments (the public calls are build.c's: they rebuild) ---- */

void coaster_priv_get_segment(const coaster_track *tr, int s, coaster_priv_seg *out)
{
    memcpy(out->cp, tr->cp[s], sizeof out->cp);
    out->lift = tr->lift[s];
    out->lift_speed = tr->lift_speed[s];
    out->src_line = tr->src_line[s];
    out->bank_fixed = tr->bank_fixed[s];
    out->bank_deg = tr->bank_deg[s];
    memcpy(out->section, tr->section[s], sizeof out->section);
}

void coaster_priv_put_segment(coaster_track *tr, int s, const coaster_priv_seg *seg)
{
    memcpy(tr->cp[s], seg->cp, sizeof seg->cp);
    tr->lift[s] = seg->lift;
    tr->lift_speed[s] = seg->lift_speed;
    tr->src_line[s] = seg->src_line;
    tr->bank_fixed[s] = seg->bank_fixed;
    tr->bank_deg[s] = seg->bank_deg;
    memcpy(tr->section[s], seg->section, sizeof seg->section);
    tr->built_ = 0;
}

void coaster_priv_insert_segment(coaster_track *tr, int at, const coaster_priv_seg *seg)
{
    coaster_priv_seg move;
    int i;
    for (i = tr->count; i > at; i--) {
        coaster_priv_get_segment(tr, i - 1, &move);
        coaster_priv_put_segment(tr, i, &move);
    }
    coaster_priv_put_segment(tr, at, seg);
    tr->count++;
}

void coaster_priv_delete_segment(coaster_track *tr, int at)
{
    coaster_priv_seg move;
    int i;
    for (i = at; i + 1 < tr->count; i++) {
        coaster_priv_get_segment(tr, i + 1, &move);
        coaster_priv_put_segment(tr, i, &move);
    }
    tr->count--;
    tr->built_ = 0;
}

/* The sections over [a, b) of a segment, re-mapped onto a piece's [0, 1] (a section reaching b
 * reaches the piece's end); the rest of out zeroed. in and out may be the same. */
static void sections_part(const coaster_section *in, float a, float b, coaster_section *out)
{
    coaster_section src[COASTER_SECTIONS];
    int i, n = 0;
    memcpy(src, in, sizeof src);
    memset(out, 0, sizeof src);
    for (i = 0; i < COASTER_SECTIONS; i++) {
        coaster_section c = src[i];
        int to_end = c.to >= b;
        if (c.kind == COASTER_SECTION_NONE || !(c.to > a && c.from < b)) continue;
        c.from = c.from <= a ? 0.0f : (c.from - a) / (b - a);
        c.to = to_end ? 1.0f : (c.to - a) / (b - a);
        if (c.from < c.to) out[n++] = c; /* a sliver that rounding closed is dropped */
    }
}

void coaster_priv_split_halves(const coaster_track *tr, int s, float t, coaster_priv_seg half[2])
{
    int next = (s + 1) % tr->count;
    float w = t * t * (3.0f - 2.0f * t); /* the fixed rolls' smoothstep (bank.c) */
    coaster_priv_get_segment(tr, s, &half[0]);
    half[1] = half[0];
    coaster_bezier_split(tr->cp[s], t, half[0].cp, half[1].cp, NULL);
    sections_part(tr->section[s], 0.0f, t, half[0].section);
    sections_part(tr->section[s], t, 1.0f, half[1].section);
    half[1].src_line = 0; /* no line of the file holds it */
    /* the new joint: the roll there was between two fixed rolls, or blended into the mode's */
    half[1].bank_fixed = (unsigned char)(tr->bank_fixed[s] && tr->bank_fixed[next]);
    half[1].bank_deg = half[1].bank_fixed ? tr->bank_deg[s] + (tr->bank_deg[next] - tr->bank_deg[s]) * w : 0.0f;
}

/* Where the joint lies in the joined segment: a split at t leaves the handles either side of it
 * t : 1 - t of the derivative there, so their lengths give t back; the chords where a handle is
 * degenerate. Held to [0.02, 0.98] (the joined handles are at most 50 times as long). */
static float joint_t(const coaster_track *tr, int p, int s)
{
    float hi = coaster_priv_len(v_sub(tr->cp[p][3], tr->cp[p][2]));
    float ho = coaster_priv_len(v_sub(tr->cp[s][1], tr->cp[s][0])), t = 0.5f;
    if (hi > 1e-3f * ho && ho > 1e-3f * hi) {
        t = hi / (hi + ho);
    } else {
        hi = coaster_priv_len(v_sub(tr->cp[p][3], tr->cp[p][0]));
        ho = coaster_priv_len(v_sub(tr->cp[s][3], tr->cp[s][0]));
        if (hi + ho > 0.0f) t = hi / (hi + ho);
    }
    return t < 0.02f ? 0.02f : t > 0.98f ? 0.98f : t;
}

/* The sections of a (over [0, t)) and b (over [t, 1]) on one segment; a section the joint cut in
 * two (same kind and speed either side) is one again. Returns how many, or -1: too many. */
static int join_sections(const coaster_section *a, const coaster_section *b, float t, coaster_section *out)
{
    coaster_section all[2 * COASTER_SECTIONS];
    int i, n = 0, k;
    for (i = 0; i < COASTER_SECTIONS; i++)
        if (a[i].kind != COASTER_SECTION_NONE) {
            all[n] = a[i];
            all[n].from = a[i].from * t;
            all[n++].to = a[i].to >= 1.0f ? t : a[i].to * t;
        }
    for (i = 0; i < COASTER_SECTIONS; i++)
        if (b[i].kind != COASTER_SECTION_NONE) {
            coaster_section c = b[i];
            c.from = c.from <= 0.0f ? t : t + c.from * (1.0f - t);
            c.to = c.to >= 1.0f ? 1.0f : t + c.to * (1.0f - t);
            for (k = 0; k < n; k++) /* the other half of one the joint cut */
                if (all[k].to == t && c.from == t && all[k].kind == c.kind && all[k].speed == c.speed) break;
            if (k < n) all[k].to = c.to;
            else all[n++] = c;
        }
    for (i = k = 0; i < n; i++)
        if (all[i].from < all[i].to) all[k++] = all[i];
    if (k > COASTER_SECTIONS) return -1;
    memset(out, 0, COASTER_SECTIONS * sizeof *out);
    memcpy(out, all, (size_t)k * sizeof *out);
    return k;
}

coaster_result coaster_priv_join_pair(const coaster_track *tr, int s, coaster_priv_seg *out, coaster_status *st)
{
    int n = tr->count, p = (s + n - 1) % n, next = (s + 1) % n, i;
    float t = joint_t(tr, p, s);
    vec3 end = tr->cp[next][0];
    coaster_priv_seg joined;
    coaster_priv_get_segment(tr, p, &joined); /* the previous one's start, lift and bank */
    joined.cp[1] = v_add(joined.cp[0], v_scale(v_sub(tr->cp[p][1], tr->cp[p][0]), 1.0f / t));
    joined.cp[2] = v_add(end, v_scale(v_sub(tr->cp[s][2], tr->cp[s][3]), 1.0f / (1.0f - t)));
    joined.cp[3] = end;
    for (i = 1; i < 3; i++)
        if (!coaster_priv_point_ok(joined.cp[i]))
            return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(tr->src_line[s], s),
                                     "the joined segment's handle would lie beyond 1e6");
    if (join_sections(tr->section[p], tr->section[s], t, joined.section) < 0)
        return coaster_priv_failn(st, COASTER_ECAPACITY, coaster_priv_at(tr->src_line[s], s),
                                  "the joined segment would have more than ", COASTER_SECTIONS,
                                  " sections (COASTER_SECTIONS)");
    *out = joined;
    return COASTER_OK;
}
