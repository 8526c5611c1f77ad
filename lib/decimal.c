/* decimal.c - decimal text to float, correctly rounded (to nearest, ties to even), in float and
 * integer arithmetic only: no locale, no stdio, and no double, so a firmware on a core without
 * a double unit links no double arithmetic for its track files. Short numbers take one exact
 * float operation; the rest an exact quotient of big integers. Exact for text of up to 19
 * significant digits (the formatter writes at most 9); of longer text the digits after the
 * 19th only say whether it is a little more, which rounds differently from the exact value
 * only within 1e-18 (relative) of a point halfway between two floats. Exponents and digit
 * counts saturate at +-2e8, beyond any use (a track line is at most COASTER_MAX_LINE bytes). */
#include "internal.h"

#define SIG 19    /* significant digits kept exactly (< 2^64); later ones only say "more" */
#define EXP_CAP 200000000 /* exponents saturate here: far past 1e38, far inside an int */
#define LIMBS 22  /* 352 bits: 10^66 shifted by 27, or a 64-bit mantissa shifted past it */

/* A big integer in 16-bit limbs: every product and carry fits 32 bits, so a core without a
 * 64-bit multiply (the Cortex-M0) calls no library routine for it. */
typedef struct big { uint16_t w[LIMBS]; } big;

static void big_set(big *a, uint64_t v)
{
    int i;
    for (i = 0; i < LIMBS; i++, v >>= 16) a->w[i] = (uint16_t)v;
}

static void big_pow10(big *a, int e) /* a *= 10^e */
{
    for (; e > 0; e -= 4) {
        uint32_t carry = 0, k = e >= 4 ? 10000u : e == 3 ? 1000u : e == 2 ? 100u : 10u;
        int i;
        for (i = 0; i < LIMBS; i++) {
            carry += a->w[i] * k;
            a->w[i] = (uint16_t)carry;
            carry >>= 16;
        }
    }
}

static int big_bits(const big *a)
{
    int i, b;
    for (i = LIMBS - 1; i >= 0; i--)
        if (a->w[i]) { for (b = 15; !(a->w[i] >> b); b--) {} return 16 * i + b + 1; }
    return 0;
}

static void big_shl(big *a, unsigned n)
{
    int i, limbs = (int)(n / 16);
    unsigned bits = n % 16;
    for (i = LIMBS - 1; i >= 0; i--) {
        uint32_t hi = i - limbs >= 0 ? a->w[i - limbs] : 0, lo = i - limbs - 1 >= 0 ? a->w[i - limbs - 1] : 0;
        a->w[i] = (uint16_t)(((hi << 16 | lo) << bits) >> 16);
    }
}

static void big_shr1(big *a)
{
    int i;
    for (i = 0; i < LIMBS; i++) a->w[i] = (uint16_t)((a->w[i] >> 1) | (i + 1 < LIMBS ? a->w[i + 1] << 15 : 0));
}

/* a -= b if a >= b; returns 1 if it did. */
static int big_sub_if(big *a, const big *b)
{
    uint32_t borrow = 0;
    int i;
    for (i = LIMBS - 1; i >= 0 && a->w[i] == b->w[i]; i--) {}
    if (i >= 0 && a->w[i] < b->w[i]) return 0;
    for (i = 0; i < LIMBS; i++) {
        uint32_t t = (uint32_t)a->w[i] - b->w[i] - borrow;
        a->w[i] = (uint16_t)t;
        borrow = t >> 31;
    }
    return 1;
}

static int big_zero(const big *a) { return big_bits(a) == 0; }

/* The float nearest m * 10^e10 (plus a little more when `more`), m > 0, from the exact
 * quotient q = floor(m 10^e10 2^s) of 26 or 27 bits and whether a remainder is left. */
static float from_quotient(uint32_t q, int s, int more)
{
    int len = 0, eu, shift;
    uint32_t mant, half, bits;
    float f;
    while (len < 32 && (q >> len)) len++;
    eu = len - 1 - s; /* value in [2^eu, 2^(eu+1)) */
    if (eu > 127) return HUGE_VALF;
    shift = eu >= -126 ? len - 24 : s - 149; /* to the ulp of the result (subnormal below 2^-126) */
    if (shift > 31) return 0.0f;             /* below half the least subnormal */
    mant = q >> shift;
    half = (q >> (shift - 1)) & 1u;
    more |= (q & ((1u << (shift - 1)) - 1u)) != 0;
    if (half && (more || (mant & 1u))) mant++;
    bits = eu >= -126 ? ((uint32_t)(eu + 126) << 23) + mant : mant; /* a carry moves the exponent */
    memcpy(&f, &bits, sizeof f);
    return f;
}

