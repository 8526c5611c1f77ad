/* report.c - see report.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "cli.h"
#include "report.h"

int report_init(ride_report *r, const coaster_track *track, const coaster_ride_state *start, int limits, char *err,
                size_t errlen)
{
    coaster_status st;
    r->limits = limits;
    if (coaster_meter_init(&r->meter, track, NULL, &st) != COASTER_OK) {
        snprintf(err, errlen, "cannot keep the ride's statistics: %s", st.message);
        return -1;
    }
    coaster_meter_add(&r->meter, start, 0.0);
    return 0;
}

void report_read(const ride_report *r, coaster_meter_report *out)
{
    if (coaster_meter_read(&r->meter, out, NULL) != COASTER_OK) memset(out, 0, sizeof *out);
}

static int outside(const ride_report *r, const coaster_meter_report *m)
{
    return r->limits == CLI_LIMITS_ASTM ? m->exceeded : m->envelope.outside;
}

int report_outside(const ride_report *r)
{
    coaster_meter_report m;
    report_read(r, &m);
    return outside(r, &m);
}

/* ---- text --------------------------------------------------------------------------------- */

/* The largest kink and curvature jump over the track's joints. */
static void worst_joint(const coaster_track *tr, coaster_joint *w)
{
    int j;
    memset(w, 0, sizeof *w);
    for (j = 0; j < tr->count; j++) {
        coaster_joint jt;
        if (coaster_track_joint(tr, j, &jt, NULL) != COASTER_OK) continue;
        if (jt.kink_deg > w->kink_deg) w->kink_deg = jt.kink_deg;
        if (jt.curvature_jump > w->curvature_jump) w->curvature_jump = jt.curvature_jump;
    }
}

static void print_envelope(const coaster_envelope *e, const coaster_track *tr, FILE *f, const char *pre)
{
    coaster_joint w;
    const coaster_limits *l = &e->limits;
    worst_joint(tr, &w);
    fprintf(f, "%sforces: vertical %+.2f..%+.2f g, lateral %.2f g max, airtime %.2f s, "
            "load step %.3f g between ticks (at %.1f m)\n", pre, e->vert_min, e->vert_max, e->lat_max, e->airtime,
            e->step_max, e->step_at);
    fprintf(f, "%sjoints: largest kink %.2f deg, curvature jump %.4f 1/m\n", pre, w.kink_deg, w.curvature_jump);
    fprintf(f, "%s%s the envelope (vertical %+.1f..%+.1f g, |lateral| <= %.1f g, held %.1f s); "
            "longest outside %.2f s\n", pre, e->outside ? "OUTSIDE" : "inside", l->vert_min, l->vert_max, l->lat_max,
            l->hold_s, e->held_max);
}

/* The worst event of each axis against the limits by duration. */
static void print_judge(const coaster_meter_report *j, FILE *f, const char *pre)
{
    int a;
    fprintf(f, "%s%s the limits by duration (after ASTM F2291, 5 Hz low-pass; docs/ride.md)\n", pre,
            j->exceeded ? "OUTSIDE" : "within");
    for (a = 0; a < COASTER_AXES; a++) {
        const coaster_event *e = &j->worst[a];
        if (e->segment < 0) {
            fprintf(f, "%s  %-5s no load held 0.2 s\n", pre, coaster_axis_name((coaster_axis)a));
            continue;
        }
        fprintf(f, "%s  %-5s %.2f g held %.2f s at %.1f m (segment %d, %.2f s), limit %.1f g, margin %+.2f g%s\n", pre,
                coaster_axis_name((coaster_axis)a), e->load, e->seconds, e->distance, e->segment, e->time, e->limit,
                e->margin, e->margin < 0.0f ? "  EXCEEDED" : "");
    }
}

static void print_stats(const coaster_stats *s, FILE *f, const char *pre)
{
    fprintf(f, "%sstats: length %.1f m, height %.1f..%.1f m, largest drop %.1f m, top speed %.1f m/s, "
            "lap %.1f s, %d inversion%s, airtime %.2f s in %d moment%s, %d direction change%s\n", pre,
            s->length, s->height_min, s->height_max, s->drop_max, s->speed_max, s->lap_time, s->inversions,
            s->inversions == 1 ? "" : "s", s->airtime, s->air_moments, s->air_moments == 1 ? "" : "s",
            s->direction_changes, s->direction_changes == 1 ? "" : "s");
    fprintf(f, "%slargest loads: up %.2f g, air %.2f g, side %.2f g, back %.2f g, front %.2f g\n", pre,
            s->load_max[COASTER_AXIS_UP], s->load_max[COASTER_AXIS_AIR], s->load_max[COASTER_AXIS_SIDE],
            s->load_max[COASTER_AXIS_BACK], s->load_max[COASTER_AXIS_FRONT]);
}

