/* bank.c - the track's roll: the heartline angle that cancels the lateral load at
 * the ride's speed (auto), smoothed and rate-limited, and the designer's fixed
 * rolls from `bank` lines, applied to the upright base frames of frame.c. */
#include <string.h>
#include "physics.h"

#define DEG (3.14159265358979f / 180.0f)

const char *coaster_bank_name(coaster_bank mode)
{
    return mode == COASTER_BANK_NONE ? "none" : "auto";
}

coaster_result coaster_track_set_bank(coaster_track *track, coaster_bank mode, const coaster_ride_desc *ride, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (mode != COASTER_BANK_AUTO && mode != COASTER_BANK_NONE) return coaster_priv_error(st, COASTER_EINVAL, "not a coaster_bank");
    if (ride && (r = coaster_priv_desc_check(ride, st)) != COASTER_OK) return r;
    track->bank_mode_ = mode;
    if (ride) track->bank_ride_ = *ride; else memset(&track->bank_ride_, 0, sizeof track->bank_ride_);
    if (track->built_ == COASTER_BUILT_FRAMES) {
        coaster_priv_build_frames(track);
        coaster_priv_apply_bank(track);
    }
    return COASTER_OK;
}

coaster_result coaster_track_set_segment_bank(coaster_track *track, int segment, int fixed, float degrees, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (segment < 0 || segment >= track->count) return coaster_priv_fail(st, COASTER_EINVAL, coaster_priv_at(0, segment), "no such segment");
    if (fixed && !(degrees >= -3600.0f && degrees <= 3600.0f))
        return coaster_priv_fail(st, COASTER_ERANGE, coaster_priv_at(0, segment), "bank angle not within +-3600 degrees");
    track->bank_fixed[segment] = (unsigned char)(fixed != 0);
    track->bank_deg[segment] = fixed ? degrees : 0.0f;
    track->built_ = 0;
    return COASTER_OK;
}

static float key_t(const coaster_track *tr, int j) { return (float)j / (float)(tr->keys_ - 1); }

static float key_distance(const coaster_track *tr, int k)
{
    return coaster_priv_distance_of(tr, k / tr->keys_, key_t(tr, k % tr->keys_));
}

/* Metres from each key to the next round the loop. */
static void key_steps(const coaster_track *tr, int n, float *step)
{
    float first = key_distance(tr, 0), a = first;
    int k;
    for (k = 0; k < n; k++) {
        float b = k == n - 1 ? first + tr->length_ : key_distance(tr, k + 1); /* across the seam */
        step[k] = b > a ? b - a : 0.0f; /* a joint's two keys may round a hair apart */
        a = b;
    }
}

/* What the roll is computed from at every key, evaluated once per build (rows of the build's scratch). */
typedef struct key_geo { vec3 *tan, *curv; float *y; } key_geo;

/* Height (above the track's start), unit tangent and curvature vector at key k. */
static void key_sense(const coaster_track *tr, int k, const key_geo *g)
{
    vec3 d1, d2;
    coaster_priv_eval_raw(tr, k / tr->keys_, key_t(tr, k % tr->keys_), NULL, &d1, &d2);
    g->tan[k] = coaster_priv_unit_tangent(tr, k / tr->keys_, key_t(tr, k % tr->keys_));
    g->curv[k] = coaster_priv_curvature(d1, d2, g->tan[k]);
    g->y[k] = coaster_priv_height(tr, k / tr->keys_, key_t(tr, k % tr->keys_));
}

/* The ride's speed at every key: constant mode's speed, or the physics ride's energy
 * walked key to key for two laps from the ride's start (the second lap is kept). */
static void key_speeds(const coaster_track *tr, const coaster_ride_desc *d, int n, float *v, const float *step,
                       const key_geo *geo)
{
    int k0 = 0, i, k;
    float e = 0.0f, g = d->gravity, drag_per_kg = d->drag / d->mass;
    if (d->mode == COASTER_MODE_CONSTANT || (d->mode == COASTER_MODE_CLASSIC && coaster_priv_classic_constant(tr, d))) {
        for (i = 0; i < n; i++) v[i] = d->speed;
        return;
    }
    {
        float start = coaster_priv_wrap_float(d->start_distance, tr->length_); /* as the ride places the car */
        while (k0 < n - 1 && key_distance(tr, k0) < start) k0++;
    }
    for (i = 0, k = k0; i <= 2 * n; i++, k = k == n - 1 ? 0 : k + 1) {
        float y = geo->y[k], v2 = i == 0 ? d->start_speed * d->start_speed : 2.0f * (e - g * y);
        int added = 0;
        v2 = coaster_priv_powered_v2(tr, k / tr->keys_, key_t(tr, k % tr->keys_), d, v2, step[k ? k - 1 : n - 1], 1e30f, &added);
        if (!(v2 >= 0.0f)) v2 = 0.0f; /* a car that would not get here: bank it as standing */
        v[k] = COASTER_SQRTF(v2);
        e = 0.5f * v2 + g * y - coaster_priv_loss_per_m(d, drag_per_kg, geo->tan[k], geo->curv[k], v[k]) * step[k];
    }
}

