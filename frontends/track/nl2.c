/* nl2.c - see nl2.h: the export, and the import's steps (read, fit the curve, fit the roll as
 * bank lines, build, measure). The CSV's grammar is nl2csv.c's, the curve fitting fit.c's. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "fit.h"
#include "nl2.h"
#include "nl2csv.h"
#include "trackmem.h"

#define PI 3.14159265358979323846
#define CAP (NL2_MAX_ROWS + 1) /* a piece holds a row at least: the fit never needs more */
#define ROLL_PASSES 40 /* splits where the banked track misses the rows' roll, then measured again */
/* The rows are fitted within this part of the tolerance: the curve between rows strays a little
 * further (measured: up to 5% at 0.5 m rows). */
#define NL2_FIT_MARGIN 0.85

static const char header[] = "\"No.\"\t\"PosX\"\t\"PosY\"\t\"PosZ\"\t\"FrontX\"\t\"FrontY\"\t\"FrontZ\"\t"
                             "\"LeftX\"\t\"LeftY\"\t\"LeftZ\"\t\"UpX\"\t\"UpY\"\t\"UpZ\"\n";

int nl2_export(const coaster_track *tr, float step, outfile *o, char *err, size_t errlen)
{
    double len = coaster_track_length(tr), n;
    coaster_status st;
    int i, rows;
    if (!(step > 0.0f) || !isfinite(step)) { snprintf(err, errlen, "export --nl2: the step must be a positive number of metres"); return -1; }
    if (!(len > 0.0)) { snprintf(err, errlen, "export --nl2: the track is not built"); return -1; }
    n = floor(len / step + 0.5);
    if (n > NL2_MAX_ROWS) {
        snprintf(err, errlen, "export --nl2: a row every %g m makes %.0f rows of a %.1f m track, more than an import takes (%d): a larger --step",
                 (double)step, n, len, NL2_MAX_ROWS);
        return -1;
    }
    rows = n < NL2_MIN_ROWS ? NL2_MIN_ROWS : (int)n;
    outfile_write(o, header, sizeof header - 1);
    for (i = 0; i < rows; i++) { /* the loop's length divided evenly; NL2 closes the circuit itself */
        coaster_point p;
        coaster_vec3 a, f, u;
        if (coaster_track_point(tr, COASTER_BY_DISTANCE, (float)((double)i * len / rows), COASTER_POINT_ALL, &p, &st) != COASTER_OK) {
            snprintf(err, errlen, "export --nl2: %s", st.message);
            return -1;
        }
        a = p.pos; f = p.tangent; u = p.up;
        outfile_printf(o, "%d\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\t%.6f\n", i + 1,
                       a.x, a.y, a.z, f.x, f.y, f.z, -p.lateral.x, -p.lateral.y, -p.lateral.z, u.x, u.y, u.z);
    }
    if (o->err) { outfile_error(o, o->is_stdout ? "stdout" : o->path, err, errlen); return -1; }
    return 0;
}

/* ---- import ---------------------------------------------------------------------------- */
static double row_pos[NL2_MAX_ROWS + 1][3], row_front[NL2_MAX_ROWS + 1][3], row_up[NL2_MAX_ROWS + 1][3];
static double row_u[NL2_MAX_ROWS + 1], row_roll[NL2_MAX_ROWS + 1];
static int row_seg[NL2_MAX_ROWS + 1];
static double fit_cp[CAP][4][3];
static int fit_start[CAP + 1];

/* The fitted pieces as the track: segments, closed, bank lines (degrees, or none), built. */
static int make_track(coaster_track *out, int count, const double *bank_deg, coaster_bank mode, coaster_status *st)
{
    int s, i, k;
    if (trackmem_init(out, count) != 0) {
        snprintf(st->message, sizeof st->message, "out of memory for %d segments", count);
        return -1;
    }
    for (s = 0; s < count; s++) {
        coaster_vec3 v[4];
        for (i = 0; i < 4; i++) {
            float *c = &v[i].x;
            for (k = 0; k < 3; k++) c[k] = (float)fit_cp[s][i][k];
        }
        if (coaster_track_add_segment(out, v, 0, 0.0f, st) != COASTER_OK) return -1;
    }
    if (coaster_track_close(out, st) != COASTER_OK) return -1;
    for (s = 0; bank_deg && s < count; s++)
        if (coaster_track_set_segment_bank(out, s, 1, (float)bank_deg[s], st) != COASTER_OK) return -1;
    if (coaster_track_set_bank(out, mode, NULL, st) != COASTER_OK) return -1;
    return coaster_track_build(out, st) == COASTER_OK ? 0 : -1;
}

