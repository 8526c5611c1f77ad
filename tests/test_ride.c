/* test_ride.c - the three ride modes, g-forces, the clock, random tracks, morphing, editing. */
#include "helpers.h"
#include "report.h"
#include "physics.h" /* COASTER_CLASSIC_START_STEP */

static coaster_track tr, tr2, probe;
static coaster_ride ride;
static coaster_morph morph, probe_morph;

static int state_finite(const coaster_ride_state *s)
{
    const float f[] = {s->t, s->distance, s->pos.x, s->pos.y, s->pos.z, s->speed, s->height, s->slope_k,
                       s->pitch, s->g_vert, s->g_lat, s->kinetic, s->potential, s->tangent.x, s->up.y,
                       s->lateral.z};
    size_t i;
    for (i = 0; i < sizeof f / sizeof f[0]; i++)
        if (!isfinite(f[i])) return 0;
    return isfinite(s->time_s) && s->t >= 0.0f && s->t < 1.0f;
}

/* Rolling hills, no lift: a closed loop in x-z with ups and downs. */
static void make_hills(coaster_track *t)
{
    coaster_vec3 s[4][4] = {
        {{0, 20, 0}, {20, 20, 0}, {30, 4, 10}, {40, 6, 30}},
        {{40, 6, 30}, {50, 8, 50}, {30, 14, 60}, {10, 10, 60}},
        {{10, 10, 60}, {-10, 6, 60}, {-30, 3, 40}, {-30, 8, 20}},
        {{-30, 8, 20}, {-30, 13, 0}, {-20, 20, 0}, {0, 20, 0}},
    };
    int i;
    track_new(t, 0);
    for (i = 0; i < 4; i++) coaster_track_add_segment(t, s[i], 0, 0, NULL);
    coaster_track_make_c1(t, NULL);
    assert_int_equal(coaster_track_build(t, NULL), COASTER_OK);
}

static void desc_defaults_resolve(void **state)
{
    coaster_ride_desc d = {0}, r;
    (void)state;
    r = coaster_ride_desc_resolve(&d);
    assert_int_equal(r.mode, COASTER_MODE_PHYSICS);
    assert_float_equal(r.mass, 50, 0);
    assert_float_equal(r.gravity, 9.8f, 0);
    assert_float_equal(r.rate, 120, 0);
    assert_float_equal(r.speed, 10, 0);
    assert_true(r.friction > 0 && r.friction < 0.05f);
    assert_true(r.drag > 0 && r.drag < 0.5f);
    d.friction = COASTER_DISABLED;
    d.drag = COASTER_DISABLED;
    d.mass = 70;
    r = coaster_ride_desc_resolve(&d);
    assert_float_equal(r.friction, 0, 0);
    assert_float_equal(r.drag, 0, 0);
    assert_float_equal(r.mass, 70, 0);
    assert_string_equal(coaster_mode_name(COASTER_MODE_CLASSIC), "classic");
}

static void frictionless_energy_conserved(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s;
    double e0, worst = 0;
    long ticks = 0, lift_ticks = 0;
    (void)state;
    make_hills(&tr);
    d.friction = COASTER_DISABLED;
    d.drag = COASTER_DISABLED;
    d.start_speed = 3.0f;
    assert_int_equal(coaster_ride_init(&ride, &tr, &d, NULL), COASTER_OK);
    coaster_ride_query(&ride, &tr, 0, &s, NULL);
    e0 = s.kinetic + s.potential;
    while (coaster_ride_laps(&ride) < 100 && ticks < 10000000) {
        coaster_ride_tick(&ride, &tr, NULL);
        coaster_ride_query(&ride, &tr, 0, &s, NULL);
        ticks++;
        if (s.lift) { lift_ticks++; continue; }
        worst = fmax(worst, fabs(s.kinetic + s.potential - e0) / e0);
        assert_true(state_finite(&s));
    }
    assert_int_equal(coaster_ride_laps(&ride), 100);
    assert_int_equal(lift_ticks, 0);
    assert_true(worst < 1e-3);
}

