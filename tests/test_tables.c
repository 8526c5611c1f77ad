/* test_tables.c - the fixed-step tables hold the report's de Casteljau points bit for bit,
 * unit tangents and an arc length at least as accurate as SISL's double chord sum; the lean
 * queries agree with the table; a point gives only the parts asked for. */
#include "helpers.h"
#include "report.h"

static coaster_track tr;

/* The report's ComputeBezier at the report's t, against the table and the point there, bit for bit. */
static void assert_table_is_the_reports(const coaster_track *t)
{
    int s, i, steps = track_steps(t);
    assert_true(steps >= 2);
    for (s = 0; s < t->count; s++) {
        const GLfloatPoint *p = (const GLfloatPoint *)t->cp[s];
        coaster_table tab;
        assert_int_equal(coaster_track_table(t, s, &tab, NULL), COASTER_OK);
        assert_int_equal(tab.count, steps);
        for (i = 0; i < tab.count; i++) {
            GLfloatPoint want;
            coaster_point pt;
            float tl;
            ComputeBezier(&want, &p[0], &p[1], &p[2], &p[3], (float)i / (float)(steps - 1));
            assert_true(memcmp(&tab.x[i], &want.x, 4) == 0 && memcmp(&tab.y[i], &want.y, 4) == 0 &&
                        memcmp(&tab.z[i], &want.z, 4) == 0);
            assert_int_equal(coaster_track_point(t, s, (float)i / (float)(steps - 1), 0, &pt, NULL), COASTER_OK);
            assert_true(memcmp(&pt.pos, &want, sizeof want) == 0);
            assert_true(memcmp(&pt.tangent.x, &tab.tx[i], 4) == 0 && memcmp(&pt.tangent.y, &tab.ty[i], 4) == 0 &&
                        memcmp(&pt.tangent.z, &tab.tz[i], 4) == 0);
            tl = vlen(pt.tangent);
            assert_float_equal(tl, 1.0, 1e-6);
            assert_float_equal(pt.distance, tab.start + tab.arc[i], 1e-4);
        }
    }
}

static void table_holds_the_reports_points(void **state)
{
    (void)state;
    load_default(&tr);
    assert_table_is_the_reports(&tr);
    make_circle(&tr, 20.0f, 5.0f);
    assert_table_is_the_reports(&tr);
    track_new(&tr, 0);
    assert_int_equal(coaster_track_random(&tr, 7, NULL), COASTER_OK);
    assert_table_is_the_reports(&tr);
}

/* The tangent is the direction of the derivative (from the Bernstein form in double). */
static void tangents_are_the_derivative(void **state)
{
    int s, i, k;
    (void)state;
    load_default(&tr);
    for (s = 0; s < tr.count; s++)
        for (i = 0; i < COASTER_STEPS; i += 7) {
            double t = (double)i / (COASTER_STEPS - 1), u = 1 - t, d[3], l = 0, dot = 0;
            coaster_point smp;
            assert_int_equal(table_read(&tr, s, i, &smp, NULL), COASTER_OK);
            for (k = 0; k < 3; k++) {
                const float *c0 = &tr.cp[s][0].x, *c1 = &tr.cp[s][1].x, *c2 = &tr.cp[s][2].x, *c3 = &tr.cp[s][3].x;
                d[k] = 3 * (u * u * (c1[k] - c0[k]) + 2 * u * t * (c2[k] - c1[k]) + t * t * (c3[k] - c2[k]));
                l += d[k] * d[k];
            }
            for (k = 0; k < 3; k++) dot += d[k] / sqrt(l) * (&smp.tangent.x)[k];
            assert_true(dot > 1.0 - 1e-6);
        }
}

/* |p'(t)| in double. */
static double speed(const coaster_vec3 *c, double t)
{
    double u = 1 - t, sum = 0;
    int k;
    for (k = 0; k < 3; k++) {
        double a = (&c[0].x)[k], b = (&c[1].x)[k], cc = (&c[2].x)[k], d = (&c[3].x)[k];
        double v = 3 * (u * u * (b - a) + 2 * u * t * (cc - b) + t * t * (d - cc));
        sum += v * v;
    }
    return sqrt(sum);
}

