/*
 * coaster.h - libcoaster 0.4: a car riding a closed track of cubic Bezier curves.
 * C99, no heap allocation, no I/O, no hidden global state. The caller owns every struct and hands
 * in the memory a track's tables live in (jsmn's way): coaster_track_bytes says how much for sizes
 * chosen at run time, COASTER_TRACK_BYTES the same as a constant for static storage.
 *
 * CALL ORDER: coaster_track_init (in the caller's memory), coaster_track_parse (or _add_segment),
 * coaster_track_close (the report's SetupCurves), coaster_track_build (tables, frames, bank),
 * coaster_ride_init (a desc: zero means default), then per frame coaster_ride_advance (runs the
 * fixed ticks due) and coaster_ride_query (position, speed, loads, frame); coaster_meter_add feeds
 * the one ride meter. coaster_track_random does parse..build in one; coaster_morph_* reshapes.
 *
 * EXAMPLE (whole in docs/library.md, compiled and run by make check)
 *   static unsigned char mem[COASTER_TRACK_BYTES(3, COASTER_STEPS, COASTER_FRAME_KEYS)];
 *   coaster_track_desc sizes = {3, 0, 0};
 *   if (coaster_track_init(&track, mem, sizeof mem, &sizes, &st) || coaster_track_parse(&track, "t.txt",
 *       text, len, &st) || coaster_track_close(&track, &st) || coaster_track_build(&track, &st) ||
 *       coaster_ride_init(&ride, &track, NULL, &st)) fprintf(stderr, "t.txt:%d: %s\n", st.line, st.message);
 *   coaster_ride_advance(&ride, &track, 1.0 / 60, NULL, NULL);
 *   coaster_ride_query(&ride, &track, 0.0f, &s, NULL);   -> s.speed, s.pos, s.g_vert ...
 *
 * ERRORS, one rule: a call that can fail returns a coaster_result (COASTER_OK == 0) and fills a
 * non-NULL coaster_status (the last parameter): code, place (line, segment), a one-line message.
 * A call given a track answers COASTER_EINVAL for NULL, one not set up by coaster_track_init or a
 * count out of range, before reading more; one that needs more room than the track's memory has
 * answers COASTER_ECAPACITY and changes nothing (grow: coaster_track_copy into a larger track).
 * Calls returning a value give a neutral one (0, "unknown"). -DCOASTER_NO_MESSAGES links no text.
 * Units: metres, seconds, kilograms, radians (degrees where named); y is up. docs/library.md says
 * more of each call, and what changed in each release ("Changes in 0.4").
 */
#ifndef COASTER_H
#define COASTER_H

#include <float.h>
#include <stddef.h>
#include <stdint.h>

/* ---- the float rules results depend on (docs/embedded.md, "Bit-identical") ------------ */
/* Float evaluated wider (s390x gcc -std=c99, i386 x87) gives other bits: refused (tools/float-flags). */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && !defined(COASTER_ALLOW_EXCESS_PRECISION)
#error "coaster: FLT_EVAL_METHOD is not 0 (float evaluated in a wider type): build with -fexcess-precision=fast (gcc, s390x) or -msse2 -mfpmath=sse (i386), or define COASTER_ALLOW_EXCESS_PRECISION"
#endif
#if defined(__FAST_MATH__) && !defined(COASTER_ALLOW_FAST_MATH)
#error "coaster: -ffast-math changes float results from target to target: build without it, or define COASTER_ALLOW_FAST_MATH"
#endif
#if defined(__TINYC__) && __TINYC__ <= 927 && !defined(COASTER_ALLOW_TCC)
#error "coaster: tcc 0.9.27 miscompiles functions returning coaster_vec3 (results wrong): use gcc or clang, or define COASTER_ALLOW_TCC"
#endif