static void print_rating(const char *name, const coaster_rating *r, FILE *f, const char *pre)
{
    char line[512];
    int i, n = snprintf(line, sizeof line, "%s %.2f =", name, r->total);
    for (i = 0; i < r->count && n > 0 && (size_t)n < sizeof line; i++)
        n += snprintf(line + n, sizeof line - (size_t)n, "%s %s %+.2f", i ? "," : "", r->term[i].name, r->term[i].value);
    fprintf(f, "%s%s\n", pre, line);
}

void report_print(const ride_report *r, const coaster_track *track, FILE *f, const char *pre)
{
    coaster_meter_report m;
    if (coaster_meter_read(&r->meter, &m, NULL) != COASTER_OK) return;
    print_envelope(&m.envelope, track, f, pre);
    if (r->limits == CLI_LIMITS_ASTM) print_judge(&m, f, pre);
    print_stats(&m.stats, f, pre);
    print_rating("excitement", &m.ratings.excitement, f, pre);
    print_rating("intensity", &m.ratings.intensity, f, pre);
    print_rating("nausea", &m.ratings.nausea, f, pre);
}

/* ---- JSON -------------------------------------------------------------------------------- */

/* A number as JSON has them: no nan or inf (null instead), enough digits to read back. */
void report_json_value(outfile *o, double v, const char *after)
{
    if (isfinite(v)) outfile_printf(o, "%.9g%s", v, after);
    else outfile_printf(o, "null%s", after);
}

void report_json_num(outfile *o, const char *key, double v, const char *after)
{
    outfile_printf(o, "\"%s\": ", key);
    report_json_value(o, v, after);
}

void report_json_str(outfile *o, const char *key, const char *v, const char *after)
{
    outfile_printf(o, "\"%s\": \"", key);
    for (; *v; v++) {
        unsigned char c = (unsigned char)*v;
        if (c == '"' || c == '\\') outfile_printf(o, "\\%c", c);
        else if (c < 0x20) outfile_printf(o, "\\u%04x", c);
        else outfile_printf(o, "%c", c);
    }
    outfile_printf(o, "\"%s", after);
}

static void json_ride(outfile *o, const ride_facts *f)
{
    outfile_printf(o, "  \"ride\": {");
    report_json_str(o, "mode", f->mode, ", ");
    report_json_str(o, "bank", f->bank, ", ");
    report_json_num(o, "seconds", f->seconds, ", ");
    outfile_printf(o, "\"laps\": %llu, ", f->laps);
    report_json_num(o, "top_speed_mps", f->top_speed, ", ");
    if (f->valley[0]) report_json_str(o, "valley", f->valley, ", ");
    else outfile_printf(o, "\"valley\": null, ");
    outfile_printf(o, "\"stopped_by_signal\": %s},\n", f->stopped ? "true" : "false");
}

static void json_stats(outfile *o, const coaster_stats *s)
{
    int a;
    outfile_printf(o, "  \"stats\": {");
    report_json_num(o, "length_m", s->length, ", ");
    report_json_num(o, "height_max_m", s->height_max, ", ");
    report_json_num(o, "height_min_m", s->height_min, ", ");
    report_json_num(o, "drop_max_m", s->drop_max, ", ");
    report_json_num(o, "speed_max_mps", s->speed_max, ", ");
    report_json_num(o, "lap_time_s", s->lap_time, ", ");
    outfile_printf(o, "\"inversions\": %d, ", s->inversions);
    report_json_num(o, "airtime_s", s->airtime, ", ");
    outfile_printf(o, "\"air_moments\": %d, \"direction_changes\": %d, ", s->air_moments, s->direction_changes);
    report_json_num(o, "seconds", s->seconds, ", ");
    outfile_printf(o, "\"load_max_g\": {");
    for (a = 0; a < COASTER_AXES; a++) report_json_num(o, coaster_axis_name((coaster_axis)a), s->load_max[a], a + 1 < COASTER_AXES ? ", " : "");
    outfile_printf(o, "}},\n");
}

