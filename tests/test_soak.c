/* test_soak.c - long runs and hostile shapes: ten simulated hours per mode, a thousand
 * morphs while riding, control points at the edges of the allowed range. */
#include "helpers.h"

static coaster_track tr, tr2;
static coaster_ride ride;
static coaster_morph morph;

static int finite_state(const coaster_ride_state *s)
{
    return isfinite(s->time_s) && isfinite(s->t) && isfinite(s->distance) && isfinite(s->pos.x) &&
           isfinite(s->pos.y) && isfinite(s->pos.z) && isfinite(s->speed) && isfinite(s->slope_k) &&
           isfinite(s->pitch) && isfinite(s->g_vert) && isfinite(s->g_lat) && isfinite(s->kinetic) &&
           isfinite(s->potential) && isfinite(s->up.x) && isfinite(s->up.y) && isfinite(s->lateral.z) &&
           s->t >= 0 && s->t < 1;
}

/* The track's highest point (its bounds' top). */
static float track_top(const coaster_track *t)
{
    coaster_vec3 lo, hi;
    coaster_track_bounds(t, &lo, &hi);
    return hi.y;
}

static void ten_hours_each_mode(void **state)
{
    const double hours = 10 * 3600.0;
    int mode;
    (void)state;
    load_default(&tr);
    for (mode = COASTER_MODE_PHYSICS; mode <= COASTER_MODE_CONSTANT; mode++) {
        coaster_ride_desc d = {0};
        coaster_ride_state s;
        double emax = 0, elimit;
        long i, n;
        d.mode = (coaster_mode)mode;
        coaster_ride_init(&ride, &tr, &d, NULL);
        n = (long)(hours / coaster_ride_tick_seconds(&ride) + 0.5);
        elimit = 9.8 * track_top(&tr) + 0.5 * 16.0 * 16.0; /* the top, plus lift / floor speed, per kg */
        for (i = 0; i < n; i++) {
            coaster_ride_tick(&ride, &tr, NULL);
            if (i % 997 == 0) {
                coaster_ride_query(&ride, &tr, 0, &s, NULL);
                assert_true(finite_state(&s));
                if (mode == COASTER_MODE_PHYSICS) emax = fmax(emax, (s.kinetic + s.potential) / 50.0);
            }
        }
        coaster_ride_query(&ride, &tr, 0, &s, NULL);
        assert_float_equal(s.time_s, hours, 1e-6);
        if (mode == COASTER_MODE_CONSTANT) {
            double expect = floor(10.0 * hours / coaster_track_length(&tr));
            assert_true(fabs((double)s.lap - expect) <= 1.0);
        } else {
            assert_true(s.lap > 100);
        }
        if (mode == COASTER_MODE_PHYSICS) assert_true(emax < elimit);
    }
}

static void thousand_morphs_while_riding(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s, prev;
    int m, done;
    (void)state;
    load_default(&tr);
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_query(&ride, &tr, 0, &prev, NULL);
    for (m = 0; m < 1000; m++) {
        track_new(&tr2, 0);
        coaster_track_random(&tr2, (uint64_t)m + 1000u, NULL);
        assert_int_equal(morph_start(&morph, &tr, &tr2, 0.5f, NULL), COASTER_OK);
        do {
            /* the car may move by its own motion plus the track's motion under it, no more */
            float shape = 0, moved, allowed;
            int k, j;
            coaster_vec3 before[TEST_DEFAULT_SEGMENTS][4];
            assert_true(tr.count <= TEST_DEFAULT_SEGMENTS);
            memcpy(before, tr.cp, sizeof before[0] * (size_t)tr.count);
            assert_int_equal(coaster_morph_advance(&morph, &tr, 1.0f / 30, &done, NULL), COASTER_OK);
            for (k = 0; k < tr.count; k++)
                for (j = 0; j < 4; j++) shape = fmaxf(shape, vlen(vsub(tr.cp[k][j], before[k][j])));
            coaster_ride_advance(&ride, &tr, 1.0 / 30, NULL, NULL);
            coaster_ride_query(&ride, &tr, 0, &s, NULL);
            assert_true(finite_state(&s));
            moved = vlen(vsub(s.pos, prev.pos));
            allowed = fmaxf(s.speed, prev.speed) / 30.0f + 2.0f * shape + 1.0f;
            if (moved > allowed) fail_msg("morph %d: the car jumped %.1f m (allowed %.1f)", m, moved, allowed);
            prev = s;
        } while (!done);
    }
}

