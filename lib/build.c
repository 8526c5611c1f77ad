/* build.c - the whole track built from its control points: the fixed-step tables, then the
 * frames and their bank (which rides the track: bank.c); and the edits that rebuild: a point moved,
 * a segment split or removed (track.c does their points and sections). */
#include <string.h>
#include "curve.h"

/* The same bits (a joint must be exact; -0 is not 0 here, as memcmp had it), word by word. */
static int same_point(const vec3 *a, const vec3 *b)
{
    uint32_t x[3], y[3];
    memcpy(x, a, sizeof x);
    memcpy(y, b, sizeof y);
    return x[0] == y[0] && x[1] == y[1] && x[2] == y[2];
}

/* The first segment that does not begin where the one before it ends, or -1 (a loop). */
static int open_joint(const coaster_track *tr)
{
    int k;
    for (k = 1; k <= tr->count; k++) { /* segment 1 first: the seam is checked last */
        int s = k < tr->count ? k : 0; /* no division: the M0 has none */
        if (!same_point(&tr->cp[k - 1][3], &tr->cp[s][0])) return s;
    }
    return -1;
}

/* A float's bits as an integer in the float's order (finite values; -0 below +0): the magnitude,
 * its bits flipped for a negative float. Only values below 2^31 change type, so every step is
 * defined C. Integer minima and maxima vectorise where a float compare-and-select does not. */
static inline int32_t order_key(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return (int32_t)(u & 0x7fffffffu) ^ -(int32_t)(u >> 31);
}

