/* test_parse.c - the track format: what is accepted, every rejection class with
 * its line, the destination untouched on failure, exact round trip. */
#include "helpers.h"

static coaster_track tr, before;

static coaster_result parse(const char *text, size_t len, coaster_status *st)
{
    return coaster_track_parse(&tr, "t.txt", text, len, st);
}
#define PARSE(s, st) parse(s, sizeof(s) - 1, st)

static void accepts_variants(void **state)
{
    static const char text[] =
        "\xEF\xBB\xBF# a comment\r\n"
        "\r\n"
        "lift 3.5\r\n"
        "0,1,0\r\n"
        "1.5\t2e1  -3   # trailing comment\r\n"
        "+2, .5, 5.\r\n"
        "3 1 0\r\n"
        "lift\n"
        "3 1 0\n4 1 1\n5 1 2\n0 1 0";
    coaster_status st;
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(PARSE(text, &st), COASTER_OK);
    assert_int_equal(tr.count, 2);
    assert_int_equal(tr.lift[0], 1);
    assert_float_equal(tr.lift_speed[0], 3.5, 0);
    assert_int_equal(tr.lift[1], 1);
    assert_float_equal(tr.lift_speed[1], 0, 0);
    assert_float_equal(tr.cp[0][1].y, 20.0, 0);
    assert_float_equal(tr.cp[0][1].z, -3.0, 0);
    assert_float_equal(tr.cp[0][2].y, 0.5, 0);
    assert_float_equal(tr.cp[0][2].z, 5.0, 0);
    assert_float_equal(tr.cp[1][3].x, 0.0, 0);
    assert_int_equal(tr.src_line[1], 9); /* its first point, not the `lift` line before it */
    /* a second file appends */
    assert_int_equal(PARSE("1 1 1\n2 2 2\n3 3 3\n4 4 4\n", &st), COASTER_OK);
    assert_int_equal(tr.count, 3);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_OK);
}

typedef struct bad { const char *text; size_t len; int line; coaster_result code; const char *needle; } bad;

