/* test_judge.c - the limits by duration (after ASTM F2291): the table, the 5 Hz filter, the sampling
 * and the judge, on made-up load histories fed tick by tick as a ride would feed them. */
#include "helpers.h"
#include "internal.h"

/* One of the judge's filtered loads as it stands (0 vertical, 1 lateral, 2 longitudinal). */
static float filtered(const coaster_meter *m, int axis)
{
    float out[3];
    coaster_priv_judge_filtered(m, out);
    return out[axis];
}

/* A made-up ride: ticks at `rate` Hz, the car at 10 m/s from 0 m (segments of 50 m), every
 * tick fed to a meter (on a track that only gives it a length), read after each stretch. */
typedef struct rig {
    coaster_meter m;
    coaster_meter_report rep;
    double rate;
    long ticks;
} rig;
static rig r1, r2;
static coaster_track track;

static void rig_start(rig *r, double rate)
{
    if (coaster_track_length(&track) == 0.0f) make_circle(&track, 20.0f, 1.0f);
    assert_int_equal(coaster_meter_init(&r->m, &track, NULL, NULL), COASTER_OK);
    assert_int_equal(coaster_meter_read(&r->m, &r->rep, NULL), COASTER_OK);
    r->rate = rate;
    r->ticks = 0;
}

static void hold(rig *r, double seconds, float vert, float lat, float lon)
{
    long n = lround(seconds * r->rate), i;
    for (i = 0; i < n; i++, r->ticks++) {
        coaster_ride_state s;
        memset(&s, 0, sizeof s);
        s.time_s = (double)r->ticks / r->rate;
        s.distance = (float)(10.0 * s.time_s);
        s.segment = (int)(s.distance / 50.0f);
        s.g_vert = vert;
        s.g_lat = lat;
        s.g_long = lon;
        coaster_meter_add(&r->m, &s, 1.0 / r->rate);
    }
    assert_int_equal(coaster_meter_read(&r->m, &r->rep, NULL), COASTER_OK);
}

/* 1 g seated for 2 s, the load for `seconds`, then 1 g seated for 3 s. */
static const coaster_meter_report *ride_load(rig *r, double rate, double seconds, float vert, float lat, float lon)
{
    rig_start(r, rate);
    hold(r, 2.0, 1.0f, 0.0f, 0.0f);
    hold(r, seconds, vert, lat, lon);
    hold(r, 3.0, 1.0f, 0.0f, 0.0f);
    return &r->rep;
}

static void limit_table_corners(void **state)
{
    const float up[][2] = {{0.2f, 6}, {1, 6}, {1.2f, 5}, {1.5f, 5}, {1.6f, 4}, {2, 4}, {4, 4}, {4.5f, 3},
                           {5, 3}, {11.8f, 3}, {11.9f, 2}, {12, 2}, {100, 2}, {1e30f, 2}};
    const float air[][2] = {{0.2f, 2.0f}, {0.3f, 1.5f}, {0.5f, 1.5f}, {4, 1.5f}, {6.99f, 1.5f}, {7, 1.1f}, {12, 1.1f}};
    const float side[][2] = {{0.2f, 3}, {1, 3}, {1.5f, 2}, {2, 2}, {60, 2}};
    const float back[][2] = {{0.2f, 6}, {1, 6}, {1.5f, 4}, {2, 4}, {4, 4}, {5, 3}, {11.8f, 3}, {12, 2.5f}, {100, 2.5f}};
    const float front[][2] = {{0.2f, 2.0f}, {0.3f, 1.5f}, {0.5f, 1.5f}, {30, 1.5f}};
    size_t i;
    int a;
    (void)state;
    for (i = 0; i < sizeof up / sizeof up[0]; i++) assert_true(coaster_limit_astm(COASTER_AXIS_UP, up[i][0]) == up[i][1]);
    for (i = 0; i < sizeof air / sizeof air[0]; i++) assert_true(coaster_limit_astm(COASTER_AXIS_AIR, air[i][0]) == air[i][1]);
    for (i = 0; i < sizeof side / sizeof side[0]; i++) assert_true(coaster_limit_astm(COASTER_AXIS_SIDE, side[i][0]) == side[i][1]);
    for (i = 0; i < sizeof back / sizeof back[0]; i++) assert_true(coaster_limit_astm(COASTER_AXIS_BACK, back[i][0]) == back[i][1]);
    for (i = 0; i < sizeof front / sizeof front[0]; i++)
        assert_true(coaster_limit_astm(COASTER_AXIS_FRONT, front[i][0]) == front[i][1]);
    for (a = 0; a < COASTER_AXES; a++) { /* shorter than 0.2 s, or no duration at all: not judged */
        assert_true(coaster_limit_astm((coaster_axis)a, 0.19f) == 0.0f);
        assert_true(coaster_limit_astm((coaster_axis)a, 0.0f) == 0.0f);
        assert_true(coaster_limit_astm((coaster_axis)a, -1.0f) == 0.0f);
        assert_true(coaster_limit_astm((coaster_axis)a, NAN) == 0.0f);
    }
    assert_true(coaster_limit_astm(COASTER_AXES, 1.0f) == 0.0f);
    assert_true(coaster_limit_astm((coaster_axis)-1, 1.0f) == 0.0f);
    assert_string_equal(coaster_axis_name(COASTER_AXIS_UP), "up");
    assert_string_equal(coaster_axis_name(COASTER_AXIS_AIR), "air");
    assert_string_equal(coaster_axis_name(COASTER_AXIS_SIDE), "side");
    assert_string_equal(coaster_axis_name(COASTER_AXIS_BACK), "back");
    assert_string_equal(coaster_axis_name(COASTER_AXIS_FRONT), "front");
    assert_string_equal(coaster_axis_name(COASTER_AXES), "unknown");
}

