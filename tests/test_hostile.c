/* test_hostile.c - the library against hostile inputs: bounded work, refused nonsense,
 * and state that neither freezes nor drifts at scale. */
#include "helpers.h"

static coaster_track tr, lifted;
static coaster_ride ride;

static void tiny_fast_track_returns(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s;
    int i;
    (void)state;
    make_circle(&tr, 4e-6f, 1.0f); /* 25 um round */
    d.mode = COASTER_MODE_CONSTANT;
    d.speed = 1000;
    d.rate = 1;
    assert_int_equal(coaster_ride_init(&ride, &tr, &d, NULL), COASTER_OK);
    for (i = 0; i < 10; i++) assert_int_equal(coaster_ride_tick(&ride, &tr, NULL), COASTER_OK);
    assert_true(coaster_ride_laps(&ride) > 3.9e8 && coaster_ride_laps(&ride) < 4.1e8); /* 10 km over 25 um: 4e8 laps, each tick bounded */
    assert_int_equal(coaster_ride_query(&ride, &tr, 0, &s, NULL), COASTER_OK);
    assert_true(isfinite(s.pos.x) && s.t >= 0 && s.t < 1);
}

static void nonsense_descs_are_refused(void **state)
{
    coaster_ride_desc d;
    size_t i;
    const struct { int field; float v; } bad[] = {
        {0, INFINITY}, {1, 1e30f}, {2, 1e-30f}, {3, 1e30f}, {3, -50}, {4, -9.8f}, {3, NAN}, {5, -0.5f},
        {6, -2}, {2, -120}, {7, -1}, {8, NAN}, {1, -1.5f},
    };
    (void)state;
    load_default(&tr);
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        memset(&d, 0, sizeof d);
        switch (bad[i].field) {
        case 0: d.mode = COASTER_MODE_CONSTANT; d.speed = bad[i].v; break;
        case 1: d.min_speed = bad[i].v; break;
        case 2: d.rate = bad[i].v; break;
        case 3: d.mode = COASTER_MODE_CLASSIC; d.mass = bad[i].v; break;
        case 4: d.gravity = bad[i].v; break;
        case 5: d.friction = bad[i].v; break;
        case 6: d.drag = bad[i].v; break;
        case 7: d.start_distance = bad[i].v; break;
        default: d.start_speed = bad[i].v; break;
        }
        {
            static const char *const names[] = {"desc.speed", "desc.min_speed", "desc.rate", "desc.mass",
                                                 "desc.gravity", "desc.friction", "desc.drag",
                                                 "desc.start_distance", "desc.start_speed"};
            coaster_status st;
            memset(&st, 0, sizeof st);
            if (coaster_ride_init(&ride, &tr, &d, &st) != COASTER_ERANGE) fail_msg("case %d accepted", (int)i);
            if (st.code != COASTER_ERANGE || strncmp(st.message, names[bad[i].field], strlen(names[bad[i].field])) != 0 ||
                st.message[strlen(names[bad[i].field])] != ':')
                fail_msg("case %d: message '%s' does not name %s", (int)i, st.message, names[bad[i].field]);
        }
        assert_int_equal(coaster_ride_desc_check(&d, NULL), COASTER_ERANGE);
    }
    memset(&d, 0, sizeof d);
    d.mode = (coaster_mode)42;
    assert_int_equal(coaster_ride_init(&ride, &tr, &d, NULL), COASTER_EINVAL);
    /* the largest accepted mass in classic mode still ticks in bounded time, finite */
    memset(&d, 0, sizeof d);
    d.mode = COASTER_MODE_CLASSIC;
    d.mass = 1e6f;
    assert_int_equal(coaster_ride_init(&ride, &tr, &d, NULL), COASTER_OK);
    for (i = 0; i < 6000; i++) coaster_ride_tick(&ride, &tr, NULL);
    assert_true(isfinite(ride_distance(&ride, &tr)) && isfinite(coaster_ride_speed(&ride)));
}

