/* test_edit.c - the editor's calls: coaster_track_move_point (a joint carries its handles, a
 * handle's opposite mirrors it or, broken, stays), coaster_track_split_segment (the curve
 * unchanged, sections re-mapped, the roll kept) and coaster_track_remove_segment (the neighbours
 * joined, a split undone), and their refusals, each with the status filled and the track untouched. */
#include "helpers.h"

static coaster_track tr, before;

/* The largest distance between the curve cp at t0 + (t1 - t0) u and the piece q at u, sampled. */
static float piece_error(const coaster_vec3 cp[4], float t0, float t1, const coaster_vec3 q[4])
{
    float worst = 0.0f;
    int i;
    for (i = 0; i <= 200; i++) {
        float u = (float)i / 200.0f, d;
        coaster_vec3 a, b;
        assert_int_equal(coaster_bezier_eval(cp, t0 + (t1 - t0) * u, &a, NULL, NULL, NULL), COASTER_OK);
        assert_int_equal(coaster_bezier_eval(q, u, &b, NULL, NULL, NULL), COASTER_OK);
        d = vlen(vsub(a, b)) / (1.0f + vlen(a)); /* relative to the coordinates' size */
        if (d > worst) worst = d;
    }
    return worst;
}

static float kink(const coaster_track *t, int joint)
{
    coaster_joint j;
    assert_int_equal(coaster_track_joint(t, joint, &j, NULL), COASTER_OK);
    return j.kink_deg;
}

static void split_keeps_the_curve(void **state)
{
    static const float ts[] = {0.5f, 0.25f, 0.8f, 0.01f};
    coaster_status st;
    size_t k;
    int s, i;
    (void)state;
    for (s = 0; s < 3; s++)
        for (k = 0; k < sizeof ts / sizeof ts[0]; k++) {
            float len;
            load_default(&tr);
            track_dup(&before, &tr);
            len = coaster_track_length(&tr);
            assert_int_equal(coaster_track_split_segment(&tr, s, ts[k], &st), COASTER_OK);
            assert_int_equal(tr.count, 4);
            assert_true(piece_error(before.cp[s], 0.0f, ts[k], tr.cp[s]) < 1e-5f);
            assert_true(piece_error(before.cp[s], ts[k], 1.0f, tr.cp[s + 1]) < 1e-5f);
            /* the ends and the new joint meet exactly: the track is closed and built again */
            assert_memory_equal(&tr.cp[s][0], &before.cp[s][0], sizeof(coaster_vec3));
            assert_memory_equal(&tr.cp[s + 1][3], &before.cp[s][3], sizeof(coaster_vec3));
            assert_memory_equal(&tr.cp[s][3], &tr.cp[s + 1][0], sizeof(coaster_vec3));
            assert_true(fabsf(coaster_track_length(&tr) - len) < 1e-3f * len);
            assert_true(kink(&tr, s + 1) < 0.01f);
            /* the others moved up one, untouched; lift and lines carried */
            for (i = 0; i < 3; i++)
                if (i != s) assert_memory_equal(tr.cp[i < s ? i : i + 1], before.cp[i], sizeof tr.cp[0]);
            assert_int_equal(tr.lift[s], before.lift[s]);
            assert_int_equal(tr.lift[s + 1], before.lift[s]);
            assert_int_equal(tr.src_line[s], before.src_line[s]);
            assert_int_equal(tr.src_line[s + 1], 0);
        }
}

/* A track of n copies of one flat segment shape, marching along x, closed by a last segment. */
static void line_track(coaster_track *t, int n)
{
    int i;
    track_new(t, 0);
    for (i = 0; i < n; i++) {
        float x = 10.0f * (float)i, z = i == n - 1 ? -10.0f : 0.0f;
        coaster_vec3 q[4] = {{x, 1, 0}, {x + 3, 1, z}, {x + 7, 1, z}, {x + 10, 1, 0}};
        assert_int_equal(coaster_track_add_segment(t, q, 0, 0.0f, NULL), COASTER_OK);
    }
    coaster_track_close(t, NULL);
    assert_int_equal(coaster_track_build(t, NULL), COASTER_OK);
}

static coaster_section sec(int kind, float speed, float from, float to)
{
    coaster_section c;
    memset(&c, 0, sizeof c);
    c.kind = (unsigned char)kind;
    c.speed = speed;
    c.from = from;
    c.to = to;
    return c;
}

