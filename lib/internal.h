/* internal.h - helpers shared by the library's files; not installed. */
#ifndef COASTER_INTERNAL_H
#define COASTER_INTERNAL_H

/* No fused multiply-add, however the library's files are compiled: a*b+c rounded once on
 * aarch64, s390x or an FMA x86 but twice elsewhere would part the targets. gcc's ISO modes
 * (-std=c99) contract nothing unless told to, but its default GNU modes do; clang contracts
 * within an expression even under -std=c99. So a build that copies lib/ without the Makefile's
 * flags gets the same bits (make portable-check builds it so). gcc's pragma only where it is
 * needed: it also moves code a little (the optimize pragma is not meant to be everywhere).
 * COASTER_ALLOW_CONTRACTION lets fusing through (make target-check proves the difference). */
#if defined(COASTER_ALLOW_CONTRACTION) /* results then differ between targets */
#elif defined(__clang__)
#pragma STDC FP_CONTRACT OFF
#elif defined(__GNUC__) && !defined(__STRICT_ANSI__)
#pragma GCC optimize("fp-contract=off")
#endif

#include <math.h>
#include <string.h>
#include "coaster.h"

typedef coaster_vec3 vec3;

/* Square root, correctly rounded: the FPU's where there is one; on a core without (the
 * Cortex-M0) trig.c's integer one, which gives the same bits and, unlike newlib's sqrtf,
 * sets no errno (whose state would be a firmware's only .data). */
float coaster_priv_sqrtf(float x);
#if defined(__arm__) && !defined(__ARM_FP)
#define COASTER_SQRTF coaster_priv_sqrtf
#else
#define COASTER_SQRTF sqrtf
#endif

