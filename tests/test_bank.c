/* test_bank.c - the upright, banked track (issue: a believable ride): level straights,
 * heartline banking, bank lines, random layouts inside the force envelope, classic's
 * fallback, and distances that neither stall nor drift at high tick rates. */
#include "helpers.h"
#ifndef RANDOM_HASH_1
#define RANDOM_HASH_1 0x0a8a4e9b42857f3eULL
#define RANDOM_HASH_42 0x0f214d4d76a238feULL
#define RANDOM_HASH_99 0x3f6ee0d5fcb74085ULL
#endif

static coaster_track tr;
static coaster_ride ride;

#define DEG (180.0 / M_PI)

/* Roll against the upright frame (valid where the track is not near vertical). */
static double roll_of(const coaster_ride_state *s) { return atan2(-s->lateral.y, s->up.y) * DEG; }

static void step(coaster_ride_state *s)
{
    coaster_ride_tick(&ride, &tr, NULL);
    coaster_ride_query(&ride, &tr, 0, s, NULL);
}

/* Horizontal curvature (1/m) at a loop distance: the curvature across the vertical plane of travel. */
static float plan_curvature(const coaster_track *t, float d)
{
    coaster_point p;
    coaster_vec3 n;
    coaster_track_point(t, COASTER_BY_DISTANCE, d, COASTER_POINT_ALL, &p, NULL);
    n = vcross(V(0, 1, 0), p.tangent);
    return vlen(n) > 1e-3f ? fabsf(vdot(p.curvature, n)) / vlen(n) : 0.0f;
}

/* Straight: horizontal curvature under 0.002 1/m (a 500 m radius) for 2.5 m either side. */
static int straight_at(const coaster_track *t, float d)
{
    float x;
    for (x = -2.5f; x <= 2.5f; x += 0.25f)
        if (plan_curvature(t, d + x < 0 ? d + x + coaster_track_length(t) : d + x) > 0.002f) return 0;
    return 1;
}

/* The default ride as designed: level wherever the track runs straight (the station from t = 0,
 * the whole climb, the crest), no lateral load on segment 0, braked into the station. */
static void default_lift_is_level(void **state)
{
    static coaster_meter meter;
    coaster_meter_report m;
    coaster_ride_state s;
    int seen = 0, straight = 0, was_station = 1;
    float entry = 0;
    (void)state;
    load_default(&tr);
    coaster_ride_init(&ride, &tr, NULL, NULL);
    assert_int_equal(coaster_meter_init(&meter, &tr, NULL, NULL), COASTER_OK);
    coaster_ride_query(&ride, &tr, 0, &s, NULL);
    assert_int_equal(coaster_track_section_at(&tr, s.segment, s.t, NULL), COASTER_SECTION_STATION);
    while (coaster_ride_laps(&ride) < 2) {
        int in_station = coaster_track_section_at(&tr, s.segment, s.t, NULL) == COASTER_SECTION_STATION;
        if (in_station && !was_station) entry = fmaxf(entry, s.speed);
        was_station = in_station;
        if (straight_at(&tr, s.distance)) {
            straight++;
            if (fabs(roll_of(&s)) > 0.5) fail_msg("straight at %.1f m: roll %.2f deg", s.distance, roll_of(&s));
        }
        if (s.segment == 0) {
            seen++;
            if (fabs(s.g_lat) > 0.02 || fabs(roll_of(&s)) > 0.5)
                fail_msg("segment 0 at %.1f m (y %.1f): g_lat %.3f, roll %.2f deg", s.distance, s.pos.y, s.g_lat, roll_of(&s));
        }
        step(&s);
        coaster_meter_add(&meter, &s, 1.0 / 120);
    }
    assert_true(seen > 2000 && straight > 2000);
    assert_true(entry > 0.5f && entry <= 3.0f);
    assert_int_equal(coaster_meter_read(&meter, &m, NULL), COASTER_OK);
    assert_false(m.envelope.outside);
    assert_false(coaster_ride_valley(&ride, NULL));
}