/* A step of 1 g: the filter does not pass it at once, overshoots as a 4-pole Butterworth does
 * (10.8 %), and settles to the input. */
static void filter_step_settles(void **state)
{
    float peak = 0.0f;
    long i;
    (void)state;
    rig_start(&r1, 120);
    hold(&r1, 1.0, 0.0f, 0.0f, 0.0f);
    assert_true(filtered(&r1.m, 0) == 0.0f);
    hold(&r1, 1.0 / 120, 1.0f, 1.0f, -1.0f);
    assert_true(filtered(&r1.m, 0) > 0.0f && filtered(&r1.m, 0) < 0.01f); /* not passed through */
    for (i = 0; i < 119; i++) {
        hold(&r1, 1.0 / 120, 1.0f, 1.0f, -1.0f);
        if (filtered(&r1.m, 0) > peak) peak = filtered(&r1.m, 0);
    }
    assert_true(peak > 1.09f && peak < 1.13f);
    assert_float_equal(filtered(&r1.m, 0), 1.0f, 1e-4);
    assert_float_equal(filtered(&r1.m, 1), 1.0f, 1e-4);
    assert_float_equal(filtered(&r1.m, 2), -1.0f, 1e-4);
    hold(&r1, 5.0, 1.0f, 1.0f, -1.0f); /* float rounding leaves it a few ulps off */
    assert_float_equal(filtered(&r1.m, 0), 1.0f, 1e-5);
    /* a ride starts settled at its first tick's loads: no step from 0 g */
    rig_start(&r2, 120);
    hold(&r2, 1.0 / 120, 1.0f, 0.0f, 0.0f);
    assert_float_equal(filtered(&r2.m, 0), 1.0f, 1e-6);
}

/* The amplitude out of the filter, after 1 s to settle, of a sine of 1 g at `hz` fed at `rate`. */
static float sine_out(double rate, double hz)
{
    float amp = 0.0f;
    long i, n = lround(3.0 * rate);
    rig_start(&r1, rate);
    for (i = 0; i < n; i++) {
        float x = (float)sin(2.0 * M_PI * hz * (double)i / rate);
        hold(&r1, 1.0 / rate, 1.0f, x, 0.0f);
        if (i >= lround(rate) && fabsf(filtered(&r1.m, 1)) > amp) amp = fabsf(filtered(&r1.m, 1));
    }
    return amp;
}

static void filter_passes_slow_stops_fast(void **state)
{
    (void)state;
    assert_true(sine_out(120, 20) < 0.1f);        /* 20 Hz: more than 20 dB down */
    assert_true(sine_out(120, 20) < 0.005f);      /* (a 4-pole at 4 octaves: ~50 dB) */
    assert_true(sine_out(120, 1) > 0.98f);        /* 1 Hz passes */
    assert_true(sine_out(120, 5) > 0.695f && sine_out(120, 5) < 0.72f); /* 5 Hz: -3 dB, 0.707 (pre-warped) */
    assert_true(sine_out(120, 10) < 0.07f);       /* 10 Hz: -25 dB */
    assert_true(sine_out(1000, 20) < 0.01f);      /* the cut-off follows the tick rate */
    assert_true(sine_out(1000, 5) > 0.695f && sine_out(1000, 5) < 0.72f);
    assert_true(sine_out(60, 20) < 0.1f);
}