#ifdef __cplusplus
extern "C" {
#endif

#if defined(COASTER_BUILD) && defined(__GNUC__)
#define COASTER_API __attribute__((visibility("default")))
#else
#define COASTER_API
#endif

#define COASTER_VERSION "0.4.0"
#define COASTER_VERSION_NUM 400 /* major * 10000 + minor * 100 + patch */

/* ---- sizes and constants (docs/reference.md) ------------------------------------------ */
#define COASTER_STEPS 1000        /* default samples per segment, as in the report */
#define COASTER_FRAME_KEYS 64     /* default rotation-minimizing frame keys per segment */
#define COASTER_LIMIT_SEGMENTS 1000000 /* the most segments one track may hold */
#define COASTER_SECTIONS 2        /* brake, station or launch sections a segment may hold */
#define COASTER_MAX_LINE 256      /* longest accepted track-file line, bytes */
#define COASTER_MAX_COORD 1e6f    /* largest accepted |coordinate| */
#define COASTER_DISABLED (-1.0f)  /* for a desc's friction or drag: none at all (0 means default) */
#define COASTER_BRAKE_SPEED 2.0f  /* m/s, a brake section's speed when it names none */
#define COASTER_STATION_SPEED 1.5f /* m/s, a station's tyres when it names none */
#define COASTER_BRAKE_G 0.5f      /* brakes and station tyres decelerate by at most this, g */
#define COASTER_LAUNCH_G 0.8f     /* a launch accelerates by at most this, g */
#define COASTER_DRIVE_G 0.3f      /* a chain or station tyres bring a slower car up to speed at this, g */
#define COASTER_BANK_SMOOTH_M 0.5f /* the heartline angle is smoothed over this many metres */
#define COASTER_ROLL_RATE_M 20.0f /* the bank's roll rate is held to this many degrees per metre */
#define COASTER_ROLL_RATE_S 110.0f /* and to this many degrees per second at the ride's speed */
#define COASTER_BANK_MAX 175.0f   /* the heartline angle is held to this many degrees */
#define COASTER_KINK_DEG 1.0f     /* a joint whose tangents turn more than this is a kink */
#define COASTER_MAX_ADVANCE_TICKS 20000000 /* ticks one coaster_ride_advance runs at most */

/* ---- status ---------------------------------------------------------------------------- */
/* EINVAL: a bad argument (NULL, t outside [0,1], no such index, a track not set up); EPARSE: bad
 * track text; ERANGE: not finite or out of range; ECAPACITY: more segments (or sections) than the
 * memory (or a segment) holds; EEMPTY: no segments; EZEROLEN: a track of zero length; ESPACE: a
 * buffer or memory too small; EMISMATCH: kept for its number (unused since 0.4); EOPEN: the
 * segments do not join (close the track first). */
typedef enum coaster_result {
    COASTER_OK = 0, COASTER_EINVAL, COASTER_EPARSE, COASTER_ERANGE, COASTER_ECAPACITY, COASTER_EEMPTY,
    COASTER_EZEROLEN, COASTER_ESPACE, COASTER_EMISMATCH, COASTER_EOPEN
} coaster_result;
typedef struct coaster_status {
    coaster_result code;
    int line, segment, what; /* 1-based line in the text (0: none); segment (-1: none); always 0 */
    char message[160];  /* one line, no newline: what was wrong */
} coaster_status;
COASTER_API const char *coaster_version(void);
COASTER_API const char *coaster_result_name(coaster_result r);

/* ---- vectors and cubic Bezier evaluation ------------------------------------------------ */
typedef struct coaster_vec3 { float x, y, z; } coaster_vec3;
/* de Casteljau (the report's ComputeBezier cascade): point, d/dt, d2/dt2 at t; any output may be NULL. */
COASTER_API coaster_result coaster_bezier_eval(const coaster_vec3 cp[4], float t, coaster_vec3 *p, coaster_vec3 *d1,
                                               coaster_vec3 *d2, coaster_status *st);
/* Split a cubic at t into two cubics (left[3] == right[0]). */
COASTER_API coaster_result coaster_bezier_split(const coaster_vec3 cp[4], float t, coaster_vec3 left[4],
                                                coaster_vec3 right[4], coaster_status *st);
/* Bicubic patch, 16 control points row-major (cp[4*row+col], u along columns): de Casteljau both ways. */
COASTER_API coaster_result coaster_patch_eval(const coaster_vec3 cp[16], float u, float v, coaster_vec3 *p,
                                              coaster_vec3 *du, coaster_vec3 *dv, coaster_status *st);

/* ---- ride settings (the track's auto-bank uses them too) ---------------------------------- */
/* How the track rolls (--bank): upright (level on straights, continuous through inversions), and
 * with AUTO rolled into turns by the heartline angle that cancels the lateral load at speed. */
typedef enum coaster_bank { COASTER_BANK_AUTO = 0, COASTER_BANK_NONE = 1 } coaster_bank;
COASTER_API const char *coaster_bank_name(coaster_bank mode);
typedef enum coaster_mode {
    COASTER_MODE_DEFAULT = 0, /* physics */
    COASTER_MODE_PHYSICS,     /* energy per unit mass; friction, drag, sections (docs/library.md) */
    COASTER_MODE_CLASSIC,     /* the report's CheckSlope bands at 60 ticks/s (docs/report.md) */
    COASTER_MODE_CONSTANT     /* constant speed along arc length */
} coaster_mode;
/* Classic mode's rule: AUTO the report's (its bands on the default track, the desc's constant speed
 * elsewhere), BANDS on any track (1.5 m/s where they stall), CONSTANT on any track. */
typedef enum coaster_classic { COASTER_CLASSIC_AUTO = 0, COASTER_CLASSIC_BANDS, COASTER_CLASSIC_CONSTANT } coaster_classic;
/* Zero means default for every field (sokol-style). */
typedef struct coaster_ride_desc {
    coaster_mode mode;  /* physics */
    float mass, gravity; /* 50 kg, 9.8 m/s^2 */
    float rate;         /* 120 ticks/s for constant and physics; classic always 60 */
    float speed;        /* constant mode: 10 m/s */
    float friction;     /* rolling coefficient: 0.015; COASTER_DISABLED for none */
    float drag;         /* F = drag * v^2, kg/m: 0.02; COASTER_DISABLED for none */
    float min_speed;    /* physics: a floor speed everywhere (a hidden motor): none (0) */
    float lift_speed;   /* chain speed for `lift` segments without their own: 4 m/s */
    float start_speed;  /* physics speed at the start: 1.5 m/s (a station dispatching the car) */
    float start_distance; /* loop distance where the car starts: 0 */
    coaster_classic classic; /* classic mode's rule: AUTO */
} coaster_ride_desc;

/* ---- the track ---------------------------------------------------------------------------- */
/* A section: a part t in [from, to) of a segment where the ride takes or adds energy (docs/reference.md):
 * BRAKE slows the car to speed, STATION tyres carry it at speed, LAUNCH accelerates it to speed. */
typedef enum coaster_section_kind {
    COASTER_SECTION_NONE = 0, COASTER_SECTION_BRAKE, COASTER_SECTION_STATION, COASTER_SECTION_LAUNCH
} coaster_section_kind;
typedef struct coaster_section {
    unsigned char kind;   /* coaster_section_kind */
    float speed, from, to; /* m/s (0: the kind's default; a launch needs its own); 0 <= from < to <= 1 */
} coaster_section;
COASTER_API const char *coaster_section_name(coaster_section_kind kind);

/* A track's sizes, chosen at run time (zero means default); the report's 1000 steps by default. */
typedef struct coaster_track_desc {
    int segments;   /* the most segments the track may hold: 32 (1 .. COASTER_LIMIT_SEGMENTS) */
    int steps;      /* samples per segment: COASTER_STEPS (2 .. 100000) */
    int frame_keys; /* frame keys per segment: COASTER_FRAME_KEYS (2 .. 4096) */
} coaster_track_desc;
/* The bytes a track of these sizes needs (give every argument), a constant for static storage: 28 a
 * sample, 60 a key, 226 a segment, a few more (docs/library.md, "Memory"); coaster_track_bytes the
 * same at run time (0: out of range). */
#define COASTER_PRIV_A16(n) ((((size_t)(n)) + 15u) & ~(size_t)15u)
#define COASTER_PRIV_MAX(a, b) ((a) > (b) ? (a) : (b))
#define COASTER_TRACK_BYTES(segments, steps, keys) \
    (15u + COASTER_PRIV_A16((size_t)(segments) * 48u) + 2u * COASTER_PRIV_A16(segments) + \
     3u * COASTER_PRIV_A16((size_t)(segments) * 4u) + COASTER_PRIV_A16((size_t)(segments) * 32u) + \
     2u * COASTER_PRIV_A16((size_t)(segments) * 64u) + 2u * COASTER_PRIV_A16((size_t)(segments) * (steps) * 12u) + \
     COASTER_PRIV_A16((size_t)(segments) * (steps) * 4u) + COASTER_PRIV_A16(((size_t)(segments) + 1u) * 4u) + \
     COASTER_PRIV_A16((size_t)(segments) * (keys) * 12u) + \
     COASTER_PRIV_A16(COASTER_PRIV_MAX((size_t)(steps) * 8u, (size_t)(segments) * (keys) * 48u)))
COASTER_API size_t coaster_track_bytes(const coaster_track_desc *desc);

/* A header the caller owns, the arrays in its memory; public fields free for segments 0..count-1. */
typedef struct coaster_track {
    int count;                          /* segments */
    coaster_vec3 (*cp)[4];              /* control points */
    unsigned char *lift;                /* 1: chain lift segment */
    float *lift_speed;                  /* m/s, 0: the ride's default */
    int *src_line;                      /* line of the segment's first point */
    unsigned char *bank_fixed;          /* 1: a `bank` line fixes the roll at the start */
    float *bank_deg;                    /* that roll, degrees, positive towards the right */
    coaster_section (*section)[COASTER_SECTIONS]; /* brake, station, launch runs */
    uint32_t magic_;                    /* private (docs/library.md, "Memory"): */
    int cap_, steps_, keys_, built_;
    float last_, inv_last_;             /* steps - 1 and its reciprocal */
    coaster_bank bank_mode_;
    coaster_ride_desc bank_ride_;
    float (*coef_)[4][4], (*dcoef_)[4][4], *pos_, *tan_, *arc_, *seg_start_, *work_; /* work_ NULL: prebuilt */
    coaster_vec3 *up_key_, bbox_min_, bbox_max_;
    void *mem_;
    float length_, twist_;
} coaster_track;

/* Set the track up empty in mem (any alignment); desc NULL: every default. COASTER_ESPACE (naming the
 * bytes needed) for too little memory, COASTER_ERANGE for sizes out of range. */
COASTER_API coaster_result coaster_track_init(coaster_track *track, void *mem, size_t size, const coaster_track_desc *desc,
                                              coaster_status *st);
/* Its sizes, and the memory it was given (for the caller to free; NULL: not set up, or prebuilt). */
COASTER_API coaster_track_desc coaster_track_sizes(const coaster_track *track);
COASTER_API void *coaster_track_memory(const coaster_track *track);
/* src into dst (its own memory): how a program grows a track. COASTER_ECAPACITY if dst holds fewer
 * segments (dst unchanged); other steps or keys: dst rebuilt as far as src was built. */
COASTER_API coaster_result coaster_track_copy(coaster_track *dst, const coaster_track *src, coaster_status *st);
/* Append one segment (control points as given; not closed, not built). */
COASTER_API coaster_result coaster_track_add_segment(coaster_track *track, const coaster_vec3 cp[4], int lift,
                                                     float lift_speed, coaster_status *st);
/* The report's SetupCurves: each segment's last point becomes the next one's first (the last's, the first's). */
COASTER_API coaster_result coaster_track_close(coaster_track *track, coaster_status *st);
/* C1 at every joint of the closed track: each incoming handle the reflection of the outgoing one. */
COASTER_API coaster_result coaster_track_make_c1(coaster_track *track, coaster_status *st);
/* The rule at the joint where `joint` begins, or (LONGER) the shorter handle mirroring the longer. */
#define COASTER_C1_LONGER 1
COASTER_API coaster_result coaster_track_make_joint_c1(coaster_track *track, int joint, int flags, coaster_status *st);
/* C2 at every joint, the joint points kept (one cubic spline through them); closes; not built. */
COASTER_API coaster_result coaster_track_make_c2(coaster_track *track, coaster_status *st);
/* Build the tables, then the frames and their bank (an empty, open or zero-length track fails). */
COASTER_API coaster_result coaster_track_build(coaster_track *track, coaster_status *st);
/* Only the tables (no frame or bank code linked): a ride moves alike, with no frame or load. */
COASTER_API coaster_result coaster_track_build_table(coaster_track *track, coaster_status *st);
/* The bank mode and, for AUTO, the ride it banks for (NULL: the default), kept for later builds. */
COASTER_API coaster_result coaster_track_set_bank(coaster_track *track, coaster_bank mode, const coaster_ride_desc *ride,
                                                  coaster_status *st);
/* Fix (1) or free (0) the roll at the start of `segment`, as a `bank` line does. Not built. */
COASTER_API coaster_result coaster_track_set_segment_bank(coaster_track *track, int segment, int fixed, float degrees,
                                                          coaster_status *st);
/* Views of a built track (0 when not built): loop length, the centreline's box, the bank mode. */
COASTER_API float coaster_track_length(const coaster_track *track);
COASTER_API void coaster_track_bounds(const coaster_track *track, coaster_vec3 *min, coaster_vec3 *max);
COASTER_API coaster_bank coaster_track_bank(const coaster_track *track);
/* The joint where `joint` begins: the tangents' angle, the curvature's jump (1/m), its line. */
typedef struct coaster_joint { float kink_deg, curvature_jump; int line; } coaster_joint;
COASTER_API coaster_result coaster_track_joint(const coaster_track *track, int joint, coaster_joint *out, coaster_status *st);
/* The section covering (segment, t), or NONE; *speed (optional) its speed, the default resolved. */
COASTER_API coaster_section_kind coaster_track_section_at(const coaster_track *track, int segment, float t, float *speed);
/* 1 if the curve is the default track's (data/track-1..3.txt), the one the classic bands fit. */
COASTER_API int coaster_track_is_default(const coaster_track *track);

/* ---- editing (each rebuilds as far as the track was built; on failure it is unchanged) ---- */
/* Move point `index` (0..3) of `segment`: a joint point carries its two handles along; a handle
 * mirrors the opposite one through the joint, or with BREAK leaves it. ERANGE beyond 1e6. */
#define COASTER_MOVE_MIRROR 0
#define COASTER_MOVE_BREAK 1
COASTER_API coaster_result coaster_track_move_point(coaster_track *track, int segment, int index, coaster_vec3 pos, int flags,
                                                    coaster_status *st);
/* Split `segment` at t in (0, 1), the curve unchanged (docs/library.md); ECAPACITY when full. */
COASTER_API coaster_result coaster_track_split_segment(coaster_track *track, int segment, float t, coaster_status *st);
/* Remove `segment`, the previous one spanning both (a split's inverse); at least 2 are kept. */
COASTER_API coaster_result coaster_track_remove_segment(coaster_track *track, int segment, coaster_status *st);

/* ---- points on the track -------------------------------------------------------------------- */
/* tangent, up, lateral (the rider's right): a right-handed frame; curvature: to the centre, 1/r long. */
typedef struct coaster_point {
    int segment;
    float t, distance;         /* distance from the loop's start */
    coaster_vec3 pos, tangent, up, lateral, curvature;
    float slope_k;             /* dy / sqrt(dx^2 + dz^2) along travel, clamped to +-1e6 */
    float pitch;               /* atan2(dy, horizontal run), positive climbing */
} coaster_point;
/* The one query: the point at (segment, t in [0, 1]), or with COASTER_BY_DISTANCE at loop distance t
 * (wrapped): segment, t, distance, pos, tangent, and the parts asked for (the others zero). pos and
 * tangent by the report's cascade (at t = i / (steps - 1) the table's sample bit for bit), or FAST
 * by the power basis (3e-5 m from it on 100 m). A frame needs coaster_track_build. */
#define COASTER_BY_DISTANCE (-1)
#define COASTER_POINT_FRAME 1u      /* up, lateral */
#define COASTER_POINT_CURVATURE 2u
#define COASTER_POINT_PITCH 4u      /* pitch, slope_k */
#define COASTER_POINT_ALL 7u
#define COASTER_POINT_FAST 8u       /* position and tangent by the power basis */
COASTER_API coaster_result coaster_track_point(const coaster_track *track, int segment, float t, unsigned parts,
                                               coaster_point *out, coaster_status *st);
/* A segment's table in place, for hot loops: sample i's point, tangent, distance start + arc[i]. */
typedef struct coaster_table { const float *x, *y, *z, *tx, *ty, *tz, *arc; float start; int count; } coaster_table;
COASTER_API coaster_result coaster_track_table(const coaster_track *track, int segment, coaster_table *out, coaster_status *st);

/* ---- text and C source ---------------------------------------------------------------------- */
/* Append one file's segments (coaster-track(5)); on any error the track is as it was. Not closed. */
COASTER_API coaster_result coaster_track_parse(coaster_track *track, const char *name, const char *text, size_t len,
                                               coaster_status *st);
/* The segments in the track format into buf (terminated when size > 0); *written: the length needed. */
COASTER_API coaster_result coaster_track_format(const coaster_track *track, char *buf, size_t size, size_t *written,
                                                coaster_status *st);
/* A built track as C99 source (`const coaster_track NAME`, exactly its arrays) through write(), which
 * returns 0 to stop (then COASTER_ESPACE): a firmware rides it from flash (coaster-prebuild). */
typedef int (*coaster_write_fn)(void *ctx, const char *text, size_t len);
COASTER_API coaster_result coaster_track_emit_c(const coaster_track *track, const char *name, coaster_write_fn write,
                                                void *ctx, coaster_status *st);

/* ---- random tracks -------------------------------------------------------------------------- */
/* A small integer PRNG the caller owns: same seed, same numbers everywhere. */
typedef struct coaster_rng { uint64_t state; } coaster_rng;
COASTER_API void coaster_rng_seed(coaster_rng *rng, uint64_t seed);
COASTER_API uint32_t coaster_rng_next(coaster_rng *rng);
COASTER_API float coaster_rng_float(coaster_rng *rng); /* [0,1), 24 bits */
/* A random closed C2 track, ridden before it is returned (docs/library.md), the same on every
 * IEEE-754 target, built; the track must hold COASTER_RANDOM_SEGMENTS segments. */
#define COASTER_RANDOM_SEGMENTS 32
COASTER_API coaster_result coaster_track_random(coaster_track *track, uint64_t seed, coaster_status *st);

/* ---- the ride ------------------------------------------------------------------------------ */
COASTER_API coaster_ride_desc coaster_ride_desc_resolve(const coaster_ride_desc *desc);
COASTER_API const char *coaster_mode_name(coaster_mode mode);
typedef struct coaster_ride { /* opaque: public only so it can live on the stack or in static storage */
    coaster_ride_desc desc_; double time0_; int64_t owed_;
    uint64_t max_seconds_, ticks_, laps_, back_tick_, rest_tick_;
    float rate_q33_, t_, distance_, distance_lo_, prev_distance_, speed_, energy_, energy_lo_, step_, track_length_;
    float drag_per_kg_, dt_, dir_, prev_u_, back_at_, rest_at_;
    int segment_, track_count_, lift_, ok_, classic_const_, reversed_, rolled_back_, at_rest_;
    void (*tick_)(struct coaster_ride *, const struct coaster_track *), (*place_)(struct coaster_ride *, const struct coaster_track *);
    coaster_vec3 tangent_, curvature_; struct { int segment, sample; } cursor_;
} coaster_ride;
typedef struct coaster_ride_state { /* what a program shows or logs (the log's columns, the frame) */
    double time_s; uint64_t lap; int segment; float t, distance;
    coaster_vec3 pos; float speed, height, slope_k, pitch, g_vert, g_lat, kinetic, potential;
    int lift; coaster_vec3 tangent, up, lateral; coaster_mode mode;
    float g_long; /* longitudinal load, g: + presses the rider back (speeding up), - forward (braking) */
} coaster_ride_state;
/* A desc's check, as coaster_ride_init makes it: ERANGE naming a field out of range, EINVAL a mode. */
COASTER_API coaster_result coaster_ride_desc_check(const coaster_ride_desc *desc, coaster_status *st);
COASTER_API coaster_result coaster_ride_init(coaster_ride *ride, const coaster_track *track, const coaster_ride_desc *desc,
                                             coaster_status *st);
/* A physics ride only (else COASTER_EINVAL): a firmware links neither other mode. */
COASTER_API coaster_result coaster_ride_init_physics(coaster_ride *ride, const coaster_track *track,
                                                     const coaster_ride_desc *desc, coaster_status *st);
COASTER_API double coaster_ride_tick_seconds(const coaster_ride *ride);
COASTER_API coaster_result coaster_ride_tick(coaster_ride *ride, const coaster_track *track, coaster_status *st);
/* Feed frame time: runs the ticks due (the same total, however cut, the same ticks), *alpha the
 * fraction of a tick left; more than COASTER_MAX_ADVANCE_TICKS: COASTER_ERANGE, nothing run. */
COASTER_API coaster_result coaster_ride_advance(coaster_ride *ride, const coaster_track *track, double seconds, float *alpha,
                                                coaster_status *st);
/* The current tick's state, the car placed alpha of a tick further along (0: exactly the tick). */
COASTER_API coaster_result coaster_ride_query(const coaster_ride *ride, const coaster_track *track, float alpha,
                                              coaster_ride_state *out, coaster_status *st);
COASTER_API double coaster_ride_time(const coaster_ride *ride);     /* simulated seconds */
COASTER_API uint64_t coaster_ride_laps(const coaster_ride *ride);   /* laps completed */
COASTER_API coaster_mode coaster_ride_mode(const coaster_ride *ride);
COASTER_API float coaster_ride_speed(const coaster_ride *ride);     /* m/s after the last tick */
/* 1 if a physics car rolled back; out (optional): where (m) and when (s) it first did, and rests. */
typedef struct coaster_valley { int rolled_back, at_rest; float back_at, rest_at; double back_time, rest_time; } coaster_valley;
COASTER_API int coaster_ride_valley(const coaster_ride *ride, coaster_valley *out);
/* The rule a classic ride follows: BANDS or CONSTANT (other modes: AUTO). */
COASTER_API coaster_classic coaster_ride_classic_rule(const coaster_ride *ride);
/* Switch mode, the car kept where it is. */
COASTER_API coaster_result coaster_ride_set_mode(coaster_ride *ride, const coaster_track *track, coaster_mode mode,
                                                 coaster_status *st);
/* The classic mode's band table, as data (the report's CheckSlope), and one step of its rule. */
typedef struct coaster_band {
    float lo, hi, target; /* strict: lo < k < hi; the step the band pulls towards */
    int kinetic;          /* 1: KE gain m*g*0.01*dt, 0: PE gain 0.5*m*g*0.01*dt */
} coaster_band;
COASTER_API const coaster_band *coaster_classic_bands(int *count);
COASTER_API float coaster_classic_step(float step, float k, float mass, float gravity, float dt);

/* ---- the ride meter (docs/ride.md, "The meter") -------------------------------------------- */
/* Comfort limits, g: vertical in [vert_min, vert_max], |lateral| <= lat_max, held hold_s seconds. */
typedef struct coaster_limits { float vert_min, vert_max, lat_max, hold_s; } coaster_limits;
COASTER_API coaster_limits coaster_limits_default(void); /* -1.0, +4.5, 0.5 g, 0.2 s */
/* The loads a ride met against the comfort limits (g; s; m). */
typedef struct coaster_envelope {
    coaster_limits limits;
    double seconds, airtime, held_max; /* time added; below 0 g; the longest stretch outside the limits */
    float vert_min, vert_max, lat_max; /* extremes of any length; the largest |lateral| */
    float step_max, step_at;      /* the largest change of the load between two ticks, and where */
    int outside;                  /* 1: some excursion lasted hold_s or longer */
    int over_axis;                /* the longest excursion: 0 none, 1 vertical over, 2 under, 3 lateral */
    float over_load, over_limit, over_at; /* its extreme, the limit it passed, where it began */
    double over_s, run_, xrun_s_; /* how long it lasted; private: */
    float last_vert_, last_lat_, xrun_load_, xrun_limit_, xrun_at_, xrun_over_; int xrun_axis_, any_;
} coaster_envelope;
/* Limits by duration (after ASTM F2291, docs/ride.md "Limits"; not legal advice): five axes of the
 * net load, low-passed at 5 Hz, judged at COASTER_JUDGE_RATE for every duration from 0.2 s. */
/* UP +Gz (into the seat, g_vert > 0), AIR -Gz (airtime), SIDE +-Gy (|g_lat|), BACK +Gx (speeding
 * up, g_long > 0), FRONT -Gx (slowing). */
typedef enum coaster_axis { COASTER_AXIS_UP = 0, COASTER_AXIS_AIR, COASTER_AXIS_SIDE, COASTER_AXIS_BACK, COASTER_AXIS_FRONT, COASTER_AXES } coaster_axis;
COASTER_API const char *coaster_axis_name(coaster_axis axis); /* "up", "air", "side", "back", "front" */
/* The limit, g (a magnitude), for a load held `seconds` on an axis; 0 below 0.2 s (docs/ride.md). */
COASTER_API float coaster_limit_astm(coaster_axis axis, float seconds);
#define COASTER_JUDGE_RATE 50      /* Hz: the filtered loads are sampled and judged at this rate */
#define COASTER_JUDGE_SECONDS 13   /* seconds of history judged: the table's longest step (12 s) and one */
/* An axis's worst moment: closest to (or past) its limit (never loaded: load 0, segment -1). */
typedef struct coaster_event {
    float load, seconds, limit; /* g, the held magnitude; how long it had been held; the limit for that */
    float margin, distance; /* limit - load (negative: exceeded); the loop distance where it ended, m */
    int segment; double time; /* and its segment (-1: none); simulated seconds then */
} coaster_event;
/* What a ride did (docs/ride.md): the extremes cover every state, the counts the first whole lap. */
typedef struct coaster_stats {
    float length, height_max, height_min; /* m: the track; the ride state's height (y) at its extremes */
    float drop_max, speed_max; /* m, the largest fall from the highest point so far; m/s */
    double lap_time, airtime, seconds; /* s: the first whole lap (0: none); below 0 g; time added */
    int inversions, air_moments, direction_changes; /* up.y past -0.1; moments below 0 g; lateral sides */
    float load_max[COASTER_AXES]; /* g, largest magnitude per axis */
    float crest_; uint64_t lap_; double lap_start_; int up_side_, lat_side_, air_, any_; /* private */
} coaster_stats;
/* Three ratings after OpenRCT2's public model (docs/ride.md): totals and their terms, largest first. */
#define COASTER_RATING_TERMS 8
typedef struct coaster_term { const char *name; float value; } coaster_term;
typedef struct coaster_rating { float total; int count; coaster_term term[COASTER_RATING_TERMS]; } coaster_rating;
typedef struct coaster_ratings { coaster_rating excitement, intensity, nausea; } coaster_ratings;
typedef struct coaster_meter_report {
    coaster_envelope envelope;         /* against the comfort limits */
    coaster_event worst[COASTER_AXES]; /* limits by duration: per axis, the least margin */
    int exceeded;                      /* 1: some event went past its limit, or a load was not finite */
    coaster_stats stats; coaster_ratings ratings;
} coaster_meter_report;
/* Treat as opaque: every field is private. ~8 KiB (13 s of filtered loads). */
typedef struct coaster_meter {
    coaster_envelope env_; coaster_stats stats_; coaster_event worst_[COASTER_AXES]; double carry_;
    float dt_, rate_, bq_[2][5], z_[3][2][2], acc_[3], out_[3], hist_[3][COASTER_JUDGE_RATE * COASTER_JUDGE_SECONDS];
    int exceeded_, ok_, block_, count_, head_, filled_, jany_;
} coaster_meter;
/* Start (before the first tick; limits NULL: the defaults). */
COASTER_API coaster_result coaster_meter_init(coaster_meter *m, const coaster_track *track, const coaster_limits *limits,
                                              coaster_status *st);
/* One tick's state that lasted dt seconds (the ride's tick; dt 0 adds the start, as no time). */
COASTER_API void coaster_meter_add(coaster_meter *m, const coaster_ride_state *s, double dt);
/* What the ride met so far, with its ratings; COASTER_EINVAL for NULL or a meter never started. */
COASTER_API coaster_result coaster_meter_read(const coaster_meter *m, coaster_meter_report *out, coaster_status *st);

/* ---- morphing ------------------------------------------------------------------------------ */
/* From one track to another by lerping control points (the report's), with smoothstep easing and
 * the shorter track's longest segments split to match (ours); it lands on the target itself.
 * Treat as opaque: its three sides (from, to, the target) live in the memory given at the start. */
typedef struct coaster_morph_side_ {
    coaster_vec3 (*cp)[4]; unsigned char *lift, *bank; float *speed, *deg; coaster_section (*sec)[COASTER_SECTIONS];
} coaster_morph_side_;
typedef struct coaster_morph {
    int count_, target_count_, cap_, active_; coaster_morph_side_ from_, to_, target_; float duration_, elapsed_;
} coaster_morph;
/* The bytes a morph between tracks of up to `segments` segments (the larger count) needs. */
#define COASTER_PRIV_SIDE_BYTES(n) \
    (COASTER_PRIV_A16((size_t)(n) * 48u) + 2u * COASTER_PRIV_A16(n) + 2u * COASTER_PRIV_A16((size_t)(n) * 4u) + \
     COASTER_PRIV_A16((size_t)(n) * 32u))
#define COASTER_MORPH_BYTES(segments) (15u + 3u * COASTER_PRIV_SIDE_BYTES(segments))
COASTER_API size_t coaster_morph_bytes(int segments);
/* Start a morph over `seconds` in mem (ESPACE names the bytes); the ridden track must hold as many. */
COASTER_API coaster_result coaster_morph_start(coaster_morph *morph, void *mem, size_t size, const coaster_track *from,
                                               const coaster_track *to, float seconds, coaster_status *st);
/* Advance by dt, `track` (the ridden one) rebuilt in between; *done (optional): 1 once landed. */
COASTER_API coaster_result coaster_morph_advance(coaster_morph *morph, coaster_track *track, float dt, int *done,
                                                 coaster_status *st);
/* Stop it where it stands (the track keeps its shape); is it running? */
COASTER_API void coaster_morph_stop(coaster_morph *morph);
COASTER_API int coaster_morph_active(const coaster_morph *morph);

#ifdef __cplusplus
}
#endif
#endif /* COASTER_H */