/* Roll (radians) that puts the felt load a = v^2 kappa + g up through the seat. Where the seat
 * is light (a turning crest, airtime) the angle may pass 90 degrees when the load is mostly
 * sideways, up to COASTER_BANK_MAX; a load mostly along up (the top of a loop, an airtime
 * hill) is left alone: the floor on the vertical part, 0.5 g less twice the lateral, keeps
 * the angle from flipping over when the vertical load changes sign. */
static float heartline(const coaster_track *tr, int k, float v, float g, const key_geo *geo)
{
    vec3 tan = geo->tan[k], up = tr->up_key_[k], a;
    float aup, alat, floor_up, lim = COASTER_BANK_MAX * DEG, phi;
    a = v_add(v_scale(geo->curv[k], v * v), v3(0.0f, g, 0.0f));
    aup = v_dot(a, up);
    alat = v_dot(a, v_cross(tan, up));
    floor_up = 0.5f * g - 2.0f * (alat < 0.0f ? -alat : alat);
    phi = coaster_priv_atan2(alat, aup > floor_up ? aup : floor_up);
    return phi > lim ? lim : phi < -lim ? -lim : phi;
}

/* How far the base frame itself rolls from key k-1 to key k (radians, about the
 * tangent, against carrying the previous up along without twist): the smoothing
 * and the rate limit work on the rider's whole roll, base and bank together. */
static void base_roll(const coaster_track *tr, int n, float *delta, const key_geo *geo)
{
    int k;
    for (k = 0; k < n; k++) {
        int p = k ? k - 1 : n - 1;
        delta[k] = coaster_priv_roll_between(tr->up_key_[p], geo->tan[p],
                                             tr->up_key_[k], geo->tan[k]);
    }
}

/* Step i of a walk twice round the loop, forwards (dir 0) or backwards: key k, the key
 * nb before it in the walk, the edge between them (edge j joins key j to the next), and the
 * shift that re-expresses a roll at nb against k's base frame. */
COASTER_HOT_INLINE int walk_step(int n, const float *delta, int dir, int i, int *nb, int *edge, float *shift)
{
    int j = dir ? 2 * n - 1 - i : i, k = j >= n ? j - n : j;
    *nb = dir ? (k == n - 1 ? 0 : k + 1) : (k ? k - 1 : n - 1);
    *shift = dir ? delta[*nb] : -delta[k];
    *edge = dir ? k : *nb;
    return k;
}

/* Zero-phase smoothing (exponential, forwards then backwards, twice round the loop); alpha[j]
 * is edge j's weight, its metres over COASTER_BANK_SMOOTH_M plus them. */
static void smooth(int n, float *phi, const float *delta, const float *alpha)
{
    int dir, i, k, nb, edge;
    float shift;
    for (dir = 0; dir < 2; dir++) {
        float y = phi[dir ? 0 : n - 1];
        for (i = 0; i < 2 * n; i++) {
            k = walk_step(n, delta, dir, i, &nb, &edge, &shift);
            y += shift;
            y += (phi[k] - y) * alpha[edge];
            if (i >= n) phi[k] = y;
        }
    }
}

/* The smoothed angle, but never further from level than the raw one (nor across it): smoothing
 * damps the curvature's ripple, and must not carry a turn's bank onto the straight beside it. */
static float toward_level(float smoothed, float raw)
{
    if (smoothed > 0.0f && raw > 0.0f) return smoothed < raw ? smoothed : raw;
    if (smoothed < 0.0f && raw < 0.0f) return smoothed > raw ? smoothed : raw;
    return 0.0f;
}

/* Each edge's walk constants, once (the walks cross every edge eight times), in place: step[j]
 * becomes the smoothing's weight, v[j] the most roll the edge allows at the ride's speed there
 * (the faster end's): per metre, and per second. Neither is needed as it was after this. */
static void edge_constants(int n, float *step, float *v)
{
    float v0 = v[0];
    int j;
    for (j = 0; j < n; j++) {
        float ds = step[j], vn = j == n - 1 ? v0 : v[j + 1], vmax = v[j] > vn ? v[j] : vn, rate = COASTER_ROLL_RATE_M * DEG;
        if (vmax > 0.0f && COASTER_ROLL_RATE_S * DEG / vmax < rate) rate = COASTER_ROLL_RATE_S * DEG / vmax;
        v[j] = rate * ds;
        step[j] = ds / (COASTER_BANK_SMOOTH_M + ds);
    }
}