/* The Done-when corners. +4.5 g held 3 s: inside the comfort box (<= +4.5 g), past astm's 4 g
 * from 2 s; and the worst event says where. Held 1 s it passes: the duration decides. */
static void up_held_3s_fails_astm_not_comfort(void **state)
{
    const coaster_event *e;
    (void)state;
    rig_start(&r1, 120);
    hold(&r1, 10.0, 1.0f, 0.0f, 0.0f); /* to 100 m */
    hold(&r1, 3.0, 4.5f, 0.0f, 0.0f);  /* 100..130 m, segment 2 */
    hold(&r1, 5.0, 1.0f, 0.0f, 0.0f);
    assert_int_equal(r1.rep.envelope.outside, 0);
    assert_true(r1.rep.envelope.vert_max == 4.5f);
    assert_int_equal(r1.rep.exceeded, 1);
    e = &r1.rep.worst[COASTER_AXIS_UP];
    assert_true(e->margin < -0.4f && e->margin > -0.6f);
    assert_true(e->limit == 4.0f);
    assert_true(e->load > 4.4f && e->load < 4.6f);
    assert_true(e->seconds > 1.5f && e->seconds <= 3.0f);
    assert_true(e->margin == e->limit - e->load);
    assert_true(e->distance >= 100.0f && e->distance <= 132.0f); /* the filter lags ~0.1 s: 1 m */
    assert_int_equal(e->segment, 2);
    assert_true(e->time >= 10.0 && e->time <= 13.2);
    assert_true(r1.rep.worst[COASTER_AXIS_AIR].segment == -1 && r1.rep.worst[COASTER_AXIS_SIDE].segment == -1);
    assert_float_equal(r1.rep.envelope.seconds, 18.0, 1e-9);
    assert_int_equal(ride_load(&r1, 120, 1.0, 4.5f, 0, 0)->exceeded, 0);
    assert_true(r1.rep.worst[COASTER_AXIS_UP].load > 4.0f); /* seen, and let pass: 6 g to 1 s */
}

static void up_short_and_long(void **state)
{
    const coaster_meter_report *j;
    (void)state;
    j = ride_load(&r1, 120, 0.5, 5.5f, 0, 0); /* +5.5 g for 0.5 s passes (6 g to 1 s) */
    assert_int_equal(j->exceeded, 0);
    assert_true(j->worst[COASTER_AXIS_UP].load > 5.2f && j->worst[COASTER_AXIS_UP].limit == 6.0f);
    assert_true(j->worst[COASTER_AXIS_UP].margin > 0.0f && j->worst[COASTER_AXIS_UP].margin < 0.8f);
    j = ride_load(&r1, 120, 11.0, 2.5f, 0, 0); /* 2.5 g for 11 s: 3 g to 11.8 s */
    assert_int_equal(j->exceeded, 0);
    j = ride_load(&r1, 120, 14.0, 2.5f, 0, 0); /* for 14 s: 2 g beyond, found with 13 s of history */
    assert_int_equal(j->exceeded, 1);
    assert_true(j->worst[COASTER_AXIS_UP].limit == 2.0f && j->worst[COASTER_AXIS_UP].seconds > 11.8f);
}

/* -1.2 g for 8 s fails (1.1 from 7 s); for 6 s it passes (1.5 below 7 s). */
static void airtime_by_duration(void **state)
{
    const coaster_meter_report *j;
    (void)state;
    j = ride_load(&r1, 120, 8.0, -1.2f, 0, 0);
    assert_int_equal(j->exceeded, 1);
    assert_true(j->worst[COASTER_AXIS_AIR].margin < -0.05f && j->worst[COASTER_AXIS_AIR].limit == 1.1f);
    assert_true(j->worst[COASTER_AXIS_AIR].seconds >= 7.0f && j->worst[COASTER_AXIS_AIR].load > 1.15f);
    assert_true(j->worst[COASTER_AXIS_UP].margin > 0.0f);
    j = ride_load(&r1, 120, 6.0, -1.2f, 0, 0);
    assert_int_equal(j->exceeded, 0);
    assert_true(j->worst[COASTER_AXIS_AIR].limit == 1.5f && j->worst[COASTER_AXIS_AIR].load > 1.15f);
}

