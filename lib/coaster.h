/*
 * coaster.h - libcoaster 0.3: a car riding a closed track of cubic Bezier curves.
 *
 * C99, no heap allocation, no I/O, no hidden global state. The caller owns every struct
 * (keep a coaster_track in static storage: ~906 KiB with the default capacities); the
 * capacities are compile-time macros, below (build your program with the flags
 * `pkg-config --cflags coaster` gives, which carry the library's).
 *
 * CALL ORDER
 *   coaster_track_init        zero a track (COASTER_EMISMATCH: built with other capacities)
 *   coaster_track_parse       append segments from track text (or coaster_track_add_segment)
 *   coaster_track_close       join the segments into a loop (the report's SetupCurves)
 *   coaster_track_build       tables, upright frames, heartline bank
 *   coaster_ride_init         a ride on the built track, from a desc (zero means default)
 *   coaster_ride_advance      feed frame time; it runs the fixed ticks due
 *   coaster_ride_query        the car's state: position, speed, loads, frame
 * (coaster_track_random does init..build in one; coaster_morph_* reshapes a ridden track.)
 *
 * EXAMPLE (docs/library.md has it whole, compiled and run by make check)
 *   static coaster_track track;  static coaster_ride ride;
 *   coaster_status st;  coaster_ride_state s;
 *   coaster_track_init(&track);
 *   if (coaster_track_parse(&track, "t.txt", text, len, &st) || coaster_track_close(&track, &st) ||
 *       coaster_track_build(&track, &st) || coaster_ride_init(&ride, &track, NULL, &st))
 *       fprintf(stderr, "t.txt:%d: %s\n", st.line, st.message);
 *   coaster_ride_advance(&ride, &track, 1.0 / 60, NULL, NULL);
 *   coaster_ride_query(&ride, &track, 0.0f, &s, NULL);   -> s.speed, s.pos, s.g_vert ...
 *
 * ERRORS: one rule for every call. A call that can fail returns a coaster_result
 * (COASTER_OK == 0) and, when given a non-NULL coaster_status (always the last parameter),
 * fills it: the code, where (line of the parsed text, segment) and a one-line message that
 * says what was wrong (naming the desc field or the argument). Every call that takes a track
 * answers COASTER_EMISMATCH for a track set up with other capacities, COASTER_EINVAL for
 * NULL or a corrupted count, before it reads anything else. Calls that return a value
 * (length, bounds, names) give a neutral one (0, "unknown") instead. The one exception is
 * coaster_track_init, which sets the struct up and can only say EINVAL (NULL) or EMISMATCH:
 * it takes no status. A firmware may build the
 * library with -DCOASTER_NO_MESSAGES: codes and places stay, every message is empty, and no
 * message text is linked (docs/embedded.md measures the flash it saves).
 *
 * Units: metres, seconds, kilograms, radians (degrees where a name says so); y is up.
 * Changes since 0.1: docs/library.md, "Changes in 0.2", "0.2.1" and "0.3".
 */
#ifndef COASTER_H
#define COASTER_H

#include <float.h>
#include <stddef.h>
#include <stdint.h>

/* ---- the float rules results depend on (docs/embedded.md, "Bit-identical") ------------ */
/* Every target gives the same bits only where float arithmetic is done in float. gcc on s390x
 * in ISO C mode (-std=c99) and i386's x87 evaluate it wider (FLT_EVAL_METHOD 1 and 2); the
 * Makefile and coaster.pc add the flag that fixes it (tools/float-flags); a build without it is
 * refused here rather than silently different. Define COASTER_ALLOW_EXCESS_PRECISION to build
 * anyway (results then differ from other targets', e.g. a track prebuilt elsewhere). */
#if defined(FLT_EVAL_METHOD) && FLT_EVAL_METHOD != 0 && !defined(COASTER_ALLOW_EXCESS_PRECISION)
#error "coaster: FLT_EVAL_METHOD is not 0 (float evaluated in a wider type): build with -fexcess-precision=fast (gcc, s390x) or -msse2 -mfpmath=sse (i386), or define COASTER_ALLOW_EXCESS_PRECISION"
#endif
/* -ffast-math lets the compiler reorder and fuse float arithmetic: results of its choosing. */
#if defined(__FAST_MATH__) && !defined(COASTER_ALLOW_FAST_MATH)
#error "coaster: -ffast-math changes float results from target to target: build without it, or define COASTER_ALLOW_FAST_MATH"
#endif
/* tcc 0.9.27 (x86-64) stores the second half of a 12-byte float struct returned in registers
 * as 8 bytes, over the local beside it: coaster_vec3 results corrupt what is next to them (the
 * physics' curvature comes out wrong). Diagnosed on x86-64, refused on every tcc target alike
 * (the others untested) unless COASTER_ALLOW_TCC is defined. */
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

/* ---- sizes -------------------------------------------------------------------------- */
#define COASTER_STEPS 1000        /* default samples per segment, as in the report */
#define COASTER_FRAME_KEYS 64     /* default rotation-minimizing frame keys per segment */
#define COASTER_MAX_LINE 256      /* longest accepted track-file line, bytes */
#define COASTER_MAX_COORD 1e6f    /* largest accepted |coordinate| */
#define COASTER_SECTIONS 2        /* brake, station or launch sections a segment may hold */
#define COASTER_LIMIT_SEGMENTS 1000000 /* the most segments one track may hold */

/* ---- constants (what the ride and the bank hold to; docs/reference.md) ------------ */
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

/* ---- status ---------------------------------------------------------------- */
typedef enum coaster_result {
    COASTER_OK = 0,
    COASTER_EINVAL,     /* bad argument: NULL, t outside [0,1], index out of range */
    COASTER_EPARSE,     /* track text is malformed */
    COASTER_ERANGE,     /* a value is not finite or out of the allowed range */
    COASTER_ECAPACITY,  /* more than the compile-time capacity */
    COASTER_EEMPTY,     /* no segments */
    COASTER_EZEROLEN,   /* the track has zero length */
    COASTER_ESPACE,     /* output buffer too small (output truncated, terminated) */
    COASTER_EMISMATCH,  /* the struct was compiled with other capacities than the library */
    COASTER_EOPEN       /* the track's segments do not join: close it first */
} coaster_result;