/* Hold the rider's roll rate to the per-metre and per-second limits at the ride's speed (lim[j]
 * for edge j), with every transition inside the turn that asks for it: the largest profile below
 * the heartline angle (and the smallest above it) whose rate stays within the limits (an erosion,
 * by two walks each way), then whichever of the two is nearer level. Where the track runs
 * straight the angle is 0 and so is the roll: a bank finishes unrolling where its turn ends,
 * never on the straight after it. */
static void limit_rate(int n, float *phi, const float *lim, const float *delta, float *lo)
{
    float *hi = phi, shift;
    int dir, i, k, nb, edge;
    memcpy(lo, phi, sizeof(float) * (size_t)n);
    for (dir = 0; dir < 2; dir++)
        for (i = 0; i < 2 * n; i++) {
            k = walk_step(n, delta, dir, i, &nb, &edge, &shift);
            if (hi[k] > hi[nb] + shift + lim[edge]) hi[k] = hi[nb] + shift + lim[edge];
            if (lo[k] < lo[nb] + shift - lim[edge]) lo[k] = lo[nb] + shift - lim[edge];
        }
    for (k = 0; k < n; k++) phi[k] = hi[k] > 0.0f ? hi[k] : lo[k] < 0.0f ? lo[k] : 0.0f;
    /* where the base frame rolls on its own (near vertical) level is not a fixed angle: hold the
     * whole roll to the limits there too, as it comes */
    for (dir = 0; dir < 2; dir++)
        for (i = 0; i < 2 * n; i++) {
            float from;
            k = walk_step(n, delta, dir, i, &nb, &edge, &shift);
            from = phi[nb] + shift;
            if (phi[k] > from + lim[edge]) phi[k] = from + lim[edge];
            if (phi[k] < from - lim[edge]) phi[k] = from - lim[edge];
        }
}

/* ---- fixed rolls (bank lines) ---------------------------------------------------------- */
/* Between two fixed rolls the roll turns as a cubic in distance from the first to the second,
 * at each end at the mean rate of the segments either side where they are fixed at both ends too
 * (Catmull-Rom; rate 0 where such a run begins or ends), so a roll over several segments turns
 * evenly through their joints. The roll is against the upright base frame, but where the track
 * is near vertical and that frame swings round on its own, against a frame carried along without
 * twist: there the rider does not swing with it. Beside a free segment the fixed roll blends into
 * the mode's by smoothstep over the segment. */

static int fixed_both(const coaster_track *tr, int s)
{
    return tr->bank_fixed[s] && tr->bank_fixed[(s + 1) % tr->count];
}

/* Segment s's whole roll from start to end against the carried frame (radians), given the base
 * frame's own roll within it: d[j], key j from the segment's first (d[0] = 0). */
static float fixed_turn(const coaster_track *tr, int s, const float *d)
{
    return (tr->bank_deg[(s + 1) % tr->count] - tr->bank_deg[s]) * DEG + d[tr->keys_ - 1];
}

static float seg_length(const coaster_track *tr, int s)
{
    return tr->seg_start_[s + 1] - tr->seg_start_[s];
}

/* The rate (radians a metre) at segment s's start from the runs either side, 0 off a run. */
static float run_rate(const coaster_track *tr, int s, const float *d)
{
    int p = (s + tr->count - 1) % tr->count;
    float l0 = seg_length(tr, p), l1 = seg_length(tr, s);
    if (!fixed_both(tr, p) || !fixed_both(tr, s) || !(l0 > 0.0f) || !(l1 > 0.0f)) return 0.0f;
    return 0.5f * (fixed_turn(tr, p, d + p * tr->keys_) / l0 + fixed_turn(tr, s, d + s * tr->keys_) / l1);
}

/* The bank at key k of a segment fixed at both ends (d as above, for the whole track). */
static float fixed_between(const coaster_track *tr, int k, const float *d)
{
    int s = k / tr->keys_, j = k % tr->keys_;
    float len = seg_length(tr, s), turn = fixed_turn(tr, s, d + s * tr->keys_);
    float x = len > 0.0f ? (key_distance(tr, k) - tr->seg_start_[s]) / len : key_t(tr, j);
    float m0 = run_rate(tr, s, d), m1 = run_rate(tr, (s + 1) % tr->count, d), whole;
    x = x < 0.0f ? 0.0f : x > 1.0f ? 1.0f : x; /* a joint's keys may round a hair apart */
    whole = turn * x * x * (3.0f - 2.0f * x) + len * (m0 * x * (x - 1.0f) * (x - 1.0f) + m1 * x * x * (x - 1.0f));
    return tr->bank_deg[s] * DEG + whole - d[k];
}

