/* helpers.h - shared by the cmocka tests. */
#ifndef COASTER_TEST_HELPERS_H
#define COASTER_TEST_HELPERS_H
#include <stdarg.h>
#include <stddef.h>
#include <setjmp.h>
#include <stdint.h>
#include <cmocka.h>
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "coaster.h"

#ifndef M_PI
#define M_PI 3.14159265358979323846
#endif

#define DATA_DIR "data"

static inline float vlen(coaster_vec3 a) { return sqrtf(a.x * a.x + a.y * a.y + a.z * a.z); }
static inline float vdot(coaster_vec3 a, coaster_vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline coaster_vec3 vsub(coaster_vec3 a, coaster_vec3 b)
{
    coaster_vec3 r = {a.x - b.x, a.y - b.y, a.z - b.z};
    return r;
}
static inline coaster_vec3 V(float x, float y, float z) { coaster_vec3 r = {x, y, z}; return r; }
static inline coaster_vec3 vadd(coaster_vec3 a, coaster_vec3 b) { return V(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline coaster_vec3 vscale(coaster_vec3 a, float s) { return V(a.x * s, a.y * s, a.z * s); }
static inline coaster_vec3 vcross(coaster_vec3 a, coaster_vec3 b)
{
    return V(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}

/* Read a file into buf (NUL-terminated); returns its length or -1. */
static inline long read_file(const char *path, char *buf, size_t cap)
{
    FILE *f = fopen(path, "rb");
    size_t n;
    if (!f) return -1;
    n = fread(buf, 1, cap - 1, f);
    fclose(f);
    buf[n] = '\0';
    return (long)n;
}

/* The default track from data/, closed and built. */
static inline void load_default(coaster_track *tr)
{
    char buf[8192], path[64];
    int i;
    coaster_status st;
    coaster_track_init(tr);
    for (i = 1; i <= 3; i++) {
        long n;
        snprintf(path, sizeof path, DATA_DIR "/track-%d.txt", i);
        n = read_file(path, buf, sizeof buf);
        assert_true(n > 0);
        assert_int_equal(coaster_track_parse(tr, path, buf, (size_t)n, &st), COASTER_OK);
    }
    coaster_track_close(tr, NULL);
    assert_int_equal(coaster_track_build(tr, &st), COASTER_OK);
}

/* The four-arc Bezier approximation of a horizontal circle of radius r at height y. */
static inline void make_circle(coaster_track *tr, float r, float y)
{
    const float k = 0.5522847498f * r;
    coaster_vec3 q[4][4] = {
        {{r, y, 0}, {r, y, k}, {k, y, r}, {0, y, r}},
        {{0, y, r}, {-k, y, r}, {-r, y, k}, {-r, y, 0}},
        {{-r, y, 0}, {-r, y, -k}, {-k, y, -r}, {0, y, -r}},
        {{0, y, -r}, {k, y, -r}, {r, y, -k}, {r, y, 0}},
    };
    int i;
    coaster_track_init(tr);
    for (i = 0; i < 4; i++) assert_int_equal(coaster_track_add_segment(tr, q[i], 0, 0.0f, NULL), COASTER_OK);
    coaster_track_close(tr, NULL);
    assert_int_equal(coaster_track_build(tr, NULL), COASTER_OK);
}

/* A flat loop of four C1 joints, (0,2,0) (40,2,0) (40,2,40) (0,2,40), every control point's
 * coordinates small integers (so a move's sums and mirrors are exact); built. */
static inline void make_c1_square(coaster_track *tr)
{
    static const coaster_vec3 q[4][4] = {
        {{0, 2, 0}, {10, 2, -6}, {30, 2, -6}, {40, 2, 0}},
        {{40, 2, 0}, {50, 2, 6}, {50, 2, 34}, {40, 2, 40}},
        {{40, 2, 40}, {30, 2, 46}, {10, 2, 46}, {0, 2, 40}},
        {{0, 2, 40}, {-10, 2, 34}, {-10, 2, 6}, {0, 2, 0}},
    };
    int i;
    coaster_track_init(tr);
    for (i = 0; i < 4; i++) assert_int_equal(coaster_track_add_segment(tr, q[i], 0, 0.0f, NULL), COASTER_OK);
    assert_int_equal(coaster_track_build(tr, NULL), COASTER_OK);
}

/* Which control points differ between a and b (same count, at most 8 segments): bit 4 s + i. */
static inline unsigned points_changed(const coaster_track *a, const coaster_track *b)
{
    unsigned m = 0;
    int s, i;
    for (s = 0; s < a->count && s < 8; s++)
        for (i = 0; i < 4; i++)
            if (memcmp(&a->cp[s][i], &b->cp[s][i], sizeof a->cp[s][i])) m |= 1u << (4 * s + i);
    return m;
}
#define PT(s, i) (1u << (4 * (s) + (i)))

/* p is (x, y, z) to the bit. */
static inline void point_is(coaster_vec3 p, float x, float y, float z)
{
    if (!(p.x == x && p.y == y && p.z == z)) fail_msg("(%.9g, %.9g, %.9g), not (%g, %g, %g)", p.x, p.y, p.z, x, y, z);
}

/* A vertical loop of radius 10 m whose far side is 3 m off the near side's plane (so a rider
 * feels little sideways), foot at y = 1, top at 21; closed and built. */
static inline void make_vertical_loop(coaster_track *tr)
{
    const float r = 10.0f, k = 0.5522847498f * 10.0f;
    coaster_vec3 q[4][4] = {
        {{0, 1, 0}, {k, 1, 0}, {r, 11 - k, 0.75f}, {r, 11, 1.5f}},
        {{r, 11, 1.5f}, {r, 11 + k, 2.25f}, {k, 21, 3}, {0, 21, 3}},
        {{0, 21, 3}, {-k, 21, 3}, {-r, 11 + k, 2.25f}, {-r, 11, 1.5f}},
        {{-r, 11, 1.5f}, {-r, 11 - k, 0.75f}, {-k, 1, 0}, {0, 1, 0}},
    };
    int i;
    coaster_track_init(tr);
    for (i = 0; i < 4; i++) coaster_track_add_segment(tr, q[i], 0, 0, NULL);
    coaster_track_close(tr, NULL);
    assert_int_equal(coaster_track_build(tr, NULL), COASTER_OK);
}

/* A deterministic LCG for test inputs. */
static inline float test_rand(uint32_t *s)
{
    *s = *s * 1664525u + 1013904223u;
    return (float)(*s >> 8) / 16777216.0f;
}
#endif