typedef struct coaster_status {
    coaster_result code;
    int line;           /* 1-based line in the parsed text, 0 if none */
    int segment;        /* segment concerned, -1 if none */
    int what;           /* 0 since 0.2 (messages carry no place to skip); kept for 0.1 programs */
    char message[160];  /* one line, no trailing newline: what was wrong (the place is line, segment) */
} coaster_status;

COASTER_API const char *coaster_version(void);
COASTER_API const char *coaster_result_name(coaster_result r);

/* ---- vectors and cubic Bezier evaluation ------------------------------------ */
typedef struct coaster_vec3 { float x, y, z; } coaster_vec3;

/* de Casteljau (the report's ComputeBezier lerp cascade): point, first and
 * second derivative of the cubic with control points cp[0..3] at t in [0,1].
 * Any output pointer may be NULL. */
COASTER_API coaster_result coaster_bezier_eval(const coaster_vec3 cp[4], float t,
                                               coaster_vec3 *p, coaster_vec3 *d1,
                                               coaster_vec3 *d2, coaster_status *st);
/* Split a cubic at t into two cubics (left[3] == right[0]). */
COASTER_API coaster_result coaster_bezier_split(const coaster_vec3 cp[4], float t,
                                                coaster_vec3 left[4], coaster_vec3 right[4], coaster_status *st);
/* Bicubic tensor-product patch, 16 control points row-major (cp[4*row+col], u
 * along columns, v along rows): de Casteljau in both directions. */
COASTER_API coaster_result coaster_patch_eval(const coaster_vec3 cp[16], float u, float v,
                                              coaster_vec3 *p, coaster_vec3 *du,
                                              coaster_vec3 *dv, coaster_status *st);

/* ---- ride settings (used by the track's auto-bank and by the ride) ------------ */
/* How the track rolls (docs/reference.md, --bank). Both keep the track upright: level
 * on straights, continuous through inversions. AUTO also rolls it into its turns by
 * the heartline angle that cancels the lateral load at the ride's speed there. A
 * segment's `bank` line fixes the roll at its start in either mode. */
typedef enum coaster_bank { COASTER_BANK_AUTO = 0, COASTER_BANK_NONE = 1 } coaster_bank;
COASTER_API const char *coaster_bank_name(coaster_bank mode);

typedef enum coaster_mode {
    COASTER_MODE_DEFAULT = 0, /* physics */
    COASTER_MODE_PHYSICS,
    COASTER_MODE_CLASSIC,
    COASTER_MODE_CONSTANT
} coaster_mode;


/* What classic mode does on a track (docs/reference.md, "Classic mode"). The report tuned its
 * slope bands by hand for one curve and rode every other curve at constant velocity; AUTO does
 * the same: the bands on the default track (coaster_track_is_default), constant velocity at
 * the desc's speed elsewhere. */
typedef enum coaster_classic {
    COASTER_CLASSIC_AUTO = 0,
    COASTER_CLASSIC_BANDS,    /* the bands on any track (where they stall, the car moves at 1.5 m/s) */
    COASTER_CLASSIC_CONSTANT  /* constant velocity on any track */
} coaster_classic;

/* Zero means default for every field (sokol-style). */
typedef struct coaster_ride_desc {
    coaster_mode mode;  /* physics */
    float mass;         /* 50 kg */
    float gravity;      /* 9.8 m/s^2 */
    float rate;         /* 120 ticks/s for constant and physics; classic always 60 */
    float speed;        /* constant mode: 10 m/s */
    float friction;     /* rolling coefficient: 0.015; COASTER_DISABLED for none */
    float drag;         /* F = drag * v^2, kg/m: 0.02; COASTER_DISABLED for none */
    float min_speed;    /* physics: a floor speed everywhere (a hidden motor): none (0); energy is
                           otherwise added only by lift, station and launch sections */
    float lift_speed;   /* chain speed for `lift` segments without their own: 4 m/s */
    float start_speed;  /* physics speed at the start: 1.5 m/s (a station dispatching the car) */
    float start_distance; /* loop distance where the car starts: 0 */
    coaster_classic classic; /* classic mode's rule: AUTO */
} coaster_ride_desc;

/* ---- the track -------------------------------------------------------------- */
/* Sections (docs/reference.md, "Sections"): a part of a segment, t in [from, to), where the
 * ride adds or takes energy. A `lift` segment's chain carries the car at its speed over the
 * whole segment (the part a section covers excepted); elsewhere nothing adds energy.
 *  - BRAKE: slows the car to speed (default COASTER_BRAKE_SPEED) at up to COASTER_BRAKE_G,
 *    never speeding it up.
 *  - STATION: tyres carry the car at speed (default COASTER_STATION_SPEED): a slower car is
 *    brought up to it at COASTER_DRIVE_G (as a chain is), a faster one braked as by BRAKE.
 *  - LAUNCH: accelerates the car to speed at up to COASTER_LAUNCH_G, never slowing it. */
typedef enum coaster_section_kind {
    COASTER_SECTION_NONE = 0,
    COASTER_SECTION_BRAKE,
    COASTER_SECTION_STATION,
    COASTER_SECTION_LAUNCH
} coaster_section_kind;
typedef struct coaster_section {
    unsigned char kind;   /* coaster_section_kind */
    float speed;          /* m/s, 0: the kind's default (a launch needs its own) */
    float from, to;       /* 0 <= from < to <= 1: the part of the segment it covers */
} coaster_section;
COASTER_API const char *coaster_section_name(coaster_section_kind kind);

/* ---- the track's memory (jsmn's way: the caller hands it in) --------------------------------
 * A track holds, per segment and fixed step i (t = i / (steps - 1)), in float and
 * structure-of-arrays order, the point the report's ComputeBezier cascade gives (bit for bit), its
 * unit tangent and the segment-local arc length (28 B a sample), the frame at `frame_keys` keys (12
 * B a key) and the build's working rows (48 B a key): docs/library.md, "Memory", lists every part.
 * Sizes are chosen at run time; zero means default. */
