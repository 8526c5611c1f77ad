/* number.c - decimal text <-> float without the C locale (a user's setlocale
 * must not change what a track file means) and without stdio. */
#include <math.h>
#include "internal.h"

/* Strict: [+-] digits [. digits] [(e|E) [+-] digits], at least one digit in
 * the mantissa, the whole span consumed. Returns 1 on success. */
int coaster_priv_parse_number(const char *s, size_t n, double *out)
{
    size_t i = 0;
    int neg = 0, digits = 0, exp = 0, eneg = 0, edigits = 0, scale = 0;
    double m = 0.0;
    if (i < n && (s[i] == '+' || s[i] == '-')) neg = s[i++] == '-';
    for (; i < n && s[i] >= '0' && s[i] <= '9'; i++, digits++) {
        if (m < 1e17) m = m * 10.0 + (s[i] - '0'); else scale++;
    }
    if (i < n && s[i] == '.') {
        for (i++; i < n && s[i] >= '0' && s[i] <= '9'; i++, digits++)
            if (m < 1e17) { m = m * 10.0 + (s[i] - '0'); scale--; }
    }
    if (!digits) return 0;
    if (i < n && (s[i] == 'e' || s[i] == 'E')) {
        i++;
        if (i < n && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
        for (; i < n && s[i] >= '0' && s[i] <= '9'; i++, edigits++)
            if (exp < 100000) exp = exp * 10 + (s[i] - '0');
        if (!edigits) return 0;
    }
    if (i != n) return 0;
    exp = (eneg ? -exp : exp) + scale;
    if (m == 0.0) { *out = neg ? -0.0 : 0.0; return 1; }
    if (exp > 400) { *out = neg ? -HUGE_VAL : HUGE_VAL; return 1; }
    if (exp < -400) { *out = neg ? -0.0 : 0.0; return 1; }
    {
        /* exact powers of ten up to 1e22 keep the common cases correctly rounded */
        double p = 1.0, b = 10.0;
        int e = exp < 0 ? -exp : exp;
        while (e) { if (e & 1) p *= b; b *= b; e >>= 1; }
        m = exp < 0 ? m / p : m * p;
    }
    *out = neg ? -m : m;
    return 1;
}

size_t coaster_priv_digits(char *out, unsigned long v, int width)
{
    size_t k = 0;
    char rev[24];
    int i;
    do { rev[k++] = (char)('0' + v % 10); v /= 10; } while (v && k < sizeof rev);
    while ((int)k < width && k < sizeof rev) rev[k++] = '0';
    for (i = 0; i < (int)k; i++) out[i] = rev[k - 1 - i];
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
        double back;
        n = render(f, prec, tmp);
        if (coaster_priv_parse_number(tmp, n, &back) && (float)back == f) break;
    }
    for (i = 0; i < n && i + 1 < size; i++) buf[i] = tmp[i];
    if (size) buf[i < size ? i : size - 1] = '\0';
    return n;
}
