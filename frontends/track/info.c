/* info.c - see info.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "guard.h"
#include "info.h"
#include "report.h"
#include "trackload.h"
#include "where.h"

/* Ridden until one lap is done, the car comes to rest, or an hour of ride time. */
#define INFO_MAX_SECONDS 3600.0

static void load_or_die(const cli_track_opts *o, coaster_track *t)
{
    char err[4200];
    int rc = trackload_load(t, o, err, sizeof err);
    if (rc) cli_die(rc, "%s", err);
}

static void print_sections(FILE *f, const coaster_track *t, int s)
{
    int k;
    if (t->lift[s]) {
        if (t->lift_speed[s] > 0.0f) fprintf(f, ", lift %.3g m/s", t->lift_speed[s]);
        else fprintf(f, ", lift (the ride's speed)");
    }
    if (t->bank_fixed[s]) fprintf(f, ", bank %.6g deg", t->bank_deg[s]);
    for (k = 0; k < COASTER_SECTIONS; k++) {
        float speed;
        const coaster_section *sc = &t->section[s][k];
        if (sc->kind == COASTER_SECTION_NONE) continue;
        coaster_track_section_at(t, s, sc->from, &speed);
        fprintf(f, ", %s %.3g m/s t %.3g..%.3g", coaster_section_name((coaster_section_kind)sc->kind), speed, sc->from,
                sc->to);
    }
}

/* What the track is: its size, each segment's place and sections, each joint's kink. */
static void print_track(FILE *f, const cli_track_opts *o, const coaster_track *t)
{
    coaster_vec3 lo, hi;
    int s;
    coaster_track_bounds(t, &lo, &hi);
    fprintf(f, "length %.1f m, %d segment%s, bounds x %.1f..%.1f m, y %.1f..%.1f m, z %.1f..%.1f m\n",
            coaster_track_length(t), t->count, t->count == 1 ? "" : "s", lo.x, hi.x, lo.y, hi.y, lo.z, hi.z);
    for (s = 0; s < t->count; s++) {
        coaster_joint j;
        coaster_point pa, pb;
        float a, b;
        coaster_track_point(t, s, 0.0f, 0, &pa, NULL);
        a = pa.distance;
        b = s + 1 < t->count && coaster_track_point(t, s + 1, 0.0f, 0, &pb, NULL) == COASTER_OK ? pb.distance
                                                                                               : coaster_track_length(t);
        coaster_track_joint(t, s, &j, NULL);
        fprintf(f, "segment %d  %s: %.1f m from %.1f m; joint: kink %.2f deg, curvature jump %.4f 1/m%s", s,
                where_segment(o, t, s), b - a, a, j.kink_deg, j.curvature_jump,
                j.kink_deg > COASTER_KINK_DEG ? " (a kink)" : "");
        print_sections(f, t, s);
        fputc('\n', f);
    }
}

