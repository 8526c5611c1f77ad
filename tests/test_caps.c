/* test_caps.c - the track's sizes at run time (0.4; until 0.3 they were compile-time capacities,
 * and this file a program built with other ones): a track of 101 steps and 7 frame keys is the
 * default one's curve, coaster_track_init refuses too little memory and sizes out of range, the
 * static size macro is the run-time one, a track whose set-up mark is broken is refused by every
 * call, and copies and parses that do not fit leave the track as it was.
 * Relies on no -D: whatever the command line says, the sizes here are its own. */
#undef COASTER_STEPS
#undef COASTER_FRAME_KEYS
#include "helpers.h"

#define SMALL_STEPS 101
#define SMALL_KEYS 7

static coaster_track def, small;
static coaster_status st;

/* The lap length's error bound: the default track's arc length is within 7.9e-5 m of the exact
 * one at 1000 steps (test_tables.c); at 101 steps the chord error grows as 1/steps^2. */
static void small_sizes_give_the_same_curve(void **state)
{
    coaster_track_desc d;
    float ld, ls;
    int s, i;
    (void)state;
    load_default(&def);
    track_new_sized(&small, 0, SMALL_STEPS, SMALL_KEYS);
    d = coaster_track_sizes(&small);
    assert_int_equal(d.segments, TEST_DEFAULT_SEGMENTS);
    assert_int_equal(d.steps, SMALL_STEPS);
    assert_int_equal(d.frame_keys, SMALL_KEYS);
    d = coaster_track_sizes(&def);
    assert_true(d.steps == 1000 && d.frame_keys == 64 && d.segments == TEST_DEFAULT_SEGMENTS);
    parse_default(&small);
    assert_int_equal(small.count, def.count);
    for (s = 0; s < def.count; s++) assert_memory_equal(small.cp[s], def.cp[s], sizeof def.cp[0]);
    ld = coaster_track_length(&def);
    ls = coaster_track_length(&small);
    print_message("length: %.6f m at 1000 steps, %.6f m at %d\n", (double)ld, (double)ls, SMALL_STEPS);
    assert_true(ld > 0.0f && fabsf(ld - ls) < 1e-3f); /* 1000 steps: within 7.9e-5 m of exact */
    for (s = 0; s < small.count; s++) {
        coaster_table tab;
        assert_int_equal(coaster_track_table(&small, s, &tab, NULL), COASTER_OK);
        assert_int_equal(tab.count, SMALL_STEPS);
        for (i = 0; i < SMALL_STEPS; i++) {
            /* the sample is the cascade at t = i / 100, bit for bit, on either track */
            coaster_point p, q;
            float t = (float)i / (float)(SMALL_STEPS - 1);
            assert_int_equal(coaster_track_point(&small, s, t, 0, &p, NULL), COASTER_OK);
            assert_true(memcmp(&p.pos.x, &tab.x[i], 4) == 0 && memcmp(&p.pos.y, &tab.y[i], 4) == 0 &&
                        memcmp(&p.pos.z, &tab.z[i], 4) == 0);
            assert_true(memcmp(&p.tangent.x, &tab.tx[i], 4) == 0 && memcmp(&p.tangent.y, &tab.ty[i], 4) == 0 &&
                        memcmp(&p.tangent.z, &tab.tz[i], 4) == 0);
            assert_int_equal(coaster_track_point(&def, s, t, 0, &q, NULL), COASTER_OK);
            assert_true(memcmp(&p.pos, &q.pos, sizeof p.pos) == 0 && memcmp(&p.tangent, &q.tangent, sizeof p.tangent) == 0);
            /* and the distance there within the arc length's error */
            assert_true(fabsf(tab.start + tab.arc[i] - q.distance) < 1e-3f);
        }
    }
    /* point queries, frames included, on the small track */
    for (i = 0; i <= 200; i++) {
        coaster_point a, b;
        float dist = ls * (float)i / 200.0f;
        assert_int_equal(coaster_track_point(&small, COASTER_BY_DISTANCE, dist, COASTER_POINT_ALL, &a, NULL), COASTER_OK);
        assert_int_equal(coaster_track_point(&def, COASTER_BY_DISTANCE, dist * ld / ls, COASTER_POINT_ALL, &b, NULL), COASTER_OK);
        assert_true(vlen(vsub(a.pos, b.pos)) < 5e-2f);
        assert_float_equal(vlen(a.up), 1.0, 1e-3);
        assert_true(fabsf(vdot(a.up, a.tangent)) < 1e-3f); /* a frame (its bank is the coarser keys') */
        assert_int_equal(coaster_track_point(&small, COASTER_BY_DISTANCE, dist, COASTER_POINT_FAST, &b, NULL), COASTER_OK);
        assert_true(vlen(vsub(a.pos, b.pos)) < 3e-5f);
    }
    {
        coaster_ride ride;
        coaster_ride_state rs;
        assert_int_equal(coaster_ride_init(&ride, &small, NULL, NULL), COASTER_OK);
        assert_int_equal(coaster_ride_advance(&ride, &small, 60.0, NULL, NULL), COASTER_OK);
        assert_int_equal(coaster_ride_query(&ride, &small, 0.0f, &rs, NULL), COASTER_OK);
        assert_true(isfinite(rs.speed) && rs.speed > 0.0f && coaster_ride_laps(&ride) >= 1);
    }
}

