/* emit.c - a built track as C99 source: `const coaster_track NAME = {...}` with every table
 * precomputed, floats as exact hexadecimal literals, so a firmware keeps the track in flash
 * and rides it without building it (the library writes no file: the caller's writer does). */
#include <string.h>
#include "internal.h"

typedef struct emitter {
    coaster_write_fn write;
    void *ctx;
    char buf[256];
    size_t n;
    int failed, nonfinite;
} emitter;

static void flush(emitter *e)
{
    if (e->n && !e->failed && !e->write(e->ctx, e->buf, e->n)) e->failed = 1;
    e->n = 0;
}

static void put(emitter *e, const char *s)
{
    for (; *s; s++) {
        if (e->n == sizeof e->buf) flush(e);
        e->buf[e->n++] = *s;
    }
}

static void put_u(emitter *e, unsigned long v)
{
    char d[24];
    d[coaster_priv_digits(d, v, 1)] = '\0';
    put(e, d);
}

static void put_i(emitter *e, long v)
{
    if (v < 0) put(e, "-");
    put_u(e, (unsigned long)(v < 0 ? -v : v));
}

/* A float exactly, as a C99 hexadecimal literal: -0x1.8p+3f, 0x0.000002p-126f, 0.0f. */
static void put_f(emitter *e, float f)
{
    uint32_t u, man;
    int ex, k;
    char h[16] = "0x1.";
    memcpy(&u, &f, sizeof u);
    if (u >> 31) put(e, "-");
    ex = (int)((u >> 23) & 255u);
    man = (u & 0x7fffffu) << 1; /* 24 bits: six hex digits */
    if (ex == 255) { e->nonfinite = 1; put(e, "0.0f"); return; } /* a built track has none: refused */
    if (ex == 0 && man == 0) { put(e, "0.0f"); return; }
    if (ex == 0) { h[2] = '0'; ex = 1; } /* subnormal: 0x0.mantissa p-126 */
    for (k = 0; k < 6; k++) h[4 + k] = "0123456789abcdef"[(man >> (20 - 4 * k)) & 15u];
    h[10] = '\0';
    put(e, h);
    put(e, "p");
    if (ex - 127 >= 0) put(e, "+");
    put_i(e, ex - 127);
    put(e, "f");
}

static void put_floats(emitter *e, const float *p, int n)
{
    int i;
    put(e, "{");
    for (i = 0; i < n; i++) {
        if (i) put(e, i % 6 ? ", " : ",\n    ");
        put_f(e, p[i]);
    }
    put(e, "}");
}

static void put_vec(emitter *e, vec3 v) { put_floats(e, &v.x, 3); }

static void put_ints(emitter *e, const int *ip, const unsigned char *cp, int n)
{
    int i;
    put(e, "{");
    for (i = 0; i < n; i++) {
        if (i) put(e, ", ");
        put_i(e, ip ? ip[i] : cp[i]);
    }
    put(e, "}");
}

static void field(emitter *e, const char *name)
{
    put(e, ",\n    .");
    put(e, name);
    put(e, " = ");
}

/* Per segment rows of a [segment][rows][n] float array (rows 0: [segment][n]), for the
 * segments in use. */
static void put_rows(emitter *e, const char *name, const float *base, int count, int rows, int n)
{
    int s, r, k = rows ? rows : 1;
    field(e, name);
    put(e, "{");
    for (s = 0; s < count; s++) {
        put(e, s ? ",\n   " : "");
        if (rows) put(e, "{");
        for (r = 0; r < k; r++) {
            if (r) put(e, ",\n    ");
            put_floats(e, base + ((size_t)s * (size_t)k + (size_t)r) * (size_t)n, n);
        }
        if (rows) put(e, "}");
    }
    put(e, "}");
}

static void put_desc(emitter *e, const coaster_ride_desc *d)
{
    const float f[10] = {d->mass, d->gravity, d->rate, d->speed, d->friction, d->drag, d->min_speed,
                         d->lift_speed, d->start_speed, d->start_distance};
    int i;
    field(e, "bank_ride_");
    put(e, "{(coaster_mode)");
    put_i(e, (long)d->mode);
    for (i = 0; i < 10; i++) { put(e, ", "); put_f(e, f[i]); }
    put(e, ", (coaster_classic)");
    put_i(e, (long)d->classic);
    put(e, "}");
}

/* Every segment's sections as {kind, speed, from, to} rows. */
static void put_sections(emitter *e, const coaster_track *t)
{
    int s, i;
    field(e, "section");
    put(e, "{");
    for (s = 0; s < t->count; s++) {
        put(e, s ? ",\n   {" : "{");
        for (i = 0; i < COASTER_SECTIONS; i++) {
            const coaster_section *c = &t->section[s][i];
            put(e, i ? ", {" : "{");
            put_i(e, c->kind);
            put(e, ", "); put_f(e, c->speed);
            put(e, ", "); put_f(e, c->from);
            put(e, ", "); put_f(e, c->to);
            put(e, "}");
        }
        put(e, "}");
    }
    put(e, "}");
}