/* No hidden motor: on hills without a lift the car only loses energy, rolls back where it can
 * no longer crest, swings and comes to rest in a valley; with min_speed the old floor carries it. */
static void friction_and_drag_only_lose_energy(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s;
    coaster_valley v;
    double prev;
    int pass;
    (void)state;
    for (pass = 0; pass < 4; pass++) {
        long lifts = 0, ticks = 0;
        make_hills(&tr);
        memset(&d, 0, sizeof d);
        d.start_speed = 3;
        if (pass == 1) d.drag = COASTER_DISABLED;
        if (pass == 2) d.friction = COASTER_DISABLED;
        if (pass == 3) d.min_speed = 1.5f;
        coaster_ride_init(&ride, &tr, &d, NULL);
        coaster_ride_query(&ride, &tr, 0, &s, NULL);
        prev = s.kinetic + s.potential;
        while (coaster_ride_laps(&ride) < 20 && ticks++ < 120L * 1200 && !coaster_ride_valley(&ride, &v)) {
            double e;
            coaster_ride_tick(&ride, &tr, NULL);
            coaster_ride_query(&ride, &tr, 0, &s, NULL);
            e = s.kinetic + s.potential;
            if (s.lift) lifts++;
            else assert_true(e <= prev * (1 + 1e-6) + 1e-3);
            prev = e;
        }
        if (pass == 3) {
            assert_int_equal(coaster_ride_laps(&ride), 20); /* the floor carried it */
            assert_true(lifts > 0);
            continue;
        }
        assert_int_equal(lifts, 0);
        if (pass == 2) { /* drag alone never holds a car still: it swings on, lower and lower */
            double e0 = s.kinetic + s.potential;
            for (ticks = 0; ticks < 120L * 300; ticks++) coaster_ride_tick(&ride, &tr, NULL);
            coaster_ride_query(&ride, &tr, 0, &s, NULL);
            assert_true(coaster_ride_valley(&ride, &v) && v.rolled_back && !v.at_rest);
            assert_true(s.kinetic + s.potential < e0);
            continue;
        }
        while (ticks++ < 120L * 1200 && !(coaster_ride_valley(&ride, &v) && v.at_rest)) coaster_ride_tick(&ride, &tr, NULL);
        assert_true(coaster_ride_valley(&ride, &v));
        assert_true(v.rolled_back);
        assert_true(v.at_rest);
        assert_true(v.rest_time >= v.back_time);
        assert_float_equal(coaster_ride_speed(&ride), 0, 0);
        { /* at rest where rolling friction (0.015) holds it, in a valley below its start */
            coaster_point b;
            coaster_track_point(&tr, COASTER_BY_DISTANCE, v.rest_at, COASTER_POINT_ALL, &b, NULL);
            assert_true(fabsf(b.tangent.y) < 0.02f);
            assert_true(b.pos.y < 8.0f);
        }
    }
}

static void constant_speed_is_constant(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state a, b;
    int i;
    (void)state;
    load_default(&tr);
    d.mode = COASTER_MODE_CONSTANT;
    d.speed = 12.0f;
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_query(&ride, &tr, 0, &a, NULL);
    for (i = 0; i < 120 * 80; i++) { /* 80 s: three laps of the 267 m default track */
        float moved, dd;
        coaster_ride_tick(&ride, &tr, NULL);
        coaster_ride_query(&ride, &tr, 0, &b, NULL);
        moved = vlen(vsub(b.pos, a.pos)); /* the real distance in space */
        dd = b.distance - a.distance;
        if (dd < 0) dd += coaster_track_length(&tr);
        assert_float_equal(b.speed, 12.0, 12.0 * 0.005);
        assert_float_equal(moved, 12.0 / 120, 0.1 * 0.005);
        assert_float_equal(dd, 12.0 / 120, 0.1 * 0.005);
        a = b;
    }
    assert_true(coaster_ride_laps(&ride) >= 3);
}

