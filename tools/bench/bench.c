/* bench.c - libcoaster against a hand-written baseline (baseline.c), the report's own loops
 * and SISL (peer.c), in one binary with the library's flags, on the default track.
 *   bench time            every time ratio: medians of alternated runs, in this one run
 *   bench accuracy        errors against long double, and the checks that both sides of a
 *                         ratio compute the same (exit 1 if not: a bench bug)
 *   bench list            the timed loops, with the units one call of each covers
 *   bench count NAME N    N calls of loop NAME (under callgrind, --toggle-collect=NAME)
 *   bench count-physics N | count-base-physics N | count-classic N    N ticks from the start
 *   bench physics-check N the largest speed difference between our tick and the baseline's
 * BENCH_COUNTS names a file of `loop instructions-per-unit` lines (tools/bench/run writes it
 * from callgrind before `bench time`): each ratio line then carries both sides' counts. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <time.h>
#include <unistd.h>
#include "coaster.h"
#include "load.h"
#include "report.h"
#include "bench.h"
#include "baseline.h"

#define REPS 101
#define INNER 10
#define TICKS 2000 /* ticks in one timed tick loop */

coaster_track track;
volatile float sink;
int rseg[CALLS], ridx[CALLS];
float rt[CALLS], rdist[CALLS];
static coaster_ride ride0;
static base_ride bride0;
static GLfloatPoint out_pts[BASE_SEGMENTS][BASE_STEPS];
coaster_point ring[64]; /* results land here: no chain of dependent adds between calls */
/* Every segment's table, read in place (coaster_track_table, once after the build: valid until the
 * track changes, and a rebuild writes the same memory). */
static coaster_table tabs[BASE_SEGMENTS];

/* Sample i of a table, as the plain array read gives it: position, unit tangent, loop distance. */
static inline void table_read(const coaster_table *tb, int i, coaster_point *out)
{
    out->pos.x = tb->x[i];
    out->pos.y = tb->y[i];
    out->pos.z = tb->z[i];
    out->tangent.x = tb->tx[i];
    out->tangent.y = tb->ty[i];
    out->tangent.z = tb->tz[i];
    out->distance = tb->start + tb->arc[i];
}

/* The checked way: the table asked for at every read (0.3's coaster_track_read). */
static inline void checked_read(int s, int i, coaster_point *out)
{
    coaster_table tb;
    if (coaster_track_table(&track, s, &tb, NULL) == COASTER_OK) table_read(&tb, i, out);
}

/* ---- the timed loops (named, not static: callgrind toggles on them) ---------------------- */
/* One loop each, the same shape on both sides: every sample in order, or the CALLS random
 * arguments; each result lands in the ring (OUT). The call is the only difference. */
#define SEQ_LOOP(name, call)                                                                       \
    BENCH_NOINLINE void name(void)                                                                 \
    {                                                                                              \
        int s, i, k = 0;                                                                           \
        for (s = 0; s < track.count; s++)                                                          \
            for (i = 0; i < BASE_STEPS; i++, k++) call;                                            \
        sink = ring[5].pos.x;                                                                      \
    }
#define RAND_LOOP(name, call)                                                                      \
    BENCH_NOINLINE void name(void)                                                                 \
    {                                                                                              \
        int k;                                                                                     \
        for (k = 0; k < CALLS; k++) call;                                                          \
        sink = ring[5].pos.x;                                                                      \
    }
