/* peer.c - libcoaster against a real peer, SINTEF's SISL (Debian libsisl-dev), in the same
 * binary on the same track and queries: each Bezier segment becomes a SISL cubic (order 4,
 * knots 0 0 0 0 1 1 1 1) evaluated by s1227. Every ratio has both sides compute the same
 * outputs: SISL's table holds position, unit tangent and loop distance, the distance from its
 * derivatives (the trapezoid rule on |p'| with the Euler-Maclaurin end correction, as ours,
 * in double); SISL keeps no table, so there is no read ratio against it (the baseline's plain
 * array is the read's reference). SISL gives no frame, so the point ratio leaves it out. */
#define _POSIX_C_SOURCE 200809L
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <sisl.h>
#include "bench.h"
#include "baseline.h"

#define N BASE_STEPS

static SISLCurve *curve[BASE_SEGMENTS];
static double sx[BASE_SEGMENTS][N][3], stan[BASE_SEGMENTS][N][3], sarc[BASE_SEGMENTS][N];
static double sstart[BASE_SEGMENTS + 1];
static double sring[64][10];
static coaster_point pring[64];

void peer_setup(void)
{
    static double knots[8] = {0, 0, 0, 0, 1, 1, 1, 1};
    int s, k;
    for (s = 0; s < track.count; s++) {
        double c[12];
        for (k = 0; k < 12; k++) c[k] = (&track.cp[s][0].x)[k];
        curve[s] = newCurve(4, 4, knots, c, 1, 3, 1);
        if (!curve[s]) { fprintf(stderr, "bench: SISL newCurve failed\n"); exit(1); }
    }
}

/* Position and derivatives up to ider at t (out: 3 (ider + 1) doubles). */
static void sisl_at(int s, double t, int ider, double *out)
{
    int left = 0, stat = 0;
    s1227(curve[s], ider, t, &left, out, &stat);
}

/* SISL's table: per sample s1227's point and derivatives, the unit tangent, and the arc length
 * by the trapezoid rule on |p'| corrected by -h^2/12 (d|p'|/dt(t) - d|p'|/dt(0)). */
BENCH_NOINLINE void table_sisl(void)
{
    const double h = 1.0 / (N - 1), corr = h * h / 12.0;
    double total = 0.0;
    int s, i, k;
    for (s = 0; s < track.count; s++) {
        double sum = 0.0, prev = 0.0, g0 = 0.0;
        for (i = 0; i < N; i++) {
            double d[9], sp, g;
            sisl_at(s, (double)i * h, 2, d);
            sp = sqrt(d[3] * d[3] + d[4] * d[4] + d[5] * d[5]);
            for (k = 0; k < 3; k++) sx[s][i][k] = d[k], stan[s][i][k] = d[3 + k] / sp;
            g = (d[6] * d[3] + d[7] * d[4] + d[8] * d[5]) / sp;
            if (i == 0) g0 = g;
            else sum += 0.5 * h * (prev + sp);
            prev = sp;
            sarc[s][i] = sum - corr * (g - g0);
        }
        sstart[s] = total;
        total += sarc[s][N - 1];
    }
    sstart[track.count] = total;
    sink = (float)total;
}

/* Loop distance of (s, t) in SISL's table, linear between samples (as ours). */
static double sisl_distance(int s, double t)
{
    double f = t * (N - 1);
    int i = (int)f;
    if (i >= N - 1) i = N - 2;
    return sstart[s] + sarc[s][i] + (sarc[s][i + 1] - sarc[s][i]) * (f - i);
}

/* Position, unit tangent, loop distance at (s, t); with curv, the curvature vector too. */
static void sisl_query(int s, double t, int curv, double *o)
{
    double d[9], l2, dk;
    int k;
    sisl_at(s, t, curv ? 2 : 1, d);
    l2 = d[3] * d[3] + d[4] * d[4] + d[5] * d[5];
    for (k = 0; k < 3; k++) o[k] = d[k], o[3 + k] = d[3 + k] / sqrt(l2);
    o[6] = sisl_distance(s, t);
    if (!curv) return;
    dk = d[6] * o[3] + d[7] * o[4] + d[8] * o[5];
    for (k = 0; k < 3; k++) o[7 + k] = (d[6 + k] - o[3 + k] * dk) / l2;
}