/* 2.5 g lateral for 0.5 s passes (3 g to 1 s); for 3 s it fails (2 g from then), either side. */
static void lateral_by_duration(void **state)
{
    const coaster_meter_report *j;
    (void)state;
    j = ride_load(&r1, 120, 0.5, 1.0f, 2.5f, 0);
    assert_int_equal(j->exceeded, 0);
    assert_true(j->worst[COASTER_AXIS_SIDE].load > 2.3f && j->worst[COASTER_AXIS_SIDE].limit == 3.0f);
    j = ride_load(&r1, 120, 3.0, 1.0f, 2.5f, 0);
    assert_int_equal(j->exceeded, 1);
    assert_true(j->worst[COASTER_AXIS_SIDE].limit == 2.0f && j->worst[COASTER_AXIS_SIDE].margin < -0.4f);
    j = ride_load(&r1, 120, 3.0, 1.0f, -2.5f, 0);
    assert_int_equal(j->exceeded, 1);
    assert_true(j->worst[COASTER_AXIS_SIDE].margin < -0.4f);
}

/* Longitudinal: +Gx (speeding up) 4.5 g for 3 s past 4 g, -Gx (braking) 1.8 g for 1 s past 1.5. */
static void longitudinal_by_duration(void **state)
{
    const coaster_meter_report *j;
    (void)state;
    j = ride_load(&r1, 120, 0.5, 1.0f, 0, 4.5f);
    assert_int_equal(j->exceeded, 0);
    j = ride_load(&r1, 120, 3.0, 1.0f, 0, 4.5f);
    assert_true(j->exceeded && j->worst[COASTER_AXIS_BACK].limit == 4.0f && j->worst[COASTER_AXIS_FRONT].segment == -1);
    j = ride_load(&r1, 120, 1.0, 1.0f, 0, -1.8f);
    assert_true(j->exceeded && j->worst[COASTER_AXIS_FRONT].limit == 1.5f && j->worst[COASTER_AXIS_BACK].segment == -1);
}

/* A 0.15 s spike, `phase` ticks later than ride_load's, then 1 g seated for 3 s. */
static const coaster_meter_report *ride_spike(rig *r, int phase, float vert, float lat, float lon)
{
    rig_start(r, 120);
    hold(r, 2.0 + phase / 120.0, 1.0f, 0.0f, 0.0f);
    hold(r, 0.15, vert, lat, lon);
    hold(r, 3.0, 1.0f, 0.0f, 0.0f);
    return &r->rep;
}

/* A 0.15 s spike: what the judge guarantees. The limits start at 0.2 s, and a judge that ignored
 * duration (the peak against 6 g up, 2 g air, 3 g side, 2 g front) would fail every spike below.
 * But the judge judges the FILTERED load, as the standard does, and the 5 Hz low-pass spreads a
 * spike: a 0.15 s box comes out ~0.3 s wide, ringing after. So a 0.15 s spike is not judged as
 * a spike, but what the filter makes of it is: 12 % to 21 % of its height over the load before
 * it is held for 0.2 s, depending on where the 50 Hz samples fall (measured here over every phase
 * of the samples against 120 Hz ticks; docs/ride.md, "Limits"). The test's spikes stay within
 * that at every phase: 20 g from 1 g holds at most ~5 g for 0.2 s, under 6 g. It is no "any size":
 * a 50 g spike from 1 g holds 7 g or more and is judged past 6 g, which is the filter's (and the
 * standard's) verdict on it, not a defect. */