/* Longest stretch (s) with |g_lat| above lim over the second lap. */
static double lateral_held_above(coaster_bank bank, float lim, float *most)
{
    coaster_ride_state s, prev;
    double run = 0, worst = 0, roll_step = 0;
    load_default(&tr);
    coaster_track_set_bank(&tr, bank, NULL, NULL);
    coaster_ride_init(&ride, &tr, NULL, NULL);
    coaster_ride_query(&ride, &tr, 0, &prev, NULL);
    *most = 0;
    while (coaster_ride_laps(&ride) < 2) {
        step(&s);
        roll_step = fmax(roll_step, fabs(roll_of(&s) - roll_of(&prev)));
        prev = s;
        if (coaster_ride_laps(&ride) != 1) continue;
        *most = fmaxf(*most, fabsf(s.g_lat));
        run = fabsf(s.g_lat) > lim ? run + 1.0 / 120 : 0;
        worst = fmax(worst, run);
        /* level everywhere (no slope is vertical), within the lift's 0.5 deg */
        if (bank == COASTER_BANK_NONE) assert_float_equal(s.lateral.y, 0, 0.0087);
    }
    assert_true(roll_step <= 1.0); /* no tick at 120 Hz rolls the rider by more than 1 degree */
    return worst;
}

static void default_ride_banks_into_its_turns(void **state)
{
    float most_auto, most_none;
    (void)state;
    assert_true(lateral_held_above(COASTER_BANK_AUTO, 0.25f, &most_auto) < 0.1);
    assert_true(lateral_held_above(COASTER_BANK_NONE, 0.25f, &most_none) > 1.0);
    assert_true(most_none > 1.2f && most_auto < 0.5f);
    /* left turns bank left: in the drop's turn the rider's up leans to the left (towards +z... the centre) */
    {
        coaster_point p;
        load_default(&tr);
        coaster_track_point(&tr, 2, 0.5f, COASTER_POINT_ALL, &p, NULL);    /* the U-turn's apex, turning left */
        assert_true(vdot(p.curvature, p.lateral) < 0); /* the centre is on the left */
        assert_true(vdot(p.up, p.curvature) > 0.5f * vlen(p.curvature)); /* up leans into it, > 30 deg */
    }
}

/* A loop whose far side is 3 m off the near side's plane: a rider feels little sideways. */
static void nearly_planar_loop(void **state)
{
    coaster_ride_desc d = {0};
    coaster_ride_state s, prev;
    float lat = 0, upmin = 1, turn = 0;
    int i;
    (void)state;
    make_vertical_loop(&tr);
    d.start_speed = 23; /* over the top at about 9.5 m/s: near weightless, inverted */
    d.friction = d.drag = COASTER_DISABLED;
    coaster_track_set_bank(&tr, COASTER_BANK_AUTO, &d, NULL);
    coaster_ride_init(&ride, &tr, &d, NULL);
    coaster_ride_query(&ride, &tr, 0, &prev, NULL);
    for (i = 0; i < 120 * 20; i++) {
        step(&s);
        lat = fmaxf(lat, fabsf(s.g_lat));
        upmin = fminf(upmin, s.up.y);
        turn = fmaxf(turn, acosf(fminf(1.0f, vdot(s.up, prev.up))));
        prev = s;
    }
    assert_true(coaster_ride_laps(&ride) >= 2);
    print_message("nearly planar loop: |g_lat| <= %.3f g, up.y down to %.3f, up turns <= %.4f rad a tick\n", lat, upmin, turn);
    assert_true(lat <= 0.3f);
    assert_true(upmin < -0.85f);   /* inverted at the top (auto-bank rolls the near-weightless top a little) */
    assert_true(turn < 0.05f);     /* no flip, no snap: up turns less than 3 deg a tick */
    /* unbanked, the top is exactly upside down */
    coaster_track_set_bank(&tr, COASTER_BANK_NONE, &d, NULL);
    coaster_ride_init(&ride, &tr, &d, NULL);
    for (i = 0, upmin = 1; i < 120 * 5; i++) {
        step(&s);
        upmin = fminf(upmin, s.up.y);
    }
    assert_true(upmin < -0.99f);
}

