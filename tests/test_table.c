/* test_table.c - the fixed-step table: entries, arc length, look-ups by distance, set-up. */
#include "helpers.h"

static coaster_track tr;

static void entries_match_direct_evaluation(void **state)
{
    int s, i;
    (void)state;
    load_default(&tr);
    for (s = 0; s < tr.count; s++)
        for (i = 0; i < COASTER_STEPS; i += 37) {
            coaster_point pt;
            coaster_vec3 p, d1;
            float run;
            assert_int_equal(coaster_track_point(&tr, s, sample_t(&tr, i), COASTER_POINT_ALL, &pt, NULL), COASTER_OK);
            coaster_bezier_eval(tr.cp[s], (float)i / (COASTER_STEPS - 1), &p, &d1, NULL, NULL);
            assert_true(vlen(vsub(pt.pos, p)) < 1e-4f);
            assert_float_equal(vdot(pt.tangent, d1) / vlen(d1), 1.0, 1e-5);
            run = sqrtf(d1.x * d1.x + d1.z * d1.z);
            assert_float_equal(pt.slope_k, d1.y / run, 1e-4 * (1 + fabsf(pt.slope_k)));
            assert_float_equal(pt.pitch, atanf(pt.slope_k), 1e-5);
        }
}

static void straight_segment_equals_chord(void **state)
{
    coaster_vec3 a[4] = {{0, 1, 0}, {3, 2, 1}, {6, 3, 2}, {9, 4, 3}};
    coaster_vec3 b[4] = {{9, 4, 3}, {6, 3, 2}, {3, 2, 1}, {0, 1, 0}};
    (void)state;
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    assert_float_equal(coaster_track_length(&tr), 2 * sqrt(81 + 9 + 9), 1e-4);
    {
        coaster_table tab;
        coaster_point p;
        assert_int_equal(coaster_track_table(&tr, 1, &tab, NULL), COASTER_OK);
        assert_float_equal(tab.start, sqrt(99), 1e-4);
        assert_int_equal(coaster_track_point(&tr, 1, 0.0f, 0, &p, NULL), COASTER_OK);
        assert_float_equal(p.distance, sqrt(99), 1e-4);
    }
}

static void circle_circumference(void **state)
{
    (void)state;
    make_circle(&tr, 20.0f, 5.0f);
    assert_true(fabs(coaster_track_length(&tr) - 2 * M_PI * 20) / (2 * M_PI * 20) < 1e-3);
    make_circle(&tr, 1000.0f, 5.0f);
    assert_true(fabs(coaster_track_length(&tr) - 2 * M_PI * 1000) / (2 * M_PI * 1000) < 1e-3);
}

static void distance_lookup_inverts_arc_length(void **state)
{
    int s, i;
    (void)state;
    load_default(&tr);
    for (s = 0; s < tr.count; s++)
        for (i = 0; i <= 100; i++) {
            float t = i / 100.0f, d;
            coaster_point pt;
            assert_int_equal(distance_of(&tr, s, t, &d, NULL), COASTER_OK);
            assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, &pt, NULL), COASTER_OK);
            if (i == 100 && s == tr.count - 1) continue; /* the end wraps to the start */
            if (i == 100) { assert_int_equal(pt.segment, s + 1); assert_float_equal(pt.t, 0, 1e-4); continue; }
            assert_int_equal(pt.segment, s);
            assert_float_equal(pt.t, t, 2e-5);
            assert_float_equal(pt.distance, d, 1e-4);
        }
    /* wrapping: negative and beyond one lap */
    {
        coaster_point a, b;
        coaster_track_point(&tr, COASTER_BY_DISTANCE, 10.0f, COASTER_POINT_ALL, &a, NULL);
        coaster_track_point(&tr, COASTER_BY_DISTANCE, 10.0f + 3 * coaster_track_length(&tr), COASTER_POINT_ALL, &b, NULL);
        assert_true(vlen(vsub(a.pos, b.pos)) < 1e-2f);
        coaster_track_point(&tr, COASTER_BY_DISTANCE, 10.0f - coaster_track_length(&tr), COASTER_POINT_ALL, &b, NULL);
        assert_true(vlen(vsub(a.pos, b.pos)) < 1e-2f);
    }
}

