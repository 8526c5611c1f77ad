/* frame.c - the track's base frame, before any bank: upright (lateral axis level)
 * wherever the track is not near vertical, and carried on by rotation-minimizing
 * double reflection (Wang et al. 2008) where "upright" is undefined, so a loop
 * inverts the rider with no flip or snap. Whatever twist is left at the seam is
 * spread over the near-vertical (rotation-minimizing) stretches only, so straights
 * stay level. bank.c then rolls these keys into the turns. */
#include "curve.h"

/* Horizontal run of the unit tangent (cos pitch) below which the frame is purely
 * rotation-minimizing (pitch > 75.5 deg), and above which it is purely upright (< 60 deg):
 * a wide blend, so a loop a little out of plane, whose level direction swings round near
 * vertical, is carried through by the rotation-minimizing frame instead. */
#define RUN_RMF 0.25f
#define RUN_UPRIGHT 0.5f

#define rotate_between coaster_priv_rotate_between

/* v with its component along unit t removed */
static vec3 project_out(vec3 v, vec3 t) { return v_sub(v, v_scale(t, v_dot(v, t))); }

static vec3 any_perpendicular(vec3 t)
{
    vec3 a = fabsf(t.y) < 0.9f ? v3(0, 1, 0) : v3(1, 0, 0);
    return coaster_priv_normalize(project_out(a, t), v3(0, 0, 1));
}

/* up made perpendicular to t and unit; any perpendicular only if up was parallel to t */
static vec3 ortho_or_any(vec3 up, vec3 t)
{
    vec3 r = project_out(up, t);
    float l2 = v_dot(r, r);
    if (l2 > 1e-20f) return v_scale(r, 1.0f / COASTER_SQRTF(l2));
    return any_perpendicular(t);
}

/* How far the frame is upright (1) rather than rotation-minimizing (0) at tangent t. */
static float upright_weight(vec3 t)
{
    float run = COASTER_SQRTF(t.x * t.x + t.z * t.z), w = (run - RUN_RMF) / (RUN_UPRIGHT - RUN_RMF);
    if (!(w > 0.0f)) return 0.0f;
    if (w >= 1.0f) return 1.0f;
    return w * w * (3.0f - 2.0f * w);
}

/* The transported frame r pulled towards level by weight w, on the side it is on
 * (an inverted rider stays inverted). */
static vec3 pull_upright(vec3 r, vec3 t, float w)
{
    vec3 level;
    if (w <= 0.0f) return r;
    level = ortho_or_any(v3(0, 1, 0), t);
    if (v_dot(level, r) < 0.0f) level = v_scale(level, -1.0f);
    if (w >= 1.0f) return level;
    return ortho_or_any(v_add(v_scale(r, 1.0f - w), v_scale(level, w)), t);
}

/* Position and unit tangent at key j; the slow, careful tangent only where d1 vanishes. */
static vec3 key_eval(const coaster_track *tr, int s, int j, vec3 prev, vec3 *pos)
{
    float t = (float)j / (float)(tr->keys_ - 1), l2;
    vec3 d1;
    coaster_priv_eval_raw(tr, s, t, pos, &d1, NULL);
    l2 = v_dot(d1, d1);
    if (l2 > 1e-20f) return v_scale(d1, 1.0f / COASTER_SQRTF(l2));
    d1 = coaster_priv_unit_tangent(tr, s, t);
    return v_dot(d1, d1) > 0.0f ? d1 : prev;
}

/* One double-reflection step from (xp, tp, rp) to a key at (x, t). */
static vec3 transport(vec3 xp, vec3 tp, vec3 rp, vec3 x, vec3 t)
{
    vec3 v1 = v_sub(x, xp), rl, tl, v2;
    float c1 = v_dot(v1, v1), c2;
    if (!(c1 > 1e-12f)) return ortho_or_any(rotate_between(rp, tp, t), t); /* joint: no chord */
    rl = v_sub(rp, v_scale(v1, 2.0f * v_dot(v1, rp) / c1));
    tl = v_sub(tp, v_scale(v1, 2.0f * v_dot(v1, tp) / c1));
    v2 = v_sub(t, tl);
    c2 = v_dot(v2, v2);
    return ortho_or_any(c2 > 1e-20f ? v_sub(rl, v_scale(v2, 2.0f * v_dot(v2, rl) / c2)) : rl, t);
}

/* Keys in loop order from the starting key k0: the m-th is (k0 + m) mod n. */
static vec3 *key_up(coaster_track *tr, int k) { return &tr->up_key_[k]; }

/* The lowest key where the frame is fully upright (else 0). The rider is the right way up
 * there (the bottom of a loop, a station, never the top of a loop), and the seam is on a
 * level part, so what is left over when the frame comes round is 0 or a half turn. */