#define OUT ring[k & 63]
/* In order, ours asks for each segment's table once and reads it in place. */
BENCH_NOINLINE void read_ours_seq(void)
{
    int s, i, k = 0;
    for (s = 0; s < track.count; s++) {
        coaster_table tb;
        coaster_track_table(&track, s, &tb, NULL);
        for (i = 0; i < tb.count; i++, k++) table_read(&tb, i, &ring[k & 63]);
    }
    sink = ring[5].pos.x;
}
SEQ_LOOP(read_checked_seq, checked_read(s, i, &OUT))
SEQ_LOOP(read_base_seq, base_read(s, i, &OUT))
RAND_LOOP(read_ours_rand, table_read(&tabs[rseg[k]], ridx[k], &OUT))
RAND_LOOP(read_base_rand, base_read(rseg[k], ridx[k], &OUT))
RAND_LOOP(eval_ours, coaster_track_point(&track, rseg[k], rt[k], COASTER_POINT_FAST, &OUT, NULL))
RAND_LOOP(eval_lean_ours, coaster_track_point(&track, rseg[k], rt[k], 0, &OUT, NULL))
RAND_LOOP(eval_horner, base_eval(rseg[k], rt[k], &OUT))
RAND_LOOP(dist_ours, coaster_track_point(&track, COASTER_BY_DISTANCE, rdist[k], COASTER_POINT_FAST, &OUT, NULL))
RAND_LOOP(dist_lean_ours, coaster_track_point(&track, COASTER_BY_DISTANCE, rdist[k], 0, &OUT, NULL))
RAND_LOOP(dist_base, base_at_distance(rdist[k], &OUT))
#undef OUT
/* The tables alone: what the report's loop computed (bit for bit), with tangents and arc length. */
BENCH_NOINLINE void table_ours(void)
{
    coaster_track_build_table(&track, NULL);
    sink = coaster_track_length(&track);
}
BENCH_NOINLINE void build_ours(void)
{
    coaster_track_build(&track, NULL);
    sink = coaster_track_length(&track);
}
/* The report's bare point loop (tests/report.h ComputeBezier) over the same samples, from the
 * segment's control points in its own array, as the report kept them (through the track's pointer
 * the compiler would reload them each sample: the stores might alias them). */
BENCH_NOINLINE void report_decasteljau(void)
{
    int s, i;
    for (s = 0; s < track.count; s++) {
        GLfloatPoint p[4];
        memcpy(p, track.cp[s], sizeof p);
        for (i = 0; i < BASE_STEPS; i++)
            ComputeBezier(&out_pts[s][i], &p[0], &p[1], &p[2], &p[3], (float)i / (float)(BASE_STEPS - 1));
    }
    sink = out_pts[track.count - 1][BASE_STEPS - 1].x;
}
BENCH_NOINLINE void report_bernstein(void)
{
    int s, i;
    for (s = 0; s < track.count; s++) {
        GLfloatPoint p[4];
        memcpy(p, track.cp[s], sizeof p);
        for (i = 0; i < BASE_STEPS; i++) out_pts[s][i] = PointOnSpline(p, (float)i / (float)(BASE_STEPS - 1));
    }
    sink = out_pts[track.count - 1][BASE_STEPS - 1].x;
}
BENCH_NOINLINE void tick_ours(void)
{
    static coaster_ride r;
    int k;
    r = ride0;
    for (k = 0; k < TICKS; k++) coaster_ride_tick(&r, &track, NULL);
    sink = coaster_ride_speed(&r);
}
BENCH_NOINLINE void tick_base(void)
{
    static base_ride r;
    int k;
    r = bride0;
    for (k = 0; k < TICKS; k++) base_tick(&r);
    sink = r.speed;
}

#define SAMPLES ((double)track.count * BASE_STEPS)
typedef bench_loop loop;
static const loop *find_loop(const char *name, double *per);

/* ---- setup ------------------------------------------------------------------------- */
static void load_default(void)
{
    int s;
    bench_load_default(&track, BASE_SEGMENTS, BASE_STEPS);
    if (coaster_track_build(&track, NULL) != COASTER_OK) exit(1);
    for (s = 0; s < track.count; s++)
        if (coaster_track_table(&track, s, &tabs[s], NULL) != COASTER_OK || tabs[s].count != BASE_STEPS) exit(1);
}

static void setup(void)
{
    coaster_rng rng;
    coaster_ride_desc d;
    int k;
    load_default();
    coaster_rng_seed(&rng, 14);
    for (k = 0; k < CALLS; k++) {
        rseg[k] = (int)(coaster_rng_next(&rng) % (uint32_t)track.count);
        ridx[k] = (int)(coaster_rng_next(&rng) % BASE_STEPS);
        rt[k] = coaster_rng_float(&rng);
        rdist[k] = coaster_rng_float(&rng) * coaster_track_length(&track);
        if (!(rdist[k] < coaster_track_length(&track))) rdist[k] = 0.0f;
    }
    memset(&d, 0, sizeof d);
    d.mode = COASTER_MODE_PHYSICS;
    if (coaster_ride_init(&ride0, &track, &d, NULL) != COASTER_OK) exit(1);
    base_setup(&track, &d);
    base_ride_start(&bride0);
    peer_setup();
}

/* ---- timing, the load mark, the lines -------------------------------------------------- */
static double now(void)
{
    struct timespec ts;
    clock_gettime(CLOCK_MONOTONIC, &ts);
    return (double)ts.tv_sec + ts.tv_nsec * 1e-9;
}