static inline vec3 v3(float x, float y, float z) { vec3 r; r.x = x; r.y = y; r.z = z; return r; }
static inline vec3 v_add(vec3 a, vec3 b) { return v3(a.x + b.x, a.y + b.y, a.z + b.z); }
static inline vec3 v_sub(vec3 a, vec3 b) { return v3(a.x - b.x, a.y - b.y, a.z - b.z); }
static inline vec3 v_scale(vec3 a, float s) { return v3(a.x * s, a.y * s, a.z * s); }
static inline float v_dot(vec3 a, vec3 b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
static inline vec3 v_cross(vec3 a, vec3 b)
{
    return v3(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x);
}
/* (1-t)a + t b rather than the report's a + (b-a)t: exact at both ends, so a
 * segment ends exactly where the next begins and a morph lands on its target. */
/* h's reflection through the joint j: the one C1 rule (coaster_track_make_c1, _make_joint_c1 and
 * _move_point's mirrored handle), j + (j - h) to the bit. */
static inline vec3 coaster_priv_mirror(vec3 j, vec3 h) { return v_add(j, v_sub(j, h)); }
static inline vec3 v_lerp(vec3 a, vec3 b, float t)
{
    float s = 1.0f - t;
    return v3(s * a.x + t * b.x, s * a.y + t * b.y, s * a.z + t * b.z);
}
static inline int f_finite(float f) { return f == f && f - f == 0.0f; }

static inline float coaster_priv_len(vec3 a) { return COASTER_SQRTF(v_dot(a, a)); }
static inline vec3 coaster_priv_normalize(vec3 a, vec3 fallback)
{
    float l2 = v_dot(a, a);
    if (!(l2 > 1e-30f) || !(l2 < 1e30f)) return fallback;
    return v_scale(a, 1.0f / COASTER_SQRTF(l2));
}

/* A control point the library accepts: finite, |coordinate| <= COASTER_MAX_COORD. On the bits,
 * as integers: the magnitude's bits order as the magnitudes, NaN and infinity above every finite
 * float (a core without an FPU would call the float compares). */
static inline int coaster_priv_coord_ok(float f)
{
    uint32_t u, m;
    float lim = COASTER_MAX_COORD;
    memcpy(&u, &f, sizeof u);
    memcpy(&m, &lim, sizeof m);
    return (u & 0x7fffffffu) <= m;
}
static inline int coaster_priv_point_ok(vec3 p)
{
    return coaster_priv_coord_ok(p.x) & coaster_priv_coord_ok(p.y) & coaster_priv_coord_ok(p.z);
}

/* The one error convention (status.c): return the code and, given a status, fill it: where
 * (the text's line, 0 if none; the segment, -1 if none) and a one-line message. */
typedef struct coaster_where { int line, segment; } coaster_where;
coaster_result coaster_priv_fail_text(coaster_status *st, coaster_result code, coaster_where where, const char *message);
/* The same with a number between two texts ("more than " 32 " segments"). */
coaster_result coaster_priv_failn_text(coaster_status *st, coaster_result code, coaster_where where, const char *before,
                                       long n, const char *after);
/* COASTER_NO_MESSAGES (as stb_image's STBI_NO_FAILURE_STRINGS): a firmware that wants the code
 * and the place but not the text builds the library with it; every message is then empty and no
 * message text is linked (docs/embedded.md measures what it saves). COASTER_TEXT marks a message
 * that is not passed straight to a fail call. */
#ifdef COASTER_NO_MESSAGES
#define COASTER_TEXT(s) ""
#define coaster_priv_fail(st, code, where, message) ((void)(message), coaster_priv_fail_text(st, code, where, ""))
#define coaster_priv_failn(st, code, where, before, n, after)                                                 \
    ((void)(before), (void)(n), (void)(after), coaster_priv_fail_text(st, code, where, ""))
#else
#define COASTER_TEXT(s) s
#define coaster_priv_fail coaster_priv_fail_text
#define coaster_priv_failn coaster_priv_failn_text
#endif
static inline coaster_where coaster_priv_at(int line, int segment)
{
    coaster_where w;
    w.line = line;
    w.segment = segment;
    return w;
}
/* A message with no place. */
static inline coaster_result coaster_priv_error(coaster_status *st, coaster_result code, const char *message)
{
    return coaster_priv_fail(st, code, coaster_priv_at(0, -1), message);
}
/* What coaster_track_build_table (tables) and coaster_track_build (tables and frames) leave. */
#define COASTER_BUILT_TABLE 1
#define COASTER_BUILT_FRAMES 2
/* What coaster_track_init writes in magic_: a struct not set up by it is refused. */
#define COASTER_PRIV_MAGIC 0x34414f43u
/* The one entry check of every call that takes a track: COASTER_EINVAL for NULL, a track not set
 * up by coaster_track_init, a count out of range or a track not built as far as `need` (0,
 * COASTER_BUILT_TABLE or _FRAMES); OK otherwise. */
coaster_result coaster_priv_track_fail(const coaster_track *t, int need, coaster_status *st);
static inline coaster_result coaster_priv_check_track(const coaster_track *t, int need, coaster_status *st)
{
    if (t && t->magic_ == COASTER_PRIV_MAGIC && t->count >= 0 && t->count <= t->cap_ &&
        (need == 0 || (t->built_ >= need && t->count >= 1)))
        return COASTER_OK;
    return coaster_priv_track_fail(t, need, st); /* says which */
}
/* The track empty again, as coaster_track_init leaves it, in the memory it has (memory.c). */
void coaster_priv_clear(coaster_track *track);
/* COASTER_ECAPACITY: the track's memory holds no more segments (track.c). */
coaster_result coaster_priv_full(const coaster_track *t, int segment, coaster_status *st);
/* The tables' rows: a coordinate's (0 x, 1 y, 2 z) of the points or tangents, the arc length, the keys. */
static inline float *coaster_priv_pos(const coaster_track *t, int s, int c)
{
    return t->pos_ + ((size_t)s * 3u + (size_t)c) * (size_t)t->steps_;
}
static inline float *coaster_priv_tan(const coaster_track *t, int s, int c)
{
    return t->tan_ + ((size_t)s * 3u + (size_t)c) * (size_t)t->steps_;
}
static inline float *coaster_priv_arc(const coaster_track *t, int s) { return t->arc_ + (size_t)s * (size_t)t->steps_; }
static inline vec3 *coaster_priv_keys(const coaster_track *t, int s) { return t->up_key_ + (size_t)s * (size_t)t->keys_; }
/* The build's working rows: n floats each (the table's: steps; the bank's: segments x keys). */
static inline float *coaster_priv_work(const coaster_track *t, int row, size_t n) { return t->work_ + (size_t)row * n; }

/* For the few small functions of the physics tick, where a call costs as much as the body. */
#if defined(__GNUC__)
#define COASTER_HOT_INLINE static inline __attribute__((always_inline))
#else
#define COASTER_HOT_INLINE static inline
#endif

/* A float pair hi + lo, |lo| <= ulp(hi) / 2: a sum that keeps steps far below hi's ulp, in
 * float on every target. Dekker's fast two-sum, exact while |hi| >= |b| (a distance or an
 * energy and its step; where hi passes near 0 the error is within an ulp of b), then renormalised: seven
 * operations, which on a core without an FPU are seven library calls. */
static inline void coaster_priv_pair_add(float *hi, float *lo, float b)
{
    float s = *hi + b, e = (*hi - s) + b, t = *lo + e;
    *hi = s + t;
    *lo = t - (*hi - s);
}

/* d wrapped into [0, len) by whole laps, exactly (table.c). */
float coaster_priv_wrap_float(float d, float len);

/* The bits of (double)f for a positive normal float, with integer operations only: a soft-float
 * runtime would link its whole double adder for the conversion. */
static inline uint64_t coaster_priv_double_bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, sizeof u);
    return ((uint64_t)((u >> 23) + 896u) << 52) | ((uint64_t)(u & 0x7fffffu) << 29);
}