static void bank_lines_fix_the_roll(void **state)
{
    static const char text[] =
        "bank 30\n0 2 0\n10 2 0\n20 2 0\n30 2 0\n"
        "lift\nbank -45\n30 2 0\n40 2 20\n-10 2 20\n0 2 0\n";
    static char buf[4096];
    coaster_status st;
    coaster_point p;
    size_t n;
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(coaster_track_parse(&tr, "b.txt", text, sizeof text - 1, &st), COASTER_OK);
    assert_int_equal(tr.bank_fixed[0], 1);
    assert_float_equal(tr.bank_deg[1], -45, 0);
    assert_int_equal(tr.lift[1], 1);
    assert_int_equal(tr.src_line[1], 8); /* its first point, after the lift and bank lines */
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_OK);
    coaster_track_point(&tr, 0, 0.0f, COASTER_POINT_ALL, &p, NULL); /* +30: up leans to the rider's right */
    assert_float_equal(asin(-p.lateral.y) * DEG, 30, 0.2);
    coaster_track_point(&tr, 0, 0.5f, COASTER_POINT_ALL, &p, NULL); /* smoothstep half-way to -45 */
    assert_float_equal(asin(-p.lateral.y) * DEG, -7.5, 0.5);
    coaster_track_point(&tr, 1, 0.0f, COASTER_POINT_ALL, &p, NULL);
    assert_float_equal(asin(-p.lateral.y) * DEG, -45, 0.2);
    /* formatted and parsed again: the same rolls */
    assert_int_equal(coaster_track_format(&tr, buf, sizeof buf, &n, NULL), COASTER_OK);
    assert_non_null(strstr(buf, "bank 30\n"));
    track_new(&tr, 0);
    assert_int_equal(coaster_track_parse(&tr, "again", buf, n, &st), COASTER_OK);
    assert_true(tr.bank_fixed[0] && tr.bank_fixed[1] && tr.bank_deg[0] == 30 && tr.bank_deg[1] == -45);
}

static void bank_line_errors(void **state)
{
    static const struct { const char *text, *what; int line; } bad[] = {
        {"bank\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n", "'bank' needs an angle", 1},
        {"bank x\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n", "bank angle is not a number", 1},
        {"0 0 0\nbank 5\n1 0 0\n2 0 0\n3 0 0\n", "'bank' inside a segment", 2},
        {"bank 1\nbank 2\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n", "second 'bank'", 2},
        {"0 0 0\n1 0 0\n2 0 0\n3 0 0\nbank 9\n", "'bank' not followed by a segment", 5},
        {"bank 1e9\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n", "within +-3600", 1},
        {"bank 5 6\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n", "one angle", 1},
    };
    size_t i;
    (void)state;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) {
        coaster_status st;
        track_new(&tr, 0);
        assert_int_not_equal(coaster_track_parse(&tr, "t.txt", bad[i].text, strlen(bad[i].text), &st), COASTER_OK);
        if (!strstr(st.message, bad[i].what) || st.line != bad[i].line)
            fail_msg("case %d: '%s' (line %d)", (int)i, st.message, st.line);
        assert_int_equal(tr.count, 0);
    }
}

/* Turns of the ground projection's heading over one lap. */
static int plan_turns(const coaster_track *t)
{
    double total = 0, prev = 0;
    int i, n = 4000;
    for (i = 0; i <= n; i++) {
        coaster_point p;
        double h;
        coaster_track_point(t, COASTER_BY_DISTANCE, coaster_track_length(t) * (float)(i % n) / (float)n, COASTER_POINT_ALL, &p, NULL);
        h = atan2(p.tangent.z, p.tangent.x);
        if (i > 0) {
            double dh = h - prev;
            while (dh > M_PI) dh -= 2 * M_PI;
            while (dh < -M_PI) dh += 2 * M_PI;
            total += dh;
        }
        prev = h;
    }
    return (int)lround(total / (2 * M_PI));
}

/* The nearest two points of the centreline more than 12 m apart along it. */
static float self_clearance(const coaster_track *t)
{
    static coaster_vec3 p[4000];
    int n = (int)(coaster_track_length(t) / 0.5f), i, j;
    float best = 1e9f, step = coaster_track_length(t) / (float)n;
    if (n > 4000) n = 4000, step = coaster_track_length(t) / (float)n;
    for (i = 0; i < n; i++) {
        coaster_point pt;
        coaster_track_point(t, COASTER_BY_DISTANCE, (float)i * step, COASTER_POINT_ALL, &pt, NULL);
        p[i] = pt.pos;
    }
    for (i = 0; i < n; i++)
        for (j = i + 1; j < n; j++) {
            float along = (float)(j - i) * step;
            if (along < 12 || coaster_track_length(t) - along < 12) continue;
            best = fminf(best, vlen(vsub(p[i], p[j])));
        }
    return best;
}