typedef struct coaster_track_desc {
    int segments;   /* the most segments the track may hold: 32 (1 .. COASTER_LIMIT_SEGMENTS) */
    int steps;      /* samples per segment: COASTER_STEPS, the report's 1000 (2 .. 100000) */
    int frame_keys; /* frame keys per segment: COASTER_FRAME_KEYS (2 .. 4096) */
} coaster_track_desc;
#define COASTER_PRIV_A16(n) ((((size_t)(n)) + 15u) & ~(size_t)15u)
#define COASTER_PRIV_MAX(a, b) ((a) > (b) ? (a) : (b))
/* The bytes coaster_track_init needs, as a constant expression for static storage (give every
 * argument, defaults included): equal to coaster_track_bytes for the same sizes. */
#define COASTER_TRACK_BYTES(segments, steps, keys) \
    (15u + COASTER_PRIV_A16((size_t)(segments) * 48u) + 2u * COASTER_PRIV_A16(segments) + \
     3u * COASTER_PRIV_A16((size_t)(segments) * 4u) + COASTER_PRIV_A16((size_t)(segments) * 32u) + \
     2u * COASTER_PRIV_A16((size_t)(segments) * 64u) + 2u * COASTER_PRIV_A16((size_t)(segments) * (steps) * 12u) + \
     COASTER_PRIV_A16((size_t)(segments) * (steps) * 4u) + COASTER_PRIV_A16(((size_t)(segments) + 1u) * 4u) + \
     COASTER_PRIV_A16((size_t)(segments) * (keys) * 12u) + \
     COASTER_PRIV_A16(COASTER_PRIV_MAX((size_t)(steps) * 8u, (size_t)(segments) * (keys) * 48u)))
/* The same at run time; 0 for sizes out of range (or a size that does not fit a size_t). */
COASTER_API size_t coaster_track_bytes(const coaster_track_desc *desc);

/* The track: a header the caller owns, its arrays in the memory handed to coaster_track_init. The
 * public fields are read and written freely (for segments 0..count-1); private ones end in '_'. */
typedef struct coaster_track {
    int count;                          /* segments */
    coaster_vec3 (*cp)[4];              /* control points */
    unsigned char *lift;                /* 1: chain lift segment */
    float *lift_speed;                  /* m/s, 0: the ride's default */
    int *src_line;                      /* line of the segment's first point */
    unsigned char *bank_fixed;          /* 1: a `bank` line fixes the roll at the start */
    float *bank_deg;                    /* that roll, degrees, positive towards the right */
    coaster_section (*section)[COASTER_SECTIONS]; /* brake, station, launch runs */
    /* private (docs/library.md, "Memory"): */
    uint32_t magic_;
    int cap_, steps_, keys_, built_;
    float last_, inv_last_;             /* steps - 1 and its reciprocal, for t = i / (steps - 1) */
    coaster_bank bank_mode_;
    coaster_ride_desc bank_ride_;
    float (*coef_)[4][4], (*dcoef_)[4][4]; /* the power basis and its derivatives' */
    float *pos_, *tan_, *arc_;          /* [segment][x, y, z][step], [segment][step] */
    float *seg_start_;                  /* loop distance at each segment start (count + 1) */
    coaster_vec3 *up_key_;              /* [segment][key] */
    float *work_;                       /* the build's working rows (NULL: a const, prebuilt track) */
    void *mem_;                         /* what coaster_track_init was given */
    float length_, twist_;
    coaster_vec3 bbox_min_, bbox_max_;
} coaster_track;

/* Set the track up empty in `mem` (size bytes, at least coaster_track_bytes(desc); any alignment:
 * a few bytes are skipped to align it), with auto-bank for the default ride. The memory is the
 * track's until it is given another; nothing else is kept. COASTER_ESPACE (naming the bytes
 * needed) when size is too small, COASTER_ERANGE for a desc out of range. Every call on a track
 * not set up this way (or emitted by coaster_track_emit_c) fails with COASTER_EINVAL. */
COASTER_API coaster_result coaster_track_init(coaster_track *track, void *mem, size_t size, const coaster_track_desc *desc,
                                              coaster_status *st);
/* The sizes the track was set up with (defaults resolved), and the memory it was given (NULL for a
 * track never set up, or a prebuilt one): for the caller to free or reuse. */
COASTER_API coaster_track_desc coaster_track_sizes(const coaster_track *track);
COASTER_API void *coaster_track_memory(const coaster_track *track);
/* Copy src's segments, settings and (same steps and keys, src built) tables into dst, which keeps
 * its own memory: how a program grows a track (set up a larger one, copy, retry what needed room).
 * COASTER_ECAPACITY when dst holds fewer segments than src has; dst unchanged on failure. Other
 * steps or keys: the segments are copied and dst rebuilt as far as src was. */
COASTER_API coaster_result coaster_track_copy(coaster_track *dst, const coaster_track *src, coaster_status *st);
/* Append one segment (control points as given; not closed, not built). */
COASTER_API coaster_result coaster_track_add_segment(coaster_track *track, const coaster_vec3 cp[4],
                                                     int lift, float lift_speed, coaster_status *st);
/* The report's SetupCurves rule: each segment's last point becomes the next
 * segment's first point, the last segment's becomes the first's. */
COASTER_API coaster_result coaster_track_close(coaster_track *track, coaster_status *st);
/* Optional: make the closed track C1 at every joint by mirroring handles
 * (each incoming handle becomes the reflection of the outgoing one). */
COASTER_API coaster_result coaster_track_make_c1(coaster_track *track, coaster_status *st);
/* The same rule at the one joint where segment `joint` begins (nothing closed; not built) or, with
 * COASTER_C1_LONGER, the shorter of its two handles becomes the reflection of the longer (a
 * zero-length one takes the other's direction). COASTER_ERANGE for a handle beyond 1e6 (make_c1
 * too: then no handle moved). */
#define COASTER_C1_LONGER 1
COASTER_API coaster_result coaster_track_make_joint_c1(coaster_track *track, int joint, int flags, coaster_status *st);
/* Optional: make the closed track C2 at every joint, the joint points kept: the handles are
 * moved so that tangent and curvature carry on through every joint (one cubic spline through the
 * joint points, each segment's parameter scaled to about its length). Needs two segments; closes
 * the track first (as make_c1 does); not built. COASTER_EZEROLEN for a segment of no length. */