static int cmp(const void *a, const void *b)
{
    double x = *(const double *)a, y = *(const double *)b;
    return x < y ? -1 : x > y;
}

static double timed(void (*fn)(void))
{
    double t0 = now();
    int k;
    for (k = 0; k < INNER; k++) fn();
    return (now() - t0) / INNER;
}

void bench_pair(void (*fa)(void), void (*fb)(void), int reps, double *ma, double *mb)
{
    static double a[1001], b[1001];
    int r;
    if (reps > 1001) reps = 1001;
    for (r = 0; r < 3; r++) { fa(); fb(); } /* warm up */
    for (r = 0; r < reps; r++) { /* alternate the order so drift hits both alike */
        if (r & 1) { a[r] = timed(fa); b[r] = timed(fb); }
        else { b[r] = timed(fb); a[r] = timed(fa); }
    }
    qsort(a, (size_t)reps, sizeof a[0], cmp);
    qsort(b, (size_t)reps, sizeof b[0], cmp);
    *ma = a[reps / 2];
    *mb = b[reps / 2];
}

static double load_first = -1.0, load_max;
static char mark[96];

/* The 1-minute load average, at the start and at the end of the timed part: above the cores,
 * every time line is marked unreliable. */
static void read_load(void)
{
    FILE *f = fopen("/proc/loadavg", "r");
    double l = 0.0;
    long cores = sysconf(_SC_NPROCESSORS_ONLN);
    if (f) {
        if (fscanf(f, "%lf", &l) != 1) l = 0.0;
        fclose(f);
    }
    if (cores < 1) cores = 1;
    if (load_first < 0.0) load_first = l;
    else printf("load_average start %.2f end %.2f on %ld cores\n", load_first, l, cores);
    if (l > load_max) load_max = l;
    mark[0] = '\0';
    if (load_max > (double)cores) snprintf(mark, sizeof mark, " (unreliable: load %.2f on %ld cores)", load_max, cores);
}

const char *bench_mark(void) { return mark; }

/* Lines are kept until the timed part is over: the load at its end marks them all. */
static char lines[48][480];
static int nlines, ltimed[48];

static void add_line(int timed_line, const char *fmt, ...)
{
    va_list ap;
    if (nlines >= 48) return;
    va_start(ap, fmt);
    vsnprintf(lines[nlines], sizeof lines[0], fmt, ap);
    va_end(ap);
    ltimed[nlines++] = timed_line;
}

void bench_note(const char *text) { add_line(0, "%s", text); }

static void flush_lines(void)
{
    int k;
    for (k = 0; k < nlines; k++) printf("%s%s\n", lines[k], ltimed[k] ? mark : "");
    nlines = 0;
}

/* Instructions per unit of a loop, from BENCH_COUNTS (negative: not counted). */
static double count_of(const char *fn)
{
    const char *path = getenv("BENCH_COUNTS");
    char name[64];
    double v, found = -1.0;
    FILE *f = path ? fopen(path, "r") : NULL;
    if (!f) return -1.0;
    while (fscanf(f, "%63s %lf", name, &v) == 2)
        if (strcmp(name, fn) == 0) found = v;
    fclose(f);
    return found;
}

double bench_ratio(const char *name, const char *what, void (*ours)(void), const char *ours_fn, void (*other)(void),
                   const char *other_fn, double per)
{
    double o, p, co = count_of(ours_fn), cp = count_of(other_fn);
    char counts[128] = "";
    bench_pair(ours, other, REPS, &o, &p);
    if (co >= 0.0 && cp >= 0.0)
        snprintf(counts, sizeof counts, " [callgrind instructions per call: ours %.1f, other %.1f]", co, cp);
    add_line(1, "median_ns %s ours %.2f other %.2f (a %s)", name, o * 1e9 / per, p * 1e9 / per,
             per == TICKS ? "tick" : per == SAMPLES ? "sample" : "call");
    add_line(1, "ratio %s %.2f (%s)%s", name, p / o, what, counts);
    return p / o;
}

void bench_goal(const char *name, double value, double goal, int at_least, const char *fmt, int timed_line)
{
    char v[32], gl[32];
    int met = at_least ? value >= goal : value <= goal;
    snprintf(v, sizeof v, fmt, value);
    snprintf(gl, sizeof gl, fmt, goal);
    add_line(timed_line, "goal %s %s %s (%s%s)", name, met ? "met" : "missed", v, at_least ? ">= " : "<= ", gl);
}

