/* nl2csv.c - see nl2csv.h. */
#include <ctype.h>
#include <math.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include "cli.h"
#include "nl2csv.h"

#define COLS 13
#define FIELD_MAX 64 /* a field longer than this less one is refused, not cut */

static const char *const header[COLS] = {"No.", "PosX", "PosY", "PosZ", "FrontX", "FrontY", "FrontZ",
                                         "LeftX", "LeftY", "LeftZ", "UpX", "UpY", "UpZ"};

/* One line's fields: tab- (or comma-) separated, blanks and quotes around each dropped. */
typedef struct fields { int count, too_long; char text[COLS + 1][FIELD_MAX]; } fields;

static void split(const char *s, const char *end, fields *f)
{
    f->count = 0;
    f->too_long = -1;
    for (;;) {
        const char *e = s, *a, *b;
        while (e < end && *e != '\t' && *e != ',') e++;
        a = s; b = e;
        while (a < b && (*a == ' ' || *a == '"')) a++;
        while (b > a && (b[-1] == ' ' || b[-1] == '"')) b--;
        if (f->count <= COLS) {
            size_t n = (size_t)(b - a) < FIELD_MAX - 1 ? (size_t)(b - a) : FIELD_MAX - 1;
            if ((size_t)(b - a) >= FIELD_MAX && f->too_long < 0) f->too_long = f->count;
            memcpy(f->text[f->count], a, n);
            f->text[f->count][n] = '\0';
        }
        f->count++;
        if (e >= end) return;
        s = e + 1;
    }
}

static int is_header(const fields *f)
{
    int i;
    if (f->count != COLS) return 0;
    for (i = 0; i < COLS; i++) {
        const char *want = header[i], *got = f->text[i];
        if (i == 0 && strcmp(got, "No") == 0) continue; /* the dot is optional */
        while (*want && tolower((unsigned char)*want) == tolower((unsigned char)*got)) { want++; got++; }
        if (*want || *got) return 0;
    }
    return 1;
}

/* A decimal number, as the CSV writers write them: sign, digits, fraction, exponent. */
static int decimal(const char *s)
{
    int digits = 0;
    if (*s == '+' || *s == '-') s++;
    while (isdigit((unsigned char)*s)) { s++; digits++; }
    if (*s == '.') for (s++; isdigit((unsigned char)*s); s++) digits++;
    if (!digits) return 0;
    if (*s == 'e' || *s == 'E') {
        s++;
        if (*s == '+' || *s == '-') s++;
        if (!isdigit((unsigned char)*s)) return 0;
        while (isdigit((unsigned char)*s)) s++;
    }
    return *s == '\0';
}

static int nan_or_inf(const char *s)
{
    char w[12];
    size_t i;
    if (*s == '+' || *s == '-') s++;
    for (i = 0; i < sizeof w - 1 && s[i]; i++) w[i] = (char)tolower((unsigned char)s[i]);
    w[i] = '\0';
    return strcmp(w, "nan") == 0 || strcmp(w, "inf") == 0 || strcmp(w, "infinity") == 0;
}

/* The 13 numbers of a row, or a message. */
static int numbers(const fields *f, double v[COLS], char *what, size_t wlen)
{
    int i;
    if (f->count != COLS) {
        snprintf(what, wlen, "expected %d tab-separated numbers (No., Pos, Front, Left, Up), found %d fields", COLS, f->count);
        return -1;
    }
    if (f->too_long >= 0) {
        snprintf(what, wlen, "%s is longer than %d characters", header[f->too_long], FIELD_MAX - 1);
        return -1;
    }
    for (i = 0; i < COLS; i++) {
        if (nan_or_inf(f->text[i])) { snprintf(what, wlen, "%s is NaN or infinite", header[i]); return -1; }
        if (!decimal(f->text[i])) { snprintf(what, wlen, "%s is not a number: '%s'", header[i], f->text[i]); return -1; }
        v[i] = strtod(f->text[i], NULL);
        if (!isfinite(v[i])) { snprintf(what, wlen, "%s is not finite: '%s'", header[i], f->text[i]); return -1; }
    }
    return 0;
}