static void ride_all_modes(const coaster_track *t)
{
    int mode;
    for (mode = COASTER_MODE_PHYSICS; mode <= COASTER_MODE_CONSTANT; mode++) {
        coaster_ride_desc d = {0};
        coaster_ride_state s;
        int i;
        d.mode = (coaster_mode)mode;
        assert_int_equal(coaster_ride_init(&ride, t, &d, NULL), COASTER_OK);
        for (i = 0; i < 600; i++) {
            coaster_ride_advance(&ride, t, 0.1, NULL, NULL);
            coaster_ride_query(&ride, t, 0.5f, &s, NULL);
            if (!finite_state(&s)) fail_msg("mode %d tick %d: not finite", mode, i);
        }
    }
}

static void check_tables(const coaster_track *t)
{
    int s, i;
    assert_true(isfinite(coaster_track_length(t)) && coaster_track_length(t) > 0);
    for (s = 0; s < t->count; s++) {
        coaster_table tab;
        coaster_track_desc d = coaster_track_sizes(t);
        assert_int_equal(coaster_track_table(t, s, &tab, NULL), COASTER_OK);
        assert_int_equal(tab.count, d.steps);
        for (i = 0; i < tab.count; i++) assert_true(isfinite(tab.arc[i]));
        for (i = 0; i < d.frame_keys; i++) { /* the frame at each key's t */
            coaster_point p;
            assert_int_equal(coaster_track_point(t, s, (float)i / (float)(d.frame_keys - 1), COASTER_POINT_FRAME, &p, NULL), COASTER_OK);
            assert_true(isfinite(p.up.x) && isfinite(p.up.y) && isfinite(p.up.z));
        }
    }
    for (i = 0; i <= 400; i++) {
        coaster_point p;
        coaster_track_point(t, COASTER_BY_DISTANCE, coaster_track_length(t) * (float)i / 400, COASTER_POINT_ALL, &p, NULL);
        assert_true(isfinite(p.pos.x) && isfinite(p.up.y) && isfinite(p.curvature.x) && isfinite(p.slope_k));
        assert_float_equal(vlen(p.up), 1, 1e-3);
    }
}

static void hostile_shapes_stay_finite(void **state)
{
    const float M = 999999.0f;
    coaster_vec3 huge[3][4] = {
        {{-M, 1, -M}, {M, 1, -M}, {M, M, M}, {-M, 1, M}},
        {{-M, 1, M}, {-M, -M, M}, {0, 1, 0}, {0, 1, 0}},
        {{0, 1, 0}, {0, 1, 0}, {-M, 1, 0}, {-M, 1, -M}},
    };
    coaster_vec3 coincident[3][4] = { /* handles on their joints: cusps at every end */
        {{0, 1, 0}, {0, 1, 0}, {20, 5, 0}, {20, 5, 0}},
        {{20, 5, 0}, {20, 5, 0}, {10, 2, 20}, {10, 2, 20}},
        {{10, 2, 20}, {10, 2, 20}, {0, 1, 0}, {0, 1, 0}},
    };
    coaster_vec3 dot[4] = {{20, 5, 0}, {20, 5, 0}, {20, 5, 0}, {20, 5, 0}};
    coaster_vec3 good[2][4] = {
        {{0, 1, 0}, {10, 1, 0}, {20, 5, -10}, {20, 5, 0}},
        {{20, 5, 0}, {20, 5, 10}, {10, 1, 20}, {0, 1, 0}},
    };
    int i;
    (void)state;
    track_new(&tr, 0);
    for (i = 0; i < 3; i++) assert_int_equal(coaster_track_add_segment(&tr, huge[i], i == 0, 0, NULL), COASTER_OK);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    check_tables(&tr);
    ride_all_modes(&tr);

    track_new(&tr, 0);
    for (i = 0; i < 3; i++) coaster_track_add_segment(&tr, coincident[i], 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    check_tables(&tr);
    ride_all_modes(&tr);

    /* a zero-length segment between two good ones */
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, good[0], 0, 0, NULL);
    coaster_track_add_segment(&tr, dot, 0, 0, NULL);
    coaster_track_add_segment(&tr, good[1], 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    {
        coaster_table tab;
        assert_int_equal(coaster_track_table(&tr, 1, &tab, NULL), COASTER_OK);
        assert_float_equal(tab.arc[tab.count - 1], 0, 0);
    }
    check_tables(&tr);
    ride_all_modes(&tr);
    /* and coordinates past the limit are refused, not ridden */
    dot[2].x = 2e6f;
    assert_int_equal(coaster_track_add_segment(&tr, dot, 0, 0, NULL), COASTER_ERANGE);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(ten_hours_each_mode),
        cmocka_unit_test(thousand_morphs_while_riding),
        cmocka_unit_test(hostile_shapes_stay_finite),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