static void sections_are_remapped(void **state)
{
    coaster_status st;
    int i;
    (void)state;
    line_track(&tr, 3);
    tr.section[1][0] = sec(COASTER_SECTION_STATION, 1.5f, 0.0f, 0.2f);
    tr.section[1][1] = sec(COASTER_SECTION_BRAKE, 3.0f, 0.4f, 1.0f);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_split_segment(&tr, 1, 0.5f, &st), COASTER_OK);
    /* the station lies in the first half, the brake is cut in two: one on each side */
    assert_int_equal(tr.section[1][0].kind, COASTER_SECTION_STATION);
    assert_float_equal(tr.section[1][0].from, 0.0f, 0);
    assert_float_equal(tr.section[1][0].to, 0.4f, 1e-6);
    assert_int_equal(tr.section[1][1].kind, COASTER_SECTION_BRAKE);
    assert_float_equal(tr.section[1][1].from, 0.8f, 1e-6);
    assert_float_equal(tr.section[1][1].to, 1.0f, 0);
    assert_int_equal(tr.section[2][0].kind, COASTER_SECTION_BRAKE);
    assert_float_equal(tr.section[2][0].speed, 3.0f, 0);
    assert_float_equal(tr.section[2][0].from, 0.0f, 0);
    assert_float_equal(tr.section[2][0].to, 1.0f, 0);
    assert_int_equal(tr.section[2][1].kind, COASTER_SECTION_NONE);
    /* everywhere along the curve, the same section as before */
    for (i = 0; i < 100; i++) {
        float t = ((float)i + 0.5f) / 100.0f, a, b;
        int was = coaster_track_section_at(&before, 1, t, &a);
        int now = t < 0.5f ? coaster_track_section_at(&tr, 1, t / 0.5f, &b)
                           : coaster_track_section_at(&tr, 2, (t - 0.5f) / 0.5f, &b);
        assert_int_equal(was, now);
        assert_float_equal(a, b, 0);
    }
    /* removing the second half joins the brake into one again */
    assert_int_equal(coaster_track_remove_segment(&tr, 2, &st), COASTER_OK);
    assert_int_equal(tr.count, 3);
    assert_int_equal(tr.section[1][1].kind, COASTER_SECTION_BRAKE);
    assert_float_equal(tr.section[1][1].from, 0.4f, 1e-5);
    assert_float_equal(tr.section[1][1].to, 1.0f, 0);
    assert_float_equal(tr.section[1][0].to, 0.2f, 1e-5);
}

static void split_between_fixed_rolls_keeps_the_roll(void **state)
{
    (void)state;
    line_track(&tr, 3);
    assert_int_equal(coaster_track_set_segment_bank(&tr, 0, 1, 10.0f, NULL), COASTER_OK);
    assert_int_equal(coaster_track_set_segment_bank(&tr, 1, 1, 30.0f, NULL), COASTER_OK);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    assert_int_equal(coaster_track_split_segment(&tr, 0, 0.5f, NULL), COASTER_OK);
    assert_int_equal(tr.bank_fixed[0], 1);
    assert_float_equal(tr.bank_deg[0], 10.0f, 0);
    assert_int_equal(tr.bank_fixed[1], 1);
    assert_float_equal(tr.bank_deg[1], 20.0f, 1e-5); /* the smoothstep's middle */
    /* between a fixed and a free roll the new joint is free (blended, as it was) */
    assert_int_equal(coaster_track_split_segment(&tr, 2, 0.5f, NULL), COASTER_OK);
    assert_int_equal(tr.bank_fixed[3], 0);
}

