/* test_table.c - the fixed-step table: entries, arc length, look-ups, cursor. */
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
            assert_int_equal(coaster_track_sample(&tr, s, i, &pt, NULL), COASTER_OK);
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
    coaster_track_init(&tr);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    assert_float_equal(tr.length_, 2 * sqrt(81 + 9 + 9), 1e-4);
    assert_float_equal(tr.seg_start_[1], sqrt(99), 1e-4);
}

static void circle_circumference(void **state)
{
    (void)state;
    make_circle(&tr, 20.0f, 5.0f);
    assert_true(fabs(tr.length_ - 2 * M_PI * 20) / (2 * M_PI * 20) < 1e-3);
    make_circle(&tr, 1000.0f, 5.0f);
    assert_true(fabs(tr.length_ - 2 * M_PI * 1000) / (2 * M_PI * 1000) < 1e-3);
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
            assert_int_equal(coaster_track_distance_of(&tr, s, t, &d, NULL), COASTER_OK);
            assert_int_equal(coaster_track_at_distance(&tr, d, &pt, NULL), COASTER_OK);
            if (i == 100 && s == tr.count - 1) continue; /* the end wraps to the start */
            if (i == 100) { assert_int_equal(pt.segment, s + 1); assert_float_equal(pt.t, 0, 1e-4); continue; }
            assert_int_equal(pt.segment, s);
            assert_float_equal(pt.t, t, 2e-5);
            assert_float_equal(pt.distance, d, 1e-4);
        }
    /* wrapping: negative and beyond one lap */
    {
        coaster_point a, b;
        coaster_track_at_distance(&tr, 10.0f, &a, NULL);
        coaster_track_at_distance(&tr, 10.0f + 3 * tr.length_, &b, NULL);
        assert_true(vlen(vsub(a.pos, b.pos)) < 1e-2f);
        coaster_track_at_distance(&tr, 10.0f - tr.length_, &b, NULL);
        assert_true(vlen(vsub(a.pos, b.pos)) < 1e-2f);
    }
}

static void cursor_agrees_with_random_access(void **state)
{
    coaster_cursor cur = {0, 0};
    float d;
    (void)state;
    load_default(&tr);
    for (d = 0; d < 3 * tr.length_; d += 0.173f) {
        int seg;
        float t;
        coaster_point pt;
        assert_int_equal(coaster_cursor_find(&tr, &cur, d, &seg, &t, NULL), COASTER_OK);
        coaster_track_at_distance(&tr, d, &pt, NULL);
        assert_int_equal(seg, pt.segment);
        assert_float_equal(t, pt.t, 1e-6);
    }
    /* and backwards */
    for (d = tr.length_; d > 0; d -= 0.31f) {
        int seg;
        float t;
        coaster_point pt;
        coaster_cursor_find(&tr, &cur, d, &seg, &t, NULL);
        coaster_track_at_distance(&tr, d, &pt, NULL);
        assert_int_equal(seg, pt.segment);
        assert_float_equal(t, pt.t, 1e-6);
    }
}