/* Too little memory: COASTER_ESPACE, naming the bytes needed; sizes out of range: COASTER_ERANGE. */
static void init_refuses_too_little_memory_and_bad_sizes(void **state)
{
    static const coaster_track_desc bad[] = {{-1, 0, 0}, {0, 1, 0}, {0, -5, 0}, {0, 100001, 0}, {0, 0, 1},
                                             {0, 0, 4097}, {COASTER_LIMIT_SEGMENTS + 1, 0, 0}, {0, 0, -1}};
    coaster_track_desc d = {3, SMALL_STEPS, SMALL_KEYS};
    coaster_track t;
    size_t n = coaster_track_bytes(&d), k;
    unsigned char *mem;
    char want[32];
    (void)state;
    assert_true(n > 0);
    mem = malloc(n);
    assert_non_null(mem);
    memset(&st, 0, sizeof st);
    assert_int_equal(coaster_track_init(&t, mem, n - 1, &d, &st), COASTER_ESPACE);
    assert_int_equal(st.code, COASTER_ESPACE);
    snprintf(want, sizeof want, "%lu", (unsigned long)n);
    if (!strstr(st.message, want)) fail_msg("'%s' does not name the %s bytes needed", st.message, want);
    assert_int_equal(coaster_track_init(&t, mem, 0, &d, NULL), COASTER_ESPACE);
    assert_int_equal(coaster_track_init(&t, mem, n, &d, &st), COASTER_OK);
    assert_int_equal(coaster_track_sizes(&t).segments, 3);
    assert_int_equal(coaster_track_init(&t, NULL, n, &d, NULL), COASTER_EINVAL);
    assert_int_equal(coaster_track_init(NULL, mem, n, &d, NULL), COASTER_EINVAL);
    for (k = 0; k < sizeof bad / sizeof bad[0]; k++) {
        memset(&st, 0, sizeof st);
        if (coaster_track_init(&t, mem, n, &bad[k], &st) != COASTER_ERANGE || st.code != COASTER_ERANGE || !st.message[0])
            fail_msg("desc {%d, %d, %d}: %s '%s', want COASTER_ERANGE", bad[k].segments, bad[k].steps, bad[k].frame_keys,
                     coaster_result_name(st.code), st.message);
        assert_true(coaster_track_bytes(&bad[k]) == 0);
    }
    free(mem);
}

