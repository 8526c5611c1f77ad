/* test_rating.c - a ride's statistics and its three ratings (docs/ride.md, "Statistics and
 * ratings"): the terms add up to the totals, the same ride gives the same bits, the order is
 * sensible (a gentle ring is mild, an inverting track intense, airtime exciting), the statistics
 * are what a hand-made track and hand-made states give, and the errors. */
#include "helpers.h"
#include "internal.h" /* coaster_priv_rate: ratings of hand-made statistics */

static coaster_track tr;
static coaster_ride ride;
static coaster_meter meter;
static coaster_meter_report rep;

/* The meter's statistics so far. */
static const coaster_stats *meter_stats(void)
{
    assert_int_equal(coaster_meter_read(&meter, &rep, NULL), COASTER_OK);
    return &rep.stats;
}

#define RATE 120
#define DT (1.0 / RATE)

/* Ride the built track from its start for `seconds` (physics; desc NULL: the defaults),
 * feeding every tick's state to the meter, then read its statistics and ratings. */
static void ride_and_rate(const coaster_ride_desc *desc, double seconds, coaster_stats *s, coaster_ratings *r)
{
    coaster_ride_state rs;
    coaster_status st;
    long i, n = (long)(seconds * RATE);
    assert_int_equal(coaster_ride_init(&ride, &tr, desc, &st), COASTER_OK);
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, &st), COASTER_OK);
    for (i = 0; i < n; i++) {
        assert_int_equal(coaster_ride_tick(&ride, &tr, NULL), COASTER_OK);
        assert_int_equal(coaster_ride_query(&ride, &tr, 0.0f, &rs, NULL), COASTER_OK);
        coaster_meter_add(&meter, &rs, DT);
    }
    assert_int_equal(coaster_meter_read(&meter, &rep, &st), COASTER_OK);
    *s = rep.stats;
    *r = rep.ratings;
}

/* One rating: 1..COASTER_RATING_TERMS named terms, finite, in order of size, that add up to the
 * total exactly when summed in float in the order given. */
static void check_rating(const coaster_rating *r, const char *what, const char *track)
{
    float sum = 0.0f;
    int i;
    if (r->count < 1 || r->count > COASTER_RATING_TERMS) fail_msg("%s %s: %d terms", track, what, r->count);
    for (i = 0; i < r->count; i++) {
        const coaster_term *t = &r->term[i];
        if (!t->name || !t->name[0] || !isfinite(t->value)) fail_msg("%s %s: term %d unnamed or not finite", track, what, i);
        if (i > 0 && fabsf(t->value) > fabsf(r->term[i - 1].value))
            fail_msg("%s %s: term %s (%g) after the smaller %s (%g)", track, what, t->name, t->value, r->term[i - 1].name,
                     r->term[i - 1].value);
        sum += t->value;
    }
    if (memcmp(&sum, &r->total, sizeof sum) != 0) fail_msg("%s %s: terms add up to %.9g, total %.9g", track, what, sum, r->total);
    if (!(r->total >= 0.0f && r->total <= 12.0f)) fail_msg("%s %s: %.2f, outside 0..12", track, what, r->total);
}

static void check_ratings(const coaster_ratings *r, const char *track)
{
    check_rating(&r->excitement, "excitement", track);
    check_rating(&r->intensity, "intensity", track);
    check_rating(&r->nausea, "nausea", track);
}

static void print_rating(const char *what, const coaster_rating *r)
{
    char line[400];
    size_t n;
    int i;
    n = (size_t)snprintf(line, sizeof line, "%s %.2f =", what, r->total);
    for (i = 0; i < r->count && n < sizeof line; i++)
        n += (size_t)snprintf(line + n, sizeof line - n, "%s %s %+.2f", i ? "," : "", r->term[i].name, r->term[i].value);
    print_message("  %s\n", line);
}