static void rejects_with_line(void **state)
{
    static char longline[COASTER_MAX_LINE + 20];
    static char toomany[TEST_DEFAULT_SEGMENTS * 4 * 8 + 64];
    static const char nul[] = "0 0 0\n1 1\0 1\n";
    bad cases[40];
    int n = 0, i;
    (void)state;
    memset(longline, ' ', sizeof longline);
    memcpy(longline, "0 0 0\n1", 7);
    longline[sizeof longline - 1] = '\0';
    toomany[0] = '\0';
    for (i = 0; i < (TEST_DEFAULT_SEGMENTS + 1) * 4; i++) strcat(toomany, "1 2 3\n");
#define CASE(t, l, c, s) do { cases[n].text = t; cases[n].len = strlen(t); cases[n].line = l; cases[n].code = c; cases[n].needle = s; n++; } while (0)
    CASE("0 0 0\n1 x 1\n", 2, COASTER_EPARSE, "not a number");
    CASE("0 0 0\n\n1 nan 1\n", 3, COASTER_EPARSE, "not a number");
    CASE("0 0 0\n1 1 inf\n", 2, COASTER_EPARSE, "not a number");
    CASE("0 0 0\n1 1 1e39\n", 2, COASTER_ERANGE, "beyond 1e6");
    CASE("0 0 0\n1 1 1e400\n", 2, COASTER_ERANGE, "out of range"); /* finite digits that overflow */
    CASE("0 0 0\n1,,2,3\n", 2, COASTER_EPARSE, "empty field");
    CASE("0 0 0\n1,2,3,\n", 2, COASTER_EPARSE, "empty field");
    CASE("0 0 0\n,1,2,3\n", 2, COASTER_EPARSE, "empty field");
    CASE("0 0 0\n1 -1000001 0\n", 2, COASTER_ERANGE, "beyond 1e6");
    CASE("0 0 0\n1 1\n", 2, COASTER_EPARSE, "found 2");
    CASE("0 0 0\n1 1 1 1\n", 2, COASTER_EPARSE, "found 4");
    CASE("# x\n0 0 0\n1 1 1\n2 2 2\n3 3 3\n4 4 4\n5 5 5\n", 6, COASTER_EPARSE, "2 of 4");
    CASE("", 1, COASTER_EEMPTY, "no control points");
    CASE("# only a comment\n\n", 2, COASTER_EEMPTY, "no control points");
    CASE("0 0 0\nlift\n1 1 1\n", 2, COASTER_EPARSE, "inside a segment");
    CASE("lift -2\n", 1, COASTER_ERANGE, "lift speed");
    CASE("lfit\n0 0 0\n", 1, COASTER_EPARSE, "unknown keyword 'lfit' (expected x y z, or lift, bank, brake, station, launch)");
    CASE("0 0 0\n1 x2 1\n", 2, COASTER_EPARSE, "not a number in field 2: 'x2'");
    CASE("0 0 0\n7\n", 2, COASTER_EPARSE, "found 1 field");
    CASE("0 0 0\ninf 1 1\n", 2, COASTER_EPARSE, "not a number in field 1");
    CASE("brake 0\n0 0 0\n", 1, COASTER_ERANGE, "section speed");
    CASE("brake 2 from 1.5\n", 1, COASTER_ERANGE, "t must be in");
    CASE("brake 2 from 0.6 to 0.4\n", 1, COASTER_ERANGE, "before its 'to'");
    CASE("station 1.5 upto 0.2\n", 1, COASTER_EPARSE, "expected 'from T'");
    CASE("station to\n", 1, COASTER_EPARSE, "'to' needs");
    CASE("launch\n", 1, COASTER_EPARSE, "'launch' needs a speed");
    CASE("brake to 0.5\nstation from 0.4\n", 2, COASTER_EPARSE, "overlap");
    CASE("brake to 0.3\nbrake from 0.4 to 0.5\nstation from 0.6\n", 3, COASTER_ECAPACITY, "sections in one segment");
    CASE("0 0 0\nbrake\n1 1 1\n", 2, COASTER_EPARSE, "inside a segment");
    CASE("0 0 0\n1 1 1\n2 2 2\n3 3 3\nstation\n", 5, COASTER_EPARSE, "not followed by a segment");
    CASE(longline, 2, COASTER_EPARSE, "longer than");
    /* the destination (32 segments at most: load_default's) already holds the default track's 3 */
    CASE(toomany, 4 * (TEST_DEFAULT_SEGMENTS - 3) + 1, COASTER_ECAPACITY, "the track holds 32 segments at most");
    for (i = 0; i < n; i++) {
        coaster_status st;
        load_default(&tr);
        track_dup(&before, &tr);
        assert_int_equal(parse(cases[i].text, cases[i].len, &st), cases[i].code);
        if (st.line != cases[i].line || !strstr(st.message, cases[i].needle))
            fail_msg("case %d: line %d (want %d), message '%s' (want '%s')", i, st.line, cases[i].line,
                     st.message, cases[i].needle);
        assert_null(strstr(st.message, "t.txt")); /* the place is st.line; the program names its file */
        assert_int_equal(st.what, 0);
        assert_null(strchr(st.message, '\n'));
        assert_same_track(&tr, &before); /* untouched */
    }
    {
        coaster_status st;
        load_default(&tr);
        track_dup(&before, &tr);
        assert_int_equal(parse(nul, sizeof nul - 1, &st), COASTER_EPARSE);
        assert_int_equal(st.line, 2);
        assert_non_null(strstr(st.message, "NUL"));
        assert_same_track(&tr, &before);
    }
}

/* The message says what, the status where: no "name:line:" to cut off, whatever the name. */
static void long_names_keep_their_end(void **state)
{
    static const char name[] = "/a/very/long/directory/name/that/goes/on/and/on/for/ever/and/ever/my-track.txt";
    coaster_status st;
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(coaster_track_parse(&tr, name, "0 0 0\n1 2\n", 10, &st), COASTER_EPARSE);
    assert_int_equal(st.line, 2);
    assert_int_equal(st.what, 0);
    assert_string_equal(st.message, "expected 3 numbers (x y z), found 2 fields");
}

static void rejects_zero_length_track(void **state)
{
    coaster_status st;
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(PARSE("\n5 5 5\n5 5 5\n5 5 5\n5 5 5\n", &st), COASTER_OK);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, &st), COASTER_EZEROLEN);
    assert_int_equal(st.line, 2);
}