/* Which segment each row is on (row n: the last, at its end). */
static void assign_rows(int n, int count)
{
    int s, j;
    fit_start[count] = n;
    for (s = 0; s < count; s++)
        for (j = fit_start[s]; j < fit_start[s + 1]; j++) row_seg[j] = s;
    row_seg[n] = count - 1;
}

/* The rows' Up against the track's frame at each row, radians, positive towards the right. */
static double roll_at(const coaster_track *tr, int j)
{
    coaster_point p;
    const double *u = row_up[j];
    if (coaster_track_point(tr, row_seg[j], (float)row_u[j], COASTER_POINT_ALL, &p, NULL) != COASTER_OK) return 0.0;
    return atan2(u[0] * p.lateral.x + u[1] * p.lateral.y + u[2] * p.lateral.z, u[0] * p.up.x + u[1] * p.up.y + u[2] * p.up.z);
}

/* row_roll[0..n] against the built upright (unbanked) track, unwrapped along the rows; the full
 * turns made over the lap. */
static int row_rolls(const coaster_track *tr, int n)
{
    int j;
    row_roll[0] = roll_at(tr, 0);
    for (j = 1; j <= n; j++) {
        double d = roll_at(tr, j) - row_roll[j - 1];
        d -= 2.0 * PI * floor(d / (2.0 * PI) + 0.5);
        row_roll[j] = row_roll[j - 1] + d;
    }
    return (int)floor((row_roll[n] - row_roll[0]) / (2.0 * PI) + 0.5);
}

/* More pieces than rows (which a fit cannot make): said, not assumed. */
static void too_many(const char *name, int need, char *err, size_t errlen)
{
    snprintf(err, errlen, "%s: the fit needs %d segments, more than the %d it may make", cli_shown(name), need, CAP);
}

/* Each segment's bank line: the rows' roll against the upright track at its first row (the
 * library's roll passes through it there, and turns smoothly between: lib/bank.c). */
static int banks_from_rolls(const char *name, int count, double *bank_deg, char *err, size_t errlen)
{
    int s;
    for (s = 0; s < count; s++) {
        bank_deg[s] = row_roll[fit_start[s]] * 180.0 / PI;
        if (fabs(bank_deg[s]) > 3600.0) {
            snprintf(err, errlen, "%s: the rows roll more than 3600 degrees (ten full turns) against the upright frame",
                     cli_shown(name));
            return -1;
        }
    }
    return 0;
}

/* The row inside segment s that the banked track's roll misses most, and by how much (radians). */
static int worst_roll_row(const coaster_track *tr, int s, int n, double *miss)
{
    int j, at = -1, b = s + 1 < tr->count ? fit_start[s + 1] : n;
    *miss = 0.0;
    for (j = fit_start[s] + 1; j < b; j++) {
        double m = fabs(roll_at(tr, j));
        if (m > *miss) { *miss = m; at = j; }
    }
    return at;
}

/* Segments 0..s whose rows the banked track's roll still misses: at least one split each. */
static int still_missing(const coaster_track *tr, int s, int n)
{
    int k, more = 0;
    for (k = 0; k <= s; k++) {
        double miss;
        more += worst_roll_row(tr, k, n, &miss) >= 0 && miss > NL2_ROLL_FIT_DEG * PI / 180.0;
    }
    return more;
}

static int build_or_fail(const char *name, coaster_track *out, int count, const double *bank, char *err, size_t errlen)
{
    coaster_status st;
    if (make_track(out, count, bank, bank ? COASTER_BANK_AUTO : COASTER_BANK_NONE, &st) == 0) return 0;
    snprintf(err, errlen, "%s: the fitted track does not build: %s", cli_shown(name), st.message);
    return -1;
}