/* The rider's roll between two states: the last up carried along the tangent's turn without
 * twist, against the new up (pitching round a loop is not roll). */
static double roll_between(const coaster_ride_state *a, const coaster_ride_state *b)
{
    coaster_vec3 k = vcross(a->tangent, b->tangent), c;
    double cs = vdot(a->tangent, b->tangent);
    c = vadd(vadd(vscale(a->up, (float)cs), vcross(k, a->up)), vscale(k, (float)(vdot(k, a->up) / (1.0 + cs))));
    return fabs(atan2(vdot(vcross(c, b->up), b->tangent), vdot(c, b->up))) * DEG;
}

typedef struct ride_facts { int inverted; float top, entry_max, lat_max; int brakes, stations; } ride_facts;

/* Two laps in physics with the default bank: the loads held and at any moment, the load and
 * roll steps, no roll-back, the speed into the station. */
static void ride_random(uint64_t seed, ride_facts *f)
{
    coaster_ride_state s, prev;
    double run = 0, lap_time = 0;
    float step_g = 0, roll_step = 0;
    int first = 1, j, k;
    memset(f, 0, sizeof *f);
    for (j = 0; j < tr.count; j++)
        for (k = 0; k < COASTER_SECTIONS; k++) {
            f->brakes += tr.section[j][k].kind == COASTER_SECTION_BRAKE;
            f->stations += tr.section[j][k].kind == COASTER_SECTION_STATION;
        }
    coaster_ride_init(&ride, &tr, NULL, NULL);
    coaster_ride_query(&ride, &tr, 0, &prev, NULL);
    while (coaster_ride_laps(&ride) < 2) {
        step(&s);
        lap_time += 1.0 / 120;
        if (coaster_ride_laps(&ride) == 0 && lap_time > 180) fail_msg("seed %d: no lap in 180 s", (int)seed);
        if (coaster_ride_valley(&ride, NULL)) fail_msg("seed %d: rolled back at %.1f m", (int)seed, s.distance);
        run = (s.g_vert < -1.0f || s.g_vert > 4.5f || fabsf(s.g_lat) > 0.5f) ? run + 1.0 / 120 : 0;
        if (run >= 0.2) fail_msg("seed %d: outside the envelope at %.1f m (g %.2f, lat %.2f)", (int)seed, s.distance, s.g_vert, s.g_lat);
        if (fabsf(s.g_lat) > 0.6f) fail_msg("seed %d: %.2f g lateral at %.1f m", (int)seed, s.g_lat, s.distance);
        if (!first) {
            step_g = fmaxf(step_g, hypotf(s.g_vert - prev.g_vert, s.g_lat - prev.g_lat));
            roll_step = fmaxf(roll_step, (float)roll_between(&prev, &s));
            if (coaster_track_section_at(&tr, s.segment, s.t, NULL) == COASTER_SECTION_STATION &&
                coaster_track_section_at(&tr, prev.segment, prev.t, NULL) != COASTER_SECTION_STATION)
                f->entry_max = fmaxf(f->entry_max, s.speed);
        }
        f->inverted |= s.up.y < -0.5f;
        f->top = fmaxf(f->top, s.pos.y);
        f->lat_max = fmaxf(f->lat_max, fabsf(s.g_lat));
        first = 0;
        prev = s;
    }
    if (step_g > 0.25f) fail_msg("seed %d: load step %.3f g between ticks", (int)seed, step_g);
    if (roll_step > 1.0f) fail_msg("seed %d: roll step %.2f deg between ticks", (int)seed, roll_step);
    if (f->entry_max > 3.0f || f->entry_max <= 0.0f) fail_msg("seed %d: into the station at %.2f m/s", (int)seed, f->entry_max);
    if (f->brakes < 1 || f->stations != 1) fail_msg("seed %d: %d brake sections, %d stations", (int)seed, f->brakes, f->stations);
}