/* ---- bench time ------------------------------------------------------------------------ */
static void bench_time(void)
{
    double r, a, b;
    read_load();
    r = bench_ratio("read_inorder_vs_array", "position, unit tangent, loop distance of every sample in order; coaster_track_table once a segment, its arrays read in place, against a plain array read",
                    read_ours_seq, "read_ours_seq", read_base_seq, "read_base_seq", SAMPLES);
    bench_goal("read_inorder_vs_array", r, 0.95, 1, "%.2f", 1);
    r = bench_ratio("read_random_vs_array", "the same at random (seg, i); the tables of coaster_track_table read in place against a plain array read",
                    read_ours_rand, "read_ours_rand", read_base_rand, "read_base_rand", CALLS);
    bench_goal("read_random_vs_array", r, 0.95, 1, "%.2f", 1);
    bench_ratio("read_checked_vs_array", "the same in order, coaster_track_table called for every sample (0.3's checked coaster_track_read; its checks cost more than the read)",
                read_checked_seq, "read_checked_seq", read_base_seq, "read_base_seq", SAMPLES);
    r = bench_ratio("eval_horner_vs_ours", "position, unit tangent, loop distance at random (seg, t); coaster_track_point COASTER_POINT_FAST (power basis) against the Horner baseline",
                    eval_ours, "eval_ours", eval_horner, "eval_horner", CALLS);
    bench_goal("eval_fast_vs_horner", r, 1.0, 1, "%.2f", 1);
    bench_ratio("eval_lean_vs_horner", "the same by coaster_track_point, parts 0: the report's cascade (the table's values bit for bit at a sample's t), against Horner",
                eval_lean_ours, "eval_lean_ours", eval_horner, "eval_horner", CALLS);
    r = bench_ratio("by_distance_vs_search", "position, unit tangent at random loop distances; coaster_track_point COASTER_BY_DISTANCE, COASTER_POINT_FAST against binary search + Horner",
                    dist_ours, "dist_ours", dist_base, "dist_base", CALLS);
    bench_goal("by_distance_vs_search", r, 1.0, 1, "%.2f", 1);
    bench_ratio("lean_at_distance_vs_search", "the same by coaster_track_point COASTER_BY_DISTANCE, parts 0 (the cascade) against binary search + Horner",
                dist_lean_ours, "dist_lean_ours", dist_base, "dist_base", CALLS);
    bench_ratio("physics_tick_vs_baseline", "2000 physics ticks from the start, default track and ride; coaster_ride_tick against the baseline tick",
                tick_ours, "tick_ours", tick_base, "tick_base", TICKS);
    r = bench_ratio("table_vs_report_decasteljau", "our table build (points bit-identical, tangents, arc) against the report's bare point loop",
                    table_ours, "table_ours", report_decasteljau, "report_decasteljau", SAMPLES);
    bench_goal("table_build_vs_point_loop", r, 0.62, 1, "%.2f", 1);
    bench_ratio("table_vs_report_bernstein_powf", "our table build against the report's powf Bernstein point loop",
                table_ours, "table_ours", report_bernstein, "report_bernstein", SAMPLES);
    bench_pair(table_ours, build_ours, REPS, &a, &b);
    build_ours(); /* the alternation may end on a table-only build: the point queries need frames */
    add_line(1, "median_us table_build %.2f track_build_with_frames_and_bank %.2f", a * 1e6, b * 1e6);
    bench_goal("table_build_ns_per_sample", a * 1e9 / SAMPLES, 2.2, 0, "%.2f", 1);
    peer_time();
    read_load();
    flush_lines();
}

/* ---- bench accuracy: errors, and that both sides of each ratio compute the same ----------- */
static long double ld_lerp(long double a, long double b, long double t) { return a + (b - a) * t; }

void bench_ld_point(int s, long double t, long double out[3])
{
    int k;
    for (k = 0; k < 3; k++) {
        long double a = (&track.cp[s][0].x)[k], b = (&track.cp[s][1].x)[k], c = (&track.cp[s][2].x)[k],
                    d = (&track.cp[s][3].x)[k];
        long double ab = ld_lerp(a, b, t), bc = ld_lerp(b, c, t), cd = ld_lerp(c, d, t);
        out[k] = ld_lerp(ld_lerp(ab, bc, t), ld_lerp(bc, cd, t), t);
    }
}