/* The roll at key k with the segments' fixed rolls in (d: the base frame's own roll within each
 * segment, from its first key). */
static float with_fixed(const coaster_track *tr, int k, float automatic, const float *d)
{
    int s = k / tr->keys_, next = (s + 1) % tr->count;
    float u = key_t(tr, k % tr->keys_), w = u * u * (3.0f - 2.0f * u), a, b;
    if (fixed_both(tr, s)) return fixed_between(tr, k, d);
    a = tr->bank_fixed[s] ? tr->bank_deg[s] * DEG : automatic;
    b = tr->bank_fixed[next] ? tr->bank_deg[next] * DEG : automatic;
    return a + (b - a) * w;
}

/* How much of the base frame's own roll a fixed roll leaves out at a key: none where the track
 * is less steep than OWN_FROM (the bank is against the upright frame: a constant bank is the same
 * angle all along), all of it steeper than OWN_TO (near vertical, where the upright frame swings
 * round on its own), smoothly between. */
#define OWN_FROM 0.8f  /* |tangent y|: about 53 degrees */
#define OWN_TO 0.95f   /* about 72 degrees */
static float own_weight(float ty)
{
    float x = ((ty < 0.0f ? -ty : ty) - OWN_FROM) / (OWN_TO - OWN_FROM);
    x = x < 0.0f ? 0.0f : x > 1.0f ? 1.0f : x;
    return x * x * (3.0f - 2.0f * x);
}

/* d[k]: how far the base frame rolls on its own (where steep) from its segment's first key to k. */
static void own_roll(const coaster_track *tr, int n, const float *delta, const key_geo *geo, float *d)
{
    int k;
    for (k = 0; k < n; k++)
        d[k] = k % tr->keys_ == 0 ? 0.0f : d[k - 1] + delta[k] * 0.5f * (own_weight(geo->tan[k].y) + own_weight(geo->tan[k - 1].y));
}

void coaster_priv_apply_bank(coaster_track *tr)
{
    size_t nk = (size_t)tr->cap_ * (size_t)tr->keys_; /* the working rows: six of floats, two of vectors */
    float *phi = coaster_priv_work(tr, 0, nk), *v = coaster_priv_work(tr, 1, nk), *delta = coaster_priv_work(tr, 2, nk);
    float *step = coaster_priv_work(tr, 3, nk), *lo = coaster_priv_work(tr, 4, nk);
    key_geo geo_rows, *geo = &geo_rows;
    coaster_ride_desc d = coaster_ride_desc_resolve(&tr->bank_ride_);
    int n = tr->count * tr->keys_, k, any_fixed = 0;
    if (n < tr->keys_) return; /* a built track has a segment at least (and the compiler cannot know) */
    for (k = 0; k < tr->count; k++) any_fixed |= tr->bank_fixed[k];
    if (tr->bank_mode_ == COASTER_BANK_NONE && !any_fixed) return;
    geo->tan = (vec3 *)coaster_priv_work(tr, 6, nk), geo->curv = (vec3 *)coaster_priv_work(tr, 9, nk);
    geo->y = coaster_priv_work(tr, 5, nk);
    key_steps(tr, n, step); /* metres to the next key, and the geometry, once */
    for (k = 0; k < n; k++) key_sense(tr, k, geo);
    base_roll(tr, n, delta, geo);
    if (tr->bank_mode_ == COASTER_BANK_AUTO) {
        key_speeds(tr, &d, n, v, step, geo);
        for (k = 0; k < n; k++) lo[k] = phi[k] = heartline(tr, k, v[k], d.gravity, geo);
        edge_constants(n, step, v);
        smooth(n, phi, delta, step);
        for (k = 0; k < n; k++) phi[k] = toward_level(phi[k], lo[k]);
        limit_rate(n, phi, v, delta, lo);
    } else {
        memset(phi, 0, sizeof(float) * (size_t)n);
    }
    if (any_fixed) own_roll(tr, n, delta, geo, lo); /* lo is free again: the base frame's own roll */
    for (k = 0; k < n; k++) {
        vec3 *up = &tr->up_key_[k], tan = geo->tan[k];
        float a = any_fixed ? with_fixed(tr, k, phi[k], lo) : phi[k], sn, cs;
        if (a == 0.0f) continue;
        coaster_priv_sincos(a, &sn, &cs);
        /* positive rolls up towards the rider's right (tangent x up) */
        *up = coaster_priv_normalize(v_add(v_scale(*up, cs), v_scale(v_cross(tan, *up), sn)), *up);
    }
}