/* Worst error of the loop distance at every sample against 5-point Gauss-Legendre per span. */
static double worst_arc_error(const coaster_track *t, double *length)
{
    static const double x5[5] = {-0.9061798459386640, -0.5384693101056831, 0.0, 0.5384693101056831, 0.9061798459386640};
    static const double w5[5] = {0.2369268850561891, 0.4786286704993665, 0.5688888888888889, 0.4786286704993665, 0.2369268850561891};
    double ref = 0, worst = 0;
    int s, i, q;
    for (s = 0; s < t->count; s++) {
        coaster_table tab;
        assert_int_equal(coaster_track_table(t, s, &tab, NULL), COASTER_OK);
        for (i = 0; i < tab.count; i++) {
            float dist = tab.start + tab.arc[i];
            if (i > 0) {
                double a = (double)(i - 1) / (tab.count - 1), h = 0.5 / (tab.count - 1);
                for (q = 0; q < 5; q++) ref += h * w5[q] * speed(t->cp[s], a + h * (x5[q] + 1));
            }
            if (fabs(dist - ref) > worst) worst = fabs(dist - ref);
        }
    }
    *length = ref;
    return worst;
}

/* A ride over hills: two humps out, two back, at 5 and 25 m. */
static void make_hills(coaster_track *t)
{
    coaster_vec3 q[4][4] = {
        {{0, 5, 0}, {20, 5, 0}, {20, 25, 10}, {40, 25, 10}},
        {{40, 25, 10}, {60, 25, 10}, {60, 8, 40}, {40, 8, 60}},
        {{40, 8, 60}, {20, 8, 80}, {0, 18, 60}, {-20, 18, 40}},
        {{-20, 18, 40}, {-40, 18, 20}, {-20, 5, 0}, {0, 5, 0}},
    };
    int i;
    track_new(t, 0);
    for (i = 0; i < 4; i++) assert_int_equal(coaster_track_add_segment(t, q[i], 0, 0.0f, NULL), COASTER_OK);
    coaster_track_close(t, NULL);
    assert_int_equal(coaster_track_build(t, NULL), COASTER_OK);
}

/* SISL's double chord sum at the same steps is 7.9e-5 m off on the default loop (make bench). */
static void arc_length_beats_the_chord_sum(void **state)
{
    double len, err;
    (void)state;
    load_default(&tr);
    err = worst_arc_error(&tr, &len);
    printf("arc error: default %.3g m of %.1f m\n", err, len);
    assert_true(err <= 7.9e-5);
    make_circle(&tr, 20.0f, 5.0f);
    err = worst_arc_error(&tr, &len);
    printf("arc error: circle %.3g of the length\n", err / len);
    assert_true(err <= 5e-7 * len);
    make_hills(&tr);
    err = worst_arc_error(&tr, &len);
    printf("arc error: hills %.3g of the length\n", err / len);
    assert_true(err <= 5e-7 * len);
}

/* The lean query at a sample's t is the table's sample; between samples it is the exact
 * point (against de Casteljau in double). */
static void lean_query_is_the_table(void **state)
{
    int s, i;
    uint32_t seed = 3;
    (void)state;
    load_default(&tr);
    for (s = 0; s < tr.count; s++)
        for (i = 0; i < COASTER_STEPS; i++) {
            coaster_point a, b;
            assert_int_equal(table_read(&tr, s, i, &a, NULL), COASTER_OK);
            assert_int_equal(coaster_track_point(&tr, s, (float)i / (float)(COASTER_STEPS - 1), 0, &b, NULL), COASTER_OK);
            assert_true(memcmp(&a.pos, &b.pos, sizeof a.pos) == 0);
            assert_true(memcmp(&a.tangent, &b.tangent, sizeof a.tangent) == 0);
            assert_float_equal(a.distance, b.distance, 1e-4);
        }
    for (i = 0; i < 2000; i++) {
        float t = test_rand(&seed);
        coaster_point a, b;
        coaster_point p;
        coaster_vec3 e;
        s = i % tr.count;
        coaster_track_point(&tr, s, t, 0, &a, NULL);
        coaster_bezier_eval(tr.cp[s], t, &e, NULL, NULL, NULL);
        assert_true(vlen(vsub(a.pos, e)) < 1e-4f);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, a.distance, 0, &b, NULL), COASTER_OK);
        assert_true(vlen(vsub(a.pos, b.pos)) < 2e-3f);
        coaster_track_point(&tr, s, t, COASTER_POINT_ALL, &p, NULL);
        assert_true(memcmp(&p.pos, &a.pos, sizeof p.pos) == 0 && memcmp(&p.tangent, &a.tangent, sizeof p.tangent) == 0);
    }
}