static void g_forces(void **state)
{
    coaster_vec3 out[4] = {{0, 5, 0}, {10, 5, 0}, {20, 5, 0}, {30, 5, 0}};
    coaster_vec3 back[4] = {{30, 5, 0}, {20, 5, 0}, {10, 5, 0}, {0, 5, 0}};
    coaster_ride_desc d = {0};
    coaster_ride_state s;
    int i;
    (void)state;
    track_new(&tr, 0);
    coaster_track_add_segment(&tr, out, 0, 0, NULL);
    coaster_track_add_segment(&tr, back, 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    coaster_track_build(&tr, NULL);
    d.mode = COASTER_MODE_CONSTANT;
    d.speed = 1e-3f; /* all but at rest */
    d.start_distance = 15.0f;
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_tick(&ride, &tr, NULL);
    coaster_ride_query(&ride, &tr, 0, &s, NULL);
    assert_float_equal(s.g_vert, 1.0, 1e-5);
    assert_float_equal(s.g_lat, 0.0, 1e-5);
    assert_float_equal(s.slope_k, 0.0, 1e-6);

    make_circle(&tr, 20.0f, 2.0f);
    d.speed = 10.0f;
    d.start_distance = 0;
    /* bank none: the unbanked turn, 0.510 g sideways as before the bank modes existed */
    coaster_track_set_bank(&tr, COASTER_BANK_NONE, &d, NULL);
    coaster_ride_init(&ride, &tr, &d, NULL);
    for (i = 0; i < 1200; i++) {
        coaster_ride_tick(&ride, &tr, NULL);
        coaster_ride_query(&ride, &tr, 0, &s, NULL);
        assert_float_equal(s.g_lat, 100.0 / 20.0 / 9.8, 0.510 * 0.03);
        assert_float_equal(s.g_vert, 1.0, 1e-4);
        assert_float_equal(s.lateral.y, 0.0, 1e-5); /* level */
    }
    /* auto-bank for this ride: the load goes through the seat, sqrt(1 + 0.51^2) g */
    coaster_track_set_bank(&tr, COASTER_BANK_AUTO, &d, NULL);
    coaster_ride_init(&ride, &tr, &d, NULL);
    for (i = 0; i < 1200; i++) {
        coaster_ride_tick(&ride, &tr, NULL);
        coaster_ride_query(&ride, &tr, 0, &s, NULL);
        assert_float_equal(s.g_lat, 0.0, 0.02);
        assert_float_equal(s.g_vert, sqrt(1.0 + 0.5102 * 0.5102), 1.12 * 0.03);
        /* rolled by ~27 deg into the (right-hand) turn: up leans towards the centre */
        assert_true(s.up.y < 0.92f && s.up.x * s.pos.x + s.up.z * s.pos.z < 0.0f);
    }
}

static void classic_matches_report(void **state)
{
    const float dt = 1.0f / 60.0f;
    const float probes[] = {-5, -0.1f, 0.1f, 0.2f, 0.3f, 0.4f, 0.5f, 0.7f, 0.9f, 1.0f, 1.05f, 1.1f, 1.15f,
                            1.2f, 1.3f, 1.5f, 1.65f, 1.75f, 1.9f, 2.1f, 2.4f, 2.5f, 3.0f, 1e6f};
    coaster_ride_desc d = {0};
    size_t i;
    int tick, nb;
    float step = 0.0009f;
    (void)state;
    assert_non_null(coaster_classic_bands(&nb));
    assert_int_equal(nb, 14);
    for (i = 0; i < sizeof probes / sizeof probes[0]; i++) {
        float a = coaster_classic_step(step, probes[i], 50, 9.8f, dt);
        assert_float_equal(a, report_check_slope(step, probes[i], dt), 1e-12);
    }
    /* gaps and boundaries keep the step */
    assert_float_equal(coaster_classic_step(step, 1.15f, 50, 9.8f, dt), step, 0);
    assert_float_equal(coaster_classic_step(step, 1.0f, 50, 9.8f, dt), step, 0);
    assert_float_equal(coaster_classic_step(step, 2.5f, 50, 9.8f, dt), step, 0);
    /* tick by tick on the default track, against the table's slope at the car */
    load_default(&tr);
    d.mode = COASTER_MODE_CLASSIC;
    coaster_ride_init(&ride, &tr, &d, NULL);
    assert_float_equal(coaster_ride_tick_seconds(&ride), 1.0 / 60, 1e-12);
    step = COASTER_CLASSIC_START_STEP; /* physics.h: the step a classic ride starts with */
    {
        long banded = 0;
        for (tick = 0; tick < 60 * 240; tick++) {
            coaster_point p;
            coaster_ride_state before = ride_now(&ride, &tr), after;
            int seg = before.segment, idx = (int)(before.t * (COASTER_STEPS - 1));
            float t;
            coaster_track_point(&tr, seg, sample_t(&tr, idx), COASTER_POINT_ALL, &p, NULL);
            step = report_check_slope(step, p.slope_k, dt);
            coaster_ride_tick(&ride, &tr, NULL);
            after = ride_now(&ride, &tr);
            if (after.lift) { /* the bands would stall it: the floor speed moves it further than the step */
                float moved = after.t - before.t + (float)((after.segment - before.segment + tr.count) % tr.count);
                assert_true(moved >= step - 1e-9f);
                continue;
            }
            /* the car moved by the step, to the bit: t carried over from one curve to the next */
            assert_true(step >= 0.0f && step <= 1.0f);
            t = before.t + step;
            while (t >= 1.0f) t -= 1.0f, seg = (seg + 1) % tr.count;
            if (after.segment != seg || !(after.t == t))
                fail_msg("tick %d: at (%d, %.9g), the report's step %.9g leads to (%d, %.9g)", tick, after.segment,
                         (double)after.t, (double)step, seg, (double)t);
            banded++;
        }
        print_message("classic: %ld of %d ticks moved by the bands' step\n", banded, 60 * 240);
        assert_true(banded > 60 * 120);
    }
    /* and it gets round: laps on the default track */
    assert_true(coaster_ride_laps(&ride) >= 3);
}

static void clock_is_frame_rate_independent(void **state)
{
    const double rates[] = {30, 60, 144, 7.3};
    coaster_ride ref;
    coaster_ride_desc d = {0};
    size_t i;
    int mode;
    (void)state;
    load_default(&tr);
    for (mode = COASTER_MODE_PHYSICS; mode <= COASTER_MODE_CONSTANT; mode++) {
        d.mode = (coaster_mode)mode;
        coaster_ride_init(&ref, &tr, &d, NULL);
        coaster_ride_advance(&ref, &tr, 20.0, NULL, NULL);
        for (i = 0; i < sizeof rates / sizeof rates[0]; i++) {
            int f, frames = (int)(20.0 * rates[i] + 0.5);
            float alpha = -1;
            coaster_ride_init(&ride, &tr, &d, NULL);
            for (f = 0; f < frames; f++) coaster_ride_advance(&ride, &tr, 1.0 / rates[i], &alpha, NULL);
            if (i < 3) {
                float da = ride_distance(&ride, &tr), db = ride_distance(&ref, &tr);
                float va = coaster_ride_speed(&ride), vb = coaster_ride_speed(&ref);
                assert_true(coaster_ride_time(&ride) == coaster_ride_time(&ref)); /* the same ticks run */
                assert_memory_equal(&da, &db, sizeof da);
                assert_memory_equal(&va, &vb, sizeof va);
                assert_int_equal(coaster_ride_laps(&ride), coaster_ride_laps(&ref));
            }
            assert_true(alpha >= 0 && alpha < 1);
        }
        /* identical inputs, identical results */
        coaster_ride_init(&ride, &tr, &d, NULL);
        coaster_ride_advance(&ride, &tr, 20.0, NULL, NULL);
        assert_memory_equal(&ride, &ref, sizeof ride);
    }
}

static void vertical_loop_is_finite(void **state)
{
    const float r = 10.0f, k = 0.5522847498f * 10.0f;
    /* a full vertical circle in the x-y plane, entered from the bottom */
    coaster_vec3 q[4][4] = {
        {{0, 1, 0}, {k, 1, 0}, {r, 11 - k, 0}, {r, 11, 0}},
        {{r, 11, 0}, {r, 11 + k, 0}, {k, 21, 0}, {0, 21, 0}},
        {{0, 21, 0}, {-k, 21, 0}, {-r, 11 + k, 0}, {-r, 11, 0}},
        {{-r, 11, 0}, {-r, 11 - k, 0}, {-k, 1, 0}, {0, 1, 0}},
    };
    coaster_ride_desc d = {0};
    coaster_ride_state s;
    int i, mode;
    (void)state;
    track_new(&tr, 0);
    for (i = 0; i < 4; i++) coaster_track_add_segment(&tr, q[i], 0, 0, NULL);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    for (mode = COASTER_MODE_PHYSICS; mode <= COASTER_MODE_CONSTANT; mode++) {
        float gmax = 0;
        d.mode = (coaster_mode)mode;
        d.start_speed = 16;
        coaster_ride_init(&ride, &tr, &d, NULL);
        for (i = 0; i < 120 * 60; i++) {
            coaster_ride_advance(&ride, &tr, 1.0 / 120, NULL, NULL);
            coaster_ride_query(&ride, &tr, 0.5f, &s, NULL);
            assert_true(state_finite(&s));
            gmax = fmaxf(gmax, s.g_vert);
        }
        /* classic rides this curve (not the default one) at constant velocity */
        if (mode != COASTER_MODE_PHYSICS) assert_true(coaster_ride_laps(&ride) >= 1);
        if (mode == COASTER_MODE_PHYSICS) assert_true(gmax > 2.0f); /* the loop's bottom presses */
    }
}

/* A loop entered too slowly: the car cannot crest, rolls back and swings in the valley, and no
 * energy is added (no lift or station on this track); with the old floor it crawls over. */
static void slow_loop_valleys(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s;
    coaster_valley v;
    double prev;
    long i, inverted = 0;
    (void)state;
    d.start_speed = 16; /* 16 m/s at the bottom of a 20 m loop: it needs 19.8 to crest at 0 g */
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_query(&ride, &tr, 0, &s, NULL);
    prev = s.kinetic + s.potential;
    for (i = 0; i < 120L * 60; i++) {
        coaster_ride_tick(&ride, &tr, NULL);
        coaster_ride_query(&ride, &tr, 0, &s, NULL);
        assert_int_equal(s.lift, 0);
        assert_true(s.kinetic + s.potential <= prev + 1e-4 * prev);
        prev = s.kinetic + s.potential;
        inverted += s.up.y < -0.5f;
    }
    assert_true(coaster_ride_valley(&ride, &v));
    assert_true(v.rolled_back);
    assert_true(v.back_time > 0.5 && v.back_time < 5.0);
    assert_int_equal(coaster_ride_laps(&ride), 0);
    assert_true(inverted < 120); /* never carried round upside down */
    d.min_speed = 1.5f; /* the old hidden motor, on request */
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_advance(&ride, &tr, 60.0, NULL, NULL);
    assert_false(coaster_ride_valley(&ride, NULL));
    assert_true(coaster_ride_laps(&ride) >= 1);
}

static void random_tracks(void **state)
{
    coaster_status st;
    uint64_t seed;
    int i, j;
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(coaster_track_random(&tr, 42, &st), COASTER_OK);
    track_new(&tr2, 0);
    assert_int_equal(coaster_track_random(&tr2, 42, &st), COASTER_OK);
    assert_int_equal(tr.count, tr2.count);
    assert_memory_equal(tr.cp, tr2.cp, sizeof(coaster_vec3) * 4 * (size_t)tr.count);
    assert_int_equal(coaster_track_random(&tr2, 43, &st), COASTER_OK); /* over a random track */
    assert_true(tr.count != tr2.count || memcmp(tr.cp, tr2.cp, sizeof(coaster_vec3) * 4 * (size_t)tr.count) != 0);
    {
        /* a known value pins the generator across platforms */
        coaster_rng rng;
        coaster_rng_seed(&rng, 42);
        assert_int_equal(coaster_rng_next(&rng), 0xc2f57bd6u);
    }
    for (seed = 1; seed <= 100; seed++) {
        coaster_ride_desc d = {0};
        float top = -1;
        track_new(&tr, 0);
        assert_int_equal(coaster_track_random(&tr, seed, &st), COASTER_OK);
        assert_int_equal(coaster_track_section_at(&tr, 0, 0.0f, NULL), COASTER_SECTION_STATION); /* rides start there */
        assert_int_equal(tr.lift[0], 1);
        for (i = 0; i < tr.count; i++)
            for (j = 0; j < 4; j++) {
                coaster_vec3 p = tr.cp[i][j];
                assert_true(fabsf(p.x) <= 96 && fabsf(p.z) <= 96 && p.y >= 1 && p.y <= 60);
                if (p.y > top) top = p.y;
            }
        for (i = 0; tr.lift[i + 1]; i++) {
        }
        assert_float_equal(tr.cp[i][3].y, top, 0); /* the lift climbs to the highest point */
        coaster_ride_init(&ride, &tr, &d, NULL);
        coaster_ride_advance(&ride, &tr, 180.0, NULL, NULL);
        if (coaster_ride_laps(&ride) < 1) fail_msg("seed %d: no lap in 180 s (at %.1f of %.1f m)", (int)seed, ride_distance(&ride, &tr), coaster_track_length(&tr));
    }
}

/* The farthest any control point moved between two shapes of a morph. */
static float moved_most(const coaster_track *t, coaster_vec3 before[][4], int count)
{
    float most = 0;
    int i, j;
    for (i = 0; i < count; i++)
        for (j = 0; j < 4; j++) most = fmaxf(most, vlen(vsub(t->cp[i][j], before[i][j])));
    return most;
}

static void morph_storm_stays_finite_and_smooth(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s, prev;
    int m, f, done;
    (void)state;
    load_default(&tr);
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_advance(&ride, &tr, 5.0, NULL, NULL);
    coaster_ride_query(&ride, &tr, 0, &prev, NULL);
    for (m = 0; m < 300; m++) {
        coaster_vec3 before[TEST_DEFAULT_SEGMENTS][4];
        track_new(&tr2, 0);
        assert_int_equal(coaster_track_random(&tr2, (uint64_t)m * 7919u + 1u, NULL), COASTER_OK);
        assert_int_equal(morph_start(&morph, &tr, &tr2, 0.25f, NULL), COASTER_OK);
        { /* the shape it starts from: the same morph on a copy, advanced by no time (lerp 0: exactly its "from" side) */
            int probe_done = 1;
            track_dup(&probe, &tr);
            assert_int_equal(morph_start(&probe_morph, &tr, &tr2, 0.25f, NULL), COASTER_OK);
            assert_int_equal(coaster_morph_advance(&probe_morph, &probe, 0.0f, &probe_done, NULL), COASTER_OK);
            assert_true(!probe_done && coaster_morph_active(&probe_morph));
            assert_int_equal(probe.count, tr.count > tr2.count ? tr.count : tr2.count);
            assert_true(probe.count <= TEST_DEFAULT_SEGMENTS);
            memcpy(before, probe.cp, sizeof before[0] * (size_t)probe.count);
        }
        for (f = 0, done = 0; !done; f++) {
            assert_int_equal(coaster_morph_advance(&morph, &tr, 1.0f / 60, &done, NULL), COASTER_OK);
            coaster_ride_advance(&ride, &tr, 1.0 / 60, NULL, NULL);
            coaster_ride_query(&ride, &tr, 0, &s, NULL);
            assert_true(state_finite(&s));
            /* no jump: the car moves by its ride plus the track's own motion (a point at fixed t moves
             * no more than the farthest control point; keeping the fraction of the loop may slide it
             * as far again), never across the map */
            if (vlen(vsub(s.pos, prev.pos)) > 1.0f + 2.0f * moved_most(&tr, before, tr.count))
                fail_msg("morph %d frame %d: car jumped %.2f m (track moved %.2f m)", m, f, vlen(vsub(s.pos, prev.pos)),
                         moved_most(&tr, before, tr.count));
            memcpy(before, tr.cp, sizeof before[0] * (size_t)tr.count);
            prev = s;
            assert_true(f < 100);
        }
        /* it lands on the target itself, its own segments (not the split ones it lerped through) */
        assert_int_equal(tr.count, tr2.count);
        assert_memory_equal(tr.cp, tr2.cp, sizeof tr.cp[0] * (size_t)tr2.count);
    }
}

/* A morph may split segments, so segment numbers change under the car: every mode,
 * classic included, must keep the car where it is along the loop. */
static void morph_keeps_every_mode_in_place(void **state)
{
    int mode;
    (void)state;
    for (mode = COASTER_MODE_PHYSICS; mode <= COASTER_MODE_CONSTANT; mode++) {
        coaster_ride_desc d = {0};
        coaster_ride_state before, after;
        int done = 0;
        load_default(&tr);
        d.mode = (coaster_mode)mode;
        coaster_ride_init(&ride, &tr, &d, NULL);
        coaster_ride_advance(&ride, &tr, 30.0, NULL, NULL);
        coaster_ride_query(&ride, &tr, 0, &before, NULL);
        track_new(&tr2, 0);
        assert_int_equal(coaster_track_random(&tr2, 5, NULL), COASTER_OK);
        assert_true(tr2.count > tr.count);
        morph_start(&morph, &tr, &tr2, 10.0f, NULL);
        /* the first step splits the default track's segments but barely moves them */
        coaster_morph_advance(&morph, &tr, 1e-4f, &done, NULL);
        assert_int_equal(tr.count, tr2.count);
        coaster_ride_query(&ride, &tr, 0, &after, NULL);
        if (vlen(vsub(after.pos, before.pos)) > 0.05f)
            fail_msg("mode %d: the car moved %.2f m when the segments were split", mode, vlen(vsub(after.pos, before.pos)));
        coaster_ride_tick(&ride, &tr, NULL);
        coaster_ride_query(&ride, &tr, 0, &after, NULL);
        assert_true(vlen(vsub(after.pos, before.pos)) < 0.5f);
    }
}

static void editing_while_riding(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s;
    float frac;
    coaster_vec3 p;
    (void)state;
    load_default(&tr);
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_advance(&ride, &tr, 8.0, NULL, NULL);
    frac = ride_distance(&ride, &tr) / coaster_track_length(&tr);
    p = tr.cp[1][2];
    p.y += 3;
    assert_int_equal(coaster_track_move_point(&tr, 1, 2, p, COASTER_MOVE_MIRROR, NULL), COASTER_OK);
    coaster_ride_advance(&ride, &tr, 1.0 / 120, NULL, NULL);
    coaster_ride_query(&ride, &tr, 0, &s, NULL);
    assert_true(state_finite(&s));
    assert_float_equal(ride_distance(&ride, &tr) / coaster_track_length(&tr), frac, 0.01);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(desc_defaults_resolve),
        cmocka_unit_test(frictionless_energy_conserved),
        cmocka_unit_test(friction_and_drag_only_lose_energy),
        cmocka_unit_test(constant_speed_is_constant),
        cmocka_unit_test(g_forces),
        cmocka_unit_test(classic_matches_report),
        cmocka_unit_test(clock_is_frame_rate_independent),
        cmocka_unit_test(vertical_loop_is_finite),
        cmocka_unit_test(slow_loop_valleys),
        cmocka_unit_test(random_tracks),
        cmocka_unit_test(morph_storm_stays_finite_and_smooth),
        cmocka_unit_test(morph_keeps_every_mode_in_place),
        cmocka_unit_test(editing_while_riding),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