static void remove_joins_the_neighbours(void **state)
{
    coaster_status st;
    coaster_vec3 d0, d1;
    (void)state;
    make_circle(&tr, 20.0f, 2.0f);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_remove_segment(&tr, 1, &st), COASTER_OK);
    assert_int_equal(tr.count, 3);
    /* the previous segment now runs from its start to the next one's */
    assert_memory_equal(&tr.cp[0][0], &before.cp[0][0], sizeof(coaster_vec3));
    assert_memory_equal(&tr.cp[0][3], &before.cp[2][0], sizeof(coaster_vec3));
    assert_memory_equal(tr.cp[1], before.cp[2], sizeof tr.cp[1]);
    assert_memory_equal(tr.cp[2], before.cp[3], sizeof tr.cp[2]);
    /* its handles keep their directions: the joints on either side do not kink */
    d0 = vsub(tr.cp[0][1], tr.cp[0][0]);
    d1 = vsub(before.cp[0][1], before.cp[0][0]);
    assert_true(vlen(vcross(d0, d1)) < 1e-4f * vlen(d0) * vlen(d1) && vdot(d0, d1) > 0);
    assert_true(vlen(d0) > vlen(d1));
    assert_true(kink(&tr, 0) < 0.01f && kink(&tr, 1) < 0.01f);
    assert_true(coaster_track_length(&tr) > 0.0f);
    /* segment 0's previous is the last one: it takes segment 0 in, across the seam */
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_remove_segment(&tr, 0, &st), COASTER_OK);
    assert_int_equal(tr.count, 2);
    assert_memory_equal(tr.cp[0], before.cp[1], sizeof tr.cp[0]);
    assert_memory_equal(&tr.cp[1][0], &before.cp[2][0], sizeof(coaster_vec3));
    assert_memory_equal(&tr.cp[1][3], &before.cp[1][0], sizeof(coaster_vec3));
}

static void split_then_remove_restores_the_points(void **state)
{
    static const float ts[] = {0.5f, 0.3f, 0.7f, 0.05f};
    size_t k;
    int s, i;
    (void)state;
    for (s = 0; s < 3; s++)
        for (k = 0; k < sizeof ts / sizeof ts[0]; k++) {
            load_default(&tr);
            track_dup(&before, &tr);
            assert_int_equal(coaster_track_split_segment(&tr, s, ts[k], NULL), COASTER_OK);
            assert_int_equal(coaster_track_remove_segment(&tr, s + 1, NULL), COASTER_OK);
            assert_int_equal(tr.count, before.count);
            for (i = 0; i < 4; i++) {
                coaster_vec3 a = tr.cp[s][i], b = before.cp[s][i];
                assert_true(vlen(vsub(a, b)) < 1e-5f * (1.0f + vlen(b)));
            }
            assert_int_equal(tr.lift[s], before.lift[s]);
            assert_int_equal(tr.src_line[s], before.src_line[s]);
            for (i = 0; i < COASTER_SECTIONS; i++) {
                assert_int_equal(tr.section[s][i].kind, before.section[s][i].kind);
                assert_float_equal(tr.section[s][i].from, before.section[s][i].from, 1e-5);
                assert_float_equal(tr.section[s][i].to, before.section[s][i].to, 1e-5);
            }
            for (i = 0; i < tr.count; i++)
                if (i != s) assert_memory_equal(tr.cp[i], before.cp[i], sizeof tr.cp[i]);
        }
}

/* A refusal fills the status (code, segment, message) and leaves the track as it was. */
static void refused(coaster_result got, coaster_result want, const coaster_status *st, const char *needle)
{
    assert_int_equal(got, want);
    assert_int_equal(st->code, want);
    assert_true(st->message[0] != '\0');
    if (needle && !strstr(st->message, needle)) fail_msg("'%s' not in '%s'", needle, st->message);
    assert_same_track(&tr, &before);
}

