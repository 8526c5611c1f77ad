/* check.c - the target check: the same program on a Cortex-M under QEMU and on the host. It
 * parses the default track (the report's three files, compiled in), builds it, prints the
 * built track (length, checksums of every table and of the frames) and the ride state after
 * a fixed number of ticks in every mode, all as IEEE bit patterns, so the two outputs can be
 * compared exactly. On a target it then times the library's operations with the board's
 * instruction counter: lines "instructions BOARD OPERATION N", and the stack's high-water mark.
 * The track's sizes are fwtrack.h's (FW_SEGMENTS, FW_STEPS, FW_KEYS), its memory static. */
#include <string.h>
#include "board.h"
#include "coaster.h"
#include "fwtrack.h"

extern const char coaster_fw_track_1[], coaster_fw_track_2[], coaster_fw_track_3[];

static coaster_ride ride;
#if defined(CHECK_PREBUILT) /* the track was built on the host and is in flash (tools/prebuild) */
extern const coaster_track coaster_prebuilt_track;
#define track coaster_prebuilt_track
#else
static coaster_track track;
static const coaster_track_desc desc = FW_TRACK_DESC;
static unsigned char mem[FW_TRACK_BYTES]; /* the tables and the build's working rows: the stack stays small */
#endif

/* ---- output without stdio ----------------------------------------------------------- */
static void put_u(uint32_t v)
{
    char b[12];
    int n = 11;
    b[n] = '\0';
    do b[--n] = (char)('0' + v % 10); while ((v /= 10) != 0);
    board_puts(b + n);
}

static void put_x(uint32_t v)
{
    char b[11] = "0x";
    int i;
    for (i = 0; i < 8; i++) b[2 + i] = "0123456789abcdef"[(v >> (28 - 4 * i)) & 15];
    b[10] = '\0';
    board_puts(b);
}

static uint32_t bits(float f)
{
    uint32_t u;
    memcpy(&u, &f, 4);
    return u;
}

static void put_f(const char *name, float f)
{
    board_puts(" ");
    board_puts(name);
    board_puts("=");
    put_x(bits(f));
}

static void put_v(const char *name, coaster_vec3 v)
{
    put_f(name, v.x);
    board_puts(",");
    put_x(bits(v.y));
    board_puts(",");
    put_x(bits(v.z));
}

/* FNV-1a over words. */
static uint32_t fnv(uint32_t h, const float *p, int n)
{
    int i;
    for (i = 0; i < n; i++) {
        uint32_t w = bits(p[i]);
        int k;
        for (k = 0; k < 4; k++) h = (h ^ ((w >> (8 * k)) & 255u)) * 16777619u;
    }
    return h;
}

/* ---- the checks ---------------------------------------------------------------------- */
#if defined(CHECK_PREBUILT)
static int load(void) { return 0; }
#else
static int load(void)
{
    const char *files[3] = {coaster_fw_track_1, coaster_fw_track_2, coaster_fw_track_3};
    const char *names[3] = {"track-1.txt", "track-2.txt", "track-3.txt"};
    int i;
    if (coaster_track_init(&track, mem, sizeof mem, &desc, NULL) != COASTER_OK) return 1;
    for (i = 0; i < 3; i++)
        if (coaster_track_parse(&track, names[i], files[i], strlen(files[i]), 0) != COASTER_OK) return 1;
    coaster_track_close(&track, NULL);
    return coaster_track_build(&track, 0) != COASTER_OK;
}
#endif

static void print_track(void)
{
    uint32_t hp = 2166136261u, ht = hp, ha = hp, hf = hp;
    int s, i;
    for (s = 0; s < track.count; s++) {
        coaster_table tab;
        coaster_track_table(&track, s, &tab, NULL);
        hp = fnv(fnv(fnv(hp, tab.x, tab.count), tab.y, tab.count), tab.z, tab.count);
        ht = fnv(fnv(fnv(ht, tab.tx, tab.count), tab.ty, tab.count), tab.tz, tab.count);
        ha = fnv(ha, tab.arc, tab.count);
        for (i = 0; i < tab.count; i += 7) {
            coaster_point p;
            coaster_track_point(&track, s, (float)i / (float)(tab.count - 1), COASTER_POINT_ALL, &p, NULL);
            hf = fnv(hf, &p.up.x, 3);
            hf = fnv(hf, &p.lateral.x, 3);
            hf = fnv(hf, &p.curvature.x, 3);
        }
    }
    board_puts("track segments=");
    put_u((uint32_t)track.count);
    put_f("length", coaster_track_length(&track));
    board_puts(" points=");
    put_x(hp);
    board_puts(" tangents=");
    put_x(ht);
    board_puts(" arc=");
    put_x(ha);
    board_puts(" frames=");
    put_x(hf);
    board_puts("\n");
}

static void print_state(const char *mode)
{
    coaster_ride_state s;
    coaster_ride_query(&ride, &track, 0.0f, &s, NULL);
    board_puts("ride ");
    board_puts(mode);
    board_puts(" seg=");
    put_u((uint32_t)s.segment);
    board_puts(" lap=");
    put_u((uint32_t)s.lap);
    put_f("time", (float)s.time_s);
    put_f("t", s.t);
    put_f("distance", s.distance);
    put_f("speed", s.speed);
    put_f("kinetic", s.kinetic);
    put_f("potential", s.potential);
    put_v("pos", s.pos);
    put_v("tangent", s.tangent);
    put_v("up", s.up);
    put_f("g_vert", s.g_vert);
    put_f("g_lat", s.g_lat);
    put_f("pitch", s.pitch);
    board_puts("\n");
}