/* (0.3's cursor is gone: the ride keeps its own.) Walking the loop by distance, forwards over three
 * laps and backwards over one, every query lands where the (segment, t) query says that distance
 * is, and the lean, fast and full queries agree on the place bit for bit. */
static void distance_walk_agrees_with_segment_queries(void **state)
{
    float d, len;
    (void)state;
    load_default(&tr);
    len = coaster_track_length(&tr);
    for (d = 0; d < 3 * len; d += 0.173f) {
        coaster_point pt, lean, fast, back;
        double want = fmod((double)d, (double)len);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, &pt, NULL), COASTER_OK);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, d, 0, &lean, NULL), COASTER_OK);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, d, COASTER_POINT_FAST, &fast, NULL), COASTER_OK);
        assert_int_equal(lean.segment, pt.segment);
        assert_int_equal(fast.segment, pt.segment);
        assert_true(lean.t == pt.t && fast.t == pt.t && lean.distance == pt.distance && fast.distance == pt.distance);
        assert_int_equal(coaster_track_point(&tr, pt.segment, pt.t, 0, &back, NULL), COASTER_OK);
        assert_float_equal(back.distance, want, 2e-3);
        assert_true(memcmp(&back.pos, &lean.pos, sizeof back.pos) == 0);
    }
    /* and backwards */
    for (d = len; d > 0; d -= 0.31f) {
        coaster_point pt, back;
        double want = fmod((double)d, (double)len);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, d, 0, &pt, NULL), COASTER_OK);
        assert_int_equal(coaster_track_point(&tr, pt.segment, pt.t, 0, &back, NULL), COASTER_OK);
        assert_true(fabs(back.distance - want) < 2e-3 || fabs(fabs(back.distance - want) - len) < 2e-3);
    }
}

