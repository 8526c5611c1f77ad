/* report.h - what coaster-ride says of a ride: the force report against the active limits, the
 * statistics and the ratings with their terms, on stderr and as one JSON object (--json). */
#ifndef COASTER_RIDE_REPORT_H
#define COASTER_RIDE_REPORT_H
#include "coaster.h"
#include <stdio.h>
#include "outfile.h"

typedef struct ride_report {
    int limits;            /* CLI_LIMITS_COMFORT or CLI_LIMITS_ASTM: which decide --check */
    coaster_meter meter;   /* fed every tick with coaster_meter_add */
} ride_report;

/* What the ride itself was, for the summary's first lines and the JSON's "ride". */
typedef struct ride_facts {
    const char *mode, *bank, *limits;
    double seconds;
    unsigned long long laps;
    float top_speed;
    const char *valley; /* "" when the car crested everything */
    int stopped;        /* stopped by a signal */
    /* JSON members written first (coaster-track info's "track"), each line indented two spaces and
     * ending ",\n"; NULL for none */
    void (*head)(outfile *o, const void *ctx);
    const void *head_ctx;
} ride_facts;

/* Start from the ride's first state (the log's first row); 0, or -1 with a message in err (a
 * track the statistics refuse). */
int report_init(ride_report *r, const coaster_track *track, const coaster_ride_state *start, int limits, char *err,
                size_t errlen);
/* 1 if the ride went past the active limits (comfort: held outside the box; astm: any event). */
int report_outside(const ride_report *r);
/* What the meter says so far (a zeroed report if it cannot say). */
void report_read(const ride_report *r, coaster_meter_report *out);
/* The force report, the limits' worst events, the statistics and the ratings, a line each into f,
 * each line begun by pre ("coaster-ride: " on stderr; "" for coaster-track info's stdout). */
void report_print(const ride_report *r, const coaster_track *track, FILE *f, const char *pre);
/* The summary as one JSON object into an open outfile (its keys: docs/reference.md, "--json"). */
void report_json(const ride_report *r, const ride_facts *f, outfile *out);
/* "key": value and what follows it (", ", ",\n"), as the JSON writes them: a number with 9
 * digits (null if not finite), a string escaped. */
void report_json_num(outfile *o, const char *key, double v, const char *after);
void report_json_value(outfile *o, double v, const char *after); /* the number alone */
void report_json_str(outfile *o, const char *key, const char *v, const char *after);
/* Where a car that could not crest rolled back and came to rest, into buf ("" if it did not):
 * for a summary, or (why = 1) as the reason a check fails. */
void report_valley_text(const coaster_ride *ride, char *buf, size_t n, int why);
#endif