COASTER_API coaster_result coaster_track_make_c2(coaster_track *track, coaster_status *st);
/* Build the tables, then the frames and their bank. Fails on an empty, open or zero-length
 * track (the track is then not built). */
COASTER_API coaster_result coaster_track_build(coaster_track *track, coaster_status *st);
/* Build only the fixed-step tables (points, tangents, arc length) and what evaluation needs,
 * not the frames: for programs that use the track as a curve, or ride it for its speed (a
 * small firmware then links no frame or bank code). The calls that need a frame
 * (coaster_track_eval, _sample, _at_distance, a point's COASTER_POINT_FRAME) return
 * COASTER_EINVAL until coaster_track_build; a ride moves exactly as on the full build, and
 * its state has no frame: up, lateral, g_vert and g_lat are 0. */
COASTER_API coaster_result coaster_track_build_table(coaster_track *track, coaster_status *st);
/* How the track rolls: the bank mode and, for AUTO, the ride whose speed it banks
 * for (NULL or zeroed: the default physics ride; a constant-mode desc banks for its
 * speed). Kept in the track for every later build (edits, morphs); rebuilds the
 * frames now if the track is built. The auto-bank's speed comes from an energy walk
 * along the frame keys with the ride's gravity, friction, drag, lifts and floor
 * speed (two laps from its start, so lifts and losses settle). The raw heartline
 * angle is smoothed over COASTER_BANK_SMOOTH_M metres and its roll rate held to
 * COASTER_ROLL_RATE_M degrees per metre and COASTER_ROLL_RATE_S degrees per second
 * (at 120 Hz a tick rolls the rider by 0.93 deg at most); the heartline angle is held
 * to |COASTER_BANK_MAX| deg (where the base frame itself rolls fast, near vertical, the bank
 * may pass it so that the rider's roll stays smooth). */
COASTER_API coaster_result coaster_track_set_bank(coaster_track *track, coaster_bank mode,
                                                  const coaster_ride_desc *ride, coaster_status *st);
/* Read-only views of a built track (0 / zero vectors when not built). The bounds are the
 * centreline's, at the table's samples (before 0.2.1: the control points' box). */
COASTER_API float coaster_track_length(const coaster_track *track);
COASTER_API void coaster_track_bounds(const coaster_track *track, coaster_vec3 *min, coaster_vec3 *max);
COASTER_API coaster_bank coaster_track_bank(const coaster_track *track);
/* Fix (fixed = 1) or free (0) the roll at the start of `segment` (a `bank` line). To the next
 * segment's fixed roll the roll turns as a cubic in distance, at each joint at the mean rate of
 * the segments beside it (Catmull-Rom), against the upright frame but, near vertical, against a
 * frame carried without twist (docs/reference.md, "Track files"); into a free next segment it
 * blends into the bank mode's roll (smoothstep). Not built. */
COASTER_API coaster_result coaster_track_set_segment_bank(coaster_track *track, int segment, int fixed,
                                                          float degrees, coaster_status *st);

/* The joint where segment `joint` begins (after segment joint-1, cyclically):
 * the angle between the incoming and outgoing tangents (a kink when > 1 degree),
 * the jump in the curvature vector (1/m) and the line of the segment's first point. */
typedef struct coaster_joint { float kink_deg, curvature_jump; int line; } coaster_joint;
COASTER_API coaster_result coaster_track_joint(const coaster_track *track, int joint, coaster_joint *out, coaster_status *st);

/* The section covering (segment, t), COASTER_SECTION_NONE outside every one; *speed (optional)
 * gets its speed with the kind's default resolved. A `lift` segment is track->lift. */
COASTER_API coaster_section_kind coaster_track_section_at(const coaster_track *track, int segment, float t,
                                                          float *speed);
/* 1 if the track's curve is the default track's (data/track-1..3.txt), the one curve the
 * report's classic bands were tuned for (sections and banks aside), else 0. */
COASTER_API int coaster_track_is_default(const coaster_track *track);

/* Move control point `index` (0..3) of `segment` to pos, as an editor does: a joint point (0, 3)
 * moves both segments that share it and carries its two handles by the same offset; a handle
 * (1, 2) mirrors the opposite one through the joint (make_c1's rule: the joint stays C1), or with
 * COASTER_MOVE_BREAK leaves it (a kink). Rebuilds; COASTER_ERANGE for any point beyond 1e6; on
 * failure the track is unchanged. */
#define COASTER_MOVE_MIRROR 0
#define COASTER_MOVE_BREAK 1
COASTER_API coaster_result coaster_track_move_point(coaster_track *track, int segment, int index,
                                                    coaster_vec3 pos, int flags, coaster_status *st);

/* Insert a segment after `segment` by splitting it at t (strictly inside (0, 1)) with
 * coaster_bezier_split: the curve is unchanged (each half samples it to float rounding). Both
 * halves keep the segment's lift and lift speed; its sections are re-mapped onto the halves' t
 * ranges (one the split cuts becomes one on each side); the first half keeps its `bank` line and
 * src_line, the new joint gets a fixed roll only between two fixed ones (the roll that was there),
 * and src_line 0. COASTER_ECAPACITY when the track holds COASTER_MAX_SEGMENTS. Rebuilds a built
 * track (as far as it was built); on failure the track is unchanged. */
COASTER_API coaster_result coaster_track_split_segment(coaster_track *track, int segment, float t, coaster_status *st);
/* Remove `segment`: the previous segment's end joins the next one's start, the previous segment
 * spanning both. Its handles keep their directions and are lengthened by the joint's t, read off the
 * two handles there (a split at t leaves them t : 1 - t), so removing the second half of a split
 * gives the segment back (to float rounding). The joined segment keeps the previous one's lift,
 * bank and src_line, and both ones' sections (re-mapped; one a split cut is one again).
 * COASTER_EINVAL leaving fewer than 2 segments (one would begin where it ends), COASTER_ECAPACITY
 * for more than COASTER_SECTIONS sections, COASTER_ERANGE for a handle beyond COASTER_MAX_COORD.
 * Rebuilds a built track; on failure the track is unchanged. */
