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
static void widen(coaster_track *tr, int s, int32_t lo[3], int32_t hi[3])
{
    const float *x = tr->pos_[s][0], *y = tr->pos_[s][1], *z = tr->pos_[s][2];
    int32_t a0 = lo[0], a1 = lo[1], a2 = lo[2], b0 = hi[0], b1 = hi[1], b2 = hi[2];
    int i;
    for (i = 0; i < COASTER_STEPS; i++) {
        int32_t p = order_key(x[i]), q = order_key(y[i]), r = order_key(z[i]);
        a0 = p < a0 ? p : a0, b0 = p > b0 ? p : b0;
        a1 = q < a1 ? q : a1, b1 = q > b1 ? q : b1;
        a2 = r < a2 ? r : a2, b2 = r > b2 ? r : b2;
    }
    lo[0] = a0, lo[1] = a1, lo[2] = a2, hi[0] = b0, hi[1] = b1, hi[2] = b2;
}

/* The tables, with room for each sample's t (divided once per build) and its speed's rate. */
static coaster_result build_table(coaster_track *track, float *tt, float *g, coaster_status *st)
{
    float total = 0.0f;
    int32_t lo[3], hi[3]; /* the box, as order_key */
    int s, i, same = 1;
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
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
    for (i = 0; i < 3; i++) lo[i] = hi[i] = order_key((&track->cp[0][0].x)[i]);
    coaster_priv_sample_ts(tt);
    for (s = 0; s < track->count; s++) {
        coaster_priv_build_segment(track, s, tt, g);
        track->seg_start_[s] = total;
        total += track->arc_[s][COASTER_STEPS - 1];
        widen(track, s, lo, hi); /* the centreline's bounds, at the table's samples */
    }
    track->bbox_min_ = v3(key_float(lo[0]), key_float(lo[1]), key_float(lo[2]));
    track->bbox_max_ = v3(key_float(hi[0]), key_float(hi[1]), key_float(hi[2]));
    track->seg_start_[track->count] = total;
    if (!(total > 1e-6f) || !f_finite(total)) {
        track->built_ = 0;
        return coaster_priv_fail(st, COASTER_EZEROLEN, coaster_priv_at(track->src_line[0], 0), "track has zero length");
    }
    track->length_ = total;
    track->built_ = COASTER_BUILT_TABLE;
    return COASTER_OK;
}

coaster_result coaster_track_build_table(coaster_track *track, coaster_status *st)
{
    float tt[COASTER_STEPS], g[COASTER_STEPS];
    return build_table(track, tt, g, st);
}

coaster_result coaster_track_build_with(coaster_track *track, coaster_build_work *work, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r == COASTER_OK)
        r = work ? build_table(track, work->u_.step_[0], work->u_.step_[1], st) : coaster_priv_error(st, COASTER_EINVAL, "NULL build scratch");
    if (r != COASTER_OK) return r;
    coaster_priv_build_frames(track, work);
    coaster_priv_apply_bank(track, work);
    track->built_ = COASTER_BUILT_FRAMES;
    return COASTER_OK;
}

coaster_result coaster_track_build(coaster_track *track, coaster_status *st)
{
    coaster_build_work work; /* on the stack: coaster_track_build_with takes the caller's */
    return coaster_track_build_with(track, &work, st);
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
    if (track->count >= COASTER_MAX_SEGMENTS)
        return coaster_priv_failn(st, COASTER_ECAPACITY, coaster_priv_at(0, segment), "more than ",
                                  COASTER_MAX_SEGMENTS, " segments (COASTER_MAX_SEGMENTS)");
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