static void json_rating(outfile *o, const char *name, const coaster_rating *r, const char *after)
{
    int i;
    outfile_printf(o, "    \"%s\": {", name);
    report_json_num(o, "total", r->total, ", ");
    outfile_printf(o, "\"terms\": [");
    for (i = 0; i < r->count; i++) {
        outfile_printf(o, "{");
        report_json_str(o, "name", r->term[i].name, ", ");
        report_json_num(o, "value", r->term[i].value, i + 1 < r->count ? "}, " : "}");
    }
    outfile_printf(o, "]}%s\n", after);
}

static void json_comfort(outfile *o, const coaster_envelope *e)
{
    outfile_printf(o, "    \"comfort\": {\"outside\": %s, ", e->outside ? "true" : "false");
    report_json_num(o, "vert_min_g", e->vert_min, ", ");
    report_json_num(o, "vert_max_g", e->vert_max, ", ");
    report_json_num(o, "lat_max_g", e->lat_max, ", ");
    report_json_num(o, "airtime_s", e->airtime, ", ");
    report_json_num(o, "held_max_s", e->held_max, ", ");
    report_json_num(o, "step_max_g", e->step_max, ", ");
    report_json_num(o, "step_at_m", e->step_at, "},\n");
}

static void json_astm(outfile *o, const coaster_meter_report *j)
{
    int a;
    outfile_printf(o, "    \"astm\": {\"exceeded\": %s, \"worst\": {\n", j->exceeded ? "true" : "false");
    for (a = 0; a < COASTER_AXES; a++) {
        const coaster_event *e = &j->worst[a];
        outfile_printf(o, "      \"%s\": {", coaster_axis_name((coaster_axis)a));
        report_json_num(o, "load_g", e->load, ", ");
        report_json_num(o, "seconds", e->seconds, ", ");
        report_json_num(o, "limit_g", e->limit, ", ");
        report_json_num(o, "margin_g", e->margin, ", ");
        report_json_num(o, "distance_m", e->distance, ", ");
        outfile_printf(o, "\"segment\": %d, ", e->segment);
        report_json_num(o, "time_s", e->time, a + 1 < COASTER_AXES ? "},\n" : "}\n");
    }
    outfile_printf(o, "    }}\n");
}

void report_json(const ride_report *r, const ride_facts *f, outfile *out)
{
    coaster_meter_report m;
    report_read(r, &m);
    outfile_printf(out, "{\n");
    if (f->head) f->head(out, f->head_ctx);
    json_ride(out, f);
    json_stats(out, &m.stats);
    outfile_printf(out, "  \"ratings\": {\n");
    json_rating(out, "excitement", &m.ratings.excitement, ",");
    json_rating(out, "intensity", &m.ratings.intensity, ",");
    json_rating(out, "nausea", &m.ratings.nausea, "");
    outfile_printf(out, "  },\n  \"limits\": {");
    report_json_str(out, "active", f->limits, ", ");
    outfile_printf(out, "\"outside\": %s,\n", outside(r, &m) ? "true" : "false");
    json_comfort(out, &m.envelope);
    json_astm(out, &m);
    outfile_printf(out, "  }\n}\n");
}

/* Where a car that could not crest rolled back and came to rest, into buf (empty if it did not):
 * for the summary, or (why = 1) as the reason --check fails. */
void report_valley_text(const coaster_ride *ride, char *buf, size_t n, int why)
{
    coaster_valley v;
    buf[0] = '\0';
    if (!coaster_ride_valley(ride, &v)) return;
    if (v.at_rest && why)
        snprintf(buf, n, "the car came to rest in a valley at %.1f m after %.1f s", v.rest_at, v.rest_time);
    else if (v.at_rest && v.rolled_back)
        snprintf(buf, n, "valley at %.1f m after %.1f s (rolled back at %.1f m after %.1f s, then came to rest)",
                 v.rest_at, v.rest_time, v.back_at, v.back_time);
    else if (v.at_rest)
        snprintf(buf, n, "valley at %.1f m after %.1f s (the car stopped there)", v.rest_at, v.rest_time);
    else
        snprintf(buf, n, "%srolled back at %.1f m after %.1f s (still swinging)", why ? "the car " : "", v.back_at,
                 v.back_time);
}
