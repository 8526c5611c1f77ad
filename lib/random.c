/* random.c - a caller-owned PRNG (PCG32) and random closed tracks from a seed:
 * a layout family drawn in plan, a height profile (crest, drop, falling hills, a
 * flat brake run and station, the lift), a vertical loop designed by its loads for
 * the looping families, a closed uniform cubic B-spline through the points
 * converted to Bezier segments (C2 at every joint by construction), the brakes
 * placed for the speed a ride brings, then checked by riding it; a track that
 * fails is lowered, one that crowds itself is drawn again. Only + - * / sqrt and
 * trig.c are used: same seed, same track. */
#include <string.h>
#include "curve.h"

static uint32_t pcg(coaster_rng *rng)
{
    uint64_t old = rng->state;
    uint32_t x, rot;
    rng->state = old * 6364136223846793005ULL + 1442695040888963407ULL;
    x = (uint32_t)(((old >> 18) ^ old) >> 27);
    rot = (uint32_t)(old >> 59);
    return (x >> rot) | (x << ((32u - rot) & 31u));
}

void coaster_rng_seed(coaster_rng *rng, uint64_t seed)
{
    if (!rng) return;
    rng->state = 0;
    pcg(rng);
    rng->state += seed;
    pcg(rng);
}

uint32_t coaster_rng_next(coaster_rng *rng) { return rng ? pcg(rng) : 0u; }

float coaster_rng_float(coaster_rng *rng) { return (float)(coaster_rng_next(rng) >> 8) * (1.0f / 16777216.0f); }


#define PI_F 3.14159265358979f
#define BOX 85.0f          /* plan half-size; the control points stay inside |x|, |z| <= 90 */
#define Y_LO 1.5f          /* lowest control point: the whole track stays above y = 1 */
#define SPACING 24.0f      /* metres of plan length per control point */
#define NMIN 14
#define NMAX 30
#define LOOP_PTS 13        /* control points of a vertical loop, 30 degrees apart */
#define CLEARANCE 3.0f     /* centreline to any non-neighbouring part */
#define ATTEMPTS 16
#define LOWERINGS 4

/* Layout families, by plan and profile: the first six as before, then a family coaster, a
 * hyper out-and-back, and two that loop. */
typedef enum family {
    F_RING, F_OUT_BACK, F_TWISTER, F_TERRAIN, F_FIGURE8, F_HELIX, F_FAMILY, F_HYPER, F_LOOPER, F_LOOP_OUT_BACK,
    F_COUNT
} family;

typedef struct layout {
    family fam;
    int n, lift_pts, mirror, brakes, loop;
    float a, b, w, phase, top, station, valley;
    int lobes;
} layout;

static float rnd(coaster_rng *r, float lo, float hi) { return lo + (hi - lo) * coaster_rng_float(r); }

/* The plan curve at u in [0,1): crossings, where a family has them, at u = 0 and 0.5. */
static void plan(const layout *L, float u, float *x, float *z)
{
    float s, c, s2, c2, r;
    coaster_priv_sincos(2.0f * PI_F * u, &s, &c);
    switch (L->fam) {
    case F_FIGURE8: *x = L->a * s; *z = L->b * s * c; break;
    case F_HELIX: /* two turns, radius swinging between a(1-w) and a(1+w) */
        coaster_priv_sincos(4.0f * PI_F * u + PI_F, &s2, &c2);
        r = L->a * (1.0f - L->w * s); /* cos(phi/2) = -sin(2 pi u) */
        *x = r * c2; *z = r * s2;
        break;
    case F_TWISTER:
        coaster_priv_sincos((float)L->lobes * 2.0f * PI_F * u + L->phase, &s2, &c2);
        r = 1.0f + L->w * c2;
        *x = L->a * r * c; *z = L->b * r * s;
        break;
    default: *x = L->a * c; *z = L->b * s; break;
    }
    if (L->mirror) *z = -*z;
}