/* The constant expression is the run-time size, for several sizes (defaults given). */
static void static_size_is_the_run_time_size(void **state)
{
    static const int sizes[][3] = {{1, 2, 2}, {3, SMALL_STEPS, SMALL_KEYS}, {32, 1000, 64}, {7, 13, 5},
                                   {100, 250, 33}, {1000, 2, 4096}, {5, 100000, 2}};
    static unsigned char mem[COASTER_TRACK_BYTES(4, SMALL_STEPS, SMALL_KEYS)];
    coaster_track_desc zero = {0, 0, 0}, four = {4, SMALL_STEPS, SMALL_KEYS};
    coaster_track t;
    size_t k;
    (void)state;
    for (k = 0; k < sizeof sizes / sizeof sizes[0]; k++) {
        coaster_track_desc d;
        d.segments = sizes[k][0], d.steps = sizes[k][1], d.frame_keys = sizes[k][2];
        if (COASTER_TRACK_BYTES(sizes[k][0], sizes[k][1], sizes[k][2]) != coaster_track_bytes(&d))
            fail_msg("{%d, %d, %d}: COASTER_TRACK_BYTES %lu, coaster_track_bytes %lu", d.segments, d.steps, d.frame_keys,
                     (unsigned long)COASTER_TRACK_BYTES(sizes[k][0], sizes[k][1], sizes[k][2]),
                     (unsigned long)coaster_track_bytes(&d));
    }
    assert_true(COASTER_TRACK_BYTES(32, COASTER_STEPS, COASTER_FRAME_KEYS) == coaster_track_bytes(&zero));
    assert_true(coaster_track_bytes(NULL) == coaster_track_bytes(&zero));
    assert_true(COASTER_TRACK_BYTES(2, 100, 10) > COASTER_TRACK_BYTES(1, 100, 10));
    /* static storage of that size serves (at an odd offset too: the slack is counted) */
    assert_int_equal(coaster_track_init(&t, mem, sizeof mem, &four, NULL), COASTER_OK);
    assert_int_equal(coaster_track_init(&t, mem + 1, sizeof mem - 1, &four, NULL), COASTER_ESPACE);
}

static int sink(void *ctx, const char *text, size_t len) { (void)ctx; (void)text; (void)len; return 1; }

static void broken(coaster_result r, const char *call)
{
    if (r != COASTER_EINVAL || st.code != COASTER_EINVAL || st.message[0] == '\0')
        fail_msg("%s: %s (status %s, '%s'), want COASTER_EINVAL with a message", call, coaster_result_name(r),
                 coaster_result_name(st.code), st.message);
}
#define EXPECT(call) do { memset(&st, 0, sizeof st); broken((call), #call); } while (0)

/* A track whose set-up mark is broken (private magic_ written on purpose) is refused by every call
 * with COASTER_EINVAL, fills the status and changes nothing; the views give neutral values. */