static int start_key(const coaster_track *tr, int n)
{
    int k, best = -1;
    float low = 0.0f;
    vec3 x, t = v3(1, 0, 0);
    for (k = 0; k < n; k++) {
        t = key_eval(tr, k / tr->keys_, k % tr->keys_, t, &x);
        if (upright_weight(t) >= 1.0f && (best < 0 || x.y < low)) { best = k; low = x.y; }
    }
    return best < 0 ? 0 : best;
}

/* Rotate keys by -twist: ramped over the longest near-vertical stretch (by its rotation-
 * minimizing length), and the whole of it on every key after that stretch, up to the start.
 * A half turn keeps level keys level (it turns the rider over), so straights stay level;
 * with no near-vertical stretch at all, the twist is spread by distance. */
static void spread_twist(coaster_track *tr, int k0, int n, float twist)
{
    int m, best_a = -1, best_b = -1, a = -1;
    float best = 0.0f, run = 0.0f, total = 0.0f, done = 0.0f;
    vec3 xp, tp = v3(1, 0, 0), x, t;
    float *w = coaster_priv_work(tr, 0, (size_t)n), *ds = coaster_priv_work(tr, 1, (size_t)n); /* the bank is made after this */
    key_eval(tr, k0 / tr->keys_, k0 % tr->keys_, tp, &xp);
    for (m = 0; m < n; m++) { /* weights and steps in loop order */
        int k = (k0 + m) % n;
        t = key_eval(tr, k / tr->keys_, k % tr->keys_, tp, &x);
        w[m] = 1.0f - upright_weight(t);
        ds[m] = coaster_priv_len(v_sub(x, xp));
        total += ds[m];
        xp = x; tp = t;
        if (w[m] > 0.0f) { if (a < 0) { a = m; run = 0.0f; } run += w[m] * ds[m]; }
        if ((w[m] <= 0.0f || m == n - 1) && a >= 0) {
            if (run > best) { best = run; best_a = a; best_b = w[m] > 0.0f ? m : m - 1; }
            a = -1;
        }
    }
    for (m = 0; m < n; m++) {
        int k = (k0 + m) % n;
        float f, sn, cs;
        vec3 *up = key_up(tr, k);
        if (best_a < 0) { done += ds[m]; f = done / total; }      /* no stretch: by distance */
        else if (m < best_a) f = 0.0f;
        else if (m <= best_b) { done += w[m] * ds[m]; f = done / best; }
        else f = 1.0f;
        if (f == 0.0f) continue;
        t = coaster_priv_unit_tangent(tr, k / tr->keys_, (float)(k % tr->keys_) / (float)(tr->keys_ - 1));
        coaster_priv_sincos(-twist * f, &sn, &cs);
        *up = ortho_or_any(v_add(v_scale(*up, cs), v_scale(v_cross(t, *up), sn)), t);
    }
}

coaster_result coaster_priv_build_frames(coaster_track *tr)
{
    int n = tr->count * tr->keys_, k0 = start_key(tr, n), m;
    vec3 x0, t0, r0, xp, tp, rp, r_end;
    float phi;
    t0 = key_eval(tr, k0 / tr->keys_, k0 % tr->keys_, v3(1, 0, 0), &x0);
    r0 = upright_weight(t0) > 0.0f ? ortho_or_any(v3(0, 1, 0), t0) : any_perpendicular(t0); /* right way up */
    *key_up(tr, k0) = r0;
    xp = x0; tp = t0; rp = r0;
    for (m = 1; m < n; m++) {
        int k = (k0 + m) % n;
        vec3 x, t = key_eval(tr, k / tr->keys_, k % tr->keys_, tp, &x), r;
        r = pull_upright(transport(xp, tp, rp, x, t), t, upright_weight(t));
        *key_up(tr, k) = r;
        xp = x; tp = t; rp = r;
    }
    /* carry the last frame round to the start and measure what is left over */
    r_end = pull_upright(transport(xp, tp, rp, x0, t0), t0, upright_weight(t0));
    phi = coaster_priv_atan2(v_dot(v_cross(r0, r_end), t0), v_dot(r0, r_end));
    tr->twist_ = phi;
    if (phi > 1e-5f || phi < -1e-5f) spread_twist(tr, k0, n, phi);
    return COASTER_OK;
}

vec3 coaster_priv_frame_up(const coaster_track *tr, int seg, float t, vec3 tangent)
{
    float f = t * (float)(tr->keys_ - 1);
    int j = (int)f;
    vec3 up;
    if (j >= tr->keys_ - 1) j = tr->keys_ - 2;
    if (j < 0) j = 0;
    up = v_lerp(coaster_priv_keys(tr, seg)[j], coaster_priv_keys(tr, seg)[j + 1], f - (float)j);
    return ortho_or_any(v_dot(up, up) > 1e-12f ? up : coaster_priv_keys(tr, seg)[j], tangent);
}