static void refusals_fill_the_status(void **state)
{
    coaster_status st;
    float nan = (float)NAN;
    int i;
    (void)state;
    load_default(&tr);
    track_dup(&before, &tr);
    refused(coaster_track_split_segment(&tr, -1, 0.5f, &st), COASTER_EINVAL, &st, "no such segment");
    assert_int_equal(st.segment, -1);
    refused(coaster_track_split_segment(&tr, 3, 0.5f, &st), COASTER_EINVAL, &st, "no such segment");
    refused(coaster_track_split_segment(&tr, 0, 0.0f, &st), COASTER_EINVAL, &st, "(0, 1)");
    refused(coaster_track_split_segment(&tr, 0, 1.0f, &st), COASTER_EINVAL, &st, "(0, 1)");
    refused(coaster_track_split_segment(&tr, 0, nan, &st), COASTER_EINVAL, &st, "(0, 1)");
    assert_int_equal(st.segment, 0);
    refused(coaster_track_remove_segment(&tr, 3, &st), COASTER_EINVAL, &st, "no such segment");
    assert_int_equal(coaster_track_split_segment(NULL, 0, 0.5f, &st), COASTER_EINVAL);
    assert_int_equal(coaster_track_remove_segment(NULL, 0, &st), COASTER_EINVAL);
    /* a closed track keeps two segments */
    make_circle(&tr, 10.0f, 1.0f);
    assert_int_equal(coaster_track_remove_segment(&tr, 0, NULL), COASTER_OK);
    assert_int_equal(coaster_track_remove_segment(&tr, 0, NULL), COASTER_OK);
    track_dup(&before, &tr);
    refused(coaster_track_remove_segment(&tr, 1, &st), COASTER_EINVAL, &st, "2 segments");
    /* full: the track holds as many segments as it was set up for */
    line_track(&tr, TEST_DEFAULT_SEGMENTS);
    assert_int_equal(coaster_track_sizes(&tr).segments, TEST_DEFAULT_SEGMENTS);
    track_dup(&before, &tr);
    refused(coaster_track_split_segment(&tr, 4, 0.5f, &st), COASTER_ECAPACITY, &st, "holds 32 segments at most");
    assert_int_equal(st.segment, 4);
    /* too many sections for one segment once joined */
    line_track(&tr, 3);
    for (i = 0; i < COASTER_SECTIONS; i++) {
        tr.section[0][i] = sec(COASTER_SECTION_BRAKE, 0.0f, 0.1f + 0.4f * (float)i, 0.3f + 0.4f * (float)i);
        tr.section[1][i] = sec(COASTER_SECTION_LAUNCH, 9.0f, 0.1f + 0.4f * (float)i, 0.3f + 0.4f * (float)i);
    }
    track_dup(&before, &tr);
    refused(coaster_track_remove_segment(&tr, 1, &st), COASTER_ECAPACITY, &st, "COASTER_SECTIONS");
    assert_int_equal(st.segment, 1);
}

static void a_far_handle_is_out_of_range(void **state)
{
    /* near the coordinate limit, a joint whose handles are 1 : 49: segment 0's first handle,
     * lengthened 50 times when segment 1 is joined to it, would end beyond 1e6 */
    coaster_vec3 a[4] = {{9e5f, 0, 0}, {9.1e5f, 0, 0}, {9.49e5f, 0, 0}, {9.5e5f, 0, 0}};
    coaster_vec3 b[4] = {{9.5e5f, 0, 0}, {9.5e5f, 0, 4.9e4f}, {9.2e5f, 0, 3e5f}, {9e5f, 0, 3e5f}};
    coaster_vec3 c[4] = {{9e5f, 0, 3e5f}, {8e5f, 0, 3e5f}, {8e5f, 0, 0}, {9e5f, 0, 0}};
    coaster_status st;
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(coaster_track_add_segment(&tr, a, 0, 0.0f, NULL), COASTER_OK);
    assert_int_equal(coaster_track_add_segment(&tr, b, 0, 0.0f, NULL), COASTER_OK);
    assert_int_equal(coaster_track_add_segment(&tr, c, 0, 0.0f, NULL), COASTER_OK);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    track_dup(&before, &tr);
    refused(coaster_track_remove_segment(&tr, 1, &st), COASTER_ERANGE, &st, "1e6");
    assert_int_equal(st.segment, 1);
    assert_int_equal(coaster_track_remove_segment(&tr, 2, &st), COASTER_OK); /* its other joints are fine */
}

static void an_unbuilt_track_stays_unbuilt(void **state)
{
    coaster_vec3 q[4] = {{0, 1, 0}, {1, 1, 0}, {2, 2, 0}, {3, 1, 0}};
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(coaster_track_add_segment(&tr, q, 1, 3.0f, NULL), COASTER_OK);
    assert_int_equal(coaster_track_split_segment(&tr, 0, 0.5f, NULL), COASTER_OK);
    assert_int_equal(tr.count, 2);
    assert_true(coaster_track_length(&tr) == 0.0f); /* not built: the caller builds */
    assert_int_equal(tr.lift[1], 1);
    assert_float_equal(tr.lift_speed[1], 3.0f, 0);
    assert_int_equal(coaster_track_split_segment(&tr, 1, 0.5f, NULL), COASTER_OK);
    assert_int_equal(coaster_track_remove_segment(&tr, 1, NULL), COASTER_OK);
    assert_int_equal(tr.count, 2);
    assert_true(coaster_track_length(&tr) == 0.0f);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
}