static void spikes_are_not_judged(void **state)
{
    const float spike[][3] = {{20, 0, 0}, {-10, 0, 0}, {1, 10, 0}, {1, -10, 0}, {1, 0, 10}, {1, 0, -6}};
    float most = 0.0f;
    size_t i;
    int a, phase;
    (void)state;
    for (phase = 0; phase < 12; phase++) { /* 12 ticks at 120 Hz: 5 samples at 50 Hz, every phase */
        for (i = 0; i < sizeof spike / sizeof spike[0]; i++) {
            const coaster_meter_report *j = ride_spike(&r1, phase, spike[i][0], spike[i][1], spike[i][2]);
            assert_int_equal(j->exceeded, 0);
            for (a = 0; a < COASTER_AXES; a++) assert_true(j->worst[a].margin > 0.0f);
        }
        ride_spike(&r1, phase, 20, 0, 0); /* the guarantee's figure: at most 21 % held 0.2 s */
        assert_true(r1.rep.worst[COASTER_AXIS_UP].seconds >= 0.2f && r1.rep.worst[COASTER_AXIS_UP].seconds < 0.25f);
        assert_true(r1.rep.worst[COASTER_AXIS_UP].load < 1.0f + 0.215f * 19.0f);
        if (r1.rep.worst[COASTER_AXIS_UP].load > most) most = r1.rep.worst[COASTER_AXIS_UP].load;
        assert_int_equal(ride_spike(&r1, phase, 50, 0, 0)->exceeded, 1); /* the filter's size limit */
    }
    assert_true(most > 1.0f + 0.19f * 19.0f); /* the bound is near what happens */
    assert_int_equal(ride_load(&r1, 120, 0.3, 20, 0, 0)->exceeded, 1); /* a longer one is judged */
    assert_int_equal(ride_load(&r1, 120, 0.3, -10, 0, 0)->exceeded, 1);
    assert_int_equal(ride_load(&r1, 120, 0.3, 1, 10, 0)->exceeded, 1);
    assert_int_equal(ride_load(&r1, 120, 0.3, 1, 0, -6)->exceeded, 1);
}

/* An axis never loaded reads its largest limit as margin, at segment -1; a steady 1 g ride is
 * judged 1 g held 12 s against 2 g. */
static void unloaded_axes_read_sensibly(void **state)
{
    int a;
    (void)state;
    rig_start(&r1, 120);
    for (a = 0; a < COASTER_AXES; a++) {
        const coaster_event *e = &r1.rep.worst[a];
        assert_true(e->segment == -1 && e->load == 0.0f && e->seconds == 0.0f && e->time == 0.0);
        assert_true(e->limit == coaster_limit_astm((coaster_axis)a, 0.2f) && e->margin == e->limit);
    }
    rig_start(&r1, 120);
    hold(&r1, 20.0, 1.0f, 0.0f, 0.0f);
    assert_int_equal(r1.rep.exceeded, 0);
    assert_true(r1.rep.worst[COASTER_AXIS_UP].limit == 2.0f);
    assert_float_equal(r1.rep.worst[COASTER_AXIS_UP].margin, 1.0f, 1e-5);
    assert_float_equal(r1.rep.worst[COASTER_AXIS_UP].seconds, 11.82f, 1e-5);
    for (a = COASTER_AXIS_AIR; a < COASTER_AXES; a++) {
        assert_int_equal(r1.rep.worst[a].segment, -1);
        assert_true(r1.rep.worst[a].margin == coaster_limit_astm((coaster_axis)a, 0.2f));
    }
}

/* The same history twice gives the same bits: random levels on all three loads, each held for
 * 0.05 to 2 s, for 60 s (every axis is loaded past 0.2 s, so every worst event is compared). */
static void deterministic(void **state)
{
    uint32_t seed;
    int pass, i;
    rig *r[2] = {&r1, &r2};
    (void)state;
    for (pass = 0; pass < 2; pass++) {
        seed = 7;
        rig_start(r[pass], 120);
        for (i = 0; i < 60; i++) {
            float v = 7.0f * test_rand(&seed) - 2.0f, l = 5.0f * test_rand(&seed) - 2.5f, g = 6.0f * test_rand(&seed) - 3.0f;
            hold(r[pass], 0.05 + 1.95 * test_rand(&seed), v, l, g);
        }
    }
    assert_memory_equal(r1.rep.worst, r2.rep.worst, sizeof r1.rep.worst);
    assert_int_equal(r1.rep.exceeded, r2.rep.exceeded);
    assert_int_equal(r1.rep.exceeded, 1);
    for (i = 0; i < COASTER_AXES; i++) assert_true(isfinite(r1.rep.worst[i].margin) && r1.rep.worst[i].segment >= 0);
}

static void judged_in_real_time(double rate);
/* Any tick rate samples at 50 Hz (the time carried); ticks slower than that are each a sample,
 * and ticks of 0.1 s or longer pass the loads unfiltered. The corners hold at each rate. */