static void print_stats(const char *track, const coaster_stats *s, const coaster_ratings *r)
{
    print_message("%s: length %.1f m, height %.2f..%.2f m, largest drop %.2f m, top speed %.2f m/s, lap %.2f s, "
                  "%d inversions, airtime %.2f s in %d moments, loads up %.2f air %.2f side %.2f back %.2f front %.2f g, "
                  "%d direction changes, %.1f s ridden\n",
                  track, s->length, s->height_min, s->height_max, s->drop_max, s->speed_max, s->lap_time, s->inversions,
                  s->airtime, s->air_moments, s->load_max[COASTER_AXIS_UP], s->load_max[COASTER_AXIS_AIR],
                  s->load_max[COASTER_AXIS_SIDE], s->load_max[COASTER_AXIS_BACK], s->load_max[COASTER_AXIS_FRONT],
                  s->direction_changes, s->seconds);
    print_rating("excitement", &r->excitement);
    print_rating("intensity", &r->intensity);
    print_rating("nausea", &r->nausea);
}

/* (a) the default track and seeds 1-20: every rating is the sum of its terms, in the 0-10 range */
static void terms_add_up(void **state)
{
    coaster_stats s;
    coaster_ratings r;
    char name[32];
    uint64_t seed;
    (void)state;
    load_default(&tr);
    ride_and_rate(NULL, 120, &s, &r);
    check_ratings(&r, "default");
    print_stats("default track, 120 s", &s, &r);
    assert_true(s.lap_time > 30.0 && s.lap_time < 60.0);
    assert_true(r.excitement.total > 2.0f && r.intensity.total > 2.0f && r.intensity.total < 8.0f);
    for (seed = 1; seed <= 20; seed++) {
        track_new(&tr, 0);
        assert_int_equal(coaster_track_random(&tr, seed, NULL), COASTER_OK);
        snprintf(name, sizeof name, "seed %d", (int)seed);
        ride_and_rate(NULL, 120, &s, &r);
        check_ratings(&r, name);
        if (!(s.lap_time > 0.0)) fail_msg("%s: no whole lap in 120 s", name);
    }
}

static void same_stats(const coaster_stats *a, const coaster_stats *b)
{
#define SAME(f) assert_memory_equal(&a->f, &b->f, sizeof a->f)
    SAME(length); SAME(height_max); SAME(height_min); SAME(drop_max); SAME(speed_max); SAME(lap_time);
    SAME(inversions); SAME(airtime); SAME(air_moments); SAME(load_max); SAME(direction_changes); SAME(seconds);
#undef SAME
}

static void same_rating(const coaster_rating *a, const coaster_rating *b)
{
    int i;
    assert_memory_equal(&a->total, &b->total, sizeof a->total);
    assert_int_equal(a->count, b->count);
    for (i = 0; i < a->count; i++) {
        assert_string_equal(a->term[i].name, b->term[i].name);
        assert_memory_equal(&a->term[i].value, &b->term[i].value, sizeof a->term[i].value);
    }
}

/* (b) the same ride twice: the same bits */
static void deterministic(void **state)
{
    coaster_stats s1, s2;
    coaster_ratings r1, r2;
    uint64_t seeds[2] = {5, 17};
    int k;
    (void)state;
    load_default(&tr);
    ride_and_rate(NULL, 90, &s1, &r1);
    ride_and_rate(NULL, 90, &s2, &r2);
    same_stats(&s1, &s2);
    same_rating(&r1.excitement, &r2.excitement);
    same_rating(&r1.intensity, &r2.intensity);
    same_rating(&r1.nausea, &r2.nausea);
    for (k = 0; k < 2; k++) {
        track_new(&tr, 0);
        assert_int_equal(coaster_track_random(&tr, seeds[k], NULL), COASTER_OK);
        ride_and_rate(NULL, 90, &s1, &r1);
        assert_int_equal(coaster_track_random(&tr, seeds[k], NULL), COASTER_OK); /* over the track just ridden */
        ride_and_rate(NULL, 90, &s2, &r2);
        same_stats(&s1, &s2);
        same_rating(&r1.excitement, &r2.excitement);
        same_rating(&r1.intensity, &r2.intensity);
        same_rating(&r1.nausea, &r2.nausea);
    }
    /* rating the same statistics again */
    coaster_priv_rate(&s1, &r2);
    same_rating(&r1.excitement, &r2.excitement);
}

