/* test_nl2.c - the NoLimits 2 CSV round trip (frontends/track/nl2.c): the default track, a
 * 1,200 m track of 200 segments with two corkscrews that unwind, and random seeds 1..100 exported at the default step and imported at the default tolerance come
 * back within the tolerance at every one of the original's table samples, roll within 1 degree
 * there, and a lap within 1% of the original's time (both ridden as bare curves: the CSV holds
 * no lifts or sections, so both are stripped of them and ridden over a floor speed). Since 0.4 the
 * import sizes its track at run time: every track must come back (0.3 needed a build with
 * -DCOASTER_MAX_SEGMENTS=128 for that). */
#include <stdlib.h>
#include <unistd.h>
#include "helpers.h"
#include "nl2.h"

#define SEEDS 100
#define ROLL_LIMIT_DEG 1.0
#define LAP_LIMIT 0.01

static coaster_track orig, imp, bare;
static char text[1 << 24];
static char dir[64];

typedef struct trip { double pos_err, roll_err, lap_orig, lap_imp; int segments; nl2_fit_report rep; } trip;

static size_t export_csv(const coaster_track *tr)
{
    char path[128], err[512];
    static outfile o;
    long n;
    snprintf(path, sizeof path, "%s/t.csv", dir);
    assert_int_equal(outfile_open(&o, path, err, sizeof err), 0);
    if (nl2_export(tr, NL2_STEP_DEFAULT, &o, err, sizeof err) != 0) fail_msg("export: %s", err);
    assert_int_equal(outfile_commit(&o, err, sizeof err), 0);
    n = read_file(path, text, sizeof text);
    assert_true(n > 0);
    return (size_t)n;
}

/* Double cubic of a segment of the imported track and its point at u. */
static void bez(const coaster_track *tr, int s, double u, double p[3], double d1[3], double d2[3])
{
    double v = 1 - u, b[4] = {v * v * v, 3 * u * v * v, 3 * u * u * v, u * u * u};
    int k;
    for (k = 0; k < 3; k++) {
        double c0 = (&tr->cp[s][0].x)[k], c1 = (&tr->cp[s][1].x)[k], c2 = (&tr->cp[s][2].x)[k], c3 = (&tr->cp[s][3].x)[k];
        p[k] = b[0] * c0 + b[1] * c1 + b[2] * c2 + b[3] * c3;
        d1[k] = 3 * (v * v * (c1 - c0) + 2 * u * v * (c2 - c1) + u * u * (c3 - c2));
        d2[k] = 6 * (v * (c2 - 2 * c1 + c0) + u * (c3 - 2 * c2 + c1));
    }
}