/* Where each mode's state is printed, in seconds of ride: on the drop, in the valley, through the
 * turns, on the return and its brakes, and laps later. The default track's chain lift holds the
 * car at 4 m/s until about 22 s and a physics lap takes about 40 s: a sample on the lift would
 * see none of the physics (and a build that breaks it would still match). */
static const uint16_t sample_s[] = {24, 27, 31, 35, 38, 150};

static void ride_mode(coaster_mode mode, const char *name)
{
    coaster_ride_desc d;
    uint32_t done = 0, i, k;
    memset(&d, 0, sizeof d);
    d.mode = mode;
    coaster_ride_init(&ride, &track, &d, NULL);
    for (k = 0; k < sizeof sample_s / sizeof sample_s[0]; k++) {
        uint32_t due = (uint32_t)(sample_s[k] / coaster_ride_tick_seconds(&ride) + 0.5);
        for (i = done; i < due; i++) coaster_ride_tick(&ride, &track, NULL);
        done = due;
        print_state(name);
    }
    coaster_ride_init(&ride, &track, &d, NULL); /* the clock: 29 s fed in frames of 1/50 s */
    for (i = 0; i < 1450; i++) coaster_ride_advance(&ride, &track, 0.02, 0, NULL);
    print_state(name);
}

/* ---- instruction counts (targets only) --------------------------------------------------- */
static uint32_t overhead;

static void put_count(const char *op, uint32_t counts, uint32_t reps)
{
    /* instructions = counts * scale / 1000 / reps, rounded */
    uint64_t n = ((uint64_t)counts * board_counter_scale() + 500u * reps) / (1000u * reps);
    board_puts("instructions ");
    board_puts(board_name());
    board_puts(" ");
    board_puts(op);
    board_puts(" ");
    put_u((uint32_t)n);
    board_puts("\n");
}

static uint32_t since(uint32_t c0) { return board_counter() - c0 - overhead; }

/* A loop of known length: two instructions an iteration (subs, bne). */
static void validate_counter(void)
{
    uint32_t c0, n = 100000;
    c0 = board_counter();
    overhead = board_counter() - c0;
    c0 = board_counter();
#if defined(__arm__)
    __asm__ volatile(".syntax unified\n1: subs %0, %0, #1\n bne 1b" : "+l"(n) : : "cc");
#else
    (void)n;
#endif
    put_count("known_loop_of_200000", since(c0), 1);
}

static void time_ticks(coaster_mode mode, const char *op, uint32_t reps)
{
    coaster_ride_desc d;
    uint32_t c0, i;
    memset(&d, 0, sizeof d);
    d.mode = mode;
    coaster_ride_init(&ride, &track, &d, NULL);
    c0 = board_counter();
    for (i = 0; i < reps; i++) coaster_ride_tick(&ride, &track, NULL);
    put_count(op, since(c0), reps);
}

/* Counts of reps runs of fn. */
static uint32_t run(void (*fn)(void), uint32_t reps)
{
    uint32_t c0 = board_counter(), i;
    for (i = 0; i < reps; i++) fn();
    return since(c0);
}

#if !defined(CHECK_PREBUILT)
static void do_init(void) { coaster_track_init(&track, mem, sizeof mem, &desc, NULL); }
static void do_load(void) { load(); }
static void do_build(void) { coaster_track_build(&track, 0); }
static void do_build_table(void) { coaster_track_build_table(&track, 0); }
#endif
static void do_tick(void) { coaster_ride_tick(&ride, &track, NULL); }
static void do_advance(void) { coaster_ride_advance(&ride, &track, 1.0 / 120.0, 0, NULL); }
static void do_query(void)
{
    coaster_ride_state s;
    coaster_ride_query(&ride, &track, 0.5f, &s, NULL);
}

/* Parse and build (a firmware with a prebuilt track does neither). */
static void time_build(void)
{
#if !defined(CHECK_PREBUILT)
    const uint32_t reps = 4;
    uint32_t init = run(do_init, reps), loaded, build;
    loaded = run(do_load, reps); /* init, three parses, close, build */
    build = run(do_build, reps);
    put_count("track_build", build, reps); /* tables, frames and the auto-bank */
    put_count("parse_default_track", loaded - init - build, reps);
    put_count("track_build_table", run(do_build_table, reps), reps);
    do_build(); /* the rides below need the frames again */
#endif
}

static void time_operations(void)
{
    uint32_t ticks, adv;
    coaster_ride_desc d;
    validate_counter();
    time_build();
    time_ticks(COASTER_MODE_PHYSICS, "physics_tick", 1000);
    time_ticks(COASTER_MODE_CLASSIC, "classic_tick", 1000);
    time_ticks(COASTER_MODE_CONSTANT, "constant_tick", 1000);
    memset(&d, 0, sizeof d);
    coaster_ride_init(&ride, &track, &d, NULL);
    ticks = run(do_tick, 1000);
    coaster_ride_init(&ride, &track, &d, NULL); /* each call then runs exactly one tick */
    adv = run(do_advance, 1000);
    put_count("ride_advance_beyond_tick", adv > ticks ? adv - ticks : 0, 1000);
    put_count("ride_query", run(do_query, 1000), 1000);
}

int main(void)
{
    if (load()) {
        board_puts("check: the default track did not build\n");
        return 1;
    }
    print_track();
    ride_mode(COASTER_MODE_PHYSICS, "physics");
    ride_mode(COASTER_MODE_CLASSIC, "classic");
    ride_mode(COASTER_MODE_CONSTANT, "constant");
    if (board_counter_scale() != 0) time_operations();
    board_puts("stack ");
    board_puts(board_name());
    board_puts(" check "); /* the painted stack's high-water mark, bytes */
    put_u(board_stack_used());
    board_puts("\nend\n");
    return 0;
}