/* Seeds 1-100: a designer's spread of layouts, every one ridden whole. */
static void random_layouts(void **state)
{
    int kinds[9] = {0}, nkinds = 0, i, inverting = 0, small = 0, hyper = 0;
    uint64_t seed;
    (void)state;
    for (seed = 1; seed <= 100; seed++) {
        int turns, j;
        ride_facts f;
        track_new(&tr, 0);
        assert_int_equal(coaster_track_random(&tr, seed, NULL), COASTER_OK);
        turns = plan_turns(&tr);
        assert_true(turns >= -4 && turns <= 4);
        kinds[turns + 4]++;
        if (self_clearance(&tr) < 3.0f) fail_msg("seed %d: parts of the track %.2f m apart", (int)seed, self_clearance(&tr));
        for (j = 0; j < tr.count; j++) {
            coaster_joint jt;
            coaster_track_joint(&tr, j, &jt, NULL);
            if (jt.kink_deg > 0.01f || jt.curvature_jump > 2e-3f)
                fail_msg("seed %d joint %d: kink %.3f deg, curvature jump %.4f 1/m", (int)seed, j, jt.kink_deg, jt.curvature_jump);
            for (i = 0; i < 4; i++) assert_true(tr.cp[j][i].y >= 1.0f); /* above the ground, by the hull */
        }
        ride_random(seed, &f);
        inverting += f.inverted;
        small += f.top <= 16.0f;
        hyper += f.top >= 45.0f;
    }
    for (i = 0; i < 9; i++) nkinds += kinds[i] > 0;
    print_message("plan turns -4..4 over seeds 1-100: %d %d %d %d %d %d %d %d %d; %d invert, %d at most 16 m, %d over 45 m\n",
                  kinds[0], kinds[1], kinds[2], kinds[3], kinds[4], kinds[5], kinds[6], kinds[7], kinds[8], inverting, small, hyper);
    assert_true(nkinds >= 4);
    assert_true(kinds[4] > 0 && (kinds[2] + kinds[6]) > 0); /* figure-eights and double circuits */
    assert_true(inverting >= 15);
    assert_true(small >= 5 && hyper >= 3); /* family coasters to hypers */
}

static void random_tracks_are_pinned(void **state)
{
    /* FNV-1a over the control points' bit patterns, low byte first (so big-endian cores hash
     * alike), and the sections: the same seed gives the same track everywhere */
    uint64_t seeds[3] = {1, 42, 99}, h;
    size_t i, k;
    static uint64_t got[3];
    (void)state;
    for (k = 0; k < 3; k++) {
        const float *f;
        int j, b;
        track_new(&tr, 0);
        assert_int_equal(coaster_track_random(&tr, seeds[k], NULL), COASTER_OK);
        f = &tr.cp[0][0].x;
        h = 1469598103934665603ULL;
        for (i = 0; i < 12 * (size_t)tr.count; i++) {
            uint32_t u;
            memcpy(&u, &f[i], sizeof u);
            for (b = 0; b < 4; b++) h = (h ^ ((u >> (8 * b)) & 0xffu)) * 1099511628211ULL;
        }
        for (j = 0; j < tr.count; j++) {
            uint32_t u;
            memcpy(&u, &tr.section[j][0].from, sizeof u);
            h = (h ^ tr.section[j][0].kind ^ tr.lift[j]) * 1099511628211ULL;
            for (b = 0; b < 4; b++) h = (h ^ ((u >> (8 * b)) & 0xffu)) * 1099511628211ULL;
        }
        got[k] = h;
    }
    print_message("random track hashes: %016llx %016llx %016llx\n", (unsigned long long)got[0],
                  (unsigned long long)got[1], (unsigned long long)got[2]);
    assert_true(got[0] == RANDOM_HASH_1 && got[1] == RANDOM_HASH_42 && got[2] == RANDOM_HASH_99);
}

/* Classic off the default track rides at constant velocity, as the report rode its random
 * curves; forced bands stall on their climbs and the 1.5 m/s fallback carries the car. */