static inline float key_float(int32_t k)
{
    int32_t neg = k < 0;
    uint32_t u = (uint32_t)(k ^ -neg) | ((uint32_t)neg << 31);
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

/* The centreline's box widened to hold segment s's samples: all three coordinates in one pass,
 * six running bounds side by side (one sample at a time, branching, it was a third of the table
 * build). */
static inline void widen_run(const float *x, const float *y, const float *z, int i0, int count, int32_t b[6])
{
    int32_t a0 = b[0], a1 = b[1], a2 = b[2], b0 = b[3], b1 = b[4], b2 = b[5];
    int k;
    for (k = i0; k < i0 + count; k++) {
        int32_t p = order_key(x[k]), q = order_key(y[k]), r = order_key(z[k]);
        a0 = p < a0 ? p : a0, b0 = p > b0 ? p : b0;
        a1 = q < a1 ? q : a1, b1 = q > b1 ? q : b1;
        a2 = r < a2 ? r : a2, b2 = r > b2 ? r : b2;
    }
    b[0] = a0, b[1] = a1, b[2] = a2, b[3] = b0, b[4] = b1, b[5] = b2;
}

/* b: the box as order keys, lows then highs, widened by segment s's samples, in blocks of a known
 * count (what gcc's -O2 vectorises; a loop over the run-time step count it would not). */
static void widen(coaster_track *tr, int s, int32_t b[6])
{
    const float *x = coaster_priv_pos(tr, s, 0), *y = coaster_priv_pos(tr, s, 1), *z = coaster_priv_pos(tr, s, 2);
    int i = 0, n = tr->steps_;
#ifndef __OPTIMIZE_SIZE__ /* -Os (a firmware): one loop, the smallest code; the same box */
    for (; i + 200 <= n; i += 200) widen_run(x, y, z, i, 200, b); /* 1000 = 5 x 200 */
    for (; i + 8 <= n; i += 8) widen_run(x, y, z, i, 8, b);
#endif
    widen_run(x, y, z, i, n - i, b);
}

/* The tables, in the working rows each sample's t (divided once per build) and its speed's rate. */
coaster_result coaster_track_build_table(coaster_track *track, coaster_status *st)
{
    float total = 0.0f, *tt, *g;
    int32_t box[6]; /* the box, as order_key: lows, highs */
    int s, i, same = 1;
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (!track->work_) return coaster_priv_error(st, COASTER_EINVAL, "a prebuilt track cannot be written");
    tt = coaster_priv_work(track, 0, (size_t)track->steps_), g = coaster_priv_work(track, 1, (size_t)track->steps_);
    if (track->count < 1) return coaster_priv_error(st, COASTER_EEMPTY, "track has no segments");
    for (s = 0; s < track->count; s++)
        for (i = 0; i < 4; i++) {
            if (!coaster_priv_point_ok(track->cp[s][i]))
                return coaster_priv_failn(st, COASTER_ERANGE, coaster_priv_at(track->src_line[s], s),
                                          "control point not finite or beyond 1e6 in segment ", s, "");
            if (!same_point(&track->cp[s][i], &track->cp[0][0])) same = 0;
        }
    if (same)
        return coaster_priv_fail(st, COASTER_EZEROLEN, coaster_priv_at(track->src_line[0], 0),
                                 "track has zero length (all control points coincide)");
    if ((s = open_joint(track)) >= 0)
        return coaster_priv_failn(st, COASTER_EOPEN, coaster_priv_at(track->src_line[s], s),
                                  "track is not closed: a segment does not begin where the one before ends at segment ",
                                  s, " (coaster_track_close joins them, as the report's SetupCurves)");
    for (i = 0; i < 3; i++) box[i] = box[i + 3] = order_key((&track->cp[0][0].x)[i]);
    coaster_priv_sample_ts(tt, track->steps_);
    for (s = 0; s < track->count; s++) {
        coaster_priv_build_segment(track, s, tt, g);
        track->seg_start_[s] = total;
        total += coaster_priv_arc(track, s)[track->steps_ - 1];
        widen(track, s, box); /* the centreline's bounds, at the table's samples */
    }
    track->bbox_min_ = v3(key_float(box[0]), key_float(box[1]), key_float(box[2]));
    track->bbox_max_ = v3(key_float(box[3]), key_float(box[4]), key_float(box[5]));
    track->seg_start_[track->count] = total;
    if (!(total > 1e-6f) || !f_finite(total)) {
        track->built_ = 0;
        return coaster_priv_fail(st, COASTER_EZEROLEN, coaster_priv_at(track->src_line[0], 0), "track has zero length");
    }
    track->length_ = total;
    track->built_ = COASTER_BUILT_TABLE;
    return COASTER_OK;
}

coaster_result coaster_track_build(coaster_track *track, coaster_status *st)
{
    coaster_result r = coaster_track_build_table(track, st);
    if (r != COASTER_OK) return r;
    coaster_priv_build_frames(track);
    coaster_priv_apply_bank(track);
    track->built_ = COASTER_BUILT_FRAMES;
    return COASTER_OK;
}

/* A built track's tables into a track of the same steps and keys. */
static void copy_tables(coaster_track *dst, const coaster_track *src, size_t n)
{
    size_t samples = n * (size_t)src->steps_;
    memcpy(dst->coef_, src->coef_, n * sizeof src->coef_[0]);
    memcpy(dst->dcoef_, src->dcoef_, n * sizeof src->dcoef_[0]);
    memcpy(dst->pos_, src->pos_, samples * 3u * sizeof(float));
    memcpy(dst->tan_, src->tan_, samples * 3u * sizeof(float));
    memcpy(dst->arc_, src->arc_, samples * sizeof(float));
    memcpy(dst->seg_start_, src->seg_start_, (n + 1u) * sizeof(float));
    memcpy(dst->up_key_, src->up_key_, n * (size_t)src->keys_ * sizeof(vec3));
    dst->length_ = src->length_;
    dst->twist_ = src->twist_;
    dst->bbox_min_ = src->bbox_min_;
    dst->bbox_max_ = src->bbox_max_;
    dst->built_ = src->built_;
}

/* Build again as far as it was built. */
static coaster_result rebuild(coaster_track *track, int level, coaster_status *st)
{
    return level == COASTER_BUILT_FRAMES ? coaster_track_build(track, st) : coaster_track_build_table(track, st);
}

static int target(vec3 *at[4], vec3 val[4], int k, vec3 *p, vec3 v)
{
    at[k] = p;
    val[k] = v;
    return k + 1;
}

/* The points a move of (segment, index) to pos changes (coaster.h), at[k] to go to val[k]: the
 * point, and a joint's other end and its two handles, or a handle's mirrored opposite. */
static int move_targets(coaster_track *track, int segment, int index, vec3 pos, int flags, vec3 *at[4], vec3 val[4])
{
    int n = track->count, prev = (segment + n - 1) % n, next = (segment + 1) % n;
    int k = target(at, val, 0, &track->cp[segment][index], pos);
    vec3 d = v_sub(pos, track->cp[segment][index]), *h;
    if (index == 0 || index == 3) {
        int other = index == 0 ? prev : next; /* the neighbour sharing the joint */
        k = target(at, val, k, &track->cp[other][3 - index], pos);
        h = &track->cp[segment][index == 0 ? 1 : 2];
        k = target(at, val, k, h, v_add(*h, d));
        h = &track->cp[other][index == 0 ? 2 : 1];
        k = target(at, val, k, h, v_add(*h, d));
    } else if (!(flags & COASTER_MOVE_BREAK)) {
        h = index == 1 ? &track->cp[prev][2] : &track->cp[next][1];
        k = target(at, val, k, h, coaster_priv_mirror(track->cp[segment][index == 1 ? 0 : 3], pos));
    }
    return k;
}

coaster_result coaster_track_move_point(coaster_track *track, int segment, int index, coaster_vec3 pos, int flags,
                                        coaster_status *st)
{
    vec3 *at[4], val[4], saved[4];
    int k, i, r, level;
    if ((r = coaster_priv_check_track(track, COASTER_BUILT_TABLE, st)) != COASTER_OK) return (coaster_result)r;
    if (segment < 0 || segment >= track->count || index < 0 || index > 3)
        return coaster_priv_fail(st, COASTER_EINVAL, coaster_priv_at(0, segment), "no such control point");
    if (flags & ~COASTER_MOVE_BREAK)
        return coaster_priv_fail(st, COASTER_EINVAL, coaster_priv_at(0, segment), "unknown move flags");
    if (!coaster_priv_point_ok(pos))
        return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(0, segment), "position not finite or beyond 1e6");
    k = move_targets(track, segment, index, pos, flags, at, val);
    for (i = 0; i < k; i++)
        if (!coaster_priv_point_ok(val[i]))
            return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(0, segment),
                                     "a handle moved with it would lie beyond 1e6: not moved");
    for (i = 0; i < k; i++) {
        saved[i] = *at[i];
        *at[i] = val[i];
    }
    level = track->built_;
    r = rebuild(track, level, st);
    if (r != COASTER_OK) {
        for (i = k; i-- > 0;) *at[i] = saved[i];
        rebuild(track, level, NULL);
    }
    return (coaster_result)r;
}