/* Nearest point of segment s of tr to q, Newton from u; distance, and the parameter in *u. */
static double nearest_on(const coaster_track *tr, int s, const double q[3], double *u)
{
    double p[3], d1[3], d2[3], e[3];
    int i, k;
    for (i = 0; i < 12; i++) {
        double f = 0, fp = 0;
        bez(tr, s, *u, p, d1, d2);
        for (k = 0; k < 3; k++) { e[k] = p[k] - q[k]; f += e[k] * d1[k]; fp += d1[k] * d1[k] + e[k] * d2[k]; }
        if (fp > 0) *u -= f / fp;
        if (*u < 0) *u = 0;
        if (*u > 1) *u = 1;
    }
    bez(tr, s, *u, p, d1, d2);
    return sqrt((p[0] - q[0]) * (p[0] - q[0]) + (p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

/* Distance of q (at loop distance d of a track of length lo) from the imported track, its roll
 * against the original's up there; the segment and its neighbours are tried. */
static double distance_at(const double q[3], float d, float lo, coaster_vec3 up, double *roll)
{
    coaster_point p;
    double best = 1e30, bu = 0;
    int ds, bs = 0, n = imp.count;
    coaster_track_point(&imp, COASTER_BY_DISTANCE, d * coaster_track_length(&imp) / lo, COASTER_POINT_ALL, &p, NULL);
    for (ds = -1; ds <= 1; ds++) {
        int s = (p.segment + ds + n) % n;
        double u = ds == 0 ? p.t : ds < 0 ? 1.0 : 0.0, e = nearest_on(&imp, s, q, &u);
        if (e < best) { best = e; bs = s; bu = u; }
    }
    coaster_track_point(&imp, bs, (float)bu, COASTER_POINT_ALL, &p, NULL);
    *roll = fabs(atan2(vdot(up, p.lateral), vdot(up, p.up))) * 180.0 / M_PI;
    return best;
}

static void compare_samples(trip *t)
{
    float lo = coaster_track_length(&orig);
    int s, i;
    for (s = 0; s < orig.count; s++) {
        coaster_table tab;
        assert_int_equal(coaster_track_table(&orig, s, &tab, NULL), COASTER_OK);
        for (i = 0; i < tab.count; i++) {
            double q[3] = {tab.x[i], tab.y[i], tab.z[i]}, roll, e;
            coaster_point op;
            coaster_track_point(&orig, s, (float)i / (float)(tab.count - 1), COASTER_POINT_ALL, &op, NULL);
            e = distance_at(q, tab.start + tab.arc[i], lo, op.up, &roll);
            if (e > t->pos_err) t->pos_err = e;
            if (roll > t->roll_err) t->roll_err = roll;
        }
    }
}

/* Seconds for the first lap of a physics ride over a floor speed, on tr as a bare curve. */
static double lap_time(const coaster_track *tr)
{
    static coaster_ride ride;
    coaster_ride_desc d;
    int s, k;
    track_dup(&bare, tr); /* a copy with memory of its own: tr keeps its lifts and sections */
    for (s = 0; s < bare.count; s++) {
        bare.lift[s] = 0;
        for (k = 0; k < COASTER_SECTIONS; k++) bare.section[s][k].kind = COASTER_SECTION_NONE;
    }
    assert_int_equal(coaster_track_build(&bare, NULL), COASTER_OK);
    memset(&d, 0, sizeof d);
    d.mode = COASTER_MODE_PHYSICS;
    d.min_speed = 6.0f;
    assert_int_equal(coaster_ride_init(&ride, &bare, &d, NULL), COASTER_OK);
    while (coaster_ride_laps(&ride) < 1 && coaster_ride_time(&ride) < 600.0) coaster_ride_tick(&ride, &bare, NULL);
    return coaster_ride_time(&ride);
}

static char err[512];

static void round_trip(const char *what, trip *t)
{
    size_t n = export_csv(&orig);
    memset(t, 0, sizeof *t);
    if (nl2_import("t.csv", text, n, NL2_TOLERANCE_DEFAULT, &imp, &t->rep, err, sizeof err) != 0) {
        print_message("%-8s %s\n", what, err);
        t->segments = -1;
        return;
    }
    t->segments = t->rep.segments;
    compare_samples(t);
    t->lap_orig = lap_time(&orig);
    t->lap_imp = lap_time(&imp);
    print_message("%-8s %4d rows %2d -> %2d segments  rows: %.4f m %.2f deg  samples: %.4f m %.2f deg  lap %.2f / %.2f s (%+.2f%%) kink %.3f\n",
                  what, t->rep.rows, orig.count, t->segments, t->rep.max_error, t->rep.max_roll_error, t->pos_err, t->roll_err,
                  t->lap_orig, t->lap_imp, 100.0 * (t->lap_imp / t->lap_orig - 1.0), t->rep.max_kink);
}

/* The documented round trip: rows within the tolerance and NL2_ROLL_FIT_DEG, the original's every
 * sample within the tolerance and ROLL_LIMIT_DEG, a lap within LAP_LIMIT. */
static int check(const trip *t)
{
    return t->segments > 0 && t->rep.max_error <= NL2_TOLERANCE_DEFAULT && t->rep.max_roll_error <= NL2_ROLL_FIT_DEG &&
           t->pos_err <= NL2_TOLERANCE_DEFAULT && t->roll_err <= ROLL_LIMIT_DEG && fabs(t->lap_imp / t->lap_orig - 1.0) <= LAP_LIMIT;
}

static void default_track(void **state)
{
    static char buf[65536];
    int i;
    trip t;
    (void)state;
    track_new(&orig, 0);
    for (i = 1; i <= 3; i++) {
        char path[64];
        long n;
        snprintf(path, sizeof path, DATA_DIR "/track-%d.txt", i);
        n = read_file(path, buf, sizeof buf);
        assert_true(n > 0);
        assert_int_equal(coaster_track_parse(&orig, path, buf, (size_t)n, NULL), COASTER_OK);
    }
    assert_int_equal(coaster_track_close(&orig, NULL), COASTER_OK);
    assert_int_equal(coaster_track_build(&orig, NULL), COASTER_OK);
    round_trip("default", &t);
    if (!check(&t)) fail_msg("default: %s", t.segments < 0 ? err : "outside the tolerances");
}

static void a_track_of_200_segments(void **state)
{
    trip t;
    (void)state;
    make_big_track(&orig, 0);
    assert_int_equal(orig.count, 200);
    assert_true(coaster_track_length(&orig) > 1200.0f);
    round_trip("200 segs", &t);
    if (!check(&t)) fail_msg("200 segments: %s", t.segments < 0 ? err : "outside the tolerances");
}

static void random_seeds(void **state)
{
    int seed, bad = 0, seeds = SEEDS;
    (void)state;
    for (seed = 1; seed <= seeds; seed++) {
        char what[24];
        trip t;
        track_new(&orig, 0);
        assert_int_equal(coaster_track_random(&orig, (uint64_t)seed, NULL), COASTER_OK);
        snprintf(what, sizeof what, "seed %d", seed);
        round_trip(what, &t);
        bad += !check(&t); /* a refusal (segments -1) fails too */
    }
    print_message("%d of %d seeds round-trip\n", seeds - bad, seeds);
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(default_track),
        cmocka_unit_test(a_track_of_200_segments),
        cmocka_unit_test(random_seeds),
    };
    int r;
    strcpy(dir, "/tmp/coaster-nl2-XXXXXX");
    if (!mkdtemp(dir)) return 1;
    r = cmocka_run_group_tests(tests, NULL, NULL);
    {
        char path[128];
        snprintf(path, sizeof path, "%s/t.csv", dir);
        unlink(path);
        rmdir(dir);
    }
    return r;
}
