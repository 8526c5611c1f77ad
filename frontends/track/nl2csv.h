/* nl2csv.h - read a NoLimits 2 "track spline" CSV (docs/reference.md, "NoLimits 2 CSV") into
 * rows, refusing what is not one with "file:line: what". */
#ifndef COASTER_NL2CSV_H
#define COASTER_NL2CSV_H
#include <stddef.h>

#define NL2_MAX_ROWS 200000   /* rows taken at most (static storage: 72 bytes a row) */
#define NL2_MIN_ROWS 4        /* a closed track through fewer points is no track */
#define NL2_FRAME_EPS 1e-3    /* |Front|, |Left|, |Up| off 1, their dot products, Left off Up x Front */
#define NL2_REPEAT_M 1e-4     /* a last row this close to the first repeats it, and is dropped */

/* The caller's arrays, room for NL2_MAX_ROWS + 1 rows each (one more: the loop's closing row). */
typedef struct nl2_rows {
    double (*pos)[3], (*front)[3], (*up)[3];
    int n;                    /* rows kept */
    int last_line;            /* line of the last row read */
    int repeated;             /* 1: the last row repeated the first and was dropped */
} nl2_rows;

/* Parse text (LF or CRLF, an optional UTF-8 BOM): the header, then rows of 13 numbers. Fronts
 * and Ups are stored renormalised. 0, or EXIT_USAGE with one line "name:line: what" in err. */
int nl2_read(const char *name, const char *text, size_t len, nl2_rows *rows, char *err, size_t errlen);
#endif