static void classic_never_sticks(void **state)
{
    uint64_t seed;
    coaster_ride_desc d = {0};
    (void)state;
    d.mode = COASTER_MODE_CLASSIC;
    for (seed = 1; seed <= 20; seed++) {
        long lifts = 0, i;
        coaster_ride_state s;
        track_new(&tr, 0);
        assert_int_equal(coaster_track_random(&tr, seed, NULL), COASTER_OK);
        d.classic = COASTER_CLASSIC_AUTO;
        coaster_ride_init(&ride, &tr, &d, NULL);
        assert_int_equal(coaster_ride_classic_rule(&ride), COASTER_CLASSIC_CONSTANT);
        for (i = 0; i < 60L * 120 && coaster_ride_laps(&ride) < 1; i++) {
            step(&s);
            assert_float_equal(s.speed, 10.0f, 0.1f);
            lifts += s.lift;
        }
        if (coaster_ride_laps(&ride) < 1) fail_msg("seed %d: classic made no lap in 120 s", (int)seed);
        assert_int_equal(lifts, 0);
        d.classic = COASTER_CLASSIC_BANDS;
        coaster_ride_init(&ride, &tr, &d, NULL);
        assert_int_equal(coaster_ride_classic_rule(&ride), COASTER_CLASSIC_BANDS);
        for (i = 0; i < 60L * 600 && coaster_ride_laps(&ride) < 1; i++) {
            step(&s);
            lifts += s.lift;
            assert_true(s.speed >= 1.4f);
        }
        if (coaster_ride_laps(&ride) < 1) fail_msg("seed %d: classic bands made no lap in 600 s", (int)seed);
        assert_true(lifts > 0); /* the report's bands alone would have stalled: the fallback carried it */
    }
    /* the default track never needs it: the bands alone get round */
    load_default(&tr);
    d.classic = COASTER_CLASSIC_AUTO;
    coaster_ride_init(&ride, &tr, &d, NULL);
    assert_int_equal(coaster_ride_classic_rule(&ride), COASTER_CLASSIC_BANDS);
    {
        coaster_ride_state s;
        long lifts = 0;
        while (coaster_ride_laps(&ride) < 2) { step(&s); lifts += s.lift; }
        assert_int_equal(lifts, 0);
    }
}

static void high_rates_neither_stall_nor_drift(void **state)
{
    coaster_ride_desc d = {0};
    static const float rates[] = {60, 240, 1000, 10000, 100000};
    double lap[5], covered;
    long i, n;
    int r;
    (void)state;
    make_circle(&tr, 50.0f, 2.0f); /* 314 m */
    d.mode = COASTER_MODE_CONSTANT;
    d.rate = 100000;
    coaster_ride_init(&ride, &tr, &d, NULL);
    n = 400L * 100000;
    for (i = 0; i < n; i++) coaster_ride_tick(&ride, &tr, NULL);
    covered = ride_covered(&ride, &tr);
    assert_float_equal(covered, 4000.0, 0.01);
    /* physics lap time on the default track converges as the rate rises */
    load_default(&tr);
    for (r = 0; r < 5; r++) {
        memset(&d, 0, sizeof d);
        d.rate = rates[r];
        coaster_ride_init(&ride, &tr, &d, NULL);
        for (i = 0; coaster_ride_laps(&ride) < 1; i++) coaster_ride_tick(&ride, &tr, NULL);
        lap[r] = (double)i / rates[r];
    }
    print_message("lap times at 60/240/1k/10k/100k Hz: %.4f %.4f %.4f %.4f %.4f s\n", lap[0], lap[1], lap[2], lap[3], lap[4]);
    for (r = 0; r < 3; r++) assert_true(fabs(lap[r] - lap[4]) >= fabs(lap[r + 1] - lap[4]) - 2.0 / rates[r + 1]);
    assert_true(fabs(lap[3] - lap[4]) < 0.01);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(default_lift_is_level),
        cmocka_unit_test(default_ride_banks_into_its_turns),
        cmocka_unit_test(nearly_planar_loop),
        cmocka_unit_test(bank_lines_fix_the_roll),
        cmocka_unit_test(bank_line_errors),
        cmocka_unit_test(random_layouts),
        cmocka_unit_test(random_tracks_are_pinned),
        cmocka_unit_test(classic_never_sticks),
        cmocka_unit_test(high_rates_neither_stall_nor_drift),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
