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

static void field(emitter *e, const char *name)
{
    put(e, ",\n    .");
    put(e, name);
    put(e, " = ");
}

/* `static const TYPE NAME_FIELD` and the dimensions that follow it, as "[3][4] = ". */
static void array(emitter *e, const char *type, const char *name, const char *field_name, const int dims[3])
{
    int i;
    put(e, "static const ");
    put(e, type);
    put(e, " ");
    put(e, name);
    put(e, "__"); /* not NAME_field: "coaster" + "_section" would be the library's type */
    put(e, field_name);
    for (i = 0; i < 3 && dims[i]; i++) { put(e, "["); put_u(e, (unsigned long)dims[i]); put(e, "]"); }
    put(e, " = ");
}

/* Per segment rows of a [segment][rows][n] float array (rows 0: [segment][n]), for the segments
 * in use, as a static array of the name given. */
static void put_rows(emitter *e, const char *type, const char *name, const char *field_name, const float *base, int count,
                     int rows, int n)
{
    int s, r, k = rows ? rows : 1, dims[3];
    dims[0] = count, dims[1] = rows ? rows : n, dims[2] = rows ? n : 0;
    if (type[0] == 'c') dims[2] = 0; /* coaster_vec3: the 3 is the struct's */
    array(e, type, name, field_name, dims);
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
    put(e, "};\n");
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
static void put_sections(emitter *e, const coaster_track *t, const char *name)
{
    int s, i, dims[3];
    dims[0] = t->count, dims[1] = COASTER_SECTIONS, dims[2] = 0;
    array(e, "coaster_section", name, "section", dims);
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
    put(e, "};\n");
}

/* A one-row array of ints or bytes (ip or cp), or of floats (fp). */
static void put_list(emitter *e, const char *type, const char *name, const char *field_name, const int *ip,
                     const unsigned char *cp, const float *fp, int n)
{
    int dims[3], i;
    dims[0] = n, dims[1] = dims[2] = 0;
    array(e, type, name, field_name, dims);
    if (fp) put_floats(e, fp, n);
    else {
        put(e, "{");
        for (i = 0; i < n; i++) { if (i) put(e, ", "); put_i(e, ip ? ip[i] : cp[i]); }
        put(e, "}");
    }
    put(e, ";\n");
}

/* Exactly the storage the track's segments need: one static array for each of its arrays. */
static void put_arrays(emitter *e, const coaster_track *t, const char *name)
{
    const int n = t->count, steps = t->steps_;
    put_rows(e, "coaster_vec3", name, "cp", &t->cp[0][0].x, n, 4, 3);
    put_list(e, "unsigned char", name, "lift", 0, t->lift, 0, n);
    put_list(e, "float", name, "lift_speed", 0, 0, t->lift_speed, n);
    put_list(e, "int", name, "src_line", t->src_line, 0, 0, n);
    put_list(e, "unsigned char", name, "bank_fixed", 0, t->bank_fixed, 0, n);
    put_list(e, "float", name, "bank_deg", 0, 0, t->bank_deg, n);
    put_sections(e, t, name);
    put_rows(e, "float", name, "coef_", &t->coef_[0][0][0], n, 4, 4);
    put_rows(e, "float", name, "dcoef_", &t->dcoef_[0][0][0], n, 4, 4);
    put_rows(e, "float", name, "pos_", t->pos_, n, 3, steps);
    put_rows(e, "float", name, "tan_", t->tan_, n, 3, steps);
    put_rows(e, "float", name, "arc_", t->arc_, n, 0, steps);
    put_list(e, "float", name, "seg_start_", 0, 0, t->seg_start_, n + 1);
    put_rows(e, "coaster_vec3", name, "up_key_", &t->up_key_[0].x, n, t->keys_, 3);
}

/* A pointer field to its array (const cast away: the library never writes a track without work_). */
static void point_to(emitter *e, const char *name, const char *field_name, const char *type)
{
    field(e, field_name);
    put(e, "(");
    put(e, type);
    put(e, ")");
    put(e, name);
    put(e, "__");
    put(e, field_name);
}

static void put_struct(emitter *e, const coaster_track *t, const char *name)
{
    static const char fields[14][2][40] = { /* arrays, not pointers: no relocation, no writable data */
        {"cp", "coaster_vec3 (*)[4]"}, {"lift", "unsigned char *"}, {"lift_speed", "float *"}, {"src_line", "int *"},
        {"bank_fixed", "unsigned char *"}, {"bank_deg", "float *"}, {"section", "coaster_section (*)[COASTER_SECTIONS]"},
        {"coef_", "float (*)[4][4]"}, {"dcoef_", "float (*)[4][4]"}, {"pos_", "float *"}, {"tan_", "float *"},
        {"arc_", "float *"}, {"seg_start_", "float *"}, {"up_key_", "coaster_vec3 *"}};
    int i;
    put(e, "\nconst coaster_track ");
    put(e, name);
    put(e, " = {\n    .count = ");
    put_i(e, t->count);
    for (i = 0; i < 14; i++) point_to(e, name, fields[i][0], fields[i][1]);
    field(e, "magic_"); put_u(e, (unsigned long)t->magic_); put(e, "u");
    field(e, "cap_"); put_i(e, t->count);
    field(e, "steps_"); put_i(e, t->steps_);
    field(e, "keys_"); put_i(e, t->keys_);
    field(e, "built_"); put_i(e, t->built_);
    field(e, "last_"); put_f(e, t->last_);
    field(e, "inv_last_"); put_f(e, t->inv_last_);
    field(e, "bank_mode_"); put(e, "(coaster_bank)"); put_i(e, (long)t->bank_mode_);
    put_desc(e, &t->bank_ride_);
    field(e, "length_"); put_f(e, t->length_);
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
    put(&e, "/* A built coaster track, written by coaster_track_emit_c: do not edit. */\n#include \"coaster.h\"\n"
            "#if !defined(COASTER_VERSION_NUM) || COASTER_VERSION_NUM / 100 != 4\n"
            "#error \"this track was written for libcoaster 0.4's track layout: run coaster-prebuild again\"\n#endif\n");
    put_arrays(&e, track, name);
    put_struct(&e, track, name);
    flush(&e);
    if (e.nonfinite) return coaster_priv_error(st, COASTER_ERANGE, "a value of the track is not finite");
    return e.failed ? coaster_priv_error(st, COASTER_ESPACE, "the writer stopped (returned 0)") : COASTER_OK;
}