/* Plan size, heights and point count of a family. */
static float family_size(layout *L, coaster_rng *r)
{
    switch (L->fam) {
    case F_OUT_BACK: L->a = rnd(r, 75, BOX); L->b = L->a * rnd(r, 0.42f, 0.5f); return 4.6f * L->a;
    case F_TWISTER: L->a = rnd(r, 55, 70); L->b = rnd(r, 50, 65); L->w = rnd(r, 0.12f, 0.2f);
        L->lobes = 3 + (int)(coaster_rng_next(r) % 2u); L->phase = rnd(r, 0, 6.28f); return 7.0f * L->a;
    case F_TERRAIN: L->a = rnd(r, 55, BOX); L->b = rnd(r, 40, 60); L->top = rnd(r, 12, 16);
        L->valley = rnd(r, 1.8f, 2.5f); return 5.5f * L->a;
    case F_FIGURE8: L->a = rnd(r, 65, BOX); L->b = rnd(r, 55, 75); return 6.0f * L->a;
    case F_HELIX: L->a = rnd(r, 50, 56); L->w = rnd(r, 0.35f, 0.45f); return 4.0f * PI_F * L->a;
    case F_FAMILY: L->a = rnd(r, 38, 50); L->b = L->a * rnd(r, 0.6f, 0.9f); L->top = rnd(r, 9, 13);
        L->valley = rnd(r, 1.8f, 2.5f); return 3.3f * (L->a + L->b);
    case F_HYPER: L->a = rnd(r, 80, BOX); L->b = L->a * rnd(r, 0.45f, 0.55f); L->top = rnd(r, 50, 58); return 4.6f * L->a;
    case F_LOOPER: L->a = rnd(r, 60, 78); L->b = L->a * rnd(r, 0.6f, 0.9f); L->top = rnd(r, 30, 38); L->loop = 1;
        return 3.3f * (L->a + L->b);
    case F_LOOP_OUT_BACK: L->a = rnd(r, 75, BOX); L->b = L->a * rnd(r, 0.42f, 0.5f); L->top = rnd(r, 30, 38);
        L->loop = 1; return 4.6f * L->a;
    default: L->a = rnd(r, 45, 75); L->b = L->a * rnd(r, 0.55f, 1.0f); return 3.3f * (L->a + L->b);
    }
}

static void draw_layout(layout *L, family fam, coaster_rng *r)
{
    float len;
    int nmax = NMAX;
    memset(L, 0, sizeof *L);
    L->fam = fam;
    L->mirror = (int)(coaster_rng_next(r) & 1u);
    L->top = rnd(r, 20.0f, 32.0f);
    L->station = rnd(r, Y_LO, 2.5f);
    L->valley = rnd(r, 2.0f, 4.0f);
    len = family_size(L, r);
    /* enough brake run for the speed a drop from the top gives (0.5 g, about 2 m a metre of drop) */
    L->brakes = L->top < 16.0f ? 1 : L->top < 34.0f ? 2 : L->top < 45.0f ? 3 : 4;
    L->n = (int)(len / SPACING);
    if (L->loop) nmax = COASTER_RANDOM_SEGMENTS + 1 - LOOP_PTS;
    if (nmax > NMAX) nmax = NMAX;
    if (L->n > nmax) L->n = nmax;
    if (L->n < NMIN) L->n = NMIN;
    L->lift_pts = fam == F_TERRAIN || fam == F_FAMILY ? 2 : 3;
}

/* Heights by control point: 0..2 the crest, a two-step drop, falling hills, a flat brake run
 * and station, the lift back up. Crossing families keep u = 0.5 low (the crest is u = 0); a
 * looping layout keeps points 4 and 5 in the valley, where the loop goes. */
static void heights(const layout *L, coaster_rng *r, float scale, float *y)
{
    int n = L->n, k, lift0 = n - L->lift_pts, flat0 = lift0 - 3 - L->brakes, hill = 1;
    float top = L->station + (L->top - L->station) * scale, v = L->valley;
    for (k = 0; k < n; k++) {
        float f = rnd(r, 0.3f, 0.65f) * (1.0f - 0.5f * (float)k / (float)n);
        if (k <= 2) y[k] = top;
        else if (k == 3) y[k] = 0.5f * (top + v);
        else if (k >= lift0) y[k] = L->station + (top - L->station) * (float)(k - lift0 + 1) / (float)(L->lift_pts + 1);
        else if (k >= flat0) y[k] = L->station;
        else if (L->loop && k <= 6) { y[k] = v; hill = 0; }
        else if ((L->fam == F_FIGURE8 || L->fam == F_HELIX) && k >= n / 2 - 1 && k <= n / 2 + 1) { y[k] = v; hill = 0; }
        else if (L->fam == F_TERRAIN || L->fam == F_FAMILY) y[k] = v + (hill ? rnd(r, 1.0f, 3.5f) * (L->top / 14.0f) : 0.0f);
        else y[k] = hill ? v + (top - v) * f : v;
        hill = !hill;
        if (y[k] < Y_LO) y[k] = Y_LO;
    }
}