static void broken_mark_is_refused_by_every_call(void **state)
{
    static const coaster_vec3 cp[4] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    static coaster_track t, before, good;
    static coaster_morph morph;
    static unsigned char mmem[COASTER_MORPH_BYTES(TEST_DEFAULT_SEGMENTS)];
    coaster_point p; coaster_table tab; coaster_joint j; coaster_track_desc d;
    coaster_ride ride; coaster_ride_state rs; coaster_vec3 lo, hi; char buf[64]; size_t n; float f, alpha;
    int done;
    static coaster_meter meter;
    (void)state;
    load_default(&t);
    load_default(&good);
    track_dup(&before, &t);
    assert_int_equal(coaster_ride_init(&ride, &t, NULL, NULL), COASTER_OK); /* a ride started while it was good */
    t.magic_ ^= 0x5a5a0000u; /* corrupt: on purpose */ /* the set-up mark */
    EXPECT(coaster_track_add_segment(&t, cp, 0, 0.0f, &st));
    EXPECT(coaster_track_close(&t, &st));
    EXPECT(coaster_track_make_c1(&t, &st));
    EXPECT(coaster_track_make_joint_c1(&t, 0, COASTER_C1_LONGER, &st));
    EXPECT(coaster_track_make_c2(&t, &st));
    EXPECT(coaster_track_build(&t, &st));
    EXPECT(coaster_track_build_table(&t, &st));
    EXPECT(coaster_track_set_bank(&t, COASTER_BANK_NONE, NULL, &st));
    EXPECT(coaster_track_set_segment_bank(&t, 0, 1, 10.0f, &st));
    EXPECT(coaster_track_joint(&t, 0, &j, &st));
    EXPECT(coaster_track_move_point(&t, 0, 1, cp[1], COASTER_MOVE_MIRROR, &st));
    EXPECT(coaster_track_split_segment(&t, 0, 0.5f, &st));
    EXPECT(coaster_track_remove_segment(&t, 0, &st));
    EXPECT(coaster_track_point(&t, 0, 0.5f, COASTER_POINT_ALL, &p, &st));
    EXPECT(coaster_track_point(&t, 0, 0.5f, 0, &p, &st));
    EXPECT(coaster_track_point(&t, 0, 0.5f, COASTER_POINT_FAST, &p, &st));
    EXPECT(coaster_track_point(&t, COASTER_BY_DISTANCE, 1.0f, COASTER_POINT_ALL, &p, &st));
    EXPECT(coaster_track_point(&t, COASTER_BY_DISTANCE, 1.0f, COASTER_POINT_FAST, &p, &st));
    EXPECT(coaster_track_table(&t, 0, &tab, &st));
    EXPECT(coaster_track_parse(&t, "t.txt", "0 0 0\n1 0 0\n2 1 0\n3 0 0\n", 24, &st));
    EXPECT(coaster_track_format(&t, buf, sizeof buf, &n, &st));
    EXPECT(coaster_track_emit_c(&t, "t", sink, NULL, &st));
    EXPECT(coaster_track_random(&t, 1, &st));
    EXPECT(coaster_track_copy(&good, &t, &st));
    EXPECT(coaster_track_copy(&t, &good, &st));
    EXPECT(coaster_ride_init(&ride, &t, NULL, &st));
    EXPECT(coaster_ride_init_physics(&ride, &t, NULL, &st));
    assert_int_equal(coaster_ride_init(&ride, &good, NULL, NULL), COASTER_OK);
    EXPECT(coaster_ride_tick(&ride, &t, &st));
    EXPECT(coaster_ride_advance(&ride, &t, 0.1, &alpha, &st));
    EXPECT(coaster_ride_query(&ride, &t, 0.0f, &rs, &st));
    EXPECT(coaster_ride_set_mode(&ride, &t, COASTER_MODE_CLASSIC, &st));
    EXPECT(coaster_meter_init(&meter, &t, NULL, &st));
    EXPECT(coaster_morph_start(&morph, mmem, sizeof mmem, &t, &good, 1.0f, &st));
    EXPECT(coaster_morph_start(&morph, mmem, sizeof mmem, &good, &t, 1.0f, &st));
    assert_int_equal(coaster_morph_start(&morph, mmem, sizeof mmem, &good, &good, 1.0f, NULL), COASTER_OK);
    EXPECT(coaster_morph_advance(&morph, &t, 0.1f, &done, &st));
    /* the views have no status: they give what they give for a track not built */
    assert_true(coaster_track_length(&t) == 0.0f);
    coaster_track_bounds(&t, &lo, &hi);
    assert_true(lo.x == 0.0f && lo.y == 0.0f && hi.x == 0.0f && hi.y == 0.0f);
    assert_int_equal(coaster_track_section_at(&t, 0, 0.5f, &f), COASTER_SECTION_NONE);
    assert_int_equal(coaster_track_is_default(&t), 0);
    assert_int_equal(coaster_track_bank(&t), COASTER_BANK_AUTO);
    d = coaster_track_sizes(&t);
    assert_true(d.segments == 0 && d.steps == 0 && d.frame_keys == 0);
    t.magic_ ^= 0x5a5a0000u; /* corrupt: on purpose */ /* mended: nothing was written */
    assert_same_track(&t, &before);
    assert_same_track(&good, &before);
    assert_int_equal(coaster_track_is_default(&t), 1);
    /* a struct never set up is refused alike */
    memset(&t, 0, sizeof t);
    EXPECT(coaster_track_point(&t, 0, 0.5f, 0, &p, &st));
    EXPECT(coaster_track_random(&t, 7, &st));
}

