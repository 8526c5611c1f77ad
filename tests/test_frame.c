/* test_frame.c - rotation-minimizing frames: orthonormal, smooth, closed, upright on the flat. */
#include "helpers.h"

static coaster_track tr;

static float angle(coaster_vec3 a, coaster_vec3 b)
{
    float c = vdot(a, b) / (vlen(a) * vlen(b));
    return acosf(c > 1 ? 1 : c < -1 ? -1 : c);
}

static void check_track(const coaster_track *t, float max_step_angle)
{
    coaster_point prev, pt, first, last;
    float d, step = coaster_track_length(t) / 5000.0f;
    int n = 0;
    coaster_track_point(t, COASTER_BY_DISTANCE, 0.0f, COASTER_POINT_ALL, &first, NULL);
    prev = first;
    for (d = step; d < coaster_track_length(t); d += step, n++) {
        coaster_track_point(t, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, &pt, NULL);
        assert_float_equal(vlen(pt.tangent), 1, 1e-5);
        assert_float_equal(vlen(pt.up), 1, 1e-5);
        assert_float_equal(vlen(pt.lateral), 1, 1e-5);
        assert_float_equal(vdot(pt.tangent, pt.up), 0, 1e-5);
        assert_float_equal(vdot(pt.tangent, pt.lateral), 0, 1e-5);
        assert_float_equal(vdot(pt.up, pt.lateral), 0, 1e-5);
        assert_true(angle(pt.up, prev.up) < max_step_angle);
        prev = pt;
    }
    /* closed at the seam: the frame just before the end meets the start */
    coaster_track_point(t, COASTER_BY_DISTANCE, coaster_track_length(t) - 1e-3f, COASTER_POINT_ALL, &last, NULL);
    assert_true(angle(last.up, first.up) < 0.01f);
    assert_true(n > 4000);
}

static void default_track_frames(void **state)
{
    (void)state;
    load_default(&tr);
    check_track(&tr, 0.02f);
}

static void flat_circle_keeps_world_up(void **state)
{
    float d;
    (void)state;
    make_circle(&tr, 20.0f, 3.0f);
    /* the base frame: upright; auto-bank would roll it by the ride's heartline angle */
    coaster_track_set_bank(&tr, COASTER_BANK_NONE, NULL, NULL);
    check_track(&tr, 0.01f);
    for (d = 0; d < coaster_track_length(&tr); d += 0.5f) {
        coaster_point pt;
        coaster_track_point(&tr, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, &pt, NULL);
        assert_float_equal(pt.up.y, 1.0, 1e-5);
        /* curvature points at the centre with magnitude 1/R */
        /* the four-arc approximation bends within about 2% of 1/R */
        assert_float_equal(vlen(pt.curvature), 1.0 / 20.0, 0.03 / 20.0);
        assert_true(vdot(pt.curvature, pt.pos) < 0);
    }
}

/* A helix-like 3D loop with a vertical climb: the RMF has twist to spread. */
static void twisted_loop_closes(void **state)
{
    coaster_vec3 a[4] = {{0, 2, 0}, {20, 2, 0}, {30, 2, 10}, {30, 12, 20}};
    coaster_vec3 b[4] = {{30, 12, 20}, {30, 30, 30}, {10, 30, 20}, {0, 20, 10}};
    coaster_vec3 c[4] = {{0, 20, 10}, {-10, 10, 0}, {-20, 2, 0}, {0, 2, 0}};
    coaster_vec3 vert[4] = {{0, 20, 10}, {0, 25, 10}, {0, 30, 10}, {0, 35, 10}};
    (void)state;
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, a, 0, 0, NULL);
    coaster_track_add_segment(&tr, b, 0, 0, NULL);
    coaster_track_add_segment(&tr, c, 0, 0, NULL);
    coaster_track_make_c1(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    check_track(&tr, 0.05f);
    /* a vertical straight start: no division by a zero run */
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, vert, 0, 0, NULL);
    coaster_track_add_segment(&tr, c, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    {
        coaster_point pt;
        coaster_track_point(&tr, 0, 0.2f, COASTER_POINT_ALL, &pt, NULL);
        assert_true(isfinite(pt.slope_k) && pt.slope_k >= 1e5f);
        assert_float_equal(pt.pitch, M_PI / 2, 1e-5);
        assert_float_equal(vlen(pt.up), 1, 1e-5);
    }
}

/* Review cases: a loop listed from its near-vertical climb starts the rider the right way
 * up, and a top hat whose vertical parts leave a half-turn at the seam keeps every part that
 * can be level, level (the half-turn goes on one near-vertical stretch). */
static void upright_whatever_the_start(void **state)
{
    static const char *files[] = {"tests/tracks/loop-from-the-climb.txt", "tests/tracks/top-hat.txt"};
    static char buf[8192];
    size_t f;
    (void)state;
    for (f = 0; f < 2; f++) {
        coaster_status st;
        float d, worst = 0, flat_up = 1;
        long n = read_file(files[f], buf, sizeof buf);
        assert_true(n > 0);
        track_new(&tr, 0);
        assert_int_equal(coaster_track_parse(&tr, files[f], buf, (size_t)n, &st), COASTER_OK);
        coaster_track_close(&tr, NULL);
        assert_int_equal(coaster_track_build(&tr, &st), COASTER_OK);
        coaster_track_set_bank(&tr, COASTER_BANK_NONE, NULL, NULL);
        for (d = 0; d < coaster_track_length(&tr); d += 0.25f) {
            coaster_point p;
            coaster_track_point(&tr, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, &p, NULL);
            if (sqrtf(p.tangent.x * p.tangent.x + p.tangent.z * p.tangent.z) < 0.5f) continue; /* steeper than 60 deg */
            worst = fmaxf(worst, fabsf(p.lateral.y));
            if (fabsf(p.tangent.y) < 0.05f && p.pos.y < 2.5f) flat_up = fminf(flat_up, p.up.y); /* the ground-level flats */
        }
        if (worst > 1e-3f || flat_up < 0.99f) fail_msg("%s: lateral.y up to %.4f, up.y on the flats %.3f", files[f], worst, flat_up);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(upright_whatever_the_start),
        cmocka_unit_test(default_track_frames),
        cmocka_unit_test(flat_circle_keeps_world_up),
        cmocka_unit_test(twisted_loop_closes),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