static void any_tick_rate(void **state)
{
    const double rates[] = {30, 60, 100, 120, 144, 240, 1000, 1e5};
    size_t i;
    (void)state;
    for (i = 0; i < sizeof rates / sizeof rates[0]; i++) {
        assert_int_equal(ride_load(&r1, rates[i], 3.0, 4.5f, 0, 0)->exceeded, 1);
        assert_true(r1.rep.worst[COASTER_AXIS_UP].limit == 4.0f);
        assert_int_equal(ride_load(&r1, rates[i], 0.5, 5.5f, 0, 0)->exceeded, 0);
        assert_int_equal(ride_load(&r1, rates[i], 3.0, 1.0f, 2.5f, 0)->exceeded, 1);
    }
    judged_in_real_time(120);
    judged_in_real_time(1000);
    judged_in_real_time(30);
    rig_start(&r1, 1e6); /* 1 MHz ticks (a desc's fastest): averaged over 4 ms, then filtered */
    hold(&r1, 1.0, 0.0f, 0.0f, 0.0f);
    hold(&r1, 2.0, 1.0f, 0.0f, 0.0f);
    assert_int_equal(coaster_priv_judge_block(&r1.m), 4000);
    assert_float_equal(filtered(&r1.m, 0), 1.0f, 2e-5); /* docs/ride.md: within 2e-5 g at any rate */
    judged_in_real_time(1e6); /* and sampled at 50 Hz */
    assert_true(sine_out(1e5, 20) < 0.005f);
    rig_start(&r1, 5); /* 0.2 s ticks: no filter */
    hold(&r1, 0.2, 0.0f, 0.0f, 0.0f);
    hold(&r1, 0.2, 3.0f, 0.0f, 0.0f);
    assert_true(filtered(&r1.m, 0) == 3.0f);
    hold(&r1, 0.2, -1.7f, 0.0f, 0.0f); /* one tick spans no time: not judged */
    assert_int_equal(r1.rep.exceeded, 0);
    hold(&r1, 0.8, -1.7f, 0.0f, 0.0f); /* five span 0.8 s: past 1.5 g */
    assert_int_equal(r1.rep.exceeded, 1);
    assert_true(r1.rep.worst[COASTER_AXIS_AIR].limit == 1.5f);
}

/* After 2 s at 1 g (from a settled start), the longest duration judged is the time the ride has
 * run: the UP limit steps from 4 to 3 g past 4 s, and that is judged the moment the history
 * spans more than 4 s, at the first sample past it. Samples at COASTER_JUDGE_RATE on average
 * (the time carried) or, for ticks slower than that, one a tick: the duration judged is its
 * sample count less one over that rate, so a sample too many or too few moves the event by a
 * whole sampling period (more than a tick). */
static void judged_in_real_time(double rate)
{
    const double dt = 1.0 / rate, period = dt >= 1.0 / COASTER_JUDGE_RATE ? dt : 1.0 / COASTER_JUDGE_RATE;
    const coaster_event *e = &r1.rep.worst[COASTER_AXIS_UP];
    double late;
    rig_start(&r1, rate);
    hold(&r1, 5.0, 1.0f, 0.0f, 0.0f);
    assert_true(e->limit == 3.0f);
    print_message("%g Hz: %.9g g held %.4f s, judged at %.6f s\n", rate, (double)e->load, (double)e->seconds, e->time);
    assert_float_equal(e->load, 1.0f, 1e-5);
    /* the first duration past 4 s: 4 s and at most one period more */
    assert_true(e->seconds > 4.0f && e->seconds <= 4.0 + period + 1e-6);
    /* judged at the sample that closed it: `period` after the first sample (at the first tick
     * for slow ticks, else within a tick of the first period's end) */
    late = e->time - e->seconds;
    if (dt >= 1.0 / COASTER_JUDGE_RATE) assert_true(fabs(late) < 1e-6);
    else if (!(late >= period - dt - 1e-6 && late <= period + 1e-6))
        fail_msg("%g Hz: %.4f s judged at %.6f s", rate, (double)e->seconds, e->time);
}

/* The meter r, from here on, judges a ride as a fresh meter does whose first tick was `first`
 * (NULL: none): the same worst events to the bit (so no sample, no filter state and no time was
 * left behind). The ride starts at 5.5 g up (a
 * filter not settled at the start, or settled at other loads, moves the events). */
