/* test_steps.c - fewer steps a segment, chosen per track (coaster_track_desc.steps): the 1,200 m,
 * 200-segment track (6 m segments) ridden for 120 s on tables of 500, 200, 100 and 50 samples a
 * segment agrees with the report's 1000 (the figures docs/library.md, "Memory", gives). */
#include "helpers.h"

static coaster_track ref, fewer;

typedef struct apart { double speed, vert, lat, pos, length; } apart;

/* The largest differences, tick by tick, between rides on the two tracks. */
static apart ride_apart(void)
{
    static coaster_ride a, b;
    coaster_ride_state sa, sb;
    apart d = {0, 0, 0, 0, 0};
    int i;
    assert_int_equal(coaster_ride_init(&a, &ref, NULL, NULL), COASTER_OK);
    assert_int_equal(coaster_ride_init(&b, &fewer, NULL, NULL), COASTER_OK);
    for (i = 0; i < 120 * 120; i++) {
        coaster_ride_tick(&a, &ref, NULL);
        coaster_ride_tick(&b, &fewer, NULL);
        coaster_ride_query(&a, &ref, 0.0f, &sa, NULL);
        coaster_ride_query(&b, &fewer, 0.0f, &sb, NULL);
        d.speed = fmax(d.speed, fabs(sa.speed - sb.speed));
        d.vert = fmax(d.vert, fabs(sa.g_vert - sb.g_vert));
        d.lat = fmax(d.lat, fabs(sa.g_lat - sb.g_lat));
        d.pos = fmax(d.pos, vlen(vsub(sa.pos, sb.pos)));
    }
    d.length = fabs(coaster_track_length(&ref) - coaster_track_length(&fewer));
    return d;
}

static void fewer_steps_ride_alike(void **state)
{
    static const int steps[] = {500, 200, 100, 50};
    size_t k;
    (void)state;
    make_big_track(&ref, 0);
    for (k = 0; k < sizeof steps / sizeof steps[0]; k++) {
        coaster_track_desc d = {200, steps[k], 0};
        apart a;
        coaster_table tab;
        make_big_track(&fewer, steps[k]);
        assert_int_equal(coaster_track_table(&fewer, 0, &tab, NULL), COASTER_OK);
        assert_int_equal(tab.count, steps[k]);
        a = ride_apart();
        print_message("steps %3d: %7lu B  length %.1e m  speed %.3f m/s  vertical %.1e g  lateral %.1e g  position %.4f m\n",
                      steps[k], (unsigned long)coaster_track_bytes(&d), a.length, a.speed, a.vert, a.lat, a.pos);
        assert_true(a.length < 5e-4 && a.speed < 0.05 && a.vert < 1e-4 && a.lat < 1e-4 && a.pos < 0.005);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {cmocka_unit_test(fewer_steps_ride_alike)};
    return cmocka_run_group_tests(tests, NULL, NULL);
}
