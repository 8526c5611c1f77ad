/* random.c - a caller-owned PRNG (PCG32) and random closed tracks from a seed:
 * a layout family drawn in plan, a height profile (station, lift, crest, drop,
 * falling hills), a closed uniform cubic B-spline through them converted to
 * Bezier segments (C2 at every joint by construction), then checked by riding
 * it; a track that leaves the envelope is lowered, one that crowds itself is
 * drawn again. Only + - * / sqrt and trig.c are used: same seed, same track. */
#include <string.h>
#include "internal.h"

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
#define NMIN 12
#define NMAX 30
#define CLEARANCE 3.0f     /* centreline to any non-neighbouring part */
#define ATTEMPTS 12
#define LOWERINGS 4

typedef enum family { F_RING, F_OUT_BACK, F_TWISTER, F_TERRAIN, F_FIGURE8, F_HELIX, F_COUNT } family;

typedef struct layout {
    family fam;
    int n, lift_pts, mirror;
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

static void draw_layout(layout *L, family fam, coaster_rng *r)
{
    float len;
    memset(L, 0, sizeof *L);
    L->fam = fam;
    L->mirror = (int)(coaster_rng_next(r) & 1u);
    L->top = rnd(r, 20.0f, 32.0f);
    L->station = rnd(r, Y_LO, 2.5f);
    L->valley = rnd(r, 2.0f, 4.0f);
    switch (fam) {
    case F_OUT_BACK: L->a = rnd(r, 75, BOX); L->b = L->a * rnd(r, 0.42f, 0.5f); len = 4.6f * L->a; break;
    case F_TWISTER: L->a = rnd(r, 55, 70); L->b = rnd(r, 50, 65); L->w = rnd(r, 0.12f, 0.2f);
        L->lobes = 3 + (int)(coaster_rng_next(r) % 2u); L->phase = rnd(r, 0, 6.28f); len = 7.0f * L->a; break;
    case F_TERRAIN: L->a = rnd(r, 55, BOX); L->b = rnd(r, 40, 60); L->top = rnd(r, 12, 16);
        L->valley = rnd(r, 1.8f, 2.5f); len = 5.5f * L->a; break;
    case F_FIGURE8: L->a = rnd(r, 65, BOX); L->b = rnd(r, 55, 75); len = 6.0f * L->a; break;
    case F_HELIX: L->a = rnd(r, 50, 56); L->w = rnd(r, 0.35f, 0.45f); len = 4.0f * PI_F * L->a; break;
    default: L->a = rnd(r, 45, 75); L->b = L->a * rnd(r, 0.55f, 1.0f); len = 3.3f * (L->a + L->b); break;
    }
    L->n = (int)(len / SPACING);
    if (L->n < NMIN) L->n = NMIN;
    if (L->n > NMAX) L->n = NMAX;
    if (L->n > COASTER_MAX_SEGMENTS) L->n = COASTER_MAX_SEGMENTS;
    L->lift_pts = fam == F_TERRAIN ? 2 : 3;
}

/* Heights by control point: 0..2 the crest, a two-step drop, falling hills, a flat
 * station, the lift back up. Crossing families keep u = 0.5 low (the crest is u = 0). */
static void heights(const layout *L, coaster_rng *r, float scale, float *y)
{
    int n = L->n, k, lift0 = n - L->lift_pts, hill = 1;
    float top = L->station + (L->top - L->station) * scale, v = L->valley;
    for (k = 0; k < n; k++) {
        float f = rnd(r, 0.3f, 0.65f) * (1.0f - 0.5f * (float)k / (float)n);
        if (k <= 2) y[k] = top;
        else if (k == 3) y[k] = 0.5f * (top + v);
        else if (k >= lift0) y[k] = L->station + (top - L->station) * (float)(k - lift0 + 1) / (float)(L->lift_pts + 1);
        else if (k >= lift0 - 2) y[k] = L->station;
        else if ((L->fam == F_FIGURE8 || L->fam == F_HELIX) && k >= n / 2 - 1 && k <= n / 2 + 1) { y[k] = v; hill = 0; }
        else if (L->fam == F_TERRAIN) y[k] = v + (hill ? rnd(r, 1.0f, 3.5f) : 0.0f);
        else y[k] = hill ? v + (top - v) * f : v;
        hill = !hill;
        if (y[k] < Y_LO) y[k] = Y_LO;
    }
}

/* Closed uniform cubic B-spline -> Bezier: segment i from knots i, i+1 (C2 joints).
 * Written as point + differences so equal neighbours give exactly equal points. */
static void to_bezier(coaster_track *tr, const vec3 *q, const layout *L)
{
    int n = L->n, i;
    coaster_track_init(tr);
    for (i = 0; i < n; i++) {
        vec3 a = q[(i + n - 1) % n], b = q[i], c = q[(i + 1) % n], d = q[(i + 2) % n], cp[4];
        cp[0] = v_add(b, v_scale(v_add(v_sub(a, b), v_sub(c, b)), 1.0f / 6.0f));
        cp[1] = v_add(b, v_scale(v_sub(c, b), 1.0f / 3.0f));
        cp[2] = v_sub(c, v_scale(v_sub(c, b), 1.0f / 3.0f));
        cp[3] = v_add(c, v_scale(v_add(v_sub(b, c), v_sub(d, c)), 1.0f / 6.0f));
        /* the lift: from the station up to the crest, ending with segment 0 */
        coaster_track_add_segment(tr, cp, i == 0 || i >= n - L->lift_pts - 1, 0.0f, NULL);
    }
    coaster_track_close(tr);
}

/* No part of the centreline within CLEARANCE of another part more than 12 m along it. */
static int crowded(const coaster_track *tr)
{
    vec3 p[800];
    int m = (int)(tr->length_ / 1.0f), i, j;
    float step;
    if (m > 800) m = 800;
    step = tr->length_ / (float)m;
    for (i = 0; i < m; i++) {
        coaster_point pt;
        coaster_track_at_distance(tr, (float)i * step, &pt);
        p[i] = pt.pos;
    }
    for (i = 0; i < m; i++)
        for (j = i + 1; j < m; j++) {
            float along = (float)(j - i) * step;
            vec3 d;
            if (along < 12.0f || tr->length_ - along < 12.0f) continue;
            d = v_sub(p[i], p[j]);
            if (v_dot(d, d) < CLEARANCE * CLEARANCE) return 1;
        }
    return 0;
}

/* Ride two laps in physics mode with the default bank: inside the envelope, no load
 * step over 0.25 g between ticks at 120 Hz, each lap within 180 s. */
static int rides_well(const coaster_track *tr)
{
    coaster_ride ride;
    coaster_envelope env;
    coaster_ride_state s;
    long i, max = 2L * 180 * 120;
    if (coaster_ride_init(&ride, tr, NULL) != COASTER_OK) return 0;
    coaster_envelope_init(&env, NULL);
    for (i = 0; i < max && ride.laps_ < 2; i++) {
        coaster_ride_tick(&ride, tr);
        coaster_ride_query(&ride, tr, 0.0f, &s);
        coaster_envelope_add(&env, &s, 1.0 / 120.0);
        if (env.outside || env.step_max > 0.25f) return 0;
        if (ride.laps_ == 0 && i > 180L * 120) return 0;
    }
    return ride.laps_ >= 2;
}

static coaster_result attempt(coaster_track *tr, const layout *L, coaster_rng *r, float scale)
{
    vec3 q[NMAX];
    float y[NMAX];
    int k;
    heights(L, r, scale, y);
    for (k = 0; k < L->n; k++) {
        float x, z;
        plan(L, (float)k / (float)L->n, &x, &z);
        q[k] = v3(x, y[k], z);
    }
    to_bezier(tr, q, L);
    return coaster_track_build(tr, NULL);
}

coaster_result coaster_track_random_for(coaster_track *track, size_t size, uint32_t caps, uint64_t seed,
                                        coaster_status *st)
{
    coaster_rng rng;
    layout L;
    family fam;
    int a, k;
    if (!track) return coaster_priv_error(st, COASTER_EINVAL, "NULL track");
    if (size != sizeof *track || caps != COASTER_CAPS)
        return coaster_priv_error(st, COASTER_EMISMATCH, COASTER_MISMATCH_TEXT);
    if (COASTER_MAX_SEGMENTS < NMIN)
        return coaster_priv_error_at(st, COASTER_ECAPACITY, 0, -1, "random tracks need COASTER_MAX_SEGMENTS >= ", NMIN, "");
    coaster_rng_seed(&rng, seed);
    fam = (family)(coaster_rng_next(&rng) % (uint32_t)F_COUNT);
    for (a = 0; a < ATTEMPTS; a++) {
        /* every few failures, fall back to a plainer family: a ring always fits */
        draw_layout(&L, a < ATTEMPTS - 2 ? fam : F_RING, &rng);
        for (k = 0; k < LOWERINGS; k++) {
            coaster_rng hills = rng; /* the same hills, lowered */
            if (attempt(track, &L, &hills, 1.0f - 0.2f * (float)k) != COASTER_OK) break;
            if (crowded(track)) break;
            if (rides_well(track)) return COASTER_OK;
        }
        coaster_rng_next(&rng);
    }
    /* last resort (never needed for seeds 1..3000): a wide ring with low hills */
    draw_layout(&L, F_RING, &rng);
    L.a = 70.0f;
    L.b = 55.0f;
    if (attempt(track, &L, &rng, 0.25f) == COASTER_OK && !crowded(track) && rides_well(track)) return COASTER_OK;
    return coaster_priv_error(st, COASTER_ERANGE, "no random track met the envelope");
}