/* Joint 1, (40, 2, 0), moved by (3, 3, -2): both segments' ends and the two handles beside it
 * move by exactly that, nothing else; the joint stays C1. Moved as segment 0's point 3, or with
 * COASTER_MOVE_BREAK (which is for handles), the same points. */
static void a_joint_carries_its_handles(void **state)
{
    static coaster_track first;
    const coaster_vec3 to = {43, 5, -2};
    coaster_status st;
    (void)state;
    make_c1_square(&tr);
    track_dup(&before, &tr);
    assert_int_equal(coaster_track_move_point(&tr, 1, 0, to, COASTER_MOVE_MIRROR, &st), COASTER_OK);
    point_is(tr.cp[1][0], 43, 5, -2);
    point_is(tr.cp[0][3], 43, 5, -2);
    point_is(tr.cp[0][2], 33, 5, -8); /* (30, 2, -6) + (3, 3, -2) */
    point_is(tr.cp[1][1], 53, 5, 4);  /* (50, 2, 6) + (3, 3, -2) */
    assert_int_equal(points_changed(&tr, &before), PT(0, 2) | PT(0, 3) | PT(1, 0) | PT(1, 1));
    assert_true(kink(&tr, 1) < 1e-3f);
    assert_true(coaster_track_length(&tr) != coaster_track_length(&before)); /* rebuilt */
    track_dup(&first, &tr);
    make_c1_square(&tr);
    assert_int_equal(coaster_track_move_point(&tr, 0, 3, to, COASTER_MOVE_MIRROR, &st), COASTER_OK);
    assert_memory_equal(tr.cp, first.cp, sizeof tr.cp[0] * 4);
    make_c1_square(&tr);
    assert_int_equal(coaster_track_move_point(&tr, 1, 0, to, COASTER_MOVE_BREAK, &st), COASTER_OK);
    assert_memory_equal(tr.cp, first.cp, sizeof tr.cp[0] * 4);
    /* the joint where the last segment meets the first, moved by (-1, 0, 1) */
    make_c1_square(&tr);
    assert_int_equal(coaster_track_move_point(&tr, 0, 0, V(-1, 2, 1), COASTER_MOVE_MIRROR, &st), COASTER_OK);
    point_is(tr.cp[3][3], -1, 2, 1);
    point_is(tr.cp[3][2], -11, 2, 7);
    point_is(tr.cp[0][1], 9, 2, -5);
    assert_int_equal(points_changed(&tr, &before), PT(0, 0) | PT(0, 1) | PT(3, 2) | PT(3, 3));
}

/* A handle moved: the opposite handle becomes its reflection through the joint (the joint
 * stays C1), on either side of a segment and across the wrap; with COASTER_MOVE_BREAK it stays
 * where it is (the joint kinks). Nothing else moves. */
static void a_handle_mirrors_its_opposite_unless_broken(void **state)
{
    coaster_status st;
    int f;
    (void)state;
    for (f = 0; f < 2; f++) {
        int flags = f ? COASTER_MOVE_BREAK : COASTER_MOVE_MIRROR;
        unsigned opp[3] = {PT(0, 2), PT(2, 1), PT(3, 2)}; /* the opposite handles, mirrored or kept */
        if (f) opp[0] = opp[1] = opp[2] = 0;
        make_c1_square(&tr);
        track_dup(&before, &tr);
        /* segment 1's first handle: segment 0's last one mirrors it through (40, 2, 0) */
        assert_int_equal(coaster_track_move_point(&tr, 1, 1, V(52, 7, 10), flags, &st), COASTER_OK);
        point_is(tr.cp[1][1], 52, 7, 10);
        if (!f) point_is(tr.cp[0][2], 28, -3, -10);
        assert_int_equal(points_changed(&tr, &before), PT(1, 1) | opp[0]);
        assert_true(f ? kink(&tr, 1) > 1.0f : kink(&tr, 1) < 1e-3f);
        /* segment 1's last handle: segment 2's first one mirrors it through (40, 2, 40) */
        assert_int_equal(coaster_track_move_point(&tr, 1, 2, V(47, 0, 31), flags, &st), COASTER_OK);
        if (!f) point_is(tr.cp[2][1], 33, 4, 49);
        assert_int_equal(points_changed(&tr, &before), PT(1, 1) | PT(1, 2) | opp[0] | opp[1]);
        assert_true(f ? kink(&tr, 2) > 1.0f : kink(&tr, 2) < 1e-3f);
        /* segment 0's first handle: the last segment's last one, across the wrap */
        assert_int_equal(coaster_track_move_point(&tr, 0, 1, V(12, 2, -8), flags, &st), COASTER_OK);
        if (!f) point_is(tr.cp[3][2], -12, 2, 8);
        assert_int_equal(points_changed(&tr, &before), PT(0, 1) | PT(1, 1) | PT(1, 2) | opp[0] | opp[1] | opp[2]);
        assert_true(f ? kink(&tr, 0) > 1.0f : kink(&tr, 0) < 1e-3f);
    }
}