/* An out-and-back: a chain lift from y = 1 to a crest at y = 21, the first drop to y = 1, a
 * camelback hill with its crest at `crest` m (a C1 joint at x = 100 whose curvature is
 * (crest - 1) / 96 1/m), a braked straight (to 5 m/s), then a flat turn, the flat return and a
 * flat turn home on a 5 m/s chain. */
static void make_hill(float crest)
{
    const float h = crest;
    coaster_vec3 q[8][4] = {
        {{0, 1, 0}, {15, 1, 0}, {25, 21, 0}, {40, 21, 0}},
        {{40, 21, 0}, {55, 21, 0}, {60, 1, 0}, {75, 1, 0}},
        {{75, 1, 0}, {85, 1, 0}, {92, h, 0}, {100, h, 0}},
        {{100, h, 0}, {108, h, 0}, {115, 1, 0}, {125, 1, 0}},
        {{125, 1, 0}, {140, 1, 0}, {160, 1, 0}, {175, 1, 0}},
        {{175, 1, 0}, {200, 1, 0}, {200, 1, -40}, {175, 1, -40}},
        {{175, 1, -40}, {150, 1, -40}, {25, 1, -40}, {0, 1, -40}},
        {{0, 1, -40}, {-25, 1, -40}, {-25, 1, 0}, {0, 1, 0}},
    };
    int i;
    track_new(&tr, 0);
    for (i = 0; i < 8; i++)
        assert_int_equal(coaster_track_add_segment(&tr, q[i], i == 0 || i >= 5, i >= 5 ? 5.0f : 0.0f, NULL), COASTER_OK);
    tr.section[4][0].kind = COASTER_SECTION_BRAKE;
    tr.section[4][0].speed = 5.0f;
    tr.section[4][0].from = 0.0f;
    tr.section[4][0].to = 1.0f;
    assert_int_equal(coaster_track_close(&tr, NULL), COASTER_OK);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
}

/* (c) a gentle ring is mild; every seed of 1-20 that inverts is more intense; a taller camelback
 * that gives airtime is more exciting than a low one that does not; and more airtime alone
 * raises excitement */
static void order_is_sensible(void **state)
{
    coaster_ride_desc gentle = {0};
    coaster_stats s, low, tall, more;
    coaster_ratings ring, r, rl, rt, rm;
    uint64_t seed;
    int inverting = 0;
    (void)state;
    make_circle(&tr, 20.0f, 1.0f); /* flat, 20 m radius, ridden at 5 m/s by a floor speed */
    gentle.min_speed = 5.0f;
    assert_int_equal(coaster_track_set_bank(&tr, COASTER_BANK_AUTO, &gentle, NULL), COASTER_OK);
    ride_and_rate(&gentle, 120, &s, &ring);
    check_ratings(&ring, "gentle ring");
    print_stats("gentle ring (flat, r 20 m, 5 m/s)", &s, &ring);
    assert_int_equal(s.inversions, 0);
    assert_true(ring.intensity.total < 1.0f && ring.nausea.total < 1.0f);
    for (seed = 1; seed <= 20; seed++) {
        track_new(&tr, 0);
        assert_int_equal(coaster_track_random(&tr, seed, NULL), COASTER_OK);
        ride_and_rate(NULL, 120, &s, &r);
        if (s.inversions == 0) continue;
        inverting++;
        if (!(r.intensity.total > ring.intensity.total + 3.0f))
            fail_msg("seed %d (%d inversions): intensity %.2f, the gentle ring's %.2f", (int)seed, s.inversions,
                     r.intensity.total, ring.intensity.total);
    }
    assert_true(inverting >= 3);

    make_hill(3.0f);
    ride_and_rate(NULL, 120, &low, &rl);
    make_hill(9.0f);
    ride_and_rate(NULL, 120, &tall, &rt);
    print_stats("camelback 3 m", &low, &rl);
    print_stats("camelback 9 m", &tall, &rt);
    assert_true(low.airtime == 0.0 && tall.airtime > 0.2);
    assert_true(rt.excitement.total > rl.excitement.total + 0.2f);

    more = tall; /* the same statistics with a second more airtime */
    more.airtime += 1.0;
    coaster_priv_rate(&more, &rm);
    assert_true(rm.excitement.total > rt.excitement.total + 0.5f);
    assert_true(rm.intensity.total == rt.intensity.total); /* intensity reads the negative load, not the time */
}

