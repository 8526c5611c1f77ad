/* nl2.h - NoLimits 2 "track spline" CSV: written from a built track, read and fitted back into
 * cubic Bezier segments (docs/reference.md, "NoLimits 2 CSV"). */
#ifndef COASTER_NL2_H
#define COASTER_NL2_H
#include <stddef.h>
#include "coaster.h"
#include "outfile.h"

/* Metres between rows, export: the bank rolls at up to 20 degrees a metre (COASTER_ROLL_RATE_M),
 * so rows 0.5 m apart cut its corners by up to ~2.5 degrees; 0.1 m keeps the roll within ~0.5
 * degree of the track's between rows (a 400 m ride: 4000 rows, ~0.5 MB). */
#define NL2_STEP_DEFAULT 0.1f
#define NL2_TOLERANCE_DEFAULT 0.01f /* metres, import's fit */
#define NL2_TOLERANCE_MAX 10.0      /* the largest --tolerance taken */
#define NL2_ROLL_FIT_DEG 0.85       /* import splits a segment where the built roll misses a row's by more */

/* What an import did, for the tool's report. */
typedef struct nl2_fit_report {
    int rows;                   /* rows read */
    int segments;               /* segments fitted */
    float max_error;            /* largest distance of a row from the fitted curve, metres */
    float max_roll_error;       /* largest roll difference at the rows, degrees */
    float max_kink;             /* largest joint kink of the fit, degrees */
    int repeated;               /* 1: the last row repeated the first and was dropped */
    int net_turns;              /* full rolls the rows make over the lap against the upright frame:
                                   bank lines cannot carry them, so the last segment unrolls them
                                   (0 for any track this library exported) */
} nl2_fit_report;

/* Write the built track as NL2 CSV into o, a row every `step` metres (the loop's length divided
 * evenly, row 1 at the loop's start; the first row is not repeated at the end: NL2 closes a
 * circuit itself). Pos is the track's curve (the rider's heartline), Front the tangent, Up the
 * banked up, Left = Up x Front. 0, or -1 with a message in err. */
int nl2_export(const coaster_track *tr, float step, outfile *o, char *err, size_t errlen);
/* Read CSV text (`name` for messages: "name:line: what") and fit it within `tolerance` metres (a
 * last row within 0.1 mm of the first repeats it and is dropped; the last segment joins the last
 * row to the first):
 * `out` is set up (coaster_track_init), closed, given a bank line per segment and built. 0, or
 * EXIT_USAGE with one line in err (bad row, or more segments needed than the fit may make:
 * the message says how many and how to raise it). */
int nl2_import(const char *name, const char *text, size_t len, float tolerance, coaster_track *out,
               nl2_fit_report *rep, char *err, size_t errlen);
#endif