/* A move refused leaves the whole track as it was: no such point or flag, a position or a
 * carried or mirrored handle beyond 1e6, a track not built. */
static void a_refused_move_leaves_the_track(void **state)
{
    coaster_status st;
    coaster_vec3 p = {41, 2, 1};
    (void)state;
    make_c1_square(&tr);
    track_dup(&before, &tr);
    refused(coaster_track_move_point(&tr, 4, 0, p, COASTER_MOVE_MIRROR, &st), COASTER_EINVAL, &st, "no such control point");
    refused(coaster_track_move_point(&tr, -1, 0, p, COASTER_MOVE_MIRROR, &st), COASTER_EINVAL, &st, "no such control point");
    refused(coaster_track_move_point(&tr, 0, 4, p, COASTER_MOVE_MIRROR, &st), COASTER_EINVAL, &st, "no such control point");
    refused(coaster_track_move_point(&tr, 0, 1, p, 2, &st), COASTER_EINVAL, &st, "flags");
    refused(coaster_track_move_point(&tr, 0, 1, V(NAN, 2, 0), COASTER_MOVE_MIRROR, &st), COASTER_ERANGE, &st, "1e6");
    refused(coaster_track_move_point(&tr, 0, 1, V(2e6f, 2, 0), COASTER_MOVE_BREAK, &st), COASTER_ERANGE, &st, "1e6");
    /* in range itself, its mirror through (40, 2, 0) at x = 1000070 is not; broken, it moves */
    refused(coaster_track_move_point(&tr, 1, 1, V(-999990, 2, 0), COASTER_MOVE_MIRROR, &st), COASTER_ERANGE, &st, "1e6");
    assert_int_equal(st.segment, 1);
    /* the joint in range, its handle (50, 2, 6) carried to x = 1000005 not */
    refused(coaster_track_move_point(&tr, 1, 0, V(999995, 2, 0), COASTER_MOVE_BREAK, &st), COASTER_ERANGE, &st, "1e6");
    assert_int_equal(coaster_track_move_point(&tr, 1, 1, V(-999990, 2, 0), COASTER_MOVE_BREAK, &st), COASTER_OK);
    assert_int_equal(points_changed(&tr, &before), PT(1, 1));
    assert_int_equal(coaster_track_move_point(NULL, 0, 0, p, COASTER_MOVE_MIRROR, &st), COASTER_EINVAL);
    make_c1_square(&tr);
    assert_int_equal(coaster_track_close(&tr, NULL), COASTER_OK); /* closed already: unchanged, but not built, as add_segment leaves it */
    assert_true(coaster_track_length(&tr) == 0.0f);
    track_dup(&before, &tr);
    refused(coaster_track_move_point(&tr, 0, 1, p, COASTER_MOVE_MIRROR, &st), COASTER_EINVAL, &st, "not built");
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(a_joint_carries_its_handles),
        cmocka_unit_test(a_handle_mirrors_its_opposite_unless_broken),
        cmocka_unit_test(a_refused_move_leaves_the_track),
        cmocka_unit_test(split_keeps_the_curve),
        cmocka_unit_test(sections_are_remapped),
        cmocka_unit_test(split_between_fixed_rolls_keeps_the_roll),
        cmocka_unit_test(remove_joins_the_neighbours),
        cmocka_unit_test(split_then_remove_restores_the_points),
        cmocka_unit_test(refusals_fill_the_status),
        cmocka_unit_test(a_far_handle_is_out_of_range),
        cmocka_unit_test(an_unbuilt_track_stays_unbuilt),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
