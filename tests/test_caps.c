/* test_caps.c - a program built with other capacities than the library (this file is compiled
 * with COASTER_STEPS and COASTER_FRAME_KEYS of its own, see the Makefile) hands the library a
 * track of another layout: every public call that takes a track answers COASTER_EMISMATCH, fills
 * the status it is given, and touches nothing; the calls that return a value give their neutral
 * one. */
#include <setjmp.h>
#include <stdarg.h>
#include <stddef.h>
#include <string.h>
#include <cmocka.h>
#include "coaster.h"

#if COASTER_STEPS == 1000 && COASTER_FRAME_KEYS == 64
#error "test_caps must be compiled with other capacities than the library's defaults"
#endif

static coaster_track other; /* laid out by this file's capacities, as its own program would */

/* A track as a program built with other capacities (and its own copy of the library) would hold
 * it: set up, closed and built by that build, so its caps_ names that build's capacities. */
static void other_track(void)
{
    static const coaster_vec3 cp[3][4] = {{{0, 1, 0}, {10, 1, 0}, {20, 5, 5}, {20, 1, 10}},
                                          {{20, 1, 10}, {20, 1, 20}, {0, 1, 20}, {-10, 1, 10}},
                                          {{-10, 1, 10}, {-20, 1, 0}, {-10, 1, 0}, {0, 1, 0}}};
    memset(&other, 0, sizeof other);
    other.caps_ = COASTER_CAPS; /* this build's, not the library's */
    other.count = 3;
    memcpy(other.cp, cp, sizeof cp);
    other.built_ = 2;
    other.length_ = 100.0f;
}

static coaster_status st;
static void fresh(void) { memset(&st, 0, sizeof st); }
static void mismatch(coaster_result r, const char *call)
{
    if (r != COASTER_EMISMATCH || st.code != COASTER_EMISMATCH || st.message[0] == '\0')
        fail_msg("%s: %s (status %s, '%s'), want COASTER_EMISMATCH with a message", call, coaster_result_name(r),
                 coaster_result_name(st.code), st.message);
}
#define EXPECT(call) do { fresh(); mismatch((call), #call); } while (0)

static int sink(void *ctx, const char *text, size_t len) { (void)ctx; (void)text; (void)len; return 1; }

static void every_track_call_says_mismatch(void **state)
{
    static const coaster_vec3 cp[4] = {{0, 0, 0}, {1, 0, 0}, {2, 0, 0}, {3, 0, 0}};
    static coaster_track before;
    static coaster_morph morph;
    coaster_point p; coaster_sample s; coaster_table tab; coaster_joint j; coaster_cursor cur = {0, 0};
    coaster_ride ride; coaster_ride_state rs; coaster_vec3 lo, hi; char buf[64]; size_t n; float f, alpha;
    int seg, done;
    coaster_stats stats;
    (void)state;
    other_track();
    memcpy(&before, &other, sizeof other);
    EXPECT(coaster_track_add_segment(&other, cp, 0, 0.0f, &st));
    EXPECT(coaster_track_close(&other, &st));
    EXPECT(coaster_track_make_c1(&other, &st));
    EXPECT(coaster_track_make_joint_c1(&other, 0, COASTER_C1_LONGER, &st));
    EXPECT(coaster_track_build(&other, &st));
    EXPECT(coaster_track_build_table(&other, &st));
    EXPECT(coaster_track_set_bank(&other, COASTER_BANK_NONE, NULL, &st));
    EXPECT(coaster_track_set_segment_bank(&other, 0, 1, 10.0f, &st));
    EXPECT(coaster_track_joint(&other, 0, &j, &st));
    EXPECT(coaster_track_move_point(&other, 0, 1, cp[1], COASTER_MOVE_MIRROR, &st));
    EXPECT(coaster_track_split_segment(&other, 0, 0.5f, &st));
    EXPECT(coaster_track_remove_segment(&other, 0, &st));
    EXPECT(coaster_track_eval(&other, 0, 0.5f, &p, &st));
    EXPECT(coaster_track_eval_parts(&other, 0, 0.5f, COASTER_POINT_ALL, &p, &st));
    EXPECT(coaster_track_sample(&other, 0, 1, &p, &st));
    EXPECT(coaster_track_at_distance(&other, 1.0f, &p, &st));
    EXPECT(coaster_track_read(&other, 0, 1, &s, &st));
    EXPECT(coaster_track_eval_lean(&other, 0, 0.5f, &s, &st));
    EXPECT(coaster_track_lean_at_distance(&other, 1.0f, &s, &st));
    EXPECT(coaster_track_table(&other, 0, &tab, &st));
    EXPECT(coaster_track_distance_of(&other, 0, 0.5f, &f, &st));
    EXPECT(coaster_cursor_find(&other, &cur, 1.0f, &seg, &f, &st));
    EXPECT(coaster_track_parse(&other, "t.txt", "0 0 0\n1 0 0\n2 1 0\n3 0 0\n", 24, &st));
    EXPECT(coaster_track_format(&other, buf, sizeof buf, &n, &st));
    EXPECT(coaster_track_emit_c(&other, "t", sink, NULL, &st));
    EXPECT(coaster_track_random(&other, 1, &st));
    EXPECT(coaster_ride_init(&ride, &other, NULL, &st));
    EXPECT(coaster_ride_init_physics(&ride, &other, NULL, &st));
    memset(&ride, 0, sizeof ride);
    EXPECT(coaster_ride_tick(&ride, &other, &st));
    EXPECT(coaster_ride_advance(&ride, &other, 0.1, &alpha, &st));
    EXPECT(coaster_ride_query(&ride, &other, 0.0f, &rs, &st));
    EXPECT(coaster_ride_set_mode(&ride, &other, COASTER_MODE_CLASSIC, &st));
    EXPECT(coaster_stats_init(&stats, &other, &st));
    EXPECT(coaster_morph_start(&morph, &other, &other, 1.0f, &st));
    EXPECT(coaster_morph_advance(&morph, &other, 0.1f, &done, &st));
    /* the views have no status: they give what they give for a track not built */
    assert_true(coaster_track_length(&other) == 0.0f);
    coaster_track_bounds(&other, &lo, &hi);
    assert_true(lo.x == 0.0f && hi.y == 0.0f);
    assert_int_equal(coaster_track_section_at(&other, 0, 0.5f, &f), COASTER_SECTION_NONE);
    assert_int_equal(coaster_track_is_default(&other), 0);
    assert_int_equal(coaster_track_bank(&other), COASTER_BANK_AUTO);
    assert_memory_equal(&other, &before, sizeof other); /* nothing was written */
}

/* Setting a struct up is refused before anything is written. */
static void set_up_calls_refuse_other_sizes(void **state)
{
    static coaster_track t;
    static coaster_morph m;
    (void)state;
    memset(&t, 0x5a, sizeof t);
    assert_int_equal(coaster_track_init(&t), COASTER_EMISMATCH);
    assert_int_equal(((unsigned char *)&t)[sizeof t - 1], 0x5a);
    fresh();
    mismatch(coaster_track_random(&t, 7, &st), "coaster_track_random");
    assert_int_equal(((unsigned char *)&t)[sizeof t - 1], 0x5a);
    fresh();
    other_track();
    mismatch(coaster_morph_start(&m, &other, &other, 1.0f, &st), "coaster_morph_start");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(every_track_call_says_mismatch),
        cmocka_unit_test(set_up_calls_refuse_other_sizes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