static void round_trip_exact(void **state)
{
    static char buf[65536];
    static coaster_track back;
    uint32_t s = 99;
    size_t n;
    int i, k;
    (void)state;
    track_new(&tr, 0);
    for (i = 0; i < 10; i++) {
        coaster_vec3 cp[4];
        for (k = 0; k < 4; k++) {
            cp[k].x = (test_rand(&s) - 0.5f) * 2e6f * (k == 1 ? 1e-6f : 1.0f);
            cp[k].y = (test_rand(&s) - 0.5f) * 3.0f;
            cp[k].z = (test_rand(&s) - 0.5f) * 1e-3f;
        }
        assert_int_equal(coaster_track_add_segment(&tr, cp, i % 3 == 0, i == 3 ? 4.25f : 0.0f, NULL), COASTER_OK);
    }
    assert_int_equal(coaster_track_format(&tr, buf, sizeof buf, &n, NULL), COASTER_OK);
    assert_int_equal(strlen(buf), n);
    track_new(&back, 0);
    assert_int_equal(coaster_track_parse(&back, "fmt", buf, n, NULL), COASTER_OK);
    assert_int_equal(back.count, tr.count);
    for (i = 0; i < tr.count; i++) {
        assert_memory_equal(back.cp[i], tr.cp[i], sizeof tr.cp[i]);
        assert_int_equal(back.lift[i], tr.lift[i]);
        assert_memory_equal(&back.lift_speed[i], &tr.lift_speed[i], sizeof(float));
    }
    /* a small buffer truncates safely and says so */
    {
        char small[32];
        size_t need;
        memset(small, 'x', sizeof small);
        assert_int_equal(coaster_track_format(&tr, small, sizeof small, &need, NULL), COASTER_ESPACE);
        assert_int_equal(need, n);
        assert_int_equal(small[sizeof small - 1], '\0');
    }
    /* the default track too; and plain numbers stay plain */
    load_default(&tr);
    assert_int_equal(coaster_track_format(&tr, buf, sizeof buf, &n, NULL), COASTER_OK);
    assert_non_null(strstr(buf, "\n-20 1 0\n"));
    assert_non_null(strstr(buf, "lift\n"));
}

/* The line limit counts the line's text, not its line end: 256 bytes pass with LF and CRLF. */
static void line_limit_ignores_line_ends(void **state)
{
    static char lf[600], crlf[600], over[600];
    char line[COASTER_MAX_LINE + 2];
    coaster_track t;
    coaster_status st;
    (void)state;
    memset(line, ' ', sizeof line);
    memcpy(line, "1 2 3", 5);
    line[COASTER_MAX_LINE] = '\0'; /* exactly COASTER_MAX_LINE bytes */
    snprintf(lf, sizeof lf, "%s\n0 0 1\n0 1 1\n1 1 1\n", line);
    snprintf(crlf, sizeof crlf, "%s\r\n0 0 1\r\n0 1 1\r\n1 1 1\r\n", line);
    snprintf(over, sizeof over, "%s \r\n0 0 1\r\n0 1 1\r\n1 1 1\r\n", line);
    track_new(&t, 0);
    assert_int_equal(coaster_track_parse(&t, "lf", lf, strlen(lf), &st), COASTER_OK);
    assert_int_equal(coaster_track_parse(&t, "crlf", crlf, strlen(crlf), &st), COASTER_OK);
    assert_int_equal(coaster_track_parse(&t, "over", over, strlen(over), &st), COASTER_EPARSE);
    assert_int_equal(st.line, 1);
    assert_true(strncmp(st.message, "line longer than", 16) == 0);
}

/* Section lines: parsed with their defaults, written back the same, carried through a morph's
 * split halves, and the rule a ride applies. */