static double dist_ld(const coaster_vec3 *p, const long double e[3])
{
    long double dx = e[0] - p->x, dy = e[1] - p->y, dz = e[2] - p->z;
    return (double)sqrtl(dx * dx + dy * dy + dz * dz);
}

static double vdiff(coaster_vec3 a, coaster_vec3 b)
{
    double x = fabs((double)a.x - b.x), y = fabs((double)a.y - b.y), z = fabs((double)a.z - b.z);
    return x > y ? (x > z ? x : z) : (y > z ? y : z);
}

static double table_error(void)
{
    double worst = 0.0;
    int s, i;
    for (s = 0; s < track.count; s++)
        for (i = 0; i < BASE_STEPS; i++) {
            coaster_point p;
            long double e[3];
            table_read(&tabs[s], i, &p);
            bench_ld_point(s, (long double)i / (BASE_STEPS - 1), e);
            if (dist_ld(&p.pos, e) > worst) worst = dist_ld(&p.pos, e);
        }
    return worst;
}

/* Largest difference of ours against the baseline over the random lists; fails the run beyond tol. */
static int agree(const char *what, int kind, double tol)
{
    double dp = 0.0, dt = 0.0, dd = 0.0, eo = 0.0, eb = 0.0;
    int k;
    for (k = 0; k < CALLS; k++) {
        coaster_point o, b;
        long double e[3];
        memset(&o, 0, sizeof o), memset(&b, 0, sizeof b);
        if (kind == 0) { table_read(&tabs[rseg[k]], ridx[k], &o); base_read(rseg[k], ridx[k], &b); }
        if (kind == 1) { coaster_track_point(&track, rseg[k], rt[k], COASTER_POINT_FAST, &o, NULL); base_eval(rseg[k], rt[k], &b); }
        if (kind == 2) { coaster_track_point(&track, COASTER_BY_DISTANCE, rdist[k], COASTER_POINT_FAST, &o, NULL); base_at_distance(rdist[k], &b); }
        if (kind == 3) { coaster_track_point(&track, rseg[k], rt[k], 0, &o, NULL); base_eval(rseg[k], rt[k], &b); }
        if (vdiff(o.pos, b.pos) > dp) dp = vdiff(o.pos, b.pos);
        if (vdiff(o.tangent, b.tangent) > dt) dt = vdiff(o.tangent, b.tangent);
        if (fabs((double)o.distance - b.distance) > dd) dd = fabs((double)o.distance - b.distance);
        if (kind == 1 || kind == 3) {
            bench_ld_point(rseg[k], rt[k], e);
            if (dist_ld(&o.pos, e) > eo) eo = dist_ld(&o.pos, e);
            if (dist_ld(&b.pos, e) > eb) eb = dist_ld(&b.pos, e);
        }
    }
    printf("check %s ours_vs_baseline max_diff position %.3g m tangent %.3g distance %.3g m (tolerance %.0e)\n", what, dp, dt,
           dd, tol);
    if (kind == 1 || kind == 3)
        printf("accuracy %s_max_position_error_m ours %.3g horner %.3g (random (seg,t), against long double de Casteljau)\n",
               what, eo, eb);
    if (dp > tol || dt > tol || dd > tol) {
        fprintf(stderr, "bench: %s: the baseline does not compute what ours does (a bench bug)\n", what);
        return 1;
    }
    return 0;
}

static int bench_accuracy(void)
{
    double ext = 0.0, worst = table_error();
    coaster_vec3 bmin, bmax;
    int k, bad = 0;
    coaster_track_bounds(&track, &bmin, &bmax);
    for (k = 0; k < 3; k++)
        if ((&bmax.x)[k] - (&bmin.x)[k] > ext) ext = (&bmax.x)[k] - (&bmin.x)[k];
    printf("accuracy max_position_error_m %.3g extent_m %.1f relative %.3g\n", worst, ext, worst / ext);
    bad |= agree("read", 0, 0.0);
    bad |= agree("eval_fast", 1, 1e-3);
    bad |= agree("eval_lean", 3, 1e-3);
    bad |= agree("by_distance", 2, 1e-3);
    bad |= peer_accuracy();
    flush_lines();
    return bad;
}