/* (d) the statistics of the camelback track, known by construction */
static void hand_made_track(void **state)
{
    coaster_stats s;
    coaster_ratings r;
    (void)state;
    make_hill(9.0f);
    ride_and_rate(NULL, 120, &s, &r);
    assert_true(fabsf(s.length - coaster_track_length(&tr)) == 0.0f);
    assert_true(fabsf(s.height_max - 21.0f) < 0.01f);  /* the lift's crest */
    assert_true(fabsf(s.height_min - 1.0f) < 1e-4f);   /* the flat turns and return */
    assert_true(fabsf(s.drop_max - 20.0f) < 0.01f);    /* from the crest to the floor */
    /* at most the frictionless speed at the floor: the chain's 4 m/s and 20 m of fall */
    assert_true(s.speed_max < sqrtf(16.0f + 2.0f * 9.8f * 20.0f) && s.speed_max > 17.0f);
    assert_int_equal(s.inversions, 0);
    assert_int_equal(s.air_moments, 1);                /* the camelback's crest, once a lap */
    assert_true(s.load_max[COASTER_AXIS_AIR] > 0.0f);
    assert_true(s.lap_time > 0.0 && s.lap_time < 120.0);
    assert_true(fabs(s.seconds - 120.0) < 1e-6);
}

/* A vertical loop (tests/test_bank.c's nearly planar one), frictionless from 23 m/s at its foot. */
static void vertical_loop(void **state)
{
    coaster_ride_desc d = {0};
    coaster_stats s;
    coaster_ratings r;
    (void)state;
    make_vertical_loop(&tr);
    d.start_speed = 23;
    d.friction = d.drag = COASTER_DISABLED;
    coaster_track_set_bank(&tr, COASTER_BANK_AUTO, &d, NULL);
    ride_and_rate(&d, 20, &s, &r);
    print_stats("vertical loop", &s, &r);
    assert_int_equal(s.inversions, 1);                 /* one a lap, however many laps */
    assert_true(fabsf(s.height_max - 21.0f) < 0.01f && fabsf(s.height_min - 1.0f) < 0.01f);
    assert_true(fabsf(s.drop_max - 20.0f) < 0.02f);
    assert_true(fabsf(s.speed_max - 23.0f) < 0.05f);   /* energy kept: 23 m/s at the foot */
    assert_true(s.lap_time > 0.0 && s.lap_time < 10.0);
    /* the lap: 23 m/s at the foot; no lap is longer than its length at the top's speed */
    assert_true(s.lap_time < s.length / sqrtf(23.0f * 23.0f - 2.0f * 9.8f * 20.0f));
}

static coaster_ride_state state_at(double time, uint64_t lap, float up_y, float g_vert, float g_lat)
{
    coaster_ride_state s;
    memset(&s, 0, sizeof s);
    s.time_s = time;
    s.lap = lap;
    s.distance = 50.0f;
    s.speed = 10.0f;
    s.height = 5.0f;
    s.up = V(0, up_y, 0);
    s.g_vert = g_vert;
    s.g_lat = g_lat;
    return s;
}

/* (d) hand-made states: the hysteresis of inversions, direction changes and airtime moments,
 * the loads per axis, the drop, the laps */