BENCH_NOINLINE void eval_sisl(void)
{
    int k;
    for (k = 0; k < CALLS; k++) sisl_query(rseg[k], rt[k], 0, sring[k & 63]);
    sink = (float)sring[5][0];
}

BENCH_NOINLINE void point_sisl(void)
{
    int k;
    for (k = 0; k < CALLS; k++) sisl_query(rseg[k], rt[k], 1, sring[k & 63]);
    sink = (float)sring[5][0];
}

BENCH_NOINLINE void point_ours(void)
{
    int k;
    for (k = 0; k < CALLS; k++) coaster_track_point(&track, rseg[k], rt[k], COASTER_POINT_CURVATURE, &pring[k & 63], NULL);
    sink = pring[5].curvature.y;
}

const bench_loop peer_loops[] = {{"table_sisl", table_sisl, 0}, {"eval_sisl", eval_sisl, CALLS},
                                 {"point_sisl", point_sisl, CALLS}, {"point_ours", point_ours, CALLS},
                                 {NULL, NULL, 0}};

void peer_time(void)
{
    double samples = (double)track.count * N;
    bench_ratio("table_build_sisl_vs_ours", "position, unit tangent, loop distance at every sample; build against build, SISL s1227 + trapezoid with end correction in double",
                table_ours, "table_ours", table_sisl, "table_sisl", samples);
    coaster_track_build(&track, NULL); /* the alternation may end on a table-only build */
    bench_note("sample_read: SISL keeps no sample table, so no read ratio against it (read_*_vs_array compare ours with a plain array)");
    bench_ratio("eval_sisl_vs_ours", "position, unit tangent, loop distance at random (seg, t); coaster_track_point COASTER_POINT_FAST against s1227 + normalise + SISL's table",
                eval_ours, "eval_ours", eval_sisl, "eval_sisl", CALLS);
    bench_ratio("point_sisl_vs_ours", "position, unit tangent, curvature vector, loop distance at random (seg, t); frame left out: SISL has none",
                point_ours, "point_ours", point_sisl, "point_sisl", CALLS);
}

/* |p'(t)| in long double from the float control points. */
static long double ld_speed(const coaster_vec3 *c, long double t)
{
    long double s = 1 - t, sum = 0;
    int k;
    for (k = 0; k < 3; k++) {
        long double a = (&c[0].x)[k], b = (&c[1].x)[k], cc = (&c[2].x)[k], d = (&c[3].x)[k];
        long double v = 3 * (s * s * (b - a) + 2 * s * t * (cc - b) + t * t * (d - cc));
        sum += v * v;
    }
    return sqrtl(sum);
}

static const long double x5[5] = {-0.9061798459386640L, -0.5384693101056831L, 0.0L, 0.5384693101056831L, 0.9061798459386640L};
static const long double w5[5] = {0.2369268850561891L, 0.4786286704993665L, 0.5688888888888889L, 0.4786286704993665L, 0.2369268850561891L};

/* SISL's arc length over [a, b] by 3-point Gauss-Legendre on |p'| from s1227's derivative. */
static double sisl_gauss3(int s, double a, double b)
{
    static const double x3[3] = {-0.7745966692414834, 0.0, 0.7745966692414834}, w3[3] = {5.0 / 9, 8.0 / 9, 5.0 / 9};
    double h = (b - a) / 2, sum = 0.0;
    int q;
    for (q = 0; q < 3; q++) {
        double d[6];
        sisl_at(s, a + h * (x3[q] + 1), 1, d);
        sum += h * w3[q] * sqrt(d[3] * d[3] + d[4] * d[4] + d[5] * d[5]);
    }
    return sum;
}

