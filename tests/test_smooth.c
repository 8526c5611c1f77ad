/* test_smooth.c - coaster_track_make_c2: tangent and curvature carry on through every joint, the
 * joint points kept; a spline that is C2 already keeps its shape; the refusals. The one C1 rule
 * (coaster_track_make_c1, _make_joint_c1): a handle becomes the other's reflection. */
#include "helpers.h"

static coaster_track tr, before;

static void assert_c2(const coaster_track *t)
{
    int j;
    for (j = 0; j < t->count; j++) {
        coaster_joint jt;
        assert_int_equal(coaster_track_joint(t, j, &jt, NULL), COASTER_OK);
        if (jt.kink_deg > 0.01f || jt.curvature_jump > 1e-4f)
            fail_msg("joint %d: kink %.4f deg, curvature jump %.6f 1/m", j, jt.kink_deg, jt.curvature_jump);
    }
}

static void joints_kept(const coaster_track *a, const coaster_track *b)
{
    int s;
    for (s = 0; s < a->count; s++) {
        assert_memory_equal(&a->cp[s][0], &b->cp[s][0], sizeof a->cp[s][0]);
        assert_memory_equal(&a->cp[s][3], &b->cp[s][3], sizeof a->cp[s][3]);
    }
}

static void default_track_becomes_c2(void **state)
{
    coaster_joint jt;
    coaster_status st;
    (void)state;
    load_default(&tr);
    assert_int_equal(coaster_track_joint(&tr, 1, &jt, NULL), COASTER_OK);
    assert_true(jt.curvature_jump > 0.05f); /* it was only C1 */
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_c2(&tr, &st), COASTER_OK);
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_OK);
    joints_kept(&before, &tr);
    assert_c2(&tr);
}

/* Four equal arcs of a circle, by symmetry: each handle stays on its tangent and becomes r/2
 * long (the C2 spline through four points), from the circle fit's 0.552 r: 1.05 m at r = 20.
 * Done again, nothing moves. */
static void a_circle_stays_round_and_twice_moves_nothing(void **state)
{
    int s, i;
    (void)state;
    make_circle(&tr, 20.0f, 5.0f);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_c2(&tr, NULL), COASTER_OK);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    for (s = 0; s < 4; s++)
        for (i = 0; i < 4; i++) assert_true(vlen(vsub(tr.cp[s][i], before.cp[s][i])) < 1.1f);
    assert_c2(&tr);
    /* done twice, nothing moves beyond rounding */
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_c2(&tr, NULL), COASTER_OK);
    for (s = 0; s < 4; s++)
        for (i = 0; i < 4; i++) assert_true(vlen(vsub(tr.cp[s][i], before.cp[s][i])) < 1e-4f);
}

static void random_kinked_tracks_become_c2(void **state)
{
    uint32_t seed = 7;
    int k, s;
    (void)state;
    for (k = 0; k < 20; k++) {
        track_new(&tr, 0);
        for (s = 0; s < 3 + k % 6; s++) {
            coaster_vec3 q[4];
            float a = (float)s * 6.2831853f / (float)(3 + k % 6);
            int i;
            q[0] = V(60.0f * cosf(a), 5.0f + 10.0f * test_rand(&seed), 60.0f * sinf(a));
            for (i = 1; i < 4; i++) q[i] = vadd(q[0], V(20 * test_rand(&seed) - 10, 4 * test_rand(&seed), 20 * test_rand(&seed) - 10));
            assert_int_equal(coaster_track_add_segment(&tr, q, 0, 0, NULL), COASTER_OK);
        }
        coaster_track_close(&tr, NULL);
        track_dup(&before, &tr);
        assert_int_equal(coaster_track_make_c2(&tr, NULL), COASTER_OK);
        assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
        joints_kept(&before, &tr);
        assert_c2(&tr);
    }
}