/* floorf(x) for x >= 0 (not a NaN), by clearing the fraction's bits below the binary point: no
 * libm call and no float compare on a core without an FPU. */
static inline float coaster_priv_floor_nonneg(float x)
{
    uint32_t u;
    int e;
    memcpy(&u, &x, sizeof u);
    e = (int)(u >> 23) - 127; /* the unbiased exponent (x >= 0: no sign bit) */
    if (e < 0) return 0.0f;
    if (e < 23) u &= ~(0x7fffffu >> e);
    memcpy(&x, &u, sizeof x);
    return x;
}

/* A whole float >= 0 as a count, in 32-bit conversions only (a 64-bit one is done in double
 * arithmetic by the Cortex-M0's runtime). */
static inline uint64_t coaster_priv_count(float n)
{
    float hi = coaster_priv_floor_nonneg(n * (1.0f / 4294967296.0f));
    return ((uint64_t)(uint32_t)hi << 32) + (uint32_t)(n - hi * 4294967296.0f);
}

/* Decimal digits of v, at least `width` of them, into out (no NUL); returns how many. */
size_t coaster_priv_digits(char *out, unsigned long v, int width);

/* t = i / (steps - 1) for every sample (divided once per build, not per segment). */
void coaster_priv_sample_ts(float *tt, int steps);
void coaster_priv_build_segment(coaster_track *tr, int s, const float *tt, float *g);
vec3 coaster_priv_unit_tangent(const coaster_track *tr, int seg, float t);
vec3 coaster_priv_frame_up(const coaster_track *tr, int seg, float t, vec3 tangent);
coaster_result coaster_priv_build_frames(coaster_track *tr);
void coaster_priv_apply_bank(coaster_track *tr);
void coaster_priv_fill_point(const coaster_track *tr, int seg, float t, unsigned parts, coaster_point *out);
void coaster_priv_point_at_distance(const coaster_track *tr, float d, unsigned parts, coaster_point *out);
/* The ride's look-up of (segment, t) at a loop distance, from where its cursor was (table.c). */
void coaster_priv_cursor_find(const coaster_track *tr, int *cseg, int *csample, float distance, int *segment, float *t);