/* Bank lines from the roll measured on the cut's upright track; where the banked track still
 * misses a row's roll by more than NL2_ROLL_FIT_DEG, the segment is split there and all is
 * measured again. The count (out built with its banks), or -1 with err set. */
static int fit_roll(const char *name, fit_rows *fr, coaster_track *out, int count, double *bank, int *turns,
                    char *err, size_t errlen)
{
    int pass, s, split;
    for (pass = 0;; pass++) {
        assign_rows(fr->n, count);
        if (build_or_fail(name, out, count, NULL, err, errlen)) return -1;
        *turns = row_rolls(out, fr->n);
        if (banks_from_rolls(name, count, bank, err, errlen) || build_or_fail(name, out, count, bank, err, errlen))
            return -1;
        if (pass == ROLL_PASSES) return count; /* what still misses, the report measures */
        for (s = count - 1, split = 0; s >= 0; s--) { /* from the end: the pieces before keep their places */
            double miss;
            int m = worst_roll_row(out, s, fr->n, &miss);
            if (m < 0 || miss <= NL2_ROLL_FIT_DEG * PI / 180.0) continue;
            if (count >= CAP) { too_many(name, count + still_missing(out, s, fr->n), err, errlen); return -1; }
            count = fit_split(fr, count, s, m, fit_start, fit_cp, row_u);
            split = 1;
        }
        if (!split) return count;
    }
}

/* What the fit came to: each row's distance from the built track and its roll miss, the kinks. */
static void measure(const coaster_track *tr, int n, int count, nl2_fit_report *rep)
{
    int j, s;
    rep->max_error = rep->max_roll_error = rep->max_kink = 0.0f;
    for (j = 0; j <= n; j++) {
        double cp[4][3], d = 0.0, r;
        int i, k;
        for (i = 0; i < 4; i++) /* the points as the track holds them, in float */
            for (k = 0; k < 3; k++) cp[i][k] = (double)(float)fit_cp[row_seg[j]][i][k];
        fit_nearest(cp, row_pos[j], row_u[j], &d);
        if (d > rep->max_error) rep->max_error = (float)d;
        r = fabs(roll_at(tr, j)) * 180.0 / PI;
        if (r > rep->max_roll_error) rep->max_roll_error = (float)r;
    }
    for (s = 0; s < count; s++) {
        coaster_joint jt;
        if (coaster_track_joint(tr, s, &jt, NULL) == COASTER_OK && jt.kink_deg > rep->max_kink) rep->max_kink = jt.kink_deg;
    }
}

int nl2_import(const char *name, const char *text, size_t len, float tolerance, coaster_track *out,
               nl2_fit_report *rep, char *err, size_t errlen)
{
    nl2_rows rows;
    fit_rows fr;
    static double bank[CAP];
    int r, count, turns = 0;
    rows.pos = row_pos; rows.front = row_front; rows.up = row_up;
    if (!(tolerance > 0.0f) || !isfinite(tolerance)) { snprintf(err, errlen, "import --nl2: the tolerance must be a positive number of metres"); return EXIT_USAGE; }
    if ((r = nl2_read(name, text, len, &rows, err, errlen)) != 0) return r;
    memcpy(row_pos[rows.n], row_pos[0], sizeof row_pos[0]); /* the closing row: the loop back to the first */
    memcpy(row_front[rows.n], row_front[0], sizeof row_front[0]);
    memcpy(row_up[rows.n], row_up[0], sizeof row_up[0]);
    fr.p = (const double (*)[3])row_pos; fr.t = (const double (*)[3])row_front;
    fr.n = rows.n; fr.tol = NL2_FIT_MARGIN * tolerance;
    count = fit_partition(&fr, CAP, fit_start, fit_cp, row_u);
    if (count > CAP) { too_many(name, count, err, errlen); return EXIT_USAGE; }
    if ((count = fit_roll(name, &fr, out, count, bank, &turns, err, errlen)) < 0) return EXIT_USAGE;
    memset(rep, 0, sizeof *rep);
    rep->rows = rows.n; rep->segments = count; rep->repeated = rows.repeated; rep->net_turns = turns;
    measure(out, rows.n, count, rep);
    return 0;
}
