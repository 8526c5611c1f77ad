/* random.c - a caller-owned PRNG (PCG32) and random closed tracks from a seed. */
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

#define BOX_XZ 90.0f
#define BOX_YLO 1.0f
#define MAXJ 8

/* cos and sin of 2*pi/n for n = 5..8, as literals so no libm is involved. */
static const float turn[4][2] = {
    {0.309016994f, 0.951056516f}, {0.5f, 0.866025404f}, {0.623489802f, 0.781831482f}, {0.707106781f, 0.707106781f},
};

static float clampf(float v, float lo, float hi) { return v < lo ? lo : v > hi ? hi : v; }

/* Largest s in (0,1] keeping p +- s*h inside the box. */
static float fit(vec3 p, vec3 h, float ytop)
{
    float s = 1.0f;
    const float lo[3] = {-BOX_XZ, BOX_YLO, -BOX_XZ}, hi[3] = {BOX_XZ, ytop, BOX_XZ};
    const float pp[3] = {p.x, p.y, p.z}, hh[3] = {h.x, h.y, h.z};
    int k;
    for (k = 0; k < 3; k++) {
        float a = hh[k] < 0.0f ? -hh[k] : hh[k];
        if (a <= 0.0f) continue;
        if (pp[k] + a > hi[k]) s = clampf((hi[k] - pp[k]) / a, 0.0f, s);
        if (pp[k] - a < lo[k]) s = clampf((pp[k] - lo[k]) / a, 0.0f, s);
    }
    return s;
}

coaster_result coaster_track_random(coaster_track *track, uint64_t seed, coaster_status *st)
{
    coaster_rng rng;
    vec3 p[MAXJ], tan[MAXJ], dir;
    float radius, aspect, top, c, s;
    int n, j;
    if (!track) return coaster_priv_fail(st, COASTER_EINVAL, 0, -1, "NULL track", 0, -1, 0);
    coaster_rng_seed(&rng, seed);
    n = 5 + (int)(coaster_rng_next(&rng) % 4u);
    if (n > COASTER_MAX_SEGMENTS) n = COASTER_MAX_SEGMENTS;
    if (n < 5) return coaster_priv_fail(st, COASTER_ECAPACITY, 0, -1, "random tracks need 5 segments", 0, -1, 0);
    c = turn[n - 5][0];
    s = turn[n - 5][1];
    radius = 35.0f + 30.0f * coaster_rng_float(&rng);
    aspect = 0.6f + 0.4f * coaster_rng_float(&rng);
    top = 18.0f + 14.0f * coaster_rng_float(&rng);
    dir = v3(1.0f, 0.0f, 0.0f);
    for (j = 0; j < n; j++) {
        float r = radius * (0.8f + 0.3f * coaster_rng_float(&rng));
        float side = (coaster_rng_float(&rng) - 0.5f) * 0.25f * r;
        float h;
        if (j == 0) h = 1.5f + 1.5f * coaster_rng_float(&rng);          /* the station */
        else if (j == 1) h = top;                                       /* the lift's crest */
        else h = 2.0f + (0.72f * top - 2.0f) * coaster_rng_float(&rng) * (1.0f - 0.35f * (float)(j - 2) / (float)n);
        p[j] = v3(clampf((r * dir.x - side * dir.z), -0.85f * BOX_XZ, 0.85f * BOX_XZ), h,
                  clampf(aspect * (r * dir.z + side * dir.x), -0.85f * BOX_XZ, 0.85f * BOX_XZ));
        /* rotate by 2*pi/n (clockwise seen from above, so the ride turns right) */
        dir = v3(dir.x * c + dir.z * s, 0.0f, -dir.x * s + dir.z * c);
    }
    for (j = 0; j < n; j++) { /* Catmull-Rom tangents; level at the station and the crest */
        vec3 t = v_scale(v_sub(p[(j + 1) % n], p[(j + n - 1) % n]), 0.5f / 3.0f);
        if (j <= 1) t.y = 0.0f;
        tan[j] = v_scale(t, 0.999f * fit(p[j], t, top)); /* margin for rounding */
    }
    coaster_track_init(track);
    for (j = 0; j < n; j++) {
        vec3 cp[4];
        int k = (j + 1) % n;
        cp[0] = p[j];
        cp[1] = v_add(p[j], tan[j]);
        cp[2] = v_sub(p[k], tan[k]);
        cp[3] = p[k];
        coaster_track_add_segment(track, cp, j == 0, 0.0f, NULL);
    }
    coaster_track_close(track);
    return coaster_track_build(track, st);
}
