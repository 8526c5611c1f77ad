/* test_decimal.c - the track format's number reader (lib/decimal.c: float and integer arithmetic
 * only) gives the correctly rounded float, the same as glibc's strtof: on every float the
 * formatter writes, on random decimal text of every length and scale, and on the hardest case,
 * text exactly halfway between two floats (ties to even) or a digit either side of it. */
#include <stdlib.h>
#include "helpers.h"

int coaster_priv_parse_number(const char *s, size_t n, float *out); /* lib/decimal.c, private */
size_t coaster_priv_format_float(float f, char *buf, size_t size);  /* lib/number.c, private */

static uint32_t rng = 12345;
static uint32_t next(void)
{
    rng ^= rng << 13;
    rng ^= rng >> 17;
    rng ^= rng << 5;
    return rng;
}

static int agrees(const char *text)
{
    float ours = -1.0f, ref = strtof(text, NULL);
    if (!coaster_priv_parse_number(text, strlen(text), &ours)) return 0;
    if (memcmp(&ours, &ref, sizeof ours) != 0) printf("  %s: ours %a, strtof %a\n", text, ours, ref);
    return memcmp(&ours, &ref, sizeof ours) == 0;
}

static void formatter_output_reads_back(void **state)
{
    int i, bad = 0;
    (void)state;
    for (i = 0; i < 300000; i++) {
        uint32_t u = next();
        float f, back;
        char buf[40];
        size_t n;
        memcpy(&f, &u, sizeof f);
        if (f != f || f - f != 0.0f) continue; /* not finite */
        n = coaster_priv_format_float(f, buf, sizeof buf);
        bad += !(coaster_priv_parse_number(buf, n, &back) && memcmp(&back, &f, sizeof f) == 0);
        bad += !agrees(buf);
    }
    assert_int_equal(bad, 0);
}

static void random_text_agrees_with_strtof(void **state)
{
    int i, bad = 0;
    (void)state;
    for (i = 0; i < 300000; i++) {
        char t[64];
        int k = 0, nd = 1 + (int)(next() % 19), point = (int)(next() % (unsigned)(nd + 1)), d;
        if (next() & 1) t[k++] = '-';
        for (d = 0; d < nd; d++) {
            if (d == point && d > 0) t[k++] = '.';
            t[k++] = (char)('0' + (next() % 10));
        }
        if (next() % 3) k += sprintf(t + k, "e%d", (int)(next() % 110) - 65);
        t[k] = '\0';
        bad += !agrees(t);
    }
    assert_int_equal(bad, 0);
}

/* Significant digits of a decimal text. */
static int significant(const char *t)
{
    int n = 0, lead = 1;
    for (; *t && *t != 'e'; t++) {
        if (*t < '0' || *t > '9') continue;
        if (*t != '0') lead = 0;
        n += !lead;
    }
    return n;
}

/* The midpoint of two neighbouring floats is a double; printed in full it is exact. Those of up
 * to 19 significant digits must round to even exactly, a digit more either way to the side. */
static void halfway_cases_round_to_even(void **state)
{
    int i, bad = 0, tried = 0;
    (void)state;
    for (i = 0; i < 400000; i++) {
        uint32_t u = next() & 0x7f7fffffu;
        float a, b;
        char t[96];
        int n;
        memcpy(&a, &u, sizeof a);
        b = nextafterf(a, INFINITY);
        n = sprintf(t, "%.60g", ((double)a + (double)b) / 2);
        if (significant(t) > 18) continue;
        tried++;
        bad += !agrees(t);
        if (strchr(t, 'e') == NULL && strchr(t, '.') != NULL) { /* a digit beyond the midpoint, up and down */
            t[n] = '1'; t[n + 1] = '\0';
            bad += !agrees(t);
        }
    }
    bad += !agrees("16777217") + !agrees("16777219") + !agrees("1.4012984643e-45") + !agrees("7.006492321624085e-46") +
           !agrees("7.006492321624086e-46") + !agrees("3.4028235677973366e38") + !agrees("3.4028236e38") +
           !agrees("1.401298464324817070923729583289916e-45") + !agrees("-0");
    printf("halfway cases tried: %d\n", tried);
    assert_true(tried > 20000);
    assert_int_equal(bad, 0);
}

static void malformed_text_is_refused(void **state)
{
    static const char *bad[] = {"", "-", "+", ".", "e5", "1e", "1e+", "1.2.3", "1x", " 1", "1 ", "--1", "0x10", "inf", "nan", "1e5.0"};
    size_t i;
    float v;
    (void)state;
    for (i = 0; i < sizeof bad / sizeof bad[0]; i++) assert_int_equal(coaster_priv_parse_number(bad[i], strlen(bad[i]), &v), 0);
    assert_int_equal(coaster_priv_parse_number(".5", 2, &v), 1);
    assert_true(v == 0.5f);
    assert_int_equal(coaster_priv_parse_number("5.", 2, &v), 1);
    assert_true(v == 5.0f);
    { /* digits and exponent that cancel: saturation must not make 1e900000 or 1e-900000 into 1 */
        static char t[100100];
        size_t n;
        memset(t, '0', sizeof t);
        t[1] = '.';
        n = 2 + 99999;
        memcpy(t + n, "1e1000000", 9);
        assert_int_equal(coaster_priv_parse_number(t, n + 9, &v), 1);
        assert_true(v == INFINITY);
        t[0] = '1';
        memset(t + 1, '0', 100000);
        memcpy(t + 100001, "e-1000000", 9);
        assert_int_equal(coaster_priv_parse_number(t, 100010, &v), 1);
        assert_true(v == 0.0f);
    }
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(formatter_output_reads_back),
        cmocka_unit_test(random_text_agrees_with_strtof),
        cmocka_unit_test(halfway_cases_round_to_even),
        cmocka_unit_test(malformed_text_is_refused),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