/* Half a loop in its vertical plane (x along travel, y up), designed by the felt load: from
 * the valley at speed^2 v0sq the curvature rises over the first 4 m to what gives LOOP_G_BOTTOM
 * g there, easing to LOOP_G_TOP g (pressed into the seat, inverted) at the top: kappa =
 * (n(phi) - g cos(phi)) / v^2 with v^2 = v0sq - 2 g y, phi the direction of travel. Stops at the
 * top (phi = pi); with out == NULL it returns the half's length, else the point at arc s. */
#define LOOP_G_BOTTOM 4.0f
#define LOOP_G_TOP 0.1f
static float half_loop(float v0sq, float s_want, float *x_out, float *y_out)
{
    const float g = 9.8f, ds = 0.05f;
    float x = 0.0f, y = 0.0f, phi = 0.0f, s = 0.0f;
    while (phi < PI_F && s < 400.0f) {
        float sn, cs, v2 = v0sq - 2.0f * g * y, w, n, ramp = s < 4.0f ? s / 4.0f : 1.0f;
        if (x_out && s >= s_want) break;
        if (!(v2 > 4.0f)) return -1.0f; /* too slow to get round */
        coaster_priv_sincos(phi, &sn, &cs);
        w = 0.5f * (1.0f + cs); /* 1 at the bottom, 0 at the top */
        n = g * (LOOP_G_TOP + (LOOP_G_BOTTOM - LOOP_G_TOP) * w);
        phi += ramp * (n - g * cs) / v2 * ds;
        x += cs * ds;
        y += sn * ds;
        s += ds;
    }
    if (x_out) { *x_out = x; *y_out = y; }
    return s;
}

/* A vertical loop in place of control point q[k+1], between q[k] and q[k+2] (all three in the
 * valley), for a car there at about speed^2 v0sq: LOOP_PTS points along the designed loop (the
 * half above and its mirror image), drifting sideways so that the way out passes beside the
 * way in (the climb and the descent cross in side view at the top's x, about a fifth and four
 * fifths of the way round), the drift then undone little by little over the rest of the lap.
 * Returns the new count, or n when no loop fits. */
static int insert_loop(vec3 *q, int n, int k, float v0sq)
{
    vec3 o = q[k], f = v_sub(q[k + 2], q[k]), side;
    const float drift = 5.5f;
    float half = half_loop(v0sq, 0.0f, NULL, NULL), xt, yt, room = 0.5f * coaster_priv_len(v_sub(q[k + 2], q[k]));
    int j;
    if (!(half > 0.0f)) return n;
    half_loop(v0sq, half, &xt, &yt);
    if (!(xt < room - 4.0f)) return n; /* the loop's footprint must fit between its neighbours */
    f.y = 0.0f;
    f = coaster_priv_normalize(f, v3(1, 0, 0));
    side = v3(-f.z, 0.0f, f.x);
    o = v_add(o, v_scale(f, room - xt));
    memmove(&q[k + 1 + LOOP_PTS], &q[k + 2], sizeof(vec3) * (size_t)(n - k - 2));
    for (j = k + 1 + LOOP_PTS; j < n - 1 + LOOP_PTS; j++) /* the drift undone over the rest of the lap */
        q[j] = v_add(q[j], v_scale(side, drift * (float)(n - 1 + LOOP_PTS - j) / (float)(n - k - 1)));
    for (j = 0; j < LOOP_PTS; j++) {
        float u = (float)j / (float)(LOOP_PTS - 1), sj = 2.0f * half * u, x, y;
        if (sj <= half) half_loop(v0sq, sj, &x, &y);
        else { half_loop(v0sq, 2.0f * half - sj, &x, &y); x = 2.0f * xt - x; }
        q[k + 1 + j] = v_add(v_add(o, v_scale(f, x)), v_add(v3(0.0f, y, 0.0f), v_scale(side, drift * u)));
    }
    return n - 1 + LOOP_PTS;
}

/* What each segment is: the station on the first 40% of segment 0 (the ride starts there, and
 * a platform is about 10 m), then the chain lift up to the crest. The brake run at the end of
 * the lap is placed by place_brakes. */
static void mark_sections(coaster_track *tr, const layout *L, int n)
{
    int i;
    for (i = 0; i < n; i++) tr->lift[i] = (unsigned char)(i <= L->lift_pts + 2);
    tr->section[0][0].kind = COASTER_SECTION_STATION;
    tr->section[0][0].to = 0.4f;
}

/* The brake run: the last metres of the flat stretch before the station, as long as braking at
 * COASTER_BRAKE_G from the speed the car arrives with (ridden once to find it) takes, plus 4 m,
 * so the car reaches the platform at the brake's speed instead of coasting to a stop on the way. */
