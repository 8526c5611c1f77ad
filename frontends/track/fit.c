/* fit.c - see fit.h. */
#include <math.h>
#include <string.h>
#include "fit.h"

#define REPARAM_ITERS 8 /* Newton reparameterisations per piece: enough to settle a smooth piece */

static void bernstein(double u, double b[4])
{
    double v = 1.0 - u;
    b[0] = v * v * v; b[1] = 3.0 * u * v * v; b[2] = 3.0 * u * u * v; b[3] = u * u * u;
}

void fit_eval(double cp[4][3], double u, double out[3])
{
    double b[4];
    int k;
    bernstein(u, b);
    for (k = 0; k < 3; k++) out[k] = b[0] * cp[0][k] + b[1] * cp[1][k] + b[2] * cp[2][k] + b[3] * cp[3][k];
}

static void derivs(double cp[4][3], double u, double d1[3], double d2[3])
{
    double v = 1.0 - u;
    int k;
    for (k = 0; k < 3; k++) {
        double a = cp[1][k] - cp[0][k], b = cp[2][k] - cp[1][k], c = cp[3][k] - cp[2][k];
        d1[k] = 3.0 * (v * v * a + 2.0 * u * v * b + u * u * c);
        d2[k] = 6.0 * (v * (b - a) + u * (c - b));
    }
}

static double dot3(const double a[3], const double b[3]) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

static double dist3(const double a[3], const double b[3])
{
    double d[3];
    d[0] = a[0] - b[0]; d[1] = a[1] - b[1]; d[2] = a[2] - b[2];
    return sqrt(dot3(d, d));
}

/* One Newton step on (B(u) - q) . B'(u) = 0, kept inside [0, 1]. */
static double newton(double cp[4][3], const double q[3], double u)
{
    double p[3], d1[3], d2[3], e[3], f, fp;
    fit_eval(cp, u, p);
    derivs(cp, u, d1, d2);
    e[0] = p[0] - q[0]; e[1] = p[1] - q[1]; e[2] = p[2] - q[2];
    f = dot3(e, d1);
    fp = dot3(d1, d1) + dot3(e, d2);
    if (!(fabs(fp) > 1e-300)) return u;
    u -= f / fp;
    return u < 0.0 ? 0.0 : u > 1.0 ? 1.0 : u;
}

double fit_nearest(double cp[4][3], const double q[3], double u0, double *dist)
{
    double u = u0, p[3];
    int i;
    for (i = 0; i < 8; i++) u = newton(cp, q, u);
    fit_eval(cp, u, p);
    if (dist) *dist = dist3(p, q);
    return u;
}

/* Chord-length parameters of rows a..b. */
static void chord_params(const fit_rows *r, int a, int b, double *u)
{
    double total = 0.0;
    int j;
    u[a] = 0.0;
    for (j = a + 1; j <= b; j++) u[j] = (total += dist3(r->p[j], r->p[j - 1]));
    for (j = a + 1; j <= b; j++) u[j] = total > 0.0 ? u[j] / total : (double)(j - a) / (double)(b - a);
    u[b] = 1.0;
}

/* The two handle lengths by least squares at the parameters u (Schneider), the tangent
 * directions fixed; a third of the chord each where they come out degenerate or not positive. */