static void hand_made_states(void **state)
{
    static const float up[] = {1, -0.05f, 0.05f, -0.05f, -0.5f, 0.05f, -0.5f, 0.5f, -0.5f};
    static const float lat[] = {0.2f, -0.05f, 0.2f, 0.05f, -0.2f, 0.09f, -0.09f, 0.2f, 0.3f};
    static const float gv[] = {1, -0.1f, 0.05f, -0.2f, 0.5f, -0.1f, 2.5f, 1, 1};
    static const float hs[] = {5, 10, 4, 8, 12, 6, 11, 7, 3};
    coaster_stats s;
    coaster_ride_state rs;
    int i;
    (void)state;
    make_circle(&tr, 20.0f, 1.0f);
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, NULL), COASTER_OK);
    for (i = 0; i < 9; i++) {
        rs = state_at(100.0 + i, 3, up[i], gv[i], lat[i]); /* far into a ride, in one lap */
        rs.height = hs[i];
        rs.g_long = i == 2 ? 0.7f : i == 5 ? -0.4f : 0.0f;
        coaster_meter_add(&meter, &rs, 0.5);
    }
    s = *meter_stats();
    assert_int_equal(s.inversions, 2);        /* the wobbles at 0 are none; -0.5 after +0.5 again */
    assert_int_equal(s.direction_changes, 2); /* to the left, back to the right; +-0.09 is no side */
    assert_int_equal(s.air_moments, 2);       /* -0.1, 0.05, -0.2 is one; -0.1 after 0.5 another */
    assert_true(s.airtime == 1.5);            /* three states of 0.5 s below 0 g */
    assert_true(s.load_max[COASTER_AXIS_UP] == 2.5f && s.load_max[COASTER_AXIS_AIR] == 0.2f);
    assert_true(s.load_max[COASTER_AXIS_SIDE] == 0.3f);
    assert_true(s.load_max[COASTER_AXIS_BACK] == 0.7f && s.load_max[COASTER_AXIS_FRONT] == 0.4f);
    assert_true(s.height_max == 12.0f && s.height_min == 3.0f);
    assert_true(s.drop_max == 9.0f);          /* from 12 to 3 (10 to 4 is less) */
    assert_true(s.lap_time == 0.0 && s.seconds == 4.5);
    assert_true(s.speed_max == 10.0f);

    /* laps: a ride met mid-lap counts from its first lap boundary to the next, and its counts
     * cover that lap alone */
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, NULL), COASTER_OK);
    coaster_meter_add(&meter, (rs = state_at(10.0, 0, 1, 1, 0), &rs), 0.5);
    coaster_meter_add(&meter, (rs = state_at(10.5, 0, -1, -0.5, 0), &rs), 0.5); /* before the lap: not counted */
    coaster_meter_add(&meter, (rs = state_at(11.0, 1, 1, 1, 0), &rs), 0.5);     /* the first boundary */
    coaster_meter_add(&meter, (rs = state_at(20.0, 1, -1, -0.5, 0), &rs), 0.5);
    coaster_meter_add(&meter, (rs = state_at(30.0, 0, 1, 1, 0), &rs), 0.5);     /* rolled back over the seam */
    coaster_meter_add(&meter, (rs = state_at(35.0, 1, 1, 1, 0), &rs), 0.5);     /* and forward: no boundary */
    coaster_meter_add(&meter, (rs = state_at(40.0, 2, 1, 1, 0), &rs), 0.5);     /* the second */
    coaster_meter_add(&meter, (rs = state_at(41.0, 2, -1, -0.5, 0), &rs), 0.5); /* after it: not counted */
    s = *meter_stats();
    assert_true(s.lap_time == 29.0);
    assert_int_equal(s.inversions, 1);
    assert_int_equal(s.air_moments, 1);
    assert_true(s.airtime == 0.5);
    assert_true(s.load_max[COASTER_AXIS_AIR] == 0.5f); /* the extremes cover the whole ride */

    /* a ride fed from its start at the loop's start: the start is the first boundary */
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, NULL), COASTER_OK);
    rs = state_at(DT, 0, 1, 1, 0);
    rs.distance = 0.08f;
    rs.speed = 9.8f;
    coaster_meter_add(&meter, &rs, DT);
    coaster_meter_add(&meter, (rs = state_at(25.0, 1, 1, 1, 0), &rs), DT);
    s = *meter_stats();
    assert_true(s.lap_time == 25.0);
}