static coaster_result place_brakes(coaster_track *tr, const layout *L)
{
    coaster_ride ride;
    int n = tr->count, first = n - L->brakes, s;
    float from = tr->seg_start_[first], end = tr->length_, v = 0.0f, d, need;
    long i;
    if (coaster_ride_init(&ride, tr, NULL, NULL) != COASTER_OK) return COASTER_ERANGE;
    for (i = 0; i < 180L * 120 && !ride.rolled_back_; i++) {
        coaster_ride_tick(&ride, tr, NULL);
        if (ride.distance_ >= from && ride.distance_ < end) { v = ride.speed_; break; }
    }
    if (!(v > 0.0f)) return COASTER_ERANGE;
    need = (v * v - COASTER_BRAKE_SPEED * COASTER_BRAKE_SPEED) / (2.0f * COASTER_BRAKE_G * 9.8f) + 4.0f;
    d = end - need > from ? end - need : from;
    for (s = first; s < n; s++) {
        coaster_section *b = &tr->section[s][0];
        float a = tr->seg_start_[s], len = tr->seg_start_[s + 1] - a;
        if (tr->seg_start_[s + 1] <= d) continue;
        b->kind = COASTER_SECTION_BRAKE;
        b->from = d > a ? (d - a) / len : 0.0f;
        b->to = 1.0f;
        if (b->from > 0.999f) b->kind = COASTER_SECTION_NONE;
    }
    return coaster_track_build(tr, NULL);
}

/* Closed uniform cubic B-spline -> Bezier: segment i from knots r + i, r + i + 1 (C2 joints),
 * r the station's knot, so that segment 0 is the station. Written as point + differences so
 * equal neighbours give exactly equal points. */
static void to_bezier(coaster_track *tr, const vec3 *q, const layout *L, int n)
{
    int i, r = n - L->lift_pts - 2;
    coaster_priv_clear(tr);
    for (i = 0; i < n; i++) {
        int k = (i + r) % n;
        vec3 a = q[(k + n - 1) % n], b = q[k], c = q[(k + 1) % n], d = q[(k + 2) % n], cp[4];
        cp[0] = v_add(b, v_scale(v_add(v_sub(a, b), v_sub(c, b)), 1.0f / 6.0f));
        cp[1] = v_add(b, v_scale(v_sub(c, b), 1.0f / 3.0f));
        cp[2] = v_sub(c, v_scale(v_sub(c, b), 1.0f / 3.0f));
        cp[3] = v_add(c, v_scale(v_add(v_sub(b, c), v_sub(d, c)), 1.0f / 6.0f));
        coaster_track_add_segment(tr, cp, 0, 0.0f, NULL);
    }
    mark_sections(tr, L, n);
    coaster_track_close(tr, NULL);
}

/* No part of the centreline within CLEARANCE of another part more than 12 m along it. */
static int crowded(const coaster_track *tr)
{
    vec3 p[1000];
    int m = (int)(tr->length_ / 1.0f), i, j;
    float step;
    if (m > 1000) m = 1000;
    step = tr->length_ / (float)m;
    for (i = 0; i < m; i++) {
        coaster_point pt;
        coaster_priv_point_at_distance(tr, (float)i * step, COASTER_POINT_ALL, &pt);
        p[i] = pt.pos;
    }
    for (i = 0; i < m; i++)
        for (j = i + 1; j < m; j++) {
            float along = (float)(j - i) * step;
            vec3 d;
            if (along < 12.0f || tr->length_ - along < 12.0f) continue;
            d = v_sub(p[i], p[j]);
            if (v_dot(d, d) < (CLEARANCE + 0.5f) * (CLEARANCE + 0.5f)) return 1;
        }
    return 0;
}

static float absf_(float x) { return x < 0.0f ? -x : x; }

/* One tick of the check below: 0 if it breaks a rule (the comfort envelope, |lateral| above
 * 0.6 g even for a moment, a load or roll step over 0.25 g / 1 degree between ticks). */
static int tick_ok(const coaster_ride_state *s, const coaster_ride_state *prev, const coaster_envelope *env)
{
    float dr = absf_(coaster_priv_roll_between(prev->up, prev->tangent, s->up, s->tangent));
    return !env->outside && env->step_max <= 0.25f && absf_(s->g_lat) <= 0.6f && dr <= 1.0f * PI_F / 180.0f;
}

/* Ride two laps in physics mode with the default bank: every tick_ok, no roll-back, into the
 * station at 3 m/s at most, each lap within 180 s. */