static void judges_as_fresh(rig *r, const coaster_ride_state *first)
{
    rig_start(&r2, r->rate);
    if (first) coaster_meter_add(&r2.m, first, 1.0 / r->rate);
    hold(r, 0.5, 5.5f, 0.2f, 0.3f), hold(&r2, 0.5, 5.5f, 0.2f, 0.3f);
    hold(r, 3.0, 4.5f, 1.2f, -1.6f), hold(&r2, 3.0, 4.5f, 1.2f, -1.6f);
    hold(r, 1.5, -0.6f, -0.3f, 2.0f), hold(&r2, 1.5, -0.6f, -0.3f, 2.0f);
    assert_int_equal(r2.rep.exceeded, 1);
    assert_int_equal(r->rep.exceeded, 1);
    assert_memory_equal(r->rep.worst, r2.rep.worst, sizeof r2.rep.worst);
}

static void bad_input(void **state)
{
    static coaster_meter zeroed, never_started;
    coaster_ride_state s;
    coaster_status st;
    (void)state;
    memset(&s, 0, sizeof s);
    coaster_meter_add(NULL, &s, 0.01);
    coaster_meter_add(&zeroed, &s, 0.01); /* never started: nothing */
    assert_memory_equal(&zeroed, &never_started, sizeof zeroed); /* not a byte written */
    assert_int_equal(coaster_meter_read(&zeroed, &r1.rep, &st), COASTER_EINVAL);
    assert_int_equal(coaster_meter_init(NULL, &track, NULL, &st), COASTER_EINVAL);
    assert_int_equal(coaster_meter_init(&r1.m, NULL, NULL, &st), COASTER_EINVAL);
    rig_start(&r1, 100);
    assert_int_equal(coaster_meter_read(NULL, &r1.rep, &st), COASTER_EINVAL);
    assert_int_equal(coaster_meter_read(&r1.m, NULL, &st), COASTER_EINVAL);
    coaster_meter_add(&r1.m, NULL, 0.01);
    coaster_meter_add(&r1.m, &s, 0.0);
    coaster_meter_add(&r1.m, &s, -1.0);
    coaster_meter_add(&r1.m, &s, NAN);
    coaster_meter_add(&r1.m, &s, 1e-60); /* 0 s as a float */
    /* none judged: nothing exceeded, the filter not started, no sample taken, no time carried */
    assert_int_equal(coaster_meter_read(&r1.m, &r1.rep, NULL), COASTER_OK);
    assert_int_equal(r1.rep.exceeded, 0);
    judges_as_fresh(&r1, NULL);
    rig_start(&r1, 100);
    coaster_meter_add(&r1.m, NULL, 0.01);
    coaster_meter_add(&r1.m, &s, 0.0);
    coaster_meter_add(&r1.m, &s, -1.0);
    coaster_meter_add(&r1.m, &s, NAN);
    coaster_meter_add(&r1.m, &s, 1e-60);
    s.g_vert = NAN; /* cannot be judged: not passed, and kept out of the filter */
    coaster_meter_add(&r1.m, &s, 0.01);
    assert_int_equal(coaster_meter_read(&r1.m, &r1.rep, NULL), COASTER_OK);
    assert_int_equal(r1.rep.exceeded, 1);
    s.g_vert = 1.0f;
    coaster_meter_add(&r1.m, &s, 0.01); /* the filter starts here, settled at 1 g */
    judges_as_fresh(&r1, &s);
    rig_start(&r1, 100);
    s.g_vert = 1e30f; /* finite, but past what the filter can take */
    coaster_meter_add(&r1.m, &s, 0.01);
    assert_int_equal(coaster_meter_read(&r1.m, &r1.rep, NULL), COASTER_OK);
    assert_true(r1.rep.exceeded == 1);
    judges_as_fresh(&r1, NULL); /* the filter not started by it */
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(limit_table_corners),
        cmocka_unit_test(filter_step_settles),
        cmocka_unit_test(filter_passes_slow_stops_fast),
        cmocka_unit_test(up_held_3s_fails_astm_not_comfort),
        cmocka_unit_test(up_short_and_long),
        cmocka_unit_test(airtime_by_duration),
        cmocka_unit_test(lateral_by_duration),
        cmocka_unit_test(longitudinal_by_duration),
        cmocka_unit_test(spikes_are_not_judged),
        cmocka_unit_test(unloaded_axes_read_sensibly),
        cmocka_unit_test(deterministic),
        cmocka_unit_test(any_tick_rate),
        cmocka_unit_test(bad_input),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
