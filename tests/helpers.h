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
#include <stdlib.h>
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

/* ---- tracks in memory of their own (0.4: the caller hands a track its memory) ---------- */
/* The memory each track was last given, so that setting the same track up again reuses (or
 * replaces) it instead of leaking one block per test; freed at exit. */
#define TEST_TRACKS 64
static struct test_track_mem { const void *t; void *mem; size_t n; } test_track_mem[TEST_TRACKS];
static int test_track_atexit;
static void test_track_free_all(void)
{
    int i;
    for (i = 0; i < TEST_TRACKS; i++) {
        free(test_track_mem[i].mem);
        test_track_mem[i].mem = NULL, test_track_mem[i].t = NULL, test_track_mem[i].n = 0;
    }
}
/* n bytes of memory for the track (or morph) t (the block t had before, if large enough). */
static inline void *test_track_memory(const void *t, size_t n)
{
    int i, freeslot = -1;
    if (!test_track_atexit) { atexit(test_track_free_all); test_track_atexit = 1; }
    for (i = 0; i < TEST_TRACKS; i++) {
        if (test_track_mem[i].t == t) {
            if (test_track_mem[i].n < n) {
                free(test_track_mem[i].mem);
                test_track_mem[i].mem = malloc(n);
                assert_non_null(test_track_mem[i].mem);
                test_track_mem[i].n = n;
            }
            return test_track_mem[i].mem;
        }
        if (!test_track_mem[i].t && freeslot < 0) freeslot = i;
    }
    assert_true(freeslot >= 0);
    test_track_mem[freeslot].t = t;
    test_track_mem[freeslot].mem = malloc(n);
    assert_non_null(test_track_mem[freeslot].mem);
    test_track_mem[freeslot].n = n;
    return test_track_mem[freeslot].mem;
}
/* Set t up empty with its own memory: the sizes given (0: default). */
static inline void track_new_sized(coaster_track *t, int segments, int steps, int frame_keys)
{
    coaster_track_desc d;
    coaster_status st;
    size_t n;
    d.segments = segments, d.steps = steps, d.frame_keys = frame_keys;
    n = coaster_track_bytes(&d);
    assert_true(n > 0);
    if (coaster_track_init(t, test_track_memory(t, n), n, &d, &st) != COASTER_OK) fail_msg("track_new: %s", st.message);
}
/* Set t up empty, holding `segments` segments (0: the default 32), default steps and keys. */
static inline void track_new(coaster_track *t, int segments) { track_new_sized(t, segments, 0, 0); }
/* dst: a track of src's sizes with its own memory, holding a copy of src. */
static inline void track_dup(coaster_track *dst, const coaster_track *src)
{
    coaster_track_desc d = coaster_track_sizes(src);
    coaster_status st;
    assert_true(d.segments > 0);
    track_new_sized(dst, d.segments, d.steps, d.frame_keys);
    if (coaster_track_copy(dst, src, &st) != COASTER_OK) fail_msg("coaster_track_copy: %s", st.message);
}

static inline int test_same_bits(const void *a, const void *b, size_t n) { return memcmp(a, b, n) == 0; }

/* a and b hold the same track: count, every public per-segment field, the bank mode and, where
 * either is built, the same build (tables bit for bit, length, bounds, frames at sample points). */