/* track.c: one segment's own fields, for splitting and joining segments (build.c's
 * coaster_track_split_segment and _remove_segment check the arguments and rebuild). */
typedef struct coaster_priv_seg {
    vec3 cp[4];
    unsigned char lift, bank_fixed;
    float lift_speed, bank_deg;
    int src_line;
    coaster_section section[COASTER_SECTIONS];
} coaster_priv_seg;
void coaster_priv_get_segment(const coaster_track *tr, int s, coaster_priv_seg *out);
void coaster_priv_put_segment(coaster_track *tr, int s, const coaster_priv_seg *seg);
/* Segment `at` made (the later ones moved up; count < the track's capacity) or taken out. Not built. */
void coaster_priv_insert_segment(coaster_track *tr, int at, const coaster_priv_seg *seg);
void coaster_priv_delete_segment(coaster_track *tr, int at);
/* Segment s split at t in (0, 1): the two halves, the curve unchanged (coaster_bezier_split). */
void coaster_priv_split_halves(const coaster_track *tr, int s, float t, coaster_priv_seg half[2]);
/* Segment s and the one before it as one segment, from the previous one's start to the next one's:
 * the inverse of a split (the joint's t read off its handles). COASTER_ECAPACITY (sections) or
 * COASTER_ERANGE (a handle beyond COASTER_MAX_COORD); nothing changed. */
coaster_result coaster_priv_join_pair(const coaster_track *tr, int s, coaster_priv_seg *out, coaster_status *st);

/* The section covering (seg, t) and its speed (the kind's default resolved), or NONE. */
static inline int coaster_priv_section(const coaster_track *tr, int seg, float t, float *speed)
{
    int i;
    for (i = 0; i < COASTER_SECTIONS; i++) {
        const coaster_section *s = &tr->section[seg][i];
        if (s->kind != COASTER_SECTION_NONE && t >= s->from && (t < s->to || s->to >= 1.0f)) {
            *speed = s->speed > 0.0f ? s->speed
                     : s->kind == COASTER_SECTION_STATION ? COASTER_STATION_SPEED : COASTER_BRAKE_SPEED;
            return s->kind;
        }
    }
    return COASTER_SECTION_NONE;
}


/* desc.c: a known coaster_mode; the desc's range check naming the bad field. */
int coaster_priv_known_mode(coaster_mode m);
coaster_result coaster_priv_desc_check(const coaster_ride_desc *d, coaster_status *st);

/* Deterministic trigonometry (trig.c): + - * / only, identical on every IEEE-754 target. */
void coaster_priv_sincos(float x, float *s, float *c);
float coaster_priv_atan2(float y, float x);

/* Number text <-> float (locale-independent). */
int coaster_priv_parse_number(const char *s, size_t n, float *out);
size_t coaster_priv_format_float(float f, char *buf, size_t size);


/* The meter's parts (meter.c composes them): the force envelope, the limits by duration, the
 * statistics and the ratings; each add takes a state known to be there. */
void coaster_priv_envelope_init(coaster_envelope *env, const coaster_limits *limits);
void coaster_priv_envelope_add(coaster_envelope *env, const coaster_ride_state *s, double dt);
void coaster_priv_judge_init(coaster_meter *m);
void coaster_priv_judge_add(coaster_meter *m, const coaster_ride_state *s, double dt);
/* The judge's filter as it stands (for white-box tests): the filtered loads (vertical, lateral,
 * longitudinal) and the ticks one filter step averages. */
void coaster_priv_judge_filtered(const coaster_meter *m, float out[3]);
int coaster_priv_judge_block(const coaster_meter *m);
void coaster_priv_stats_init(coaster_stats *stats, float length);
void coaster_priv_stats_add(coaster_stats *stats, const coaster_ride_state *s, double dt);
void coaster_priv_rate(const coaster_stats *stats, coaster_ratings *out);

#endif