static float exact(uint64_t m, int e10, int more)
{
    big a, b;
    int s, k;
    uint32_t q = 0;
    if (e10 > 38) return HUGE_VALF; /* at least 1e39 */
    if (e10 < -66) return 0.0f;     /* below 1e-47 (m < 10^19) */
    big_set(&a, m);
    big_set(&b, 1);
    if (e10 >= 0) big_pow10(&a, e10); else big_pow10(&b, -e10);
    s = 26 + big_bits(&b) - big_bits(&a); /* a 2^s / b then has 26 or 27 bits */
    if (s >= 0) big_shl(&a, (unsigned)s); else big_shl(&b, (unsigned)-s);
    big_shl(&b, 26);
    for (k = 0; k < 27; k++) { /* restoring division: one quotient bit a step */
        q = (q << 1) | (uint32_t)big_sub_if(&a, &b);
        big_shr1(&b);
    }
    return from_quotient(q, s, more || !big_zero(&a));
}

/* Exact powers of ten in float (5^10 < 2^24). */
static const float pow10f[11] = {1e0f, 1e1f, 1e2f, 1e3f, 1e4f, 1e5f, 1e6f, 1e7f, 1e8f, 1e9f, 1e10f};

/* m = m * 10 + d. On a core without a 64-bit multiply (Thumb-1: the Cortex-M0) in two 32-bit
 * halves of 16-bit products, which the runtime's multiply routine would otherwise do; the same
 * integer either way. */
static uint64_t times10_add(uint64_t m, uint32_t d)
{
#if defined(__thumb__) && !defined(__thumb2__)
    uint32_t lo = (uint32_t)m, t = (lo & 0xffffu) * 10u + d, u = (lo >> 16) * 10u + (t >> 16);
    return ((uint64_t)((uint32_t)(m >> 32) * 10u + (u >> 16)) << 32) | (u << 16) | (t & 0xffffu);
#else
    return m * 10u + d;
#endif
}

/* The digits of [+-] digits [. digits]: the first SIG significant ones in *m, the decimal
 * exponent of m's last digit added to *e10, *more if a later digit is not 0. Returns the count
 * of digits read. */
static size_t digits(const char *s, size_t n, size_t *i, uint64_t *m, int *e10, int *more, int *nsig)
{
    size_t count = 0;
    int frac = 0;
    for (; *i < n; (*i)++) {
        char c = s[*i];
        if (c == '.' && !frac) { frac = 1; continue; }
        if (c < '0' || c > '9') break;
        count++;
        if (*nsig < SIG && (*nsig > 0 || c != '0')) {
            *m = times10_add(*m, (uint32_t)(c - '0'));
            (*nsig)++;
            *e10 -= frac;
        } else if (*nsig < SIG) {
            *e10 -= frac && *e10 > -EXP_CAP; /* a leading zero after the point */
        } else {
            *more |= c != '0';
            *e10 += !frac && *e10 < EXP_CAP; /* a dropped digit before the point scales m */
        }
    }
    return count;
}

/* Strict: [+-] digits [. digits] [(e|E) [+-] digits], at least one digit in the mantissa, the
 * whole span consumed. Returns 1 on success. */
int coaster_priv_parse_number(const char *s, size_t n, float *out)
{
    size_t i = 0;
    uint64_t m = 0;
    int neg = 0, e10 = 0, more = 0, nsig = 0, exp = 0, eneg = 0, edigits = 0;
    float v;
    if (i < n && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
    if (!digits(s, n, &i, &m, &e10, &more, &nsig)) return 0;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
        for (; i < n && s[i] >= '0' && s[i] <= '9'; i++, edigits++)
            if (exp < EXP_CAP) exp = exp * 10 + (s[i] - '0') < EXP_CAP ? exp * 10 + (s[i] - '0') : EXP_CAP;
        if (!edigits) return 0;
    }
    if (i != n) return 0;
    e10 += eneg ? -exp : exp;
    if (m == 0) v = 0.0f;
    else if (!more && m <= (1u << 24) && e10 >= -10 && e10 <= 10) /* one exact operation, rounded once; m */
        v = e10 < 0 ? (float)(int32_t)m / pow10f[-e10] : (float)(int32_t)m * pow10f[e10]; /* fits a signed int */
    else
        v = exact(m, e10, more);
    *out = neg ? -v : v;
    return 1;
}