static void worst(double *w, double v, long double ref)
{
    double e = fabs((double)((long double)v - ref));
    if (e > *w) *w = e;
}

/* Worst error of every loop distance against a long double Gauss-Legendre reference: ours,
 * SISL's table, SISL by Gauss-Legendre from its derivative, SISL's chord sum, and s1240's length. */
static void arc_errors(void)
{
    long double ref = 0;
    double e_ours = 0, e_em = 0, e_g3 = 0, e_chord = 0, g3 = 0, chord = 0, s1240_len = 0, prev[3] = {0, 0, 0};
    int s, i, q, stat;
    for (s = 0; s < track.count; s++) {
        double len = 0.0;
        s1240(curve[s], 1e-9, &len, &stat);
        s1240_len += len;
        for (i = 0; i < N; i++) {
            coaster_table tb;
            double a = (double)(i - 1) / (N - 1), b = (double)i / (N - 1);
            if (i > 0) {
                long double h = (long double)(b - a) / 2;
                for (q = 0; q < 5; q++) ref += h * w5[q] * ld_speed(track.cp[s], (long double)a + h * (x5[q] + 1));
                g3 += sisl_gauss3(s, a, b);
            }
            if (s + i > 0)
                chord += sqrt((sx[s][i][0] - prev[0]) * (sx[s][i][0] - prev[0]) + (sx[s][i][1] - prev[1]) * (sx[s][i][1] - prev[1]) +
                              (sx[s][i][2] - prev[2]) * (sx[s][i][2] - prev[2]));
            for (q = 0; q < 3; q++) prev[q] = sx[s][i][q];
            coaster_track_table(&track, s, &tb, NULL);
            worst(&e_ours, tb.start + tb.arc[i], ref), worst(&e_em, sstart[s] + sarc[s][i], ref);
            worst(&e_g3, g3, ref), worst(&e_chord, chord, ref);
        }
    }
    printf("arc_error_m ours %.3g sisl_table_from_derivatives %.3g sisl_gauss3_from_derivatives %.3g sisl_chord_sum %.3g "
           "(worst over every sample's loop distance) sisl_s1240_length_error %.3g length_m %.3f\n",
           e_ours, e_em, e_g3, e_chord, fabs((double)((long double)s1240_len - ref)), (double)ref);
    bench_goal("arc_error_unchanged", e_ours, 2.2e-5, 0, "%.3g", 0);
}

/* SISL and ours on the same queries: the same curve to float rounding (else the ratios lie). */
int peer_accuracy(void)
{
    double dp = 0.0, dk = 0.0, dd = 0.0;
    int k, j;
    table_sisl();
    arc_errors();
    for (k = 0; k < CALLS; k++) {
        coaster_point p;
        double o[10], v[10];
        coaster_track_point(&track, rseg[k], rt[k], COASTER_POINT_CURVATURE, &p, NULL);
        sisl_query(rseg[k], rt[k], 1, o);
        v[0] = p.pos.x, v[1] = p.pos.y, v[2] = p.pos.z, v[3] = p.tangent.x, v[4] = p.tangent.y, v[5] = p.tangent.z;
        v[6] = p.distance, v[7] = p.curvature.x, v[8] = p.curvature.y, v[9] = p.curvature.z;
        for (j = 0; j < 6; j++)
            if (fabs(o[j] - v[j]) > dp) dp = fabs(o[j] - v[j]);
        if (fabs(o[6] - v[6]) > dd) dd = fabs(o[6] - v[6]);
        for (j = 7; j < 10; j++)
            if (fabs(o[j] - v[j]) > dk) dk = fabs(o[j] - v[j]);
    }
    printf("check point ours_vs_sisl max_diff position/tangent %.3g distance %.3g m curvature %.3g 1/m (tolerance 1e-3)\n", dp,
           dd, dk);
    return dp > 1e-3 || dd > 1e-3 || dk > 1e-3;
}