static void invalid_arguments(void **state)
{
    coaster_point pt;
    float d;
    (void)state;
    load_default(&tr);
    assert_int_equal(coaster_track_point(&tr, 0, 1.5f, COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, 3, 0.5f, COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, -2, 0.5f, COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, -2147483647 - 1, 0.5f, COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, 0.5f, 0, &pt, NULL), COASTER_OK); /* -1: by distance */
    assert_true(pt.segment == 0 && fabsf(pt.distance - 0.5f) < 1e-5f);
    assert_int_equal(coaster_track_point(NULL, 0, 0.5f, COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, 0, sample_t(&tr, COASTER_STEPS), COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(distance_of(&tr, 0, -0.5f, &d, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, NAN, COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, -2, 0.5f, 0, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_point(&tr, 0, 0.5f, COASTER_POINT_ALL, NULL, NULL), COASTER_EINVAL);
    {
        coaster_table tab;
        assert_int_equal(coaster_track_table(&tr, 3, &tab, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_table(&tr, -1, &tab, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_table(&tr, 0, NULL, NULL), COASTER_EINVAL);
    }
    track_new(&tr, 0);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_EEMPTY);
    assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, 1.0f, COASTER_POINT_ALL, &pt, NULL), COASTER_EINVAL);
}

static void zero_length_track_rejected(void **state)
{
    coaster_vec3 p[4] = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
    coaster_status st;
    (void)state;
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, p, 0, 0, NULL);
    coaster_track_add_segment(&tr, p, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_EZEROLEN);
    assert_non_null(strstr(st.message, "zero length"));
}

static void c1_mirrors_handles(void **state)
{
    coaster_vec3 a[4] = {{0, 1, 0}, {5, 1, 0}, {10, 1, 5}, {10, 1, 10}};
    coaster_vec3 b[4] = {{10, 1, 10}, {0, 1, 20}, {-10, 1, 10}, {0, 1, 0}};
    int i;
    (void)state;
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    assert_int_equal(coaster_track_make_c1(&tr, NULL), COASTER_OK);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    for (i = 0; i < 2; i++) {
        coaster_vec3 d_end, d_start;
        coaster_bezier_eval(tr.cp[i], 1.0f, NULL, &d_end, NULL, NULL);
        coaster_bezier_eval(tr.cp[(i + 1) % 2], 0.0f, NULL, &d_start, NULL, NULL);
        assert_true(vlen(vsub(d_end, d_start)) < 1e-4f);
    }
    /* the default track is already C1 at its joints */
    load_default(&tr);
    for (i = 0; i < 3; i++) {
        coaster_vec3 d_end, d_start;
        coaster_bezier_eval(tr.cp[i], 1.0f, NULL, &d_end, NULL, NULL);
        coaster_bezier_eval(tr.cp[(i + 1) % 3], 0.0f, NULL, &d_start, NULL, NULL);
        assert_true(vlen(vsub(d_end, d_start)) < 1e-4f);
    }
}

static void move_point_moves_joint_and_rebuilds(void **state)
{
    float before;
    coaster_vec3 p = {-20, 3, 0};
    coaster_status st;
    (void)state;
    load_default(&tr);
    before = coaster_track_length(&tr);
    assert_int_equal(coaster_track_move_point(&tr, 0, 0, p, COASTER_MOVE_MIRROR, &st), COASTER_OK);
    assert_memory_equal(&tr.cp[2][3], &p, sizeof p);
    assert_memory_equal(&tr.cp[0][0], &p, sizeof p);
    assert_true(coaster_track_length(&tr) != before);
    p.x = NAN;
    before = coaster_track_length(&tr);
    assert_int_equal(coaster_track_move_point(&tr, 1, 2, p, COASTER_MOVE_MIRROR, &st), COASTER_ERANGE);
    assert_float_equal(coaster_track_length(&tr), before, 0);
    assert_int_equal(coaster_track_move_point(&tr, 5, 2, p, COASTER_MOVE_MIRROR, &st), COASTER_EINVAL);
}

/* Two segments that do not join: the car would teleport at the seam, so build refuses. */
static void open_track_rejected(void **state)
{
    coaster_vec3 a[4] = {{0, 1, 0}, {10, 1, 0}, {20, 1, 0}, {30, 1, 0}};
    coaster_vec3 b[4] = {{130, 1, 0}, {120, 1, 10}, {110, 1, 10}, {100, 1, 0}};
    coaster_status st;
    (void)state;
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_EOPEN);
    assert_int_equal(st.segment, 1);
    assert_non_null(strstr(st.message, "not closed"));
    assert_true(coaster_track_length(&tr) == 0.0f); /* not built */
    {
        coaster_table tab;
        assert_int_equal(coaster_track_table(&tr, 0, &tab, NULL), COASTER_EINVAL);
    }
    assert_int_equal(coaster_track_close(&tr, NULL), COASTER_OK); /* the report's rule joins them */
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_OK);
}

/* Any distance wraps into [0, length), exactly as fmod does, however far out (a 7 m track
 * and 1e9 m once came back as -56.8 m). */
static void far_distances_wrap_exactly(void **state)
{
    coaster_vec3 a[4] = {{0, 1, 0}, {1, 1, 0}, {2, 1, 0}, {3.62f, 1, 0}}, b[4] = {{3.62f, 1, 0}, {2, 1, 0.5f}, {1, 1, 0.5f}, {0, 1, 0}};
    const float far[] = {1e9f, -1e9f, 3.4e38f, -3.4e38f, 7.245f * 1e6f, 123456.789f, -0.001f, 1e-30f};
    uint32_t seed = 9;
    size_t k;
    int i;
    (void)state;
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    for (k = 0; k < sizeof far / sizeof far[0]; k++) {
        coaster_point p;
        double want = fmod((double)far[k], (double)coaster_track_length(&tr));
        if (want < 0) want += coaster_track_length(&tr);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, far[k], COASTER_POINT_ALL, &p, NULL), COASTER_OK);
        assert_true(p.distance >= 0.0f && p.distance < coaster_track_length(&tr));
        assert_true(fabs(p.distance - want) < 1e-5 || fabs(fabs(p.distance - want) - coaster_track_length(&tr)) < 1e-5);
    }
    for (i = 0; i < 100000; i++) {
        coaster_point p;
        float d = (test_rand(&seed) - 0.3f) * 1e9f * test_rand(&seed);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, &p, NULL), COASTER_OK);
        assert_true(p.distance >= 0.0f && p.distance < coaster_track_length(&tr));
    }
}