static void put_header(emitter *e, const coaster_track *t, const char *name)
{
    put(e, "/* A built coaster track, written by coaster_track_emit_c: do not edit. */\n#include \"coaster.h\"\n");
    put(e, "#if COASTER_MAX_SEGMENTS != ");
    put_u(e, COASTER_MAX_SEGMENTS);
    put(e, " || COASTER_STEPS != ");
    put_u(e, COASTER_STEPS);
    put(e, " || COASTER_FRAME_KEYS != ");
    put_u(e, COASTER_FRAME_KEYS);
    put(e, "\n#error \"this track was built with -DCOASTER_MAX_SEGMENTS=");
    put_u(e, COASTER_MAX_SEGMENTS);
    put(e, " -DCOASTER_STEPS=");
    put_u(e, COASTER_STEPS);
    put(e, " -DCOASTER_FRAME_KEYS=");
    put_u(e, COASTER_FRAME_KEYS);
    put(e, "\"\n#endif\n#if !defined(COASTER_LAYOUT) || COASTER_LAYOUT != ");
    put_u(e, COASTER_LAYOUT);
    put(e, "\n#error \"this track was written for another version of coaster.h's structs: run coaster-prebuild again\"");
    put(e, "\n#endif\n\nconst coaster_track ");
    put(e, name);
    put(e, " = {\n    .caps_ = ");
    put_u(e, (unsigned long)t->caps_);
    put(e, "u");
}

/* The fields a user sets, then everything the build derived. */
static void put_body(emitter *e, const coaster_track *t)
{
    const int n = t->count;
    field(e, "count");
    put_i(e, n);
    put_rows(e, "cp", &t->cp[0][0].x, n, 4, 3);
    field(e, "lift"); put_ints(e, 0, t->lift, n);
    field(e, "lift_speed"); put_floats(e, t->lift_speed, n);
    field(e, "src_line"); put_ints(e, t->src_line, 0, n);
    field(e, "bank_fixed"); put_ints(e, 0, t->bank_fixed, n);
    field(e, "bank_deg"); put_floats(e, t->bank_deg, n);
    put_sections(e, t);
    field(e, "bank_mode_"); put(e, "(coaster_bank)"); put_i(e, (long)t->bank_mode_);
    put_desc(e, &t->bank_ride_);
    field(e, "built_"); put_i(e, t->built_);
    put_rows(e, "coef_", &t->coef_[0][0][0], n, 4, 4);
    put_rows(e, "dcoef_", &t->dcoef_[0][0][0], n, 4, 4);
    put_rows(e, "pos_", &t->pos_[0][0][0], n, 3, COASTER_STEPS);
    put_rows(e, "tan_", &t->tan_[0][0][0], n, 3, COASTER_STEPS);
    put_rows(e, "arc_", &t->arc_[0][0], n, 0, COASTER_STEPS);
    field(e, "seg_start_"); put_floats(e, t->seg_start_, n + 1);
    field(e, "length_"); put_f(e, t->length_);
    put_rows(e, "up_key_", &t->up_key_[0][0].x, n, COASTER_FRAME_KEYS, 3);
    field(e, "twist_"); put_f(e, t->twist_);
    field(e, "bbox_min_"); put_vec(e, t->bbox_min_);
    field(e, "bbox_max_"); put_vec(e, t->bbox_max_);
    put(e, "\n};\n");
}

coaster_result coaster_track_emit_c(const coaster_track *track, const char *name, coaster_write_fn write, void *ctx, coaster_status *st)
{
    emitter e;
    size_t k;
    coaster_result r = coaster_priv_check_track(track, COASTER_BUILT_FRAMES, st);
    if (r != COASTER_OK) return r;
    if (!name || !write || !name[0]) return coaster_priv_error(st, COASTER_EINVAL, "NULL or empty name, or NULL writer");
    for (k = 0; name[k]; k++) /* a C identifier */
        if (!((name[k] >= 'a' && name[k] <= 'z') || (name[k] >= 'A' && name[k] <= 'Z') || name[k] == '_' ||
              (k > 0 && name[k] >= '0' && name[k] <= '9')))
            return coaster_priv_error(st, COASTER_EINVAL, "name is not a C identifier");
    memset(&e, 0, sizeof e);
    e.write = write;
    e.ctx = ctx;
    put_header(&e, track, name);
    put_body(&e, track);
    flush(&e);
    if (e.nonfinite) return coaster_priv_error(st, COASTER_ERANGE, "a value of the track is not finite");
    return e.failed ? coaster_priv_error(st, COASTER_ESPACE, "the writer stopped (returned 0)") : COASTER_OK;
}