static void handles(const fit_rows *r, int a, int b, const double *u, double cp[4][3])
{
    double c11 = 0, c12 = 0, c22 = 0, x1 = 0, x2 = 0, det, al, be, chord = dist3(r->p[a], r->p[b]);
    int j, k;
    for (j = a + 1; j < b; j++) {
        double bs[4], a1[3], a2[3], e[3];
        bernstein(u[j], bs);
        for (k = 0; k < 3; k++) {
            a1[k] = bs[1] * r->t[a][k];
            a2[k] = -bs[2] * r->t[b][k];
            e[k] = r->p[j][k] - (bs[0] + bs[1]) * r->p[a][k] - (bs[2] + bs[3]) * r->p[b][k];
        }
        c11 += dot3(a1, a1); c12 += dot3(a1, a2); c22 += dot3(a2, a2);
        x1 += dot3(e, a1); x2 += dot3(e, a2);
    }
    det = c11 * c22 - c12 * c12;
    al = be = chord / 3.0;
    if (b - a > 1 && fabs(det) > 1e-12 * c11 * c22) {
        double al2 = (x1 * c22 - x2 * c12) / det, be2 = (c11 * x2 - c12 * x1) / det;
        if (al2 > 1e-6 * chord && be2 > 1e-6 * chord) { al = al2; be = be2; }
    }
    for (k = 0; k < 3; k++) {
        cp[0][k] = r->p[a][k];
        cp[1][k] = r->p[a][k] + al * r->t[a][k];
        cp[2][k] = r->p[b][k] - be * r->t[b][k];
        cp[3][k] = r->p[b][k];
    }
}

/* The largest distance of rows a..b from the piece at their parameters. */
static double piece_error(const fit_rows *r, int a, int b, double cp[4][3], const double *u)
{
    double worst = 0.0;
    int j;
    for (j = a + 1; j < b; j++) {
        double q[3], d;
        fit_eval(cp, u[j], q);
        if ((d = dist3(q, r->p[j])) > worst) worst = d;
    }
    return worst;
}

double fit_piece(const fit_rows *r, int a, int b, double cp[4][3], double *u)
{
    double err;
    int it, j;
    chord_params(r, a, b, u);
    handles(r, a, b, u, cp);
    err = piece_error(r, a, b, cp, u);
    /* far off: no reparameterisation will bring it in, and the search wants a quick no */
    for (it = 0; it < REPARAM_ITERS && err > 0.05 * r->tol && err < 50.0 * r->tol; it++) {
        for (j = a + 1; j < b; j++) u[j] = newton(cp, r->p[j], u[j]);
        handles(r, a, b, u, cp);
        err = piece_error(r, a, b, cp, u);
    }
    return err;
}

/* Rows a..b as one piece within the tolerance. */
static int fits(const fit_rows *r, int a, int b, double cp[4][3], double *u)
{
    return fit_piece(r, a, b, cp, u) <= r->tol;
}

/* The last row b of the longest piece from row a that fits: doubling, then bisection. */
static int longest(const fit_rows *r, int a, double *u)
{
    double cp[4][3];
    int lo = a + 1, hi, b = a + 2;
    if (lo >= r->n) return r->n;
    for (;;) {
        if (b > r->n) b = r->n;
        if (!fits(r, a, b, cp, u)) { hi = b; break; }
        lo = b;
        if (b == r->n) return b;
        b = a + 2 * (b - a);
    }
    while (hi - lo > 1) {
        int mid = lo + (hi - lo) / 2;
        if (fits(r, a, mid, cp, u)) lo = mid; else hi = mid;
    }
    return lo;
}

int fit_partition(const fit_rows *r, int cap, int *start, double (*cp)[4][3], double *u)
{
    int a = 0, count = 0;
    while (a < r->n) {
        int b = longest(r, a, u);
        double tmp[4][3], (*c)[3] = count < cap ? cp[count] : tmp;
        fit_piece(r, a, b, c, u); /* the one-row step always fits */
        if (count < cap) start[count] = a;
        count++;
        a = b;
    }
    return count;
}

int fit_split(const fit_rows *r, int count, int k, int m, int *start, double (*cp)[4][3], double *u)
{
    int i, a = start[k], b = k + 1 < count ? start[k + 1] : r->n;
    if (!(m > a && m < b)) return count;
    for (i = count; i > k + 1; i--) {
        start[i] = start[i - 1];
        memcpy(cp[i], cp[i - 1], sizeof cp[i]);
    }
    start[k + 1] = m;
    fit_piece(r, a, m, cp[k], u);
    fit_piece(r, m, b, cp[k + 1], u);
    if (b < r->n) u[b] = 0.0; /* row b begins the next piece */
    return count + 1;
}