#define assert_same_track(a, b) test_same_track((a), (b), __FILE__, __LINE__)
static inline void test_same_track(const coaster_track *a, const coaster_track *b, const char *file, int line)
{
    int s, k, i;
    coaster_vec3 lo_a, hi_a, lo_b, hi_b;
    if (a->count != b->count) fail_msg("%s:%d: count %d != %d", file, line, a->count, b->count);
    for (s = 0; s < a->count; s++) {
        for (k = 0; k < 4; k++)
            if (!test_same_bits(&a->cp[s][k].x, &b->cp[s][k].x, 4) || !test_same_bits(&a->cp[s][k].y, &b->cp[s][k].y, 4) ||
                !test_same_bits(&a->cp[s][k].z, &b->cp[s][k].z, 4))
                fail_msg("%s:%d: segment %d: control point %d differs", file, line, s, k);
        if (a->lift[s] != b->lift[s] || !test_same_bits(&a->lift_speed[s], &b->lift_speed[s], 4))
            fail_msg("%s:%d: segment %d: lift differs", file, line, s);
        if (a->src_line[s] != b->src_line[s]) fail_msg("%s:%d: segment %d: src_line differs", file, line, s);
        if (a->bank_fixed[s] != b->bank_fixed[s] || !test_same_bits(&a->bank_deg[s], &b->bank_deg[s], 4))
            fail_msg("%s:%d: segment %d: bank differs", file, line, s);
        for (k = 0; k < COASTER_SECTIONS; k++) {
            const coaster_section *x = &a->section[s][k], *y = &b->section[s][k];
            if (x->kind != y->kind || !test_same_bits(&x->speed, &y->speed, 4) || !test_same_bits(&x->from, &y->from, 4) ||
                !test_same_bits(&x->to, &y->to, 4))
                fail_msg("%s:%d: segment %d: section %d differs", file, line, s, k);
        }
    }
    if (coaster_track_bank(a) != coaster_track_bank(b)) fail_msg("%s:%d: bank mode differs", file, line);
    {
        float la = coaster_track_length(a), lb = coaster_track_length(b);
        if (!test_same_bits(&la, &lb, 4)) fail_msg("%s:%d: length %.9g != %.9g", file, line, (double)la, (double)lb);
    }
    coaster_track_bounds(a, &lo_a, &hi_a);
    coaster_track_bounds(b, &lo_b, &hi_b);
    if (!test_same_bits(&lo_a, &lo_b, sizeof lo_a) || !test_same_bits(&hi_a, &hi_b, sizeof hi_a))
        fail_msg("%s:%d: bounds differ", file, line);
    for (s = 0; s < a->count; s++) {
        coaster_table ta, tb;
        coaster_result ra = coaster_track_table(a, s, &ta, NULL), rb = coaster_track_table(b, s, &tb, NULL);
        if (ra != rb) fail_msg("%s:%d: segment %d: table %s vs %s", file, line, s, coaster_result_name(ra), coaster_result_name(rb));
        if (ra != COASTER_OK) continue;
        if (ta.count != tb.count || !test_same_bits(&ta.start, &tb.start, 4))
            fail_msg("%s:%d: segment %d: table count/start differ", file, line, s);
        if (!test_same_bits(ta.x, tb.x, (size_t)ta.count * 4) || !test_same_bits(ta.y, tb.y, (size_t)ta.count * 4) ||
            !test_same_bits(ta.z, tb.z, (size_t)ta.count * 4) || !test_same_bits(ta.tx, tb.tx, (size_t)ta.count * 4) ||
            !test_same_bits(ta.ty, tb.ty, (size_t)ta.count * 4) || !test_same_bits(ta.tz, tb.tz, (size_t)ta.count * 4) ||
            !test_same_bits(ta.arc, tb.arc, (size_t)ta.count * 4))
            fail_msg("%s:%d: segment %d: tables differ", file, line, s);
        for (i = 0; i <= 16; i++) { /* the frames (and the rest of a point) */
            coaster_point pa, pb;
            ra = coaster_track_point(a, s, (float)i / 16.0f, COASTER_POINT_ALL, &pa, NULL);
            rb = coaster_track_point(b, s, (float)i / 16.0f, COASTER_POINT_ALL, &pb, NULL);
            if (ra != rb) fail_msg("%s:%d: segment %d: point %s vs %s", file, line, s, coaster_result_name(ra), coaster_result_name(rb));
            if (ra == COASTER_OK && !test_same_bits(&pa, &pb, sizeof pa))
                fail_msg("%s:%d: segment %d: the point at t = %d/16 differs", file, line, s, i);
        }
    }
}

/* ---- the 0.3 point calls, as the one query and the table give them ------------------------ */
/* A track's steps (0 for a track not set up). */
static inline int track_steps(const coaster_track *t) { return coaster_track_sizes(t).steps; }
/* t of sample i: i / (steps - 1), as the table's. */
static inline float sample_t(const coaster_track *t, int i) { return (float)i / (float)(track_steps(t) - 1); }
/* Sample i of a segment's table read in place: pos, tangent, distance (start + arc[i]); the
 * rest of the point zero. COASTER_EINVAL (from coaster_track_table, or for i out of range). */
static inline coaster_result table_read(const coaster_track *t, int segment, int i, coaster_point *out, coaster_status *st)
{
    coaster_table tab;
    coaster_result r = coaster_track_table(t, segment, &tab, st);
    if (r != COASTER_OK) return r;
    if (i < 0 || i >= tab.count) return COASTER_EINVAL;
    memset(out, 0, sizeof *out);
    out->segment = segment;
    out->t = sample_t(t, i);
    out->pos = V(tab.x[i], tab.y[i], tab.z[i]);
    out->tangent = V(tab.tx[i], tab.ty[i], tab.tz[i]);
    out->distance = tab.start + tab.arc[i];
    return COASTER_OK;
}
/* The loop distance of (segment, t): the lean point's. */
static inline coaster_result distance_of(const coaster_track *t, int segment, float u, float *d, coaster_status *st)
{
    coaster_point p;
    coaster_result r = coaster_track_point(t, segment, u, 0, &p, st);
    *d = r == COASTER_OK ? p.distance : (float)NAN;
    return r;
}