static void point_gives_the_parts_asked_for(void **state)
{
    coaster_point all, some;
    const coaster_vec3 zero = {0, 0, 0};
    (void)state;
    load_default(&tr);
    assert_int_equal(coaster_track_point(&tr, 1, 0.3f, COASTER_POINT_ALL, &all, NULL), COASTER_OK);
    assert_int_equal(coaster_track_point(&tr, 1, 0.3f, COASTER_POINT_CURVATURE, &some, NULL), COASTER_OK);
    assert_true(memcmp(&some.curvature, &all.curvature, sizeof all.curvature) == 0);
    assert_true(memcmp(&some.up, &zero, sizeof zero) == 0 && some.pitch == 0.0f && some.slope_k == 0.0f);
    assert_int_equal(coaster_track_point(&tr, 1, 0.3f, COASTER_POINT_FRAME | COASTER_POINT_PITCH, &some, NULL), COASTER_OK);
    assert_true(memcmp(&some.up, &all.up, sizeof all.up) == 0 && some.pitch == all.pitch);
    assert_true(memcmp(&some.curvature, &zero, sizeof zero) == 0);
    assert_int_equal(coaster_track_point(&tr, 1, 0.3f, 16u, &some, NULL), COASTER_EINVAL); /* no such part */
    assert_int_equal(coaster_track_point(&tr, 1, 0.3f, ~0u, &some, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, 10.0f, 16u, &some, NULL), COASTER_EINVAL);
    /* the fast basis gives the same parts besides position and tangent */
    assert_int_equal(coaster_track_point(&tr, 1, 0.3f, COASTER_POINT_FAST | COASTER_POINT_CURVATURE, &some, NULL), COASTER_OK);
    assert_true(some.curvature.x != 0.0f || some.curvature.y != 0.0f || some.curvature.z != 0.0f);
    assert_true(memcmp(&some.up, &zero, sizeof zero) == 0 && some.pitch == 0.0f);
    assert_true(vlen(vsub(some.pos, all.pos)) < 3e-5f && some.distance == all.distance);
}

/* A table-only build serves the curve queries and refuses what needs a frame; a ride on it
 * moves exactly as on the full build and reports no frame. */
static void table_only_build(void **state)
{
    coaster_point p;
    coaster_point smp;
    static coaster_ride ride, full;
    static coaster_track framed;
    coaster_ride_state a, b;
    float len;
    int mode;
    (void)state;
    load_default(&tr);
    len = coaster_track_length(&tr);
    assert_int_equal(coaster_track_build_table(&tr, NULL), COASTER_OK);
    assert_float_equal(coaster_track_length(&tr), len, 0.0);
    assert_table_is_the_reports(&tr);
    assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, 100.0f, 0, &smp, NULL), COASTER_OK);
    assert_int_equal(coaster_track_point(&tr, 0, 0.5f, COASTER_POINT_CURVATURE | COASTER_POINT_PITCH, &p, NULL), COASTER_OK);
    assert_int_equal(coaster_track_point(&tr, 0, 0.5f, COASTER_POINT_ALL, &p, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, 1.0f, COASTER_POINT_ALL, &p, NULL), COASTER_EINVAL);
    track_dup(&framed, &tr);
    assert_int_equal(coaster_track_build(&framed, NULL), COASTER_OK);
    for (mode = COASTER_MODE_PHYSICS; mode <= COASTER_MODE_CONSTANT; mode++) {
        coaster_ride_desc d = {0};
        d.mode = (coaster_mode)mode;
        assert_int_equal(coaster_ride_init(&ride, &tr, &d, NULL), COASTER_OK);
        assert_int_equal(coaster_ride_init(&full, &framed, &d, NULL), COASTER_OK);
        coaster_ride_advance(&ride, &tr, 30.0, NULL, NULL);
        coaster_ride_advance(&full, &framed, 30.0, NULL, NULL);
        assert_int_equal(coaster_ride_query(&ride, &tr, 0.5f, &a, NULL), COASTER_OK);
        assert_int_equal(coaster_ride_query(&full, &framed, 0.5f, &b, NULL), COASTER_OK);
        assert_true(memcmp(&a.pos, &b.pos, sizeof a.pos) == 0 && a.speed == b.speed && a.distance == b.distance);
        assert_true(a.up.x == 0.0f && a.up.y == 0.0f && a.up.z == 0.0f && a.g_vert == 0.0f && a.g_lat == 0.0f);
        assert_true(b.g_vert != 0.0f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(table_holds_the_reports_points),
        cmocka_unit_test(tangents_are_the_derivative),
        cmocka_unit_test(arc_length_beats_the_chord_sum),
        cmocka_unit_test(lean_query_is_the_table),
        cmocka_unit_test(point_gives_the_parts_asked_for),
        cmocka_unit_test(table_only_build),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