static double dot(const double *a, const double *b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

/* Pos within range, Front, Left and Up an orthonormal right-handed frame (Left = Up x Front). */
static int frame_ok(const double v[COLS], char *what, size_t wlen)
{
    const double *p = v + 1, *fr = v + 4, *le = v + 7, *up = v + 10;
    const char *name[3] = {"Front", "Left", "Up"};
    double c[3];
    int i;
    for (i = 0; i < 3; i++)
        if (!(fabs(p[i]) <= 1e6)) { snprintf(what, wlen, "position beyond 1e6 m"); return -1; }
    for (i = 0; i < 3; i++) {
        double l = sqrt(dot(v + 4 + 3 * i, v + 4 + 3 * i));
        if (fabs(l - 1.0) > NL2_FRAME_EPS) { snprintf(what, wlen, "%s is not a unit vector (length %.6g)", name[i], l); return -1; }
    }
    if (fabs(dot(fr, le)) > NL2_FRAME_EPS || fabs(dot(fr, up)) > NL2_FRAME_EPS || fabs(dot(le, up)) > NL2_FRAME_EPS) {
        snprintf(what, wlen, "Front, Left and Up are not orthogonal");
        return -1;
    }
    c[0] = up[1] * fr[2] - up[2] * fr[1]; c[1] = up[2] * fr[0] - up[0] * fr[2]; c[2] = up[0] * fr[1] - up[1] * fr[0];
    if (fabs(c[0] - le[0]) + fabs(c[1] - le[1]) + fabs(c[2] - le[2]) > 3.0 * NL2_FRAME_EPS) {
        snprintf(what, wlen, "Left is not Up x Front (a mirrored frame)");
        return -1;
    }
    return 0;
}

static void store(nl2_rows *rows, const double v[COLS])
{
    int k, n = rows->n;
    double lf = sqrt(dot(v + 4, v + 4)), lu = sqrt(dot(v + 10, v + 10));
    for (k = 0; k < 3; k++) {
        rows->pos[n][k] = v[1 + k];
        rows->front[n][k] = v[4 + k] / lf;
        rows->up[n][k] = v[10 + k] / lu;
    }
    rows->n = n + 1;
}

/* One data row: checked against the one before, then stored. */
static int take_row(nl2_rows *rows, const fields *f, double *last_no, char *what, size_t wlen)
{
    double v[COLS], d[3];
    int k;
    if (numbers(f, v, what, wlen) || frame_ok(v, what, wlen)) return -1;
    if (rows->n > 0 && !(v[0] > *last_no)) {
        snprintf(what, wlen, "No. %.15g does not follow %.15g (rows must be numbered in increasing order)", v[0], *last_no);
        return -1;
    }
    if (rows->n >= NL2_MAX_ROWS) { snprintf(what, wlen, "more than %d rows", NL2_MAX_ROWS); return -1; }
    if (rows->n > 0) {
        for (k = 0; k < 3; k++) d[k] = v[1 + k] - rows->pos[rows->n - 1][k];
        if (sqrt(dot(d, d)) < 1e-9) { snprintf(what, wlen, "the row repeats the position of the one before"); return -1; }
    }
    *last_no = v[0];
    store(rows, v);
    return 0;
}

static int blank(const char *s, const char *end)
{
    while (s < end && (*s == ' ' || *s == '\t')) s++;
    return s == end;
}

/* The last row repeating the first (a writer that closes the loop itself): dropped. */
static void drop_repeat(nl2_rows *rows)
{
    double d[3];
    int k, n = rows->n;
    if (n < 2) return;
    for (k = 0; k < 3; k++) d[k] = rows->pos[n - 1][k] - rows->pos[0][k];
    if (sqrt(dot(d, d)) <= NL2_REPEAT_M) { rows->n = n - 1; rows->repeated = 1; }
}

int nl2_read(const char *name, const char *text, size_t len, nl2_rows *rows, char *err, size_t errlen)
{
    const char *s = text, *end = text + len;
    int line = 0, seen_header = 0;
    double last_no = 0.0;
    char what[160];
    static fields f;
    rows->n = 0; rows->repeated = 0; rows->last_line = 0;
    if (len >= 3 && memcmp(s, "\xEF\xBB\xBF", 3) == 0) s += 3;
    if (memchr(text, '\0', len)) {
        const char *z = memchr(text, '\0', len), *q;
        int at = 1;
        for (q = text; q < z; q++) at += *q == '\n';
        snprintf(err, errlen, "%s:%d: a NUL byte: not a CSV text file", cli_shown(name), at);
        return EXIT_USAGE;
    }
    while (s < end) {
        const char *e = memchr(s, '\n', (size_t)(end - s)), *stop;
        if (!e) e = end;
        stop = e > s && e[-1] == '\r' ? e - 1 : e;
        line++;
        if (!blank(s, stop)) {
            split(s, stop, &f);
            if (!seen_header) {
                if (!is_header(&f)) {
                    snprintf(err, errlen, "%s:%d: not an NL2 track spline header (expected \"No.\" \"PosX\" ... \"UpZ\", 13 tab-separated names)", cli_shown(name), line);
                    return EXIT_USAGE;
                }
                seen_header = 1;
            } else if (take_row(rows, &f, &last_no, what, sizeof what)) {
                snprintf(err, errlen, "%s:%d: %s", cli_shown(name), line, what);
                return EXIT_USAGE;
            } else {
                rows->last_line = line;
            }
        }
        s = e + 1;
    }
    if (!seen_header) {
        snprintf(err, errlen, "%s:%d: no NL2 track spline header: the file is empty", cli_shown(name), line > 0 ? line : 1);
        return EXIT_USAGE;
    }
    drop_repeat(rows);
    if (rows->n < NL2_MIN_ROWS) {
        snprintf(err, errlen, "%s:%d: %d row%s make%s no closed track (at least %d needed)", cli_shown(name),
                 line > 0 ? line : 1, rows->n, rows->n == 1 ? "" : "s", rows->n == 1 ? "s" : "", NL2_MIN_ROWS);
        return EXIT_USAGE;
    }
    return 0;
}