/* The segments a track holds by default (coaster_track_desc.segments 0). */
#define TEST_DEFAULT_SEGMENTS 32

/* coaster_morph_start with memory of the morph's own (as many bytes as the larger count needs). */
static inline coaster_result morph_start(coaster_morph *m, const coaster_track *from, const coaster_track *to, float seconds,
                                         coaster_status *st)
{
    int n = from && to ? (from->count > to->count ? from->count : to->count) : 1;
    size_t bytes = coaster_morph_bytes(n > 0 ? n : 1);
    assert_true(bytes > 0);
    return coaster_morph_start(m, test_track_memory(m, bytes), bytes, from, to, seconds, st);
}

/* Parse the default track from data/ into a track set up empty; close and build it. */
static inline void parse_default(coaster_track *tr)
{
    char buf[8192], path[64];
    int i;
    coaster_status st;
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

/* The default track from data/, closed and built (in a track of the default sizes). */
static inline void load_default(coaster_track *tr)
{
    track_new(tr, 0);
    parse_default(tr);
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
    track_new(tr, 0);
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
    track_new(tr, 0);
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
    track_new(tr, 0);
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
/* Point and velocity (d/dtheta) of the big track's centreline: a 191 m ring with three hills. */
static inline coaster_vec3 ring_at(double th, double scale)
{
    return V((float)(scale * 191.0 * cos(th)), (float)(20.0 * (scale == 1.0) + 6.0 * scale * sin(3.0 * th)),
             (float)(scale * 191.0 * sin(th)));
}
static inline coaster_vec3 ring_dir(double th)
{
    return V((float)(-191.0 * sin(th)), (float)(18.0 * cos(3.0 * th)), (float)(191.0 * cos(th)));
}

/* 200 cubic segments (Hermite to Bezier), a corkscrew rolling +360 degrees over segments 40..45
 * and one rolling back over 120..125: 1,202.7 m, net roll 0; built at `steps` (0: the default). */
static inline void make_big_track(coaster_track *tr, int steps)
{
    const int n = 200;
    int s;
    track_new_sized(tr, n, steps, 0);
    for (s = 0; s < n; s++) {
        double a = 2.0 * M_PI * s / n, b = 2.0 * M_PI * (s + 1) / n, h = (b - a) / 3.0;
        coaster_vec3 q[4];
        q[0] = ring_at(a, 1.0), q[3] = ring_at(b, 1.0);
        q[1] = vadd(q[0], vscale(ring_dir(a), (float)h)), q[2] = vsub(q[3], vscale(ring_dir(b), (float)h));
        assert_int_equal(coaster_track_add_segment(tr, q, s == 0, 0.0f, NULL), COASTER_OK);
        if (s == 0 || (s >= 40 && s <= 46) || (s >= 120 && s <= 125))
            assert_int_equal(coaster_track_set_segment_bank(tr, s, 1, s == 0 ? 0.0f : s <= 46 ? 72.0f * (float)(s > 45 ? 5 : s - 40)
                                                                                      : 360.0f - 72.0f * (float)(s - 120), NULL),
                             COASTER_OK);
    }
    assert_int_equal(coaster_track_close(tr, NULL), COASTER_OK);
    assert_int_equal(coaster_track_build(tr, NULL), COASTER_OK);
}

/* ---- the ride through its public calls (no test reads a private field) -------------------- */
/* The ride's state at its current tick (alpha 0): segment, t, distance as a program sees them. */
static inline coaster_ride_state ride_now(const coaster_ride *ride, const coaster_track *track)
{
    coaster_ride_state s;
    coaster_status st;
    if (coaster_ride_query(ride, track, 0.0f, &s, &st) != COASTER_OK) fail_msg("coaster_ride_query: %s", st.message);
    return s;
}
/* The loop distance the car is at (the distance pair's sum, as the query gives it). */
static inline float ride_distance(const coaster_ride *ride, const coaster_track *track) { return ride_now(ride, track).distance; }
/* The way covered: whole laps of the track's length, and the distance into this one. */
static inline double ride_covered(const coaster_ride *ride, const coaster_track *track)
{
    return (double)coaster_ride_laps(ride) * coaster_track_length(track) + ride_distance(ride, track);
}

#endif