COASTER_API coaster_result coaster_track_remove_segment(coaster_track *track, int segment, coaster_status *st);

/* A point on the track with its frame. tangent is the unit direction of
 * travel, up and lateral (= tangent x up, the rider's right) complete a
 * right-handed orthonormal frame. curvature is the curvature vector
 * (towards the centre, magnitude 1/radius). */
typedef struct coaster_point {
    int segment;
    float t;
    float distance;            /* from the loop's start */
    coaster_vec3 pos, tangent, up, lateral, curvature;
    float slope_k;             /* dy / sqrt(dx^2 + dz^2) along travel, clamped to +-1e6 */
    float pitch;               /* atan2(dy, horizontal run), positive climbing */
} coaster_point;

/* The one query: the point at (segment, t), t in [0, 1], or with segment COASTER_BY_DISTANCE at
 * the loop distance t (wrapped into [0, length)). segment, t, distance, pos and tangent always;
 * the parts asked for besides (the fields of the others are zero). By default position and
 * tangent come from the report's cascade (at t = i / (steps - 1): the table's sample bit for bit;
 * the distance is linear between samples); COASTER_POINT_FAST takes them from the power basis
 * instead (Horner: faster, within 3e-5 m of the cascade on a 100 m track). A frame needs
 * coaster_track_build (coaster_track_build_table: COASTER_EINVAL). */
#define COASTER_BY_DISTANCE (-1)
#define COASTER_POINT_FRAME 1u      /* up, lateral */
#define COASTER_POINT_CURVATURE 2u  /* curvature */
#define COASTER_POINT_PITCH 4u      /* pitch, slope_k */
#define COASTER_POINT_ALL 7u
#define COASTER_POINT_FAST 8u       /* position and tangent by the power basis */
COASTER_API coaster_result coaster_track_point(const coaster_track *track, int segment, float t, unsigned parts,
                                               coaster_point *out, coaster_status *st);

/* A segment's whole table, read in place for hot loops (valid until the track changes): sample i
 * is (x[i], y[i], z[i]), tangent (tx[i], ty[i], tz[i]), loop distance start + arc[i]; count is the
 * track's steps. */
typedef struct coaster_table {
    const float *x, *y, *z, *tx, *ty, *tz, *arc;
    float start;
    int count;
} coaster_table;
COASTER_API coaster_result coaster_track_table(const coaster_track *track, int segment, coaster_table *out, coaster_status *st);

/* ---- track text format (coaster-track(5), docs/reference.md) ------------------ */
/* Parse one file's text and append its segments. `name` is used in messages.
 * On any error the track is left exactly as it was. Does not close or build. */
COASTER_API coaster_result coaster_track_parse(coaster_track *track, const char *name,
                                               const char *text, size_t len, coaster_status *st);
/* Write the track's segments in the track format into buf (always terminated
 * when size > 0). *written (optional) gets the length needed, excluding NUL. */
COASTER_API coaster_result coaster_track_format(const coaster_track *track, char *buf, size_t size,
                                                size_t *written, coaster_status *st);

/* ---- a built track as C source, for flash ---------------------------------------- */
/* Write a built track as a C99 source file defining `const coaster_track NAME` with every
 * table precomputed (floats as exact hexadecimal literals), through write(ctx, text, len),
 * which returns 0 to stop (then COASTER_ESPACE; COASTER_ERANGE if some value is not finite, which
 * a built track never has). The file refuses to compile with other
 * capacities (COASTER_CAPS). A firmware links it and rides the const track without building
 * it: tools/prebuild (coaster-prebuild) does this from track files. NAME must be a C identifier. */
typedef int (*coaster_write_fn)(void *ctx, const char *text, size_t len);
COASTER_API coaster_result coaster_track_emit_c(const coaster_track *track, const char *name,
                                                coaster_write_fn write, void *ctx, coaster_status *st);

/* ---- random tracks ------------------------------------------------------------- */
/* A small integer PRNG the caller owns: same seed, same numbers everywhere. */
typedef struct coaster_rng { uint64_t state; } coaster_rng;
COASTER_API void coaster_rng_seed(coaster_rng *rng, uint64_t seed);
COASTER_API uint32_t coaster_rng_next(coaster_rng *rng);
COASTER_API float coaster_rng_float(coaster_rng *rng); /* [0,1), 24 bits */

/* A random closed, smooth (C2) track inside x,z in [-96,96], y in [1,60], in one of ten layout
 * families (ring, out-and-back, twister, terrain hugger, figure-eight, double circuit, family
 * coaster, hyper, looper, looping out-and-back; the last two with a vertical loop): segment 0
 * is the station (where a ride starts), a chain lift from it to the highest point, later hills
 * lower, a brake
 * run into the station. Every track is ridden before it is returned: inside the comfort
 * envelope, |lateral| never above 0.6 g, no load step over 0.25 g or roll step over 1 degree
 * between ticks at 120 Hz, no roll-back, into the station at 3 m/s at most, 3.5 m between
 * parts more than 12 m apart along it. Only + - * / sqrt and our own trig are used, so a
 * seed gives the same track on every IEEE-754 platform. The result is closed and built. */
COASTER_API coaster_result coaster_track_random(coaster_track *track, uint64_t seed, coaster_status *st);
/* Random tracks have at most this many segments: a track holding fewer may be refused
 * (COASTER_ECAPACITY). */
#define COASTER_RANDOM_SEGMENTS 32

/* ---- the ride ------------------------------------------------------------------ */
/*
 * Modes:
 *  - CLASSIC: the report's CheckSlope band table (coaster_classic_bands), faithfully, at 60
 *    ticks/s: the slope under the car picks a band and the parameter step is lerped towards
 *    its target. The bands were tuned by hand for one curve, and the report rode its other
 *    curves at constant velocity; so does this mode (coaster_classic: the desc's speed off the
 *    default track). docs/report.md says what the report did and where we differ from it.
 *  - CONSTANT: constant speed along arc length.
 *  - PHYSICS: the car's energy per unit mass e = v^2/2 + g y is the state.
 *    Moving ds loses (mu * N/m + drag/m * v^2) * ds (rolling friction on the
 *    normal load, quadratic air drag); v follows from e at the new height,
 *    so frictionless rides conserve energy exactly, through loops and
 *    vertical drops alike. Lifts, stations and launches add energy (flagged
 *    `lift`), brakes and station tyres take it; nothing else does (unless
 *    min_speed asks for a floor). A car that cannot crest rolls back, swings
 *    and comes to rest: coaster_ride_valley.
 */