/* A track built without frames (coaster_track_build_table) is ridden without loads or up: no
 * inversions, no airtime, and still heights, speed and laps. */
static void table_only_track(void **state)
{
    coaster_stats s;
    coaster_ratings r;
    char buf[8192], path[64];
    int i;
    (void)state;
    track_new(&tr, 0);
    for (i = 1; i <= 3; i++) {
        long n;
        snprintf(path, sizeof path, DATA_DIR "/track-%d.txt", i);
        n = read_file(path, buf, sizeof buf);
        assert_int_equal(coaster_track_parse(&tr, path, buf, (size_t)n, NULL), COASTER_OK);
    }
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build_table(&tr, NULL), COASTER_OK);
    ride_and_rate(NULL, 60, &s, &r);
    check_ratings(&r, "default, table only");
    assert_int_equal(s.inversions, 0);
    assert_true(s.airtime == 0.0 && s.load_max[COASTER_AXIS_UP] == 0.0f && s.load_max[COASTER_AXIS_SIDE] == 0.0f);
    assert_true(fabsf(s.height_max - 19.0f) < 0.01f && s.speed_max > 15.0f && s.lap_time > 30.0);
}

/* (e) the errors: NULL arguments and a track not built; every one says what was wrong */
static void errors(void **state)
{
    coaster_stats s;
    coaster_ratings r;
    coaster_status st;
    coaster_ride_state rs;
    (void)state;
    make_circle(&tr, 20.0f, 1.0f);
    memset(&st, 0, sizeof st);
    assert_int_equal(coaster_meter_init(NULL, &tr, NULL, &st), COASTER_EINVAL);
    assert_int_equal(st.code, COASTER_EINVAL);
    assert_true(st.message[0] != '\0');
    memset(&st, 0, sizeof st);
    assert_int_equal(coaster_meter_init(&meter, NULL, NULL, &st), COASTER_EINVAL);
    assert_true(st.message[0] != '\0');
    track_new(&tr, 0); /* no segments, not built */
    memset(&st, 0, sizeof st);
    memset(&meter, 0x5a, sizeof meter);
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, &st), COASTER_EINVAL);
    assert_true(st.message[0] != '\0');
    assert_int_equal(((unsigned char *)&meter)[0], 0x5a); /* untouched */
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, NULL), COASTER_EINVAL);

    make_circle(&tr, 20.0f, 1.0f);
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, NULL), COASTER_OK);
    memset(&st, 0, sizeof st);
    assert_int_equal(coaster_meter_read(NULL, &rep, &st), COASTER_EINVAL);
    assert_true(st.code == COASTER_EINVAL && st.message[0] != '\0');
    memset(&st, 0, sizeof st);
    assert_int_equal(coaster_meter_read(&meter, NULL, &st), COASTER_EINVAL);
    assert_true(st.message[0] != '\0');
    assert_int_equal(coaster_meter_read(NULL, NULL, NULL), COASTER_EINVAL);

    /* adding ignores what it cannot use */
    rs = state_at(1.0, 0, 1, 1, 0);
    coaster_meter_add(NULL, &rs, DT);
    coaster_meter_add(&meter, NULL, DT);
    coaster_meter_add(&meter, &rs, -1.0);
    coaster_meter_add(&meter, &rs, NAN);
    s = *meter_stats();
    assert_true(s.seconds == 0.0 && s.speed_max == 0.0f);

    /* statistics no ride gives (not a number, infinite) still rate, within the caps */
    s.speed_max = NAN;
    s.drop_max = INFINITY;
    s.inversions = 1000000;
    coaster_priv_rate(&s, &r);
    assert_true(isfinite(r.excitement.total) && isfinite(r.intensity.total) && isfinite(r.nausea.total));
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(terms_add_up),
        cmocka_unit_test(deterministic),
        cmocka_unit_test(order_is_sensible),
        cmocka_unit_test(hand_made_track),
        cmocka_unit_test(vertical_loop),
        cmocka_unit_test(hand_made_states),
        cmocka_unit_test(table_only_track),
        cmocka_unit_test(errors),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
