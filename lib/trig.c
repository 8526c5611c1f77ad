/* trig.c - sine, cosine and arctangent from + - * / only (and a square root for cores
 * without an FPU, in integers), so a frame, a bank
 * angle or a random track comes out bit-identical on every IEEE-754 target
 * (glibc, newlib and others round their libm differently). Accuracy, measured
 * against libm in double: sine and cosine within 2e-7 absolute for |x| <= 1e3,
 * arctangent within 3.2e-7 rad. */
#include "internal.h"

#define PI_F 3.14159265358979f

/* |r| <= pi/4: Taylor series to r^9 / r^10 (remainders below 2e-9). */
static float sin_poly(float r)
{
    float r2 = r * r;
    return r + r * r2 * (-1.0f / 6 + r2 * (1.0f / 120 + r2 * (-1.0f / 5040 + r2 * (1.0f / 362880))));
}
static float cos_poly(float r)
{
    float r2 = r * r;
    return 1.0f + r2 * (-0.5f + r2 * (1.0f / 24 + r2 * (-1.0f / 720 + r2 * (1.0f / 40320 - r2 * (1.0f / 3628800)))));
}

void coaster_priv_sincos(float x, float *s, float *c)
{
    float q, r, sr, cr;
    long k;
    if (!f_finite(x) || x > 1e6f || x < -1e6f) { *s = 0.0f; *c = 1.0f; return; }
    /* x = k * pi/2 + r, the remainder in double (exact enough for |x| <= 1e6; IEEE double
     * arithmetic is the same on every target, so this stays deterministic) */
    q = x * (2.0f / PI_F);
    k = (long)(q >= 0.0f ? q + 0.5f : q - 0.5f);
    r = (float)((double)x - (double)k * 1.5707963267948966);
    sr = sin_poly(r);
    cr = cos_poly(r);
    switch (k & 3) {
    case 0: *s = sr; *c = cr; break;
    case 1: *s = cr; *c = -sr; break;
    case 2: *s = -sr; *c = -cr; break;
    default: *s = -cr; *c = sr; break;
    }
}

/* atan for 0 <= z <= 1: reduced to |u| <= tan(pi/12), then a series to u^15. */
static float atan_unit(float z)
{
    const float sqrt3 = 1.7320508075688772f, tan15 = 0.2679491924311227f;
    float base = 0.0f, u = z, u2;
    if (z > tan15) { base = PI_F / 6.0f; u = (z * sqrt3 - 1.0f) / (z + sqrt3); }
    u2 = u * u;
    return base + u + u * u2 * (-1.0f / 3 + u2 * (1.0f / 5 + u2 * (-1.0f / 7 + u2 * (1.0f / 9 + u2 * (-1.0f / 11 +
                                 u2 * (1.0f / 13 - u2 * (1.0f / 15)))))));
}

float coaster_priv_atan2(float y, float x)
{
    float ax = x < 0.0f ? -x : x, ay = y < 0.0f ? -y : y, a;
    if (!(ax > 0.0f) && !(ay > 0.0f)) return 0.0f;
    if (!f_finite(ax) || !f_finite(ay)) return 0.0f;
    a = ay <= ax ? atan_unit(ay / ax) : PI_F * 0.5f - atan_unit(ax / ay);
    if (x < 0.0f) a = PI_F - a;
    return y < 0.0f ? -a : a;
}

/* Bit by bit, two result bits an iteration (the classic method of fdlibm's e_sqrtf), rounded
 * to nearest even from the remainder: the IEEE result, in integer operations only. */
float coaster_priv_sqrtf(float x)
{
    uint32_t ix, q = 0, s = 0, r = 0x01000000u, t;
    int m;
    memcpy(&ix, &x, sizeof ix);
    if ((ix & 0x7fffffffu) == 0 || ix == 0x7f800000u || (ix & 0x7fffffffu) > 0x7f800000u) return x; /* +-0, inf, NaN */
    if (ix >> 31) return (x - x) / (x - x);                                                      /* negative: NaN */
    m = (int)(ix >> 23);
    if (m == 0) { /* subnormal */
        while (!(ix & 0x00800000u)) { ix <<= 1; m--; }
        m++;
    }
    m -= 127;
    ix = (ix & 0x007fffffu) | 0x00800000u;
    if (m & 1) ix += ix; /* odd exponent: double the mantissa */
    m = (m - (m & 1)) / 2;
    ix += ix;
    while (r) {
        t = s + r;
        if (t <= ix) { s = t + r; ix -= t; q += r; }
        ix += ix;
        r >>= 1;
    }
    if (ix) q += q & 1u; /* round to nearest, ties to even */
    ix = (q >> 1) + 0x3f000000u + ((uint32_t)m << 23);
    memcpy(&x, &ix, sizeof x);
    return x;
}