COASTER_API coaster_ride_desc coaster_ride_desc_resolve(const coaster_ride_desc *desc);
COASTER_API const char *coaster_mode_name(coaster_mode mode);

/* The ride's state: treat as opaque (stb-style: public only so it can live on the stack
 * or in static storage); read it through coaster_ride_query and the calls below. */
typedef struct coaster_ride {
    coaster_ride_desc desc_;   /* resolved */
    double time0_;             /* simulated seconds before the current clock run */
    float rate_q33_;           /* the clock: 2^33 x ticks per second */
    int64_t owed_;             /* the clock: time fed but not yet run, ticks in 32.32 fixed point */
    uint64_t max_seconds_;     /* the clock: bits of the longest feed (COASTER_MAX_ADVANCE_TICKS) */
    uint64_t ticks_;           /* ticks run since time0 */
    uint64_t laps_;
    int segment_;              /* where the car is after the last tick (classic: its state) */
    float t_;
    float distance_, distance_lo_; /* a float pair (hi + lo): a small step at a high --rate still adds */
    float prev_distance_;
    float speed_;
    float energy_, energy_lo_; /* physics: per unit mass, J/kg, height from the track's first point; a pair */
    float step_;               /* classic: parameter advance per tick */
    float track_length_;       /* length the distance refers to (rescaled on edits) */
    int track_count_;          /* segments the position refers to (a morph may split them) */
    int lift_;                 /* energy added on the last tick (classic: the floor carried the car) */
    float drag_per_kg_, dt_;   /* physics: drag / mass; constant and physics: 1 / rate */
    int ok_;                   /* set by coaster_ride_init: a zeroed ride is refused */
    void (*tick_)(struct coaster_ride *, const struct coaster_track *); /* the mode's tick */
    void (*place_)(struct coaster_ride *, const struct coaster_track *); /* the mode's own placing, or NULL */
    coaster_vec3 tangent_, curvature_; /* physics: at the car, for the next tick's load */
    struct { int segment, sample; } cursor_; /* where the last look-up found the car */
    float dir_;                /* physics: +1 travelling forwards, -1 rolling back */
    float prev_u_;             /* velocity along the track's direction before the last tick, m/s */
    int classic_const_;        /* classic: 1 rides at constant velocity (the report's rule off its curve) */
    int reversed_;             /* physics: the last tick turned the car round without moving it */
    int rolled_back_, at_rest_; /* physics: the car rolled back at least once / has come to rest */
    float back_at_, rest_at_;  /* loop distances of the first roll-back and of the rest */
    uint64_t back_tick_, rest_tick_; /* ticks since time0 when they happened */
} coaster_ride;

/* Everything a program shows or logs (the log columns, plus the frame). */
typedef struct coaster_ride_state {
    double time_s;
    uint64_t lap;
    int segment;
    float t;
    float distance;
    coaster_vec3 pos;
    float speed, height, slope_k, pitch, g_vert, g_lat, kinetic, potential;
    int lift;
    coaster_vec3 tangent, up, lateral;
    coaster_mode mode;
    float g_long; /* longitudinal load, g: + presses the rider back into the seat (the car
                     speeds up: ASTM's +Gx, eyes back), - throws them forward (braking) */
} coaster_ride_state;

/* Check a desc without starting a ride: COASTER_ERANGE for a field that is not finite or
 * outside its range (mass <= 1e6 kg, gravity <= 1000, rate 1e-3..1e6 Hz, speeds <= 1e4 m/s,
 * min and lift speed <= 1000 m/s, friction 0..10, drag 0..1e4, start distance 0..1e9 m;
 * zero is the default, COASTER_DISABLED turns friction or drag off), COASTER_EINVAL for an
 * unknown mode. coaster_ride_init checks the same. */
COASTER_API coaster_result coaster_ride_desc_check(const coaster_ride_desc *desc, coaster_status *st);
COASTER_API coaster_result coaster_ride_init(coaster_ride *ride, const coaster_track *track,
                                             const coaster_ride_desc *desc, coaster_status *st);
/* The same for a physics ride only (desc's mode default or physics, else COASTER_EINVAL): a
 * firmware that starts its rides this way and never calls coaster_ride_set_mode links neither
 * the classic nor the constant mode. */
COASTER_API coaster_result coaster_ride_init_physics(coaster_ride *ride, const coaster_track *track,
                                                     const coaster_ride_desc *desc, coaster_status *st);
/* Seconds per tick of this ride's mode. */
COASTER_API double coaster_ride_tick_seconds(const coaster_ride *ride);
/* Run exactly one tick. */
COASTER_API coaster_result coaster_ride_tick(coaster_ride *ride, const coaster_track *track, coaster_status *st);
/* Feed frame time: runs the whole ticks now due and returns in *alpha the
 * fraction of a tick left over (for drawing between ticks). The clock counts ticks in
 * 32.32 fixed point, each feed rounded to 2^-32 of a tick, and takes a tick due within
 * 2^-16 of a tick as due, so the state after the same total time does not depend on how it
 * was cut into frames (1/144 s frames and one 20 s feed give the same ticks). One call
 * runs at most COASTER_MAX_ADVANCE_TICKS ticks (a few seconds of CPU); more is
 * refused with COASTER_ERANGE and nothing run: feed long rides in parts. */
COASTER_API coaster_result coaster_ride_advance(coaster_ride *ride, const coaster_track *track,
                                                double seconds, float *alpha, coaster_status *st);
/* The state of the current tick, with the car placed `alpha` (the fraction
 * coaster_ride_advance returned) of a tick further along the last tick's motion,
 * for drawing between ticks; 0 gives exactly the current tick. */
COASTER_API coaster_result coaster_ride_query(const coaster_ride *ride, const coaster_track *track,
                                              float alpha, coaster_ride_state *out, coaster_status *st);