/* A copy into a track that holds fewer segments than the source has: COASTER_ECAPACITY, dst as it
 * was; into a larger one: the same track, tables bit for bit. A parse into a full track: the same. */
static void copies_and_parses_that_do_not_fit(void **state)
{
    static coaster_track src, tiny, big, other_steps;
    static const char more[] = "0 1 0\n10 1 0\n20 1 10\n30 1 10\n";
    coaster_track_desc d;
    (void)state;
    load_default(&src);
    /* too small: two segments for the default track's three */
    track_new(&tiny, 2);
    {
        coaster_vec3 q[4] = {{0, 1, 0}, {5, 1, 0}, {10, 1, 5}, {10, 1, 10}}, r[4] = {{10, 1, 10}, {0, 1, 20}, {-10, 1, 10}, {0, 1, 0}};
        static coaster_track kept;
        assert_int_equal(coaster_track_add_segment(&tiny, q, 1, 3.0f, NULL), COASTER_OK);
        assert_int_equal(coaster_track_add_segment(&tiny, r, 0, 0.0f, NULL), COASTER_OK);
        assert_int_equal(coaster_track_close(&tiny, NULL), COASTER_OK);
        assert_int_equal(coaster_track_build(&tiny, NULL), COASTER_OK);
        track_dup(&kept, &tiny);
        memset(&st, 0, sizeof st);
        assert_int_equal(coaster_track_copy(&tiny, &src, &st), COASTER_ECAPACITY);
        assert_int_equal(st.code, COASTER_ECAPACITY);
        if (!strstr(st.message, "holds 2 segments at most")) fail_msg("message '%s'", st.message);
        assert_same_track(&tiny, &kept);
        assert_true(coaster_track_length(&tiny) > 0.0f);
        /* a parse into the full track: refused, the track unchanged */
        memset(&st, 0, sizeof st);
        assert_int_equal(coaster_track_parse(&tiny, "more.txt", more, sizeof more - 1, &st), COASTER_ECAPACITY);
        assert_int_equal(st.code, COASTER_ECAPACITY);
        if (!strstr(st.message, "holds 2 segments at most")) fail_msg("message '%s'", st.message);
        assert_same_track(&tiny, &kept);
    }
    /* larger: identical tables */
    track_new(&big, 200);
    assert_int_equal(coaster_track_copy(&big, &src, &st), COASTER_OK);
    assert_same_track(&big, &src);
    d = coaster_track_sizes(&big);
    assert_int_equal(d.segments, 200);
    /* and it takes what src could not: a parse src refuses when full, big takes */
    assert_int_equal(coaster_track_parse(&big, "more.txt", more, sizeof more - 1, &st), COASTER_OK);
    assert_int_equal(big.count, src.count + 1);
    /* other steps and keys: the segments copied and rebuilt at dst's sizes */
    track_new_sized(&other_steps, 3, SMALL_STEPS, SMALL_KEYS);
    assert_int_equal(coaster_track_copy(&other_steps, &src, &st), COASTER_OK);
    assert_int_equal(other_steps.count, src.count);
    assert_memory_equal(other_steps.cp[0], src.cp[0], sizeof src.cp[0] * 3);
    assert_true(fabsf(coaster_track_length(&other_steps) - coaster_track_length(&src)) < 1e-2f);
    {
        coaster_table tab;
        assert_int_equal(coaster_track_table(&other_steps, 2, &tab, NULL), COASTER_OK);
        assert_int_equal(tab.count, SMALL_STEPS);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(small_sizes_give_the_same_curve),
        cmocka_unit_test(init_refuses_too_little_memory_and_bad_sizes),
        cmocka_unit_test(static_size_is_the_run_time_size),
        cmocka_unit_test(broken_mark_is_refused_by_every_call),
        cmocka_unit_test(copies_and_parses_that_do_not_fit),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