static void sections_parse_format_and_morph(void **state)
{
    static const char text[] =
        "station to 0.25\nlift\n0 0 0\n10 0 0\n20 5 0\n30 5 0\n"
        "brake 3.5 from 0.5\n30 5 0\n40 5 10\n40 0 30\n30 0 40\n"
        "launch 20 from 0.1 to 0.9\nstation 1 from 0.95\n30 0 40\n10 0 40\n-10 0 20\n0 0 0\n";
    static coaster_track back, other;
    static coaster_morph m;
    char buf[4096];
    float sp;
    int k;
    (void)state;
    track_new(&tr, 0);
    assert_int_equal(coaster_track_parse(&tr, "s.txt", text, sizeof text - 1, NULL), COASTER_OK);
    coaster_track_close(&tr, NULL);
    assert_int_equal(coaster_track_build(&tr, NULL), COASTER_OK);
    assert_int_equal(tr.section[0][0].kind, COASTER_SECTION_STATION);
    { /* keywords in any case */
        static const char upper[] = "LIFT\nStation 2 TO 0.5\n0 0 0\n1 0 0\n2 0 0\n3 0 0\n";
        track_new(&back, 0);
        assert_int_equal(coaster_track_parse(&back, "u.txt", upper, sizeof upper - 1, NULL), COASTER_OK);
        assert_int_equal(back.lift[0], 1);
        assert_int_equal(back.section[0][0].kind, COASTER_SECTION_STATION);
        assert_float_equal(back.section[0][0].to, 0.5f, 0);
    }
    /* a segment's line is its first point's, not the lift or section line before it */
    assert_int_equal(tr.src_line[0], 3);
    assert_int_equal(tr.src_line[1], 8);
    {
        coaster_joint jt;
        assert_int_equal(coaster_track_joint(&tr, 2, &jt, NULL), COASTER_OK);
        assert_int_equal(jt.line, 14);
    }
    assert_float_equal(tr.section[0][0].to, 0.25f, 0);
    assert_int_equal(coaster_track_section_at(&tr, 0, 0.1f, &sp), COASTER_SECTION_STATION);
    assert_float_equal(sp, COASTER_STATION_SPEED, 0);
    assert_int_equal(coaster_track_section_at(&tr, 0, 0.3f, &sp), COASTER_SECTION_NONE); /* the chain's */
    assert_int_equal(coaster_track_section_at(&tr, 1, 0.49f, NULL), COASTER_SECTION_NONE);
    assert_int_equal(coaster_track_section_at(&tr, 1, 0.5f, &sp), COASTER_SECTION_BRAKE);
    assert_float_equal(sp, 3.5f, 0);
    assert_int_equal(coaster_track_section_at(&tr, 1, 1.0f, NULL), COASTER_SECTION_BRAKE);
    assert_int_equal(coaster_track_section_at(&tr, 2, 0.5f, &sp), COASTER_SECTION_LAUNCH);
    assert_float_equal(sp, 20.0f, 0);
    assert_int_equal(coaster_track_section_at(&tr, 2, 0.97f, &sp), COASTER_SECTION_STATION);
    assert_string_equal(coaster_section_name(COASTER_SECTION_BRAKE), "brake");
    /* written back and read again: the same sections, bit for bit */
    assert_int_equal(coaster_track_format(&tr, buf, sizeof buf, NULL, NULL), COASTER_OK);
    assert_non_null(strstr(buf, "brake 3.5 from 0.5\n"));
    assert_non_null(strstr(buf, "launch 20 from 0.1 to 0.9\n"));
    track_new(&back, 0);
    assert_int_equal(coaster_track_parse(&back, "b.txt", buf, strlen(buf), NULL), COASTER_OK);
    assert_memory_equal(back.section, tr.section, sizeof(tr.section[0]) * 3);
    /* a morph onto a 6-segment track splits this one: each half keeps its part of the sections */
    make_circle(&other, 20.0f, 3.0f);
    for (k = 0; k < 2; k++) {
        memcpy(other.cp[other.count], other.cp[k], sizeof other.cp[0]);
        other.count++;
    }
    coaster_track_close(&other, NULL);
    assert_int_equal(coaster_track_build(&other, NULL), COASTER_OK);
    assert_int_equal(morph_start(&m, &other, &tr, 1.0f, NULL), COASTER_OK);
    track_dup(&back, &tr);
    assert_int_equal(coaster_morph_advance(&m, &back, 0.9f, NULL, NULL), COASTER_OK);
    for (k = 0; k < back.count; k++) {
        int j;
        for (j = 0; j < COASTER_SECTIONS; j++)
            if (back.section[k][j].kind) assert_true(back.section[k][j].from < back.section[k][j].to);
    }
    assert_int_equal(coaster_morph_advance(&m, &back, 0.2f, NULL, NULL), COASTER_OK);
    assert_int_equal(back.count, 3);
    assert_memory_equal(back.section, tr.section, sizeof(tr.section[0]) * 3);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(line_limit_ignores_line_ends),
        cmocka_unit_test(accepts_variants),
        cmocka_unit_test(rejects_with_line),
        cmocka_unit_test(long_names_keep_their_end),
        cmocka_unit_test(rejects_zero_length_track),
        cmocka_unit_test(round_trip_exact),
        cmocka_unit_test(sections_parse_format_and_morph),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