/* Read-only views of the ride for programs (the struct's fields are private). */
COASTER_API double coaster_ride_time(const coaster_ride *ride);     /* simulated seconds */
COASTER_API uint64_t coaster_ride_laps(const coaster_ride *ride);   /* laps completed */
COASTER_API coaster_mode coaster_ride_mode(const coaster_ride *ride);
COASTER_API float coaster_ride_speed(const coaster_ride *ride);     /* m/s after the last tick */
/* A physics car that could not crest rolls back, swings and comes to rest in a valley (no
 * floor speed moves it on: see coaster_ride_desc.min_speed). 1 if it has rolled back; out
 * (optional) says where and when it first did and, once it has stopped, where it rests. */
typedef struct coaster_valley {
    int rolled_back, at_rest;
    float back_at, rest_at;         /* loop distances, m */
    double back_time, rest_time;    /* simulated seconds */
} coaster_valley;
COASTER_API int coaster_ride_valley(const coaster_ride *ride, coaster_valley *out);
/* The rule a classic ride follows on its track: COASTER_CLASSIC_BANDS or _CONSTANT (AUTO
 * resolved; any other mode: AUTO). */
COASTER_API coaster_classic coaster_ride_classic_rule(const coaster_ride *ride);
/* Switch mode keeping the car where it is. */
COASTER_API coaster_result coaster_ride_set_mode(coaster_ride *ride, const coaster_track *track,
                                                 coaster_mode mode, coaster_status *st);

/* The classic mode's band table, as data (the report's CheckSlope). */
typedef struct coaster_band {
    float lo, hi;        /* strict: lo < k < hi */
    float target;        /* step the band pulls towards */
    int kinetic;         /* 1: KE gain m*g*0.01*dt, 0: PE gain 0.5*m*g*0.01*dt */
} coaster_band;
COASTER_API const coaster_band *coaster_classic_bands(int *count);
/* One application of the band rule: the new step for slope k. */
COASTER_API float coaster_classic_step(float step, float k, float mass, float gravity, float dt);

/* ---- the ride meter (docs/ride.md, "The meter") ------------------------------------------- */
/* One caller-owned struct fed every tick's state: the force envelope against comfort limits, the
 * limits by duration, statistics, and ratings from them. */
/* Comfort limits (docs/reference.md): vertical load in g within [vert_min, vert_max],
 * |lateral| <= lat_max, an excursion counting only when held for hold_s seconds. */
typedef struct coaster_limits { float vert_min, vert_max, lat_max, hold_s; } coaster_limits;
COASTER_API coaster_limits coaster_limits_default(void); /* -1.0, +4.5, 0.5 g, 0.2 s */
/* The loads a ride met against the comfort limits. */
typedef struct coaster_envelope {
    coaster_limits limits;
    double seconds, airtime;      /* time accumulated; time with vertical load < 0 */
    float vert_min, vert_max;     /* g, extremes of any length */
    float lat_max;                /* g, largest |lateral| */
    float step_max, step_at;      /* g, largest change of the load (vertical, lateral) between two ticks; where, m */
    double held_max;              /* s, the longest stretch spent outside the limits */
    int outside;                  /* 1: some excursion lasted hold_s or longer */
    int over_axis;                /* the longest excursion past a limit: 0 none, 1 vertical over, 2 under, 3 lateral */
    float over_load, over_limit, over_at; /* g, its extreme and the limit it passed; m, where it began */
    double over_s;                /* s, how long it lasted */
    double run_, xrun_s_;         /* private: */
    float last_vert_, last_lat_, xrun_load_, xrun_limit_, xrun_at_, xrun_over_;
    int xrun_axis_, any_;
} coaster_envelope;
/* Limits by duration (after ASTM F2291; docs/ride.md, "Limits"): the rider's net load on five axes
 * (gravity included), low-passed at 5 Hz (a causal 4-pole Butterworth), sampled at
 * COASTER_JUDGE_RATE; for every duration d >= 0.2 s, the load held through the last d seconds
 * (its least magnitude over them) is judged against the limit for d. Not applied: the
 * combined-load ellipse, the halving of limits on quick reversals. Not legal advice. */
typedef enum coaster_axis {
    COASTER_AXIS_UP = 0,  /* +Gz, eyes down: pressed into the seat (g_vert > 0) */
    COASTER_AXIS_AIR,     /* -Gz, eyes up: lifted out of it, airtime (g_vert < 0) */
    COASTER_AXIS_SIDE,    /* +-Gy: lateral, either way (|g_lat|) */
    COASTER_AXIS_BACK,    /* +Gx, eyes back: the car speeds up (g_long > 0) */
    COASTER_AXIS_FRONT,   /* -Gx, eyes front: the car slows (g_long < 0) */
    COASTER_AXES
} coaster_axis;
COASTER_API const char *coaster_axis_name(coaster_axis axis); /* "up", "air", "side", "back", "front" */
/* The limit, g, for a load held `seconds` on an axis, as a magnitude (AIR's 1.5 means -1.5 g);
 * 0 for seconds < 0.2 (not judged) or an unknown axis. A step function: between two tabulated
 * durations the later, lower limit applies (UP: 6 g to 1 s, 5 g to 1.5 s, 4 g to 4 s, 3 g to
 * 11.8 s, then 2 g; AIR: 2.0 at 0.2 s, 1.5 below 7 s, then 1.1; SIDE: 3 to 1 s, then 2; BACK: 6
 * to 1 s, 4 to 4 s, 3 to 11.8 s, then 2.5; FRONT: 2.0 at 0.2 s, then 1.5). */
COASTER_API float coaster_limit_astm(coaster_axis axis, float seconds);
#define COASTER_JUDGE_RATE 50      /* Hz: the filtered loads are sampled and judged at this rate */
#define COASTER_JUDGE_SECONDS 13   /* seconds of history judged: the table's longest step (12 s) and one */
/* An axis's worst moment: where the load came closest to (or furthest past) its limit. Never
 * loaded for 0.2 s: load 0, seconds 0, limit and margin its 0.2 s limit, segment -1, time 0. */