/* ---- counting and the physics check ------------------------------------------------------ */
static int physics_check(long n)
{
    static coaster_ride r;
    static base_ride b;
    double worst = 0.0, at = 0.0;
    coaster_valley v;
    long k;
    r = ride0, b = bride0;
    for (k = 0; k < n; k++) {
        double d;
        coaster_ride_tick(&r, &track, NULL);
        base_tick(&b);
        d = fabs((double)coaster_ride_speed(&r) - b.speed);
        if (d > worst) worst = d, at = b.dist;
    }
    coaster_ride_valley(&r, &v);
    printf("check physics_tick ours_vs_baseline max_speed_diff %.3g m/s at %.1f m over %ld ticks, laps %lu, "
           "default track and ride (chain lift, station, brake)\n",
           worst, at, n, (unsigned long)coaster_ride_laps(&r));
    if (worst > 1e-3 || b.stalled || v.rolled_back) {
        fprintf(stderr, "bench: the baseline tick is not the library's model (or the car stalled): a bench bug\n");
        return 1;
    }
    return 0;
}

static void count_ticks(const char *mode, long n)
{
    long k;
    if (strcmp(mode, "count-base-physics") == 0) {
        static base_ride b;
        b = bride0;
        for (k = 0; k < n; k++) base_tick(&b);
        sink = b.speed;
        return;
    }
    if (strcmp(mode, "count-classic") == 0) {
        coaster_ride_desc d;
        memset(&d, 0, sizeof d);
        d.mode = COASTER_MODE_CLASSIC;
        coaster_ride_init(&ride0, &track, &d, NULL);
    }
    for (k = 0; k < n; k++) coaster_ride_tick(&ride0, &track, NULL);
    sink = coaster_ride_speed(&ride0);
}

static const loop loops[] = {
    {"read_ours_seq", read_ours_seq, 0}, {"read_checked_seq", read_checked_seq, 0}, {"eval_lean_ours", eval_lean_ours, CALLS},
    {"dist_lean_ours", dist_lean_ours, CALLS}, {"read_base_seq", read_base_seq, 0}, {"read_ours_rand", read_ours_rand, CALLS},
    {"read_base_rand", read_base_rand, CALLS}, {"eval_ours", eval_ours, CALLS}, {"eval_horner", eval_horner, CALLS},
    {"dist_ours", dist_ours, CALLS}, {"dist_base", dist_base, CALLS}, {"tick_ours", tick_ours, TICKS},
    {"tick_base", tick_base, TICKS}, {"table_ours", table_ours, 0}, {"report_decasteljau", report_decasteljau, 0},
    {"report_bernstein", report_bernstein, 0}, {"build_ours", build_ours, 0}};

/* A loop of this file or of peer.c; per: the units (calls, samples, ticks) one run covers. */
static const loop *find_loop(const char *name, double *per)
{
    size_t k;
    for (k = 0; k < sizeof loops / sizeof loops[0]; k++)
        if (strcmp(loops[k].name, name) == 0) {
            *per = loops[k].per > 0 ? loops[k].per : SAMPLES;
            return &loops[k];
        }
    for (k = 0; peer_loops[k].name; k++)
        if (strcmp(peer_loops[k].name, name) == 0) {
            *per = peer_loops[k].per > 0 ? peer_loops[k].per : SAMPLES;
            return &peer_loops[k];
        }
    return NULL;
}

static void list_loops(void)
{
    size_t k;
    double per;
    for (k = 0; k < sizeof loops / sizeof loops[0]; k++) printf("%s %.0f\n", loops[k].name, (find_loop(loops[k].name, &per), per));
    for (k = 0; peer_loops[k].name; k++) printf("%s %.0f\n", peer_loops[k].name, (find_loop(peer_loops[k].name, &per), per));
}

int main(int argc, char **argv)
{
    const char *m = argc > 1 ? argv[1] : "";
    long n = argc > 2 ? atol(argv[argc - 1]) : 1000;
    setup();
    if (strcmp(m, "time") == 0) bench_time();
    else if (strcmp(m, "accuracy") == 0) return bench_accuracy();
    else if (strcmp(m, "list") == 0) list_loops();
    else if (strcmp(m, "physics-check") == 0) return physics_check(n);
    else if (strncmp(m, "count-", 6) == 0) count_ticks(m, n);
    else if (strcmp(m, "count") == 0 && argc > 3) {
        double per;
        const loop *l = find_loop(argv[2], &per);
        long k;
        if (!l) { fprintf(stderr, "bench: no loop %s\n", argv[2]); return 2; }
        for (k = 0; k < n; k++) l->fn();
    } else {
        fprintf(stderr, "usage: bench time|accuracy|list|count LOOP N|count-physics N|count-base-physics N|count-classic N|physics-check N\n");
        return 2;
    }
    return 0;
}