static void refusals_fill_the_status(void **state)
{
    coaster_status st;
    coaster_vec3 q[4] = {{0, 1, 0}, {10, 1, 0}, {10, 1, 10}, {0, 1, 0}}, z[4] = {{0, 1, 0}, {0, 1, 0}, {0, 1, 0}, {0, 1, 0}};
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(coaster_track_make_c2(&tr, &st), COASTER_EEMPTY);
    coaster_track_add_segment(&tr, q, 0, 0, NULL);
    assert_int_equal(coaster_track_make_c2(&tr, &st), COASTER_EINVAL);
    assert_int_equal(st.code, COASTER_EINVAL);
    assert_true(strstr(st.message, "two segments") != NULL);
    coaster_track_add_segment(&tr, z, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    tr.cp[1][0] = tr.cp[0][3] = V(0, 1, 0); /* segment 1 collapses to a point */
    assert_int_equal(coaster_track_make_c2(&tr, &st), COASTER_EZEROLEN);
    assert_int_equal(st.segment, 1);
    assert_int_equal(coaster_track_make_c2(NULL, &st), COASTER_EINVAL);
}

/* Joint 1 of the square, (40, 2, 0), kinked: its incoming handle set to (30, 2, -2) (shorter
 * than the outgoing (50, 2, 6)), or to (20, 2, -8) (longer). The rule mirrors the outgoing one;
 * COASTER_C1_LONGER the longer one; only that joint's handle moves, and the track is not built. */
static void one_joint_made_c1(void **state)
{
    coaster_status st;
    (void)state;
    make_c1_square(&tr);
    tr.cp[0][2] = V(30, 2, -2);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_joint_c1(&tr, 1, 0, &st), COASTER_OK);
    point_is(tr.cp[0][2], 30, 2, -6);
    assert_int_equal(points_changed(&tr, &before), PT(0, 2));
    assert_true(coaster_track_length(&tr) == 0.0f); /* not built: the caller builds */
    tr = before;
    assert_int_equal(coaster_track_make_joint_c1(&tr, 1, COASTER_C1_LONGER, &st), COASTER_OK);
    point_is(tr.cp[0][2], 30, 2, -6);
    /* the incoming handle the longer: the outgoing one becomes its reflection */
    make_c1_square(&tr);
    tr.cp[0][2] = V(20, 2, -8);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_joint_c1(&tr, 1, COASTER_C1_LONGER, &st), COASTER_OK);
    point_is(tr.cp[1][1], 60, 2, 8);
    assert_int_equal(points_changed(&tr, &before), PT(1, 1));
    tr = before;
    assert_int_equal(coaster_track_make_joint_c1(&tr, 1, 0, &st), COASTER_OK);
    point_is(tr.cp[0][2], 30, 2, -6);
    /* a zero-length outgoing handle takes the incoming one's direction; across the wrap too */
    make_c1_square(&tr);
    tr.cp[0][1] = tr.cp[0][0];
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_joint_c1(&tr, 0, COASTER_C1_LONGER, &st), COASTER_OK);
    point_is(tr.cp[0][1], 10, 2, -6); /* (0, 2, 0) - ((-10, 2, 6) - (0, 2, 0)) */
    assert_int_equal(points_changed(&tr, &before), PT(0, 1));
}

/* make_c1 is the per-joint rule at every joint, to the bit, on kinked tracks. */
static void make_c1_is_the_joint_rule_everywhere(void **state)
{
    static coaster_track each;
    uint32_t seed = 11;
    int k, s, i;
    (void)state;
    for (k = 0; k < 10; k++) {
        track_new(&tr, 0);
        for (s = 0; s < 2 + k % 5; s++) {
            coaster_vec3 q[4];
            for (i = 0; i < 4; i++) q[i] = V(80 * test_rand(&seed) - 40, 20 * test_rand(&seed), 80 * test_rand(&seed) - 40);
            assert_int_equal(coaster_track_add_segment(&tr, q, 0, 0, NULL), COASTER_OK);
        }
        coaster_track_close(&tr, NULL);
        track_dup(&each, &tr);
        assert_int_equal(coaster_track_make_c1(&tr, NULL), COASTER_OK);
        for (s = 0; s < each.count; s++) assert_int_equal(coaster_track_make_joint_c1(&each, s, 0, NULL), COASTER_OK);
        assert_memory_equal(tr.cp, each.cp, (size_t)tr.count * sizeof tr.cp[0]);
        assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
        for (s = 0; s < tr.count; s++) {
            coaster_joint j;
            assert_int_equal(coaster_track_joint(&tr, s, &j, NULL), COASTER_OK);
            assert_true(j.kink_deg < 0.01f);
        }
    }
}

/* Refused, the track is as it was: no such joint or flag, a mirrored handle beyond 1e6 (make_c1:
 * no handle moved). */
static void c1_refusals_leave_the_track(void **state)
{
    coaster_status st;
    (void)state;
    make_c1_square(&tr);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_joint_c1(&tr, 4, 0, &st), COASTER_EINVAL);
    assert_non_null(strstr(st.message, "no such joint"));
    assert_int_equal(coaster_track_make_joint_c1(&tr, -1, 0, &st), COASTER_EINVAL);
    assert_int_equal(coaster_track_make_joint_c1(&tr, 0, 2, &st), COASTER_EINVAL);
    assert_non_null(strstr(st.message, "flags"));
    assert_int_equal(coaster_track_make_joint_c1(NULL, 0, 0, &st), COASTER_EINVAL);
    assert_same_track(&tr, &before);
    /* segment 1's outgoing handle at x = -999990: its mirror through (40, 2, 0) would be at 1000070 */
    tr.cp[1][1] = V(-999990, 2, 0);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_make_joint_c1(&tr, 1, 0, &st), COASTER_ERANGE);
    assert_int_equal(st.segment, 1);
    assert_same_track(&tr, &before);
    assert_int_equal(coaster_track_make_c1(&tr, &st), COASTER_ERANGE);
    assert_memory_equal(tr.cp, before.cp, 4 * sizeof tr.cp[0]);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(default_track_becomes_c2),
        cmocka_unit_test(a_circle_stays_round_and_twice_moves_nothing),
        cmocka_unit_test(random_kinked_tracks_become_c2),
        cmocka_unit_test(refusals_fill_the_status),
        cmocka_unit_test(one_joint_made_c1),
        cmocka_unit_test(make_c1_is_the_joint_rule_everywhere),
        cmocka_unit_test(c1_refusals_leave_the_track),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