typedef struct coaster_event {
    float load;          /* g, the held magnitude at that moment (0: the axis was never loaded) */
    float seconds;       /* how long it had been held */
    float limit;         /* the limit for that duration, g */
    float margin;        /* limit - load, g: negative when exceeded */
    float distance;      /* loop distance where the event ended, m */
    int segment;         /* and its segment (-1: none) */
    double time;         /* simulated seconds at that moment */
} coaster_event;
/* What a ride did (docs/ride.md, "Statistics and ratings"): the extremes cover every state, the
 * counts (inversions, airtime, air moments, direction changes) the first whole lap. */
typedef struct coaster_stats {
    float length;             /* m, the track */
    float height_max, height_min; /* m, the ride state's height (y) at its highest and lowest */
    float drop_max;           /* m, the largest fall from the highest point so far to a later one */
    float speed_max;          /* m/s */
    double lap_time;          /* s, the first whole lap (0: none completed) */
    int inversions;           /* times the rider turned upside down (up.y from > +0.1 to < -0.1) */
    double airtime;           /* s below 0 g vertical */
    int air_moments;          /* separate moments below 0 g */
    float load_max[COASTER_AXES]; /* g, largest magnitude per axis */
    int direction_changes;    /* times the lateral load changed side (beyond 0.1 g) */
    double seconds;           /* time accumulated */
    float crest_;             /* private: */
    uint64_t lap_;
    double lap_start_;
    int up_side_, lat_side_, air_, any_;
} coaster_stats;
/* Three ratings, modelled on OpenRCT2's public ride-rating model (docs/ride.md gives the terms):
 * each a total and the terms it sums, largest first; the same on every platform. */
#define COASTER_RATING_TERMS 8
typedef struct coaster_term { const char *name; float value; } coaster_term;
typedef struct coaster_rating { float total; int count; coaster_term term[COASTER_RATING_TERMS]; } coaster_rating;
typedef struct coaster_ratings { coaster_rating excitement, intensity, nausea; } coaster_ratings;
typedef struct coaster_meter_report {
    coaster_envelope envelope;         /* against the comfort limits */
    coaster_event worst[COASTER_AXES]; /* limits by duration: per axis, the least margin */
    int exceeded;                      /* 1: some event went past its limit, or a load was not finite */
    coaster_stats stats;
    coaster_ratings ratings;
} coaster_meter_report;
/* Treat as opaque: every field is private. ~8 KiB (13 s of filtered loads). */
typedef struct coaster_meter {
    coaster_envelope env_;
    coaster_stats stats_;
    coaster_event worst_[COASTER_AXES];
    int exceeded_, ok_;
    double carry_;                     /* the judge's: s since the last sample */
    float dt_, rate_, bq_[2][5], z_[3][2][2], acc_[3], out_[3]; /* the filter */
    float hist_[3][COASTER_JUDGE_RATE * COASTER_JUDGE_SECONDS]; /* filtered samples */
    int block_, count_, head_, filled_, jany_;
} coaster_meter;
/* Start (before the first tick; limits NULL: the defaults); errors as every call with a track. */
COASTER_API coaster_result coaster_meter_init(coaster_meter *m, const coaster_track *track,
                                              const coaster_limits *limits, coaster_status *st);
/* One tick's state that lasted dt seconds (the ride's tick; dt 0 adds the start, as no time). */
COASTER_API void coaster_meter_add(coaster_meter *m, const coaster_ride_state *s, double dt);
/* What the ride met so far, with its ratings; COASTER_EINVAL for NULL or a meter never started. */
COASTER_API coaster_result coaster_meter_read(const coaster_meter *m, coaster_meter_report *out, coaster_status *st);

/* ---- morphing -------------------------------------------------------------------- */
/* From one track to another by lerping control points with smoothstep easing,
 * the report lerped them linearly; the smoothstep easing, and the matching of tracks
 * with different segment counts below, are ours. Tracks with different segment counts are matched by
 * splitting the longest segments of the shorter one (which keeps its shape); the morph lands on
 * the target itself, with its own segments. */
/* Treat as opaque: every field is private (names ending in '_'). Its three sides (from, to and the
 * target as given) live in memory the caller hands to coaster_morph_start. */
typedef struct coaster_morph_side_ {
    coaster_vec3 (*cp)[4];
    unsigned char *lift, *bank;
    float *speed, *deg;
    coaster_section (*sec)[COASTER_SECTIONS];
} coaster_morph_side_;
typedef struct coaster_morph {
    int count_, target_count_, cap_, active_;
    coaster_morph_side_ from_, to_, target_;
    float duration_, elapsed_;
} coaster_morph;
/* The bytes a morph between tracks of up to `segments` segments (the larger count) needs. */
#define COASTER_PRIV_SIDE_BYTES(n) \
    (COASTER_PRIV_A16((size_t)(n) * 48u) + 2u * COASTER_PRIV_A16(n) + 2u * COASTER_PRIV_A16((size_t)(n) * 4u) + \
     COASTER_PRIV_A16((size_t)(n) * 32u))
#define COASTER_MORPH_BYTES(segments) (15u + 3u * COASTER_PRIV_SIDE_BYTES(segments))
COASTER_API size_t coaster_morph_bytes(int segments);
/* Start a morph from `from` to `to` over `seconds`, in mem (size bytes: COASTER_MORPH_BYTES of the
 * larger segment count; COASTER_ESPACE naming the bytes otherwise). The ridden track must hold
 * that many segments too (coaster_morph_advance: COASTER_ECAPACITY). */
COASTER_API coaster_result coaster_morph_start(coaster_morph *morph, void *mem, size_t size, const coaster_track *from,
                                               const coaster_track *to, float seconds, coaster_status *st);
/* Advance the morph by dt seconds and rebuild `track` (which should be the
 * track being ridden) to the in-between shape. The ride keeps its fraction
 * of the loop (see coaster_ride). Returns COASTER_OK; *done (optional) is 1
 * once the target shape is reached. */
COASTER_API coaster_result coaster_morph_advance(coaster_morph *morph, coaster_track *track,
                                                 float dt, int *done, coaster_status *st);

/* Stop a morph where it stands (the track keeps its in-between shape); is it running? */
COASTER_API void coaster_morph_stop(coaster_morph *morph);
COASTER_API int coaster_morph_active(const coaster_morph *morph);

#ifdef __cplusplus
}
#endif
#endif /* COASTER_H */