static int rides_well(const coaster_track *tr)
{
    coaster_ride ride;
    coaster_envelope env;
    coaster_ride_state s, prev;
    long i, max = 2L * 180 * 120;
    if (coaster_ride_init(&ride, tr, NULL, NULL) != COASTER_OK) return 0;
    coaster_priv_envelope_init(&env, NULL);
    coaster_ride_query(&ride, tr, 0.0f, &prev, NULL);
    for (i = 0; i < max && ride.laps_ < 2; i++) {
        int in_station_before = coaster_track_section_at(tr, prev.segment, prev.t, NULL) == COASTER_SECTION_STATION;
        coaster_ride_tick(&ride, tr, NULL);
        coaster_ride_query(&ride, tr, 0.0f, &s, NULL);
        coaster_priv_envelope_add(&env, &s, 1.0 / 120.0);
        if (!tick_ok(&s, &prev, &env) || ride.rolled_back_) return 0;
        if (!in_station_before && coaster_track_section_at(tr, s.segment, s.t, NULL) == COASTER_SECTION_STATION &&
            s.speed > 3.0f)
            return 0;
        if (ride.laps_ == 0 && i > 180L * 120) return 0;
        prev = s;
    }
    return ride.laps_ >= 2;
}

static coaster_result attempt(coaster_track *tr, const layout *L, coaster_rng *r, float scale)
{
    vec3 q[COASTER_RANDOM_SEGMENTS + LOOP_PTS];
    float y[NMAX];
    int k, n = L->n;
    heights(L, r, scale, y);
    for (k = 0; k < L->n; k++) {
        float x, z;
        plan(L, (float)k / (float)L->n, &x, &z);
        q[k] = v3(x, y[k], z);
    }
    if (L->loop) { /* straight in plan from point 3 to 7, so the loop stands on a straight */
        for (k = 4; k <= 6; k++) {
            float u = (float)(k - 3) / 4.0f;
            q[k].x = q[3].x + (q[7].x - q[3].x) * u;
            q[k].z = q[3].z + (q[7].z - q[3].z) * u;
        }
    }
    if (L->loop) {
        float drop = (L->station + (L->top - L->station) * scale) - L->valley;
        n = insert_loop(q, n, 4, 2.0f * 9.8f * 0.85f * drop);
        if (n == L->n) return COASTER_ERANGE;
    }
    to_bezier(tr, q, L, n);
    if (coaster_track_build(tr, NULL) != COASTER_OK) return COASTER_ERANGE;
    return place_brakes(tr, L);
}

/* The family of a seed: looping layouts a little more often, so that about one seed in five
 * inverts. */
static family pick_family(coaster_rng *rng)
{
    uint32_t k = coaster_rng_next(rng) % 12u;
    return k >= (uint32_t)F_COUNT ? (k == 10u ? F_LOOPER : F_LOOP_OUT_BACK) : (family)k;
}

coaster_result coaster_track_random(coaster_track *track, uint64_t seed, coaster_status *st)
{
    coaster_rng rng;
    layout L;
    family fam;
    int a, k;
    coaster_result r = coaster_priv_check_track(track, 0, st);
    if (r != COASTER_OK) return r;
    if (track->cap_ < COASTER_RANDOM_SEGMENTS || !track->work_)
        return coaster_priv_failn(st, COASTER_ECAPACITY, coaster_priv_at(0, -1), "random tracks need room for ",
                                  COASTER_RANDOM_SEGMENTS, " segments (COASTER_RANDOM_SEGMENTS)");
    coaster_rng_seed(&rng, seed);
    fam = pick_family(&rng);
    for (a = 0; a < ATTEMPTS; a++) {
        /* the last few failures fall back to a plainer family: a ring always fits */
        draw_layout(&L, a < ATTEMPTS - 3 ? fam : F_RING, &rng);
        for (k = 0; k < LOWERINGS; k++) {
            coaster_rng hills = rng; /* the same hills, lowered */
            if (attempt(track, &L, &hills, 1.0f - 0.15f * (float)k) != COASTER_OK) break;
            if (crowded(track)) break;
            if (rides_well(track)) return COASTER_OK;
        }
        coaster_rng_next(&rng);
    }
    /* last resort: a wide ring with low hills */
    draw_layout(&L, F_RING, &rng);
    L.a = 70.0f;
    L.b = 55.0f;
    L.brakes = 1;
    if (attempt(track, &L, &rng, 0.25f) == COASTER_OK && !crowded(track) && rides_well(track)) return COASTER_OK;
    return coaster_priv_error(st, COASTER_ERANGE, "no random track met the envelope");
}