static void zeroed_ride_is_refused(void **state)
{
    coaster_ride zero;
    coaster_ride_state s;
    (void)state;
    load_default(&tr);
    memset(&zero, 0, sizeof zero);
    assert_int_equal(coaster_ride_tick(&zero, &tr, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_ride_advance(&zero, &tr, 1.0, NULL, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_ride_query(&zero, &tr, 0, &s, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_ride_set_mode(&zero, &tr, COASTER_MODE_CLASSIC, NULL), COASTER_EINVAL);
    /* the read-only views of a ride never set up: 0, not inf or NaN */
    assert_true(coaster_ride_tick_seconds(&zero) == 0.0);
    assert_true(coaster_ride_time(&zero) == 0.0);
    assert_true(coaster_ride_laps(&zero) == 0 && coaster_ride_speed(&zero) == 0.0f);
    assert_int_equal(coaster_ride_mode(&zero), COASTER_MODE_DEFAULT);
    assert_int_equal(coaster_ride_valley(&zero, NULL), 0);
    assert_int_equal(coaster_ride_classic_rule(&zero), COASTER_CLASSIC_AUTO);
    {
        static coaster_morph m;
        static unsigned char mem[COASTER_MORPH_BYTES(TEST_DEFAULT_SEGMENTS)];
        coaster_status st;
        assert_int_equal(coaster_morph_start(NULL, mem, sizeof mem, &tr, &tr, 1.0f, &st), COASTER_EINVAL);
        assert_int_equal(coaster_morph_start(&m, mem, sizeof mem, NULL, &tr, 1.0f, &st), COASTER_EINVAL);
        assert_int_equal(coaster_morph_start(&m, mem, sizeof mem, &tr, NULL, 1.0f, &st), COASTER_EINVAL);
        assert_int_equal(coaster_morph_start(&m, NULL, sizeof mem, &tr, &tr, 1.0f, &st), COASTER_EINVAL);
    }
}

static void advance_is_bounded(void **state)
{
    (void)state;
    load_default(&tr);
    coaster_ride_init(&ride, &tr, NULL, NULL);
    assert_int_equal(coaster_ride_advance(&ride, &tr, 1e9, NULL, NULL), COASTER_ERANGE);
    assert_true(coaster_ride_time(&ride) == 0.0); /* nothing was run */
    assert_int_equal(coaster_ride_advance(&ride, &tr, 100.0, NULL, NULL), COASTER_OK);
    assert_true(coaster_ride_time(&ride) == 12000 * coaster_ride_tick_seconds(&ride));
    { /* every refusal fills the status, the one just past the largest feed included */
        coaster_status st;
        const double tick = coaster_ride_tick_seconds(&ride), feeds[] = {1e9, (COASTER_MAX_ADVANCE_TICKS + 1.5) * tick};
        size_t i;
        for (i = 0; i < 2; i++) {
            memset(&st, 0, sizeof st);
            assert_int_equal(coaster_ride_advance(&ride, &tr, feeds[i], NULL, &st), COASTER_ERANGE);
            assert_int_equal(st.code, COASTER_ERANGE);
            assert_non_null(strstr(st.message, "COASTER_MAX_ADVANCE_TICKS"));
        }
        assert_true(coaster_ride_time(&ride) == 12000 * coaster_ride_tick_seconds(&ride));
    }
}

static int refuse(void *ctx, const char *text, size_t len) { (void)ctx; (void)text; (void)len; return 0; }

/* The C emitter's writer stopping is COASTER_ESPACE, and the status says so. */
static void emit_stopped_fills_the_status(void **state)
{
    coaster_status st;
    (void)state;
    load_default(&tr);
    memset(&st, 0, sizeof st);
    assert_int_equal(coaster_track_emit_c(&tr, "t", refuse, NULL, &st), COASTER_ESPACE);
    assert_int_equal(st.code, COASTER_ESPACE);
    assert_true(st.message[0] != '\0');
}

/* A square of side a at height 2, corners rounded by the handles. */
static void make_square(coaster_track *t, float a)
{
    coaster_vec3 q[4][4] = {
        {{0, 2, 0}, {a / 3, 2, 0}, {2 * a / 3, 2, 0}, {a, 2, 0}},
        {{a, 2, 0}, {a, 2, a / 3}, {a, 2, 2 * a / 3}, {a, 2, a}},
        {{a, 2, a}, {2 * a / 3, 2, a}, {a / 3, 2, a}, {0, 2, a}},
        {{0, 2, a}, {0, 2, 2 * a / 3}, {0, 2, a / 3}, {0, 2, 0}},
    };
    int i;
    track_new(t, 0);
    for (i = 0; i < 4; i++) coaster_track_add_segment(t, q[i], 0, 0, NULL);
    coaster_track_close(t, NULL);
    assert_int_equal(coaster_track_build(t, NULL), COASTER_OK);
}

static void state_does_not_freeze_at_scale(void **state)
{
    coaster_ride_desc d = {0};
    long i;
    double covered;
    (void)state;
    make_square(&tr, 1000.0f); /* 4 km */
    d.mode = COASTER_MODE_CONSTANT;
    d.rate = 100000;
    coaster_ride_init(&ride, &tr, &d, NULL);
    for (i = 0; i < 300L * 100000; i++) coaster_ride_tick(&ride, &tr, NULL);
    covered = ride_covered(&ride, &tr);
    assert_float_equal(covered, 3000.0, 0.01); /* a float distance froze at 2048 m */
    make_circle(&tr, 127324.0f, 2.0f); /* an 800 km loop */
    d.rate = 0;
    coaster_ride_init(&ride, &tr, &d, NULL);
    for (i = 0; i < 30000L * 120; i++) coaster_ride_tick(&ride, &tr, NULL);
    covered = ride_covered(&ride, &tr);
    assert_float_equal(covered, 300000.0, 1.0); /* a float distance froze at 262144 m */
}

static void height_of_the_track_does_not_matter(void **state)
{
    coaster_ride a, b;
    int s, i, t, lap_a[4] = {0}, lap_b[4] = {0};
    (void)state;
    load_default(&tr);
    track_dup(&lifted, &tr);
    for (s = 0; s < lifted.count; s++)
        for (i = 0; i < 4; i++) lifted.cp[s][i].y += 999900.0f;
    assert_int_equal(coaster_track_build(&lifted, NULL), COASTER_OK);
    coaster_ride_init(&a, &tr, NULL, NULL);
    coaster_ride_init(&b, &lifted, NULL, NULL);
    for (t = 0; t < 120 * 120; t++) {
        uint64_t la = coaster_ride_laps(&a), lb = coaster_ride_laps(&b);
        coaster_ride_state sa, sb;
        float va, vb;
        coaster_ride_tick(&a, &tr, NULL);
        coaster_ride_tick(&b, &lifted, NULL);
        if (coaster_ride_laps(&a) != la) lap_a[la < 4 ? la : 3] = t;
        if (coaster_ride_laps(&b) != lb) lap_b[lb < 4 ? lb : 3] = t;
        /* braking at 0.5 g turns the centimetres a float has at 1e6 m into 0.04 m/s a tick: the
         * speed is compared off the brakes and the station, the laps' times everywhere */
        sa = ride_now(&a, &tr), sb = ride_now(&b, &lifted);
        if (coaster_track_section_at(&tr, sa.segment, sa.t, NULL) || coaster_track_section_at(&lifted, sb.segment, sb.t, NULL))
            continue;
        va = coaster_ride_speed(&a), vb = coaster_ride_speed(&b);
        if (fabsf(va - vb) > 0.05f + 0.01f * va)
            fail_msg("tick %d: %.3f m/s on the ground, %.3f m/s a thousand km up", t, va, vb);
    }
    assert_int_equal(coaster_ride_laps(&a), coaster_ride_laps(&b));
    assert_true(coaster_ride_laps(&a) >= 2);
    for (t = 0; t < (int)coaster_ride_laps(&a) && t < 4; t++) assert_true(lap_a[t] - lap_b[t] <= 12 && lap_b[t] - lap_a[t] <= 12); /* 0.1 s */
}

/* A caller that writes the public count out of range gets COASTER_EINVAL from every call that
 * reads it, never an access outside the struct (make check-sanitize runs this under ASan). */
static void corrupted_count_is_refused(void **state)
{
    static coaster_track bad;
    static coaster_ride r;
    static coaster_morph m;
    static unsigned char mem[COASTER_MORPH_BYTES(1000)]; /* room for any count tried */
    const int counts[] = {-5, -1, TEST_DEFAULT_SEGMENTS + 1, 1000, -2147483647 - 1};
    coaster_vec3 cp[4] = {{0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {3, 1, 0}};
    size_t k;
    char buf[256];
    (void)state;
    load_default(&tr); /* the good track beside the bad */
    for (k = 0; k < sizeof counts / sizeof counts[0]; k++) {
        coaster_point p;
        coaster_point sm;
        coaster_table tb;
        coaster_joint j;
        float d;
        int seg;
        load_default(&bad);
        bad.count = counts[k];
        assert_int_equal(coaster_track_add_segment(&bad, cp, 0, 0, NULL), COASTER_EINVAL); /* a count out of range */
        assert_int_equal(coaster_track_close(&bad, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_make_c1(&bad, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_make_joint_c1(&bad, 0, 0, NULL), COASTER_EINVAL);
        {
            coaster_status st;
            assert_int_equal(coaster_track_close(&bad, &st), COASTER_EINVAL);
            assert_non_null(strstr(st.message, "track count outside"));
        }
        assert_int_not_equal(coaster_track_build(&bad, NULL), COASTER_OK);
        bad.count = counts[k]; /* build may have refused before looking */
        assert_int_not_equal(coaster_track_build_table(&bad, NULL), COASTER_OK);
        load_default(&bad); /* built, then corrupted */
        bad.count = counts[k];
        seg = counts[k] > 0 ? counts[k] - 1 : 0;
        assert_int_equal(coaster_track_joint(&bad, seg, &j, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&bad, seg, 0.5f, COASTER_POINT_ALL, &p, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&bad, seg, 0.5f, COASTER_POINT_ALL, &p, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&bad, seg, 3.0f / (float)(COASTER_STEPS - 1), COASTER_POINT_ALL, &p, NULL), COASTER_EINVAL);
        assert_int_equal(table_read(&bad, seg, 3, &sm, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&bad, seg, 0.5f, 0, &sm, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_table(&bad, seg, &tb, NULL), COASTER_EINVAL);
        assert_int_equal(distance_of(&bad, seg, 0.5f, &d, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&bad, COASTER_BY_DISTANCE, 10.0f, COASTER_POINT_ALL, &p, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&bad, COASTER_BY_DISTANCE, 10.0f, 0, &sm, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&bad, COASTER_BY_DISTANCE, 10.0f, COASTER_POINT_FAST, &sm, NULL), COASTER_EINVAL);
        {
            coaster_track_desc dz = coaster_track_sizes(&bad);
            assert_true(dz.segments == 0 && dz.steps == 0 && dz.frame_keys == 0);
            assert_int_equal(coaster_track_copy(&tr, &bad, NULL), COASTER_EINVAL);
            assert_int_equal(coaster_track_copy(&bad, &tr, NULL), COASTER_EINVAL);
        }
        assert_int_equal(coaster_track_move_point(&bad, seg, 1, cp[1], COASTER_MOVE_MIRROR, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_split_segment(&bad, seg, 0.5f, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_remove_segment(&bad, seg, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_set_segment_bank(&bad, seg, 1, 10.0f, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_set_bank(&bad, COASTER_BANK_AUTO, NULL, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_format(&bad, buf, sizeof buf, NULL, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_section_at(&bad, seg, 0.5f, NULL), COASTER_SECTION_NONE);
        assert_int_equal(coaster_track_is_default(&bad), 0);
        assert_int_equal(coaster_ride_init(&r, &bad, NULL, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_morph_start(&m, mem, sizeof mem, &bad, &tr, 1.0f, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_morph_start(&m, mem, sizeof mem, &tr, &bad, 1.0f, NULL), COASTER_EINVAL);
        /* a ride started on the good track, then the count corrupted under it */
        load_default(&bad);
        assert_int_equal(coaster_ride_init(&r, &bad, NULL, NULL), COASTER_OK);
        bad.count = counts[k];
        assert_int_equal(coaster_ride_tick(&r, &bad, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_ride_advance(&r, &bad, 1.0, NULL, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_ride_set_mode(&r, &bad, COASTER_MODE_CLASSIC, NULL), COASTER_EINVAL);
        {
            coaster_ride_state rs;
            assert_int_equal(coaster_ride_query(&r, &bad, 0.0f, &rs, NULL), COASTER_EINVAL);
        }
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(tiny_fast_track_returns),
        cmocka_unit_test(nonsense_descs_are_refused),
        cmocka_unit_test(zeroed_ride_is_refused),
        cmocka_unit_test(advance_is_bounded),
        cmocka_unit_test(emit_stopped_fills_the_status),
        cmocka_unit_test(state_does_not_freeze_at_scale),
        cmocka_unit_test(height_of_the_track_does_not_matter),
        cmocka_unit_test(corrupted_count_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
