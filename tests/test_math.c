/* test_math.c - the library's own square root (used on cores without an FPU) gives the IEEE
 * result bit for bit: exhaustively over [1, 4) (every mantissa, both exponent parities) and
 * on a million random bit patterns, subnormals, zeros, infinities and NaNs included. */
#include "helpers.h"

float coaster_priv_sqrtf(float x); /* lib/trig.c, private */

static int same(float a, float b)
{
    return memcmp(&a, &b, sizeof a) == 0 || (a != a && b != b);
}

static float from_bits(uint32_t u)
{
    float f;
    memcpy(&f, &u, sizeof f);
    return f;
}

static void sqrt_is_ieee_on_every_mantissa(void **state)
{
    uint32_t u, bad = 0;
    (void)state;
    for (u = 0x3f800000u; u < 0x40800000u; u++) /* [1, 4) */
        bad += !same(coaster_priv_sqrtf(from_bits(u)), sqrtf(from_bits(u)));
    assert_int_equal(bad, 0);
}

static void sqrt_is_ieee_everywhere(void **state)
{
    static const uint32_t edge[] = {0, 0x80000000u, 1, 0x007fffffu, 0x00800000u, 0x7f7fffffu, 0x7f800000u,
                                    0xff800000u, 0x7fc00000u, 0xbf800000u, 0x80000001u};
    uint32_t seed = 1, i, bad = 0;
    (void)state;
    for (i = 0; i < sizeof edge / sizeof edge[0]; i++) bad += !same(coaster_priv_sqrtf(from_bits(edge[i])), sqrtf(from_bits(edge[i])));
    for (i = 0; i < 1000000; i++) {
        uint32_t u;
        seed = seed * 1664525u + 1013904223u;
        u = seed ^ (seed >> 13) * 2654435761u;
        if (i & 1) u &= 0x00ffffffu; /* half of them tiny: subnormals and small normals */
        bad += !same(coaster_priv_sqrtf(from_bits(u)), sqrtf(from_bits(u)));
    }
    assert_int_equal(bad, 0);
}

int main(void)
{
    const struct CMUnitTest tests[] = {
        cmocka_unit_test(sqrt_is_ieee_on_every_mantissa),
        cmocka_unit_test(sqrt_is_ieee_everywhere),
    };
    return cmocka_run_group_tests(tests, NULL, NULL);
}
