/* number.c - float to decimal text without the C locale (a user's setlocale must not change
 * what a track file means) and without stdio; decimal.c reads it back. */
#include <math.h>
#include "internal.h"

/* v / 10 in shifts and adds (Hacker's Delight's divu10, 64-bit where long is): a core without a
 * divide instruction (the Cortex-M0) links no division routine for it. The estimate is low by
 * at most one; the remainder mends it. */
static unsigned long div10(unsigned long v, unsigned *rem)
{
    unsigned long q = (v >> 1) + (v >> 2), r;
    q += q >> 4;
    q += q >> 8;
    q += q >> 16;
    if (sizeof q > 4) q += q >> 16 >> 16;
    q >>= 3;
    r = v - ((q << 3) + (q << 1));
    while (r > 9) { q++; r -= 10; }
    *rem = (unsigned)r;
    return q;
}

size_t coaster_priv_digits(char *out, unsigned long v, int width)
{
    size_t k = 0, i, w = width < 0 ? 0 : width > 20 ? 20 : (size_t)width; /* 20: 2^64's digits */
    char rev[24];
    do {
        unsigned r;
        v = div10(v, &r);
        rev[k++] = (char)('0' + r);
    } while (v && k < 20);
    while (k < w) rev[k++] = '0';
    for (i = 0; i < k; i++) out[i] = rev[k - 1 - i];
    return k;
}
#define put_digits coaster_priv_digits

/* %.{prec}g-like rendering of a finite float into tmp (no NUL); returns length. */
static size_t render(float f, int prec, char *tmp)
{
    double v = f, p = 1.0;
    int e10 = 0, k;
    unsigned long m;
    size_t n = 0;
    char dig[24];
    size_t nd;
    if (v < 0) { tmp[n++] = '-'; v = -v; }
    if (v == 0.0) { tmp[n++] = '0'; return n; }
    while (v >= 10.0) { v /= 10.0; e10++; }
    while (v < 1.0) { v *= 10.0; e10--; }
    for (k = 1; k < prec; k++) p *= 10.0;
    m = (unsigned long)(v * p + 0.5);
    if ((double)m >= p * 10.0) { m /= 10; e10++; }
    nd = put_digits(dig, m, prec);
    while (nd > 1 && dig[nd - 1] == '0') nd--; /* trailing zeros carry nothing */
    if (e10 >= -5 && e10 < 9) {
        if (e10 < 0) {
            tmp[n++] = '0'; tmp[n++] = '.';
            for (k = -1; k > e10; k--) tmp[n++] = '0';
            for (k = 0; k < (int)nd; k++) tmp[n++] = dig[k];
        } else {
            for (k = 0; k <= e10; k++) tmp[n++] = k < (int)nd ? dig[k] : '0';
            if ((int)nd > e10 + 1) {
                tmp[n++] = '.';
                for (k = e10 + 1; k < (int)nd; k++) tmp[n++] = dig[k];
            }
        }
    } else {
        tmp[n++] = dig[0];
        if (nd > 1) { tmp[n++] = '.'; for (k = 1; k < (int)nd; k++) tmp[n++] = dig[k]; }
        tmp[n++] = 'e';
        if (e10 < 0) { tmp[n++] = '-'; e10 = -e10; }
        n += put_digits(tmp + n, (unsigned long)e10, 1);
    }
    return n;
}

/* The shortest rendering (up to 9 digits) that reads back as the same float. */
size_t coaster_priv_format_float(float f, char *buf, size_t size)
{
    char tmp[40];
    size_t n = 0, i;
    int prec;
    for (prec = 1; prec <= 9; prec++) {
        float back;
        n = render(f, prec, tmp);
        if (coaster_priv_parse_number(tmp, n, &back) && back == f) break;
    }
    for (i = 0; i < n && i + 1 < size; i++) buf[i] = tmp[i];
    if (size) buf[i < size ? i : size - 1] = '\0';
    return n;
}