/* coaster_track_init sets the track up whatever its memory held, at any alignment: memory full of
 * garbage (and handed in one byte off) parses, builds, rides and formats bit for bit as zeroed
 * memory does, and what lies beyond the last segment is left as it was. */
static void init_works_in_any_memory(void **state)
{
    static coaster_track clean, dirty;
    static char text_a[8192], text_b[8192];
    coaster_track_desc d = {0, 0, 0};
    size_t n = coaster_track_bytes(&d);
    unsigned char *zero = calloc(1, n), *junk = malloc(n + 1);
    coaster_ride ra, rb;
    coaster_ride_state sa, sb;
    int i;
    (void)state;
    assert_true(n > 0 && zero && junk);
    memset(junk, 0xff, n + 1); /* every float a NaN, every count -1 */
    assert_int_equal(coaster_track_init(&clean, zero, n, &d, NULL), COASTER_OK);
    assert_int_equal(coaster_track_init(&dirty, junk + 1, n, &d, NULL), COASTER_OK);
    parse_default(&clean);
    parse_default(&dirty);
    assert_int_equal(coaster_track_sizes(&dirty).segments, TEST_DEFAULT_SEGMENTS);
    assert_int_equal(((const unsigned char *)dirty.cp[TEST_DEFAULT_SEGMENTS - 1])[sizeof dirty.cp[0] - 1], 0xff);
    assert_int_equal(dirty.lift[TEST_DEFAULT_SEGMENTS - 1], 0xff);
    assert_true(coaster_track_length(&clean) > 0.0f);
    assert_same_track(&clean, &dirty);
    assert_int_equal(coaster_ride_init(&ra, &clean, NULL, NULL), COASTER_OK);
    assert_int_equal(coaster_ride_init(&rb, &dirty, NULL, NULL), COASTER_OK);
    for (i = 0; i < 120 * 60; i++) {
        coaster_ride_tick(&ra, &clean, NULL);
        coaster_ride_tick(&rb, &dirty, NULL);
    }
    coaster_ride_query(&ra, &clean, 0.0f, &sa, NULL);
    coaster_ride_query(&rb, &dirty, 0.0f, &sb, NULL);
    assert_memory_equal(&sa, &sb, sizeof sa);
    assert_true(sa.lap >= 1);
    assert_int_equal(coaster_track_format(&clean, text_a, sizeof text_a, NULL, NULL), COASTER_OK);
    assert_int_equal(coaster_track_format(&dirty, text_b, sizeof text_b, NULL, NULL), COASTER_OK);
    assert_string_equal(text_a, text_b);
    free(zero);
    free(junk);
}

/* The fast queries: the power basis within 3e-5 m and 1e-5 of the cascade's point and tangent, the
 * same loop distance; the lean query at a sample's t is the table's sample read in place; bad
 * arguments are refused alike. */