static void invalid_arguments(void **state)
{
    coaster_point pt;
    float d;
    (void)state;
    load_default(&tr);
    assert_int_equal(coaster_track_eval(&tr, 0, 1.5f, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_eval(&tr, 3, 0.5f, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_eval(&tr, -1, 0.5f, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_eval(NULL, 0, 0.5f, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_sample(&tr, 0, COASTER_STEPS, &pt, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_distance_of(&tr, 0, -0.5f, &d, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_at_distance(&tr, NAN, &pt, NULL), COASTER_EINVAL);
    coaster_track_init(&tr);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_EEMPTY);
    assert_int_equal(coaster_track_at_distance(&tr, 1.0f, &pt, NULL), COASTER_EINVAL);
}

static void zero_length_track_rejected(void **state)
{
    coaster_vec3 p[4] = {{1, 2, 3}, {1, 2, 3}, {1, 2, 3}, {1, 2, 3}};
    coaster_status st;
    (void)state;
    coaster_track_init(&tr);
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
    coaster_track_init(&tr);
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
    before = tr.length_;
    assert_int_equal(coaster_track_move_point(&tr, 0, 0, p, COASTER_MOVE_MIRROR, &st), COASTER_OK);
    assert_memory_equal(&tr.cp[2][3], &p, sizeof p);
    assert_memory_equal(&tr.cp[0][0], &p, sizeof p);
    assert_true(tr.length_ != before);
    p.x = NAN;
    before = tr.length_;
    assert_int_equal(coaster_track_move_point(&tr, 1, 2, p, COASTER_MOVE_MIRROR, &st), COASTER_ERANGE);
    assert_float_equal(tr.length_, before, 0);
    assert_int_equal(coaster_track_move_point(&tr, 5, 2, p, COASTER_MOVE_MIRROR, &st), COASTER_EINVAL);
}

/* Two segments that do not join: the car would teleport at the seam, so build refuses. */
static void open_track_rejected(void **state)
{
    coaster_vec3 a[4] = {{0, 1, 0}, {10, 1, 0}, {20, 1, 0}, {30, 1, 0}};
    coaster_vec3 b[4] = {{130, 1, 0}, {120, 1, 10}, {110, 1, 10}, {100, 1, 0}};
    coaster_status st;
    (void)state;
    coaster_track_init(&tr);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_EOPEN);
    assert_int_equal(st.segment, 1);
    assert_non_null(strstr(st.message, "not closed"));
    assert_int_equal(tr.built_, 0);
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
    coaster_track_init(&tr);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    for (k = 0; k < sizeof far / sizeof far[0]; k++) {
        coaster_point p;
        double want = fmod((double)far[k], (double)tr.length_);
        if (want < 0) want += tr.length_;
        assert_int_equal(coaster_track_at_distance(&tr, far[k], &p, NULL), COASTER_OK);
        assert_true(p.distance >= 0.0f && p.distance < tr.length_);
        assert_true(fabs(p.distance - want) < 1e-5 || fabs(fabs(p.distance - want) - tr.length_) < 1e-5);
    }
    for (i = 0; i < 100000; i++) {
        coaster_point p;
        float d = (test_rand(&seed) - 0.3f) * 1e9f * test_rand(&seed);
        assert_int_equal(coaster_track_at_distance(&tr, d, &p, NULL), COASTER_OK);
        assert_true(p.distance >= 0.0f && p.distance < tr.length_);
    }
}

/* coaster_track_init writes the header only (its cost does not grow with the capacities): a
 * track full of garbage before it parses, builds, rides and formats bit for bit as a zeroed one,
 * and what lies beyond the last segment is left as it was. */
static void init_writes_only_the_header(void **state)
{
    static coaster_track clean, dirty;
    static char text_a[8192], text_b[8192];
    coaster_ride ra, rb;
    coaster_ride_state sa, sb;
    int s, i;
    (void)state;
    memset(&clean, 0, sizeof clean);
    memset(&dirty, 0xff, sizeof dirty); /* every float a NaN, every count -1 */
    load_default(&clean);
    load_default(&dirty);
    assert_int_equal(((const unsigned char *)dirty.pos_[COASTER_MAX_SEGMENTS - 1][2])[4 * COASTER_STEPS - 1], 0xff);
    assert_true(clean.length_ == dirty.length_);
    for (s = 0; s < clean.count; s++) {
        assert_memory_equal(clean.pos_[s], dirty.pos_[s], sizeof clean.pos_[s]);
        assert_memory_equal(clean.arc_[s], dirty.arc_[s], sizeof clean.arc_[s]);
        assert_memory_equal(clean.up_key_[s], dirty.up_key_[s], sizeof clean.up_key_[s]);
    }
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
}

/* The fast calls: the power basis within 3e-5 m and 1e-5 of the cascade's point and tangent, the
 * same loop distance; coaster_track_peek is coaster_track_read; bad arguments are refused alike. */
static void fast_queries_agree_with_the_cascade(void **state)
{
    coaster_rng rng;
    float worst_p = 0.0f, worst_t = 0.0f;
    int k, s, i;
    (void)state;
    load_default(&tr);
    coaster_rng_seed(&rng, 3);
    for (k = 0; k < 20000; k++) {
        coaster_sample a, b, c, d;
        int seg = (int)(coaster_rng_next(&rng) % (uint32_t)tr.count);
        float t = coaster_rng_float(&rng), dist = coaster_rng_float(&rng) * coaster_track_length(&tr) * 3.0f - 100.0f;
        assert_int_equal(coaster_track_eval_lean(&tr, seg, t, &a, NULL), COASTER_OK);
        assert_int_equal(coaster_track_eval_fast(&tr, seg, t, &b, NULL), COASTER_OK);
        assert_true(a.distance == b.distance);
        if (vlen(vsub(a.pos, b.pos)) > worst_p) worst_p = vlen(vsub(a.pos, b.pos));
        if (vlen(vsub(a.tangent, b.tangent)) > worst_t) worst_t = vlen(vsub(a.tangent, b.tangent));
        assert_int_equal(coaster_track_lean_at_distance(&tr, dist, &c, NULL), COASTER_OK);
        assert_int_equal(coaster_track_fast_at_distance(&tr, dist, &d, NULL), COASTER_OK);
        assert_true(c.distance == d.distance && vlen(vsub(c.pos, d.pos)) < 3e-5f);
    }
    print_message("fast against the cascade: position %.3g m, tangent %.3g\n", (double)worst_p, (double)worst_t);
    assert_true(worst_p < 3e-5f && worst_t < 1e-5f && worst_p > 0.0f); /* not the cascade itself */
    for (s = 0; s < tr.count; s++)
        for (i = 0; i < COASTER_STEPS; i += 37) {
            coaster_sample a, b = coaster_track_peek(&tr, s, i);
            assert_int_equal(coaster_track_read(&tr, s, i, &a, NULL), COASTER_OK);
            assert_memory_equal(&a, &b, sizeof a);
        }
    {
        coaster_sample o;
        assert_int_equal(coaster_track_eval_fast(&tr, tr.count, 0.5f, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_eval_fast(&tr, 0, 1.5f, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_eval_fast(NULL, 0, 0.5f, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_fast_at_distance(&tr, NAN, &o, NULL), COASTER_EINVAL);
        assert_int_equal(coaster_track_fast_at_distance(&tr, 1.0f, NULL, NULL), COASTER_EINVAL);
    }
}

/* A build with the caller's scratch is the build with its own, whatever the scratch held. */
static void build_with_callers_scratch(void **state)
{
    static coaster_track a, b;
    static coaster_build_work work;
    (void)state;
    load_default(&a);
    load_default(&b);
    memset(&work, 0xff, sizeof work);
    assert_int_equal(coaster_track_build_with(&b, &work, NULL), COASTER_OK);
    assert_memory_equal(&a, &b, sizeof a);
    assert_int_equal(coaster_track_build_with(&b, NULL, NULL), COASTER_EINVAL);
}

/* A track set up by another layout of the structs (0.2's prebuilt tracks carry its number) is
 * refused by every call, as one of other capacities is. */
static void older_layout_is_refused(void **state)
{
    coaster_sample o;
    coaster_ride ride;
    (void)state;
    load_default(&tr);
    tr.caps_ ^= COASTER_LAYOUT << 18; /* what 0.2 wrote */
    assert_int_equal(coaster_track_eval_fast(&tr, 0, 0.5f, &o, NULL), COASTER_EMISMATCH);
    assert_int_equal(coaster_track_lean_at_distance(&tr, 1.0f, &o, NULL), COASTER_EMISMATCH);
    assert_int_equal(coaster_ride_init(&ride, &tr, NULL, NULL), COASTER_EMISMATCH);
    tr.caps_ ^= COASTER_LAYOUT << 18;
    assert_int_equal(coaster_track_eval_fast(&tr, 0, 0.5f, &o, NULL), COASTER_OK);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(open_track_rejected),
        cmocka_unit_test(entries_match_direct_evaluation),
        cmocka_unit_test(straight_segment_equals_chord),
        cmocka_unit_test(circle_circumference),
        cmocka_unit_test(distance_lookup_inverts_arc_length),
        cmocka_unit_test(cursor_agrees_with_random_access),
        cmocka_unit_test(invalid_arguments),
        cmocka_unit_test(zero_length_track_rejected),
        cmocka_unit_test(c1_mirrors_handles),
        cmocka_unit_test(move_point_moves_joint_and_rebuilds),
        cmocka_unit_test(far_distances_wrap_exactly),
        cmocka_unit_test(init_writes_only_the_header),
        cmocka_unit_test(fast_queries_agree_with_the_cascade),
        cmocka_unit_test(build_with_callers_scratch),
        cmocka_unit_test(older_layout_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