coaster_result coaster_track_split_segment(coaster_track *track, int segment, float t, coaster_status *st)
{
    coaster_priv_seg half[2], saved;
    int level;
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (segment < 0 || segment >= track->count)
        return coaster_priv_failn(st, COASTER_EINVAL, coaster_priv_at(0, segment), "no such segment: ", segment, "");
    if (!(t > 0.0f && t < 1.0f))
        return coaster_priv_fail(st, COASTER_EINVAL, coaster_priv_at(0, segment), "split t must be inside (0, 1)");
    if (track->count >= track->cap_) return coaster_priv_full(track, segment, st);
    level = track->built_;
    coaster_priv_get_segment(track, segment, &saved);
    coaster_priv_split_halves(track, segment, t, half);
    coaster_priv_put_segment(track, segment, &half[0]);
    coaster_priv_insert_segment(track, segment + 1, &half[1]);
    if (!level || (r = rebuild(track, level, st)) == COASTER_OK) return COASTER_OK; /* the same curve builds */
    coaster_priv_delete_segment(track, segment + 1);
    coaster_priv_put_segment(track, segment, &saved);
    rebuild(track, level, NULL);
    return r;
}

coaster_result coaster_track_remove_segment(coaster_track *track, int segment, coaster_status *st)
{
    coaster_priv_seg joined, saved[2]; /* the previous segment and the removed one, as they were */
    int level, prev;
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (segment < 0 || segment >= track->count)
        return coaster_priv_failn(st, COASTER_EINVAL, coaster_priv_at(0, segment), "no such segment: ", segment, "");
    if (track->count < 3)
        return coaster_priv_fail(st, COASTER_EINVAL, coaster_priv_at(0, segment),
                                 "a closed track keeps 2 segments at least (one would begin where it ends)");
    if ((r = coaster_priv_join_pair(track, segment, &joined, st)) != COASTER_OK) return r;
    level = track->built_;
    prev = (segment + track->count - 1) % track->count;
    coaster_priv_get_segment(track, prev, &saved[0]);
    coaster_priv_get_segment(track, segment, &saved[1]);
    coaster_priv_put_segment(track, prev, &joined);
    coaster_priv_delete_segment(track, segment);
    if (!level || (r = rebuild(track, level, st)) == COASTER_OK) return COASTER_OK;
    coaster_priv_insert_segment(track, segment, &saved[1]); /* e.g. the rest has zero length: put it back */
    coaster_priv_put_segment(track, prev, &saved[0]);
    rebuild(track, level, NULL);
    return r;
}

coaster_result coaster_track_copy(coaster_track *dst, const coaster_track *src, coaster_status *st)
{
    size_t n;
    coaster_result r;
    if ((r = coaster_priv_check_track(src, 0, st)) != COASTER_OK || (r = coaster_priv_check_track(dst, 0, st)) != COASTER_OK)
        return r;
    if (dst == src) return COASTER_OK;
    if (!dst->work_) return coaster_priv_error(st, COASTER_EINVAL, "a prebuilt track cannot be written");
    if (src->count > dst->cap_) return coaster_priv_full(dst, -1, st);
    n = (size_t)src->count;
    memcpy(dst->cp, src->cp, n * sizeof src->cp[0]);
    memcpy(dst->lift, src->lift, n);
    memcpy(dst->bank_fixed, src->bank_fixed, n);
    memcpy(dst->lift_speed, src->lift_speed, n * sizeof(float));
    memcpy(dst->bank_deg, src->bank_deg, n * sizeof(float));
    memcpy(dst->src_line, src->src_line, n * sizeof(int));
    memcpy(dst->section, src->section, n * sizeof src->section[0]);
    dst->count = src->count;
    dst->bank_mode_ = src->bank_mode_;
    dst->bank_ride_ = src->bank_ride_;
    dst->built_ = 0;
    if (!src->built_) return COASTER_OK;
    if (dst->steps_ != src->steps_ || dst->keys_ != src->keys_) return rebuild(dst, src->built_, st);
    copy_tables(dst, src, n);
    return COASTER_OK;
}