static void fast_queries_agree_with_the_cascade(void **state)
{
    coaster_rng rng;
    float worst_p = 0.0f, worst_t = 0.0f;
    int k, s, i;
    (void)state;
    load_default(&tr);
    coaster_rng_seed(&rng, 3);
    for (k = 0; k < 20000; k++) {
        coaster_point a, b, c, d;
        int seg = (int)(coaster_rng_next(&rng) % (uint32_t)tr.count);
        float t = coaster_rng_float(&rng), dist = coaster_rng_float(&rng) * coaster_track_length(&tr) * 3.0f - 100.0f;
        assert_int_equal(coaster_track_point(&tr, seg, t, 0, &a, NULL), COASTER_OK);
        assert_int_equal(coaster_track_point(&tr, seg, t, COASTER_POINT_FAST, &b, NULL), COASTER_OK);
        assert_true(a.distance == b.distance);
        if (vlen(vsub(a.pos, b.pos)) > worst_p) worst_p = vlen(vsub(a.pos, b.pos));
        if (vlen(vsub(a.tangent, b.tangent)) > worst_t) worst_t = vlen(vsub(a.tangent, b.tangent));
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, dist, 0, &c, NULL), COASTER_OK);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, dist, COASTER_POINT_FAST, &d, NULL), COASTER_OK);
        assert_true(c.distance == d.distance && vlen(vsub(c.pos, d.pos)) < 3e-5f);
    }
    print_message("fast against the cascade: position %.3g m, tangent %.3g\n", (double)worst_p, (double)worst_t);
    assert_true(worst_p < 3e-5f && worst_t < 1e-5f && worst_p > 0.0f); /* not the cascade itself */
    for (s = 0; s < tr.count; s++)
        for (i = 0; i < COASTER_STEPS; i += 37) {
            coaster_point a, b;
            assert_int_equal(table_read(&tr, s, i, &a, NULL), COASTER_OK);
            assert_int_equal(coaster_track_point(&tr, s, sample_t(&tr, i), 0, &b, NULL), COASTER_OK);
            assert_memory_equal(&a.pos, &b.pos, sizeof a.pos);
            assert_memory_equal(&a.tangent, &b.tangent, sizeof a.tangent);
            assert_float_equal(a.distance, b.distance, 1e-4);
        }
    {
        coaster_point o;
        assert_int_equal(coaster_track_point(&tr, tr.count, 0.5f, COASTER_POINT_FAST, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&tr, 0, 1.5f, COASTER_POINT_FAST, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(NULL, 0, 0.5f, COASTER_POINT_FAST, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, NAN, COASTER_POINT_FAST, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, 1.0f, COASTER_POINT_FAST, NULL, NULL), COASTER_EINVAL);
    }
}

/* The build's working rows live in the track's memory: a build over memory that held another
 * track's build (its tables and rows) is the build in fresh memory, and building again changes
 * nothing. */
static void build_over_used_memory(void **state)
{
    static coaster_track a, b;
    (void)state;
    load_default(&a);
    make_circle(&b, 300.0f, 40.0f); /* b's memory now holds a circle's build */
    track_new(&b, 0);                /* the same memory again */
    parse_default(&b);
    assert_same_track(&a, &b);
    assert_int_equal(coaster_track_build(&b, NULL), COASTER_OK);
    assert_same_track(&a, &b);
    assert_int_equal(coaster_track_build(NULL, NULL), COASTER_EINVAL);
}

/* A track whose set-up mark is broken (memory overwritten, or a struct never set up) is refused
 * with COASTER_EINVAL; test_caps.c tries every call. */
static void broken_mark_is_refused(void **state)
{
    coaster_point o;
    coaster_ride ride;
    coaster_status st;
    (void)state;
    load_default(&tr);
    tr.magic_ ^= 0x100u; /* corrupt: on purpose */ /* the set-up mark */
    assert_int_equal(coaster_track_point(&tr, 0, 0.5f, COASTER_POINT_FAST, &o, &st), COASTER_EINVAL);
    assert_int_equal(st.code, COASTER_EINVAL);
    assert_true(st.message[0] != '\0');
    assert_int_equal(coaster_track_point(&tr, COASTER_BY_DISTANCE, 1.0f, 0, &o, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_ride_init(&ride, &tr, NULL, NULL), COASTER_EINVAL);
    tr.magic_ ^= 0x100u; /* corrupt: on purpose */ /* mended */
    assert_int_equal(coaster_track_point(&tr, 0, 0.5f, COASTER_POINT_FAST, &o, NULL), COASTER_OK);
    assert_int_equal(coaster_ride_init(&ride, &tr, NULL, NULL), COASTER_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(open_track_rejected),
        cmocka_unit_test(entries_match_direct_evaluation),
        cmocka_unit_test(straight_segment_equals_chord),
        cmocka_unit_test(circle_circumference),
        cmocka_unit_test(distance_lookup_inverts_arc_length),
        cmocka_unit_test(distance_walk_agrees_with_segment_queries),
        cmocka_unit_test(invalid_arguments),
        cmocka_unit_test(zero_length_track_rejected),
        cmocka_unit_test(c1_mirrors_handles),
        cmocka_unit_test(move_point_moves_joint_and_rebuilds),
        cmocka_unit_test(far_distances_wrap_exactly),
        cmocka_unit_test(init_works_in_any_memory),
        cmocka_unit_test(fast_queries_agree_with_the_cascade),
        cmocka_unit_test(build_over_used_memory),
        cmocka_unit_test(broken_mark_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
