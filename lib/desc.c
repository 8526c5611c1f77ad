/* desc.c - a ride's desc: zero means default, resolved once at entry; the range check. */
#include <stddef.h>
#include <string.h>
#include "internal.h"

/* The desc's ten floats, mass to start_distance, are read as their bits: every check below is
 * an integer compare (a float compare is a library call on a core without an FPU, and the
 * bits order like the floats for v >= 0; sign set means negative, -0 or a negative NaN). */
#define FIELDS 10
extern char coaster_priv_desc_floats_follow[offsetof(coaster_ride_desc, start_distance) -
                                            offsetof(coaster_ride_desc, mass) == (FIELDS - 1) * sizeof(float) ? 1 : -1];
typedef union fbits { float f; uint32_t u; } fbits;
#define POS_INF 0x7f800000u
#define NEG_ZERO 0x80000000u
#define FLOATS(d, type) ((type float *)(type void *)((type char *)(d) + offsetof(coaster_ride_desc, mass)))
static uint32_t field(const coaster_ride_desc *d, int i)
{
    fbits b;
    b.f = FLOATS(d, const)[i]; /* not memcpy: on the Cortex-M0 that is a call */
    return b.u;
}
static void set_field(coaster_ride_desc *d, int i, uint32_t u)
{
    fbits b;
    b.u = u;
    FLOATS(d, )[i] = b.f;
}
/* v > 0 (+inf included, NaN not); v < 0 (-inf included, NaN not). */
static int positive(uint32_t u) { return u - 1u < POS_INF; }
static int negative(uint32_t u) { return u - (NEG_ZERO + 1u) < POS_INF; }

coaster_ride_desc coaster_ride_desc_resolve(const coaster_ride_desc *desc)
{
    /* the defaults, mass to start_speed (min_speed: no floor, nothing moves a car that cannot crest) */
    static const fbits def[FIELDS - 1] = {{50.0f}, {9.8f}, {120.0f}, {10.0f}, {0.015f}, {0.02f}, {0.0f}, {4.0f}, {1.5f}};
    coaster_ride_desc d;
    int i;
    if (desc) d = *desc; else memset(&d, 0, sizeof d);
    if (d.mode == COASTER_MODE_DEFAULT) d.mode = COASTER_MODE_PHYSICS;
    for (i = 0; i < FIELDS - 1; i++) {
        uint32_t u = field(&d, i);
        /* friction and drag: below 0 (COASTER_DISABLED) none; every field: not above 0, the default */
        if (!positive(u)) u = (i == 4 || i == 5) && negative(u) ? 0u : def[i].u;
        set_field(&d, i, u);
    }
    i = FIELDS - 1; /* start_distance: kept when finite and >= 0 (-0 too) */
    if (!(field(&d, i) < POS_INF || field(&d, i) == NEG_ZERO)) d.start_distance = 0.0f;
    return d;
}

const char *coaster_mode_name(coaster_mode mode)
{
    switch (mode) {
    case COASTER_MODE_DEFAULT:
    case COASTER_MODE_PHYSICS: return "physics";
    case COASTER_MODE_CLASSIC: return "classic";
    case COASTER_MODE_CONSTANT: return "constant";
    }
    return "unknown";
}

int coaster_priv_known_mode(coaster_mode m)
{
    /* a switch, not range compares: enums may be unsigned or short on some ABIs */
    switch (m) {
    case COASTER_MODE_DEFAULT: case COASTER_MODE_PHYSICS: case COASTER_MODE_CLASSIC: case COASTER_MODE_CONSTANT: return 1;
    }
    return 0;
}

/* Each field's accepted range, [lo, hi] or either zero, or COASTER_DISABLED for friction and
 * drag: every field but rate and start_distance takes 0 for its default. */
static const struct { fbits lo, hi; } range[FIELDS] = {
    {{0.0f}, {1e6f}}, {{0.0f}, {1000.0f}}, {{1e-3f}, {1e6f}}, {{0.0f}, {1e4f}}, {{0.0f}, {10.0f}},
    {{0.0f}, {1e4f}}, {{0.0f}, {1000.0f}}, {{0.0f}, {1000.0f}}, {{0.0f}, {1e4f}}, {{0.0f}, {1e9f}},
};
#ifndef COASTER_NO_MESSAGES
/* The fields' messages in one string (no table of pointers: a shared library would relocate it). */
static const char bad_texts[] =
    "desc.mass: not finite or outside 0..1e6 kg\0"
    "desc.gravity: not finite or outside 0..1000 m/s^2\0"
    "desc.rate: outside 1e-3..1e6 Hz (0: default)\0"
    "desc.speed: not finite or outside 0..1e4 m/s\0"
    "desc.friction: outside 0..10 (COASTER_DISABLED: none)\0"
    "desc.drag: outside 0..1e4 kg/m (COASTER_DISABLED: none)\0"
    "desc.min_speed: not finite or outside 0..1000 m/s\0"
    "desc.lift_speed: not finite or outside 0..1000 m/s\0"
    "desc.start_speed: not finite or outside 0..1e4 m/s\0"
    "desc.start_distance: outside 0..1e9 m";
static const char *bad_text(int i)
{
    const char *s = bad_texts;
    for (; i > 0; i--)
        while (*s++) {}
    return s;
}
#define BAD_TEXT(i) bad_text(i)
#else
#define BAD_TEXT(i) ""
#endif

/* The first field out of its range (its index), or -1. */
static int bad_field(const coaster_ride_desc *d)
{
    int i;
    for (i = 0; i < FIELDS; i++) {
        uint32_t u = field(d, i);
        if (u << 1 == 0u || u - range[i].lo.u <= range[i].hi.u - range[i].lo.u) continue; /* +-0 or in range */
        if ((i == 4 || i == 5) && u == 0xbf800000u) continue;                             /* COASTER_DISABLED */
        return i;
    }
    return -1;
}

coaster_result coaster_priv_desc_check(const coaster_ride_desc *d, coaster_status *st)
{
    int bad;
    if (!d) return COASTER_OK;
    if (!coaster_priv_known_mode(d->mode)) return coaster_priv_error(st, COASTER_EINVAL, "desc.mode: not a coaster_mode");
    if ((bad = bad_field(d)) >= 0) return coaster_priv_error(st, COASTER_ERANGE, BAD_TEXT(bad));
    switch (d->classic) {
    case COASTER_CLASSIC_AUTO: case COASTER_CLASSIC_BANDS: case COASTER_CLASSIC_CONSTANT: return COASTER_OK;
    }
    return coaster_priv_error(st, COASTER_EINVAL, "desc.classic: not a coaster_classic");
}

coaster_result coaster_ride_desc_check(const coaster_ride_desc *d, coaster_status *st) { return coaster_priv_desc_check(d, st); }