/* The ride once round, tick by tick into the report; the ride is left where it ended. */
static void ride_once(const cli_track_opts *o, const coaster_track *t, coaster_ride *ride, ride_report *rep,
                      float *top)
{
    coaster_status st;
    coaster_ride_state s;
    coaster_valley v;
    char err[600];
    double dt;
    if (coaster_ride_init(ride, t, &o->desc, &st) != COASTER_OK) cli_die(EXIT_USAGE, "the ride: %s", st.message);
    dt = coaster_ride_tick_seconds(ride);
    coaster_ride_query(ride, t, 0.0f, &s, NULL);
    if (report_init(rep, t, &s, o->limits, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    *top = s.speed;
    while (coaster_ride_laps(ride) < 1 && coaster_ride_time(ride) < INFO_MAX_SECONDS && !guard_stop_signal) {
        if (coaster_ride_valley(ride, &v) && v.at_rest) break;
        coaster_ride_tick(ride, t, NULL);
        coaster_ride_query(ride, t, 0.0f, &s, NULL);
        coaster_meter_add(&rep->meter, &s, dt);
        if (s.speed > *top) *top = s.speed;
    }
}

static void print_ride(FILE *f, const coaster_ride *ride, const coaster_track *t, const ride_report *rep, float top)
{
    char valley[256];
    unsigned long long laps = (unsigned long long)coaster_ride_laps(ride);
    fprintf(f, "ride: %.1f s (%s, bank %s), %llu lap%s, top speed %.1f m/s\n", coaster_ride_time(ride),
            coaster_mode_name(coaster_ride_mode(ride)), coaster_bank_name(coaster_track_bank(t)), laps,
            laps == 1 ? "" : "s", top);
    report_valley_text(ride, valley, sizeof valley, 0);
    if (valley[0]) fprintf(f, "ride: %s\n", valley);
    if (coaster_ride_mode(ride) == COASTER_MODE_CLASSIC)
        fprintf(f, "ride: %s\n", coaster_ride_classic_rule(ride) == COASTER_CLASSIC_CONSTANT ? CLI_CLASSIC_CONSTANT_TEXT
                                                                                            : CLI_CLASSIC_BANDS_TEXT);
    report_print(rep, t, f, "");
}

/* ---- JSON: the "track" member ahead of coaster-ride's ------------------------------------ */

typedef struct json_ctx { const cli_track_opts *o; const coaster_track *t; } json_ctx;

static void json_vec(outfile *out, const char *key, coaster_vec3 v, const char *after)
{
    outfile_printf(out, "\"%s\": [", key);
    report_json_value(out, v.x, ", ");
    report_json_value(out, v.y, ", ");
    report_json_value(out, v.z, "");
    outfile_printf(out, "]%s", after);
}

static void json_joint(outfile *out, const json_ctx *x, int s)
{
    coaster_joint j;
    int k, n = 0;
    coaster_track_joint(x->t, s, &j, NULL);
    for (k = 0; k < COASTER_SECTIONS; k++) n += x->t->section[s][k].kind != COASTER_SECTION_NONE;
    outfile_printf(out, "    {\"segment\": %d, ", s);
    report_json_str(out, "at", where_segment(x->o, x->t, s), ", ");
    report_json_num(out, "kink_deg", j.kink_deg, ", ");
    report_json_num(out, "curvature_jump", j.curvature_jump, ", ");
    outfile_printf(out, "\"lift\": %s, \"bank_fixed\": %s, \"sections\": %d}%s\n", x->t->lift[s] ? "true" : "false",
                   x->t->bank_fixed[s] ? "true" : "false",
                   n,
                   s + 1 < x->t->count ? "," : "");
}

static void json_track(outfile *out, const void *ctx)
{
    const json_ctx *x = ctx;
    coaster_vec3 lo, hi;
    int s;
    coaster_track_bounds(x->t, &lo, &hi);
    outfile_printf(out, "  \"track\": {");
    report_json_num(out, "length_m", coaster_track_length(x->t), ", ");
    outfile_printf(out, "\"segments\": %d, ", x->t->count);
    json_vec(out, "bounds_min", lo, ", ");
    json_vec(out, "bounds_max", hi, ",\n    \"joints\": [\n");
    for (s = 0; s < x->t->count; s++) json_joint(out, x, s);
    outfile_printf(out, "  ]},\n");
}

static void write_json_or_die(const char *path, const cli_track_opts *o, const coaster_track *t,
                              const coaster_ride *ride, const ride_report *rep, float top)
{
    static outfile out;
    char err[4200], valley[256];
    ride_facts f;
    json_ctx x;
    x.o = o;
    x.t = t;
    report_valley_text(ride, valley, sizeof valley, 0);
    f.mode = coaster_mode_name(coaster_ride_mode(ride));
    f.bank = coaster_bank_name(coaster_track_bank(t));
    f.limits = o->limits == CLI_LIMITS_ASTM ? "astm" : "comfort";
    f.seconds = coaster_ride_time(ride);
    f.laps = (unsigned long long)coaster_ride_laps(ride);
    f.top_speed = top;
    f.valley = valley;
    f.stopped = guard_stop_signal != 0;
    f.head = json_track;
    f.head_ctx = &x;
    if (outfile_open(&out, path, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
    report_json(rep, &f, &out);
    if (outfile_commit(&out, err, sizeof err) != 0) cli_die(EXIT_RUNTIME, "%s", err);
}

int info_run(const cli_track_opts *o, const char *json, int check, coaster_track *t)
{
    static coaster_ride ride;
    static ride_report rep;
    char valley[256];
    float top;
    load_or_die(o, t);
    print_track(stdout, o, t);
    ride_once(o, t, &ride, &rep, &top);
    print_ride(stdout, &ride, t, &rep, top);
    if (fflush(stdout) != 0 || ferror(stdout)) cli_die(EXIT_RUNTIME, "stdout: cannot write");
    if (json) write_json_or_die(json, o, t, &ride, &rep, top);
    report_valley_text(&ride, valley, sizeof valley, 1);
    return check && (report_outside(&rep) || valley[0]);
}
