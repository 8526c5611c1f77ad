/* baseline.c - the hand-written baseline (baseline.h). Its own arrays, its own coefficients,
 * its own search and tick: only base_setup reads the library (its table, once, and the desc's
 * defaults), so what is timed or counted here is plain C. No guard for a vanishing derivative:
 * the benchmarked track has none, and a plain implementation would not check. */
#include <math.h>
#include <string.h>
#include "baseline.h"

float base_x[BASE_SEGMENTS][BASE_STEPS], base_y[BASE_SEGMENTS][BASE_STEPS], base_z[BASE_SEGMENTS][BASE_STEPS];
float base_tx[BASE_SEGMENTS][BASE_STEPS], base_ty[BASE_SEGMENTS][BASE_STEPS], base_tz[BASE_SEGMENTS][BASE_STEPS];
float base_dist[BASE_SEGMENTS][BASE_STEPS];

static float arc[BASE_SEGMENTS][BASE_STEPS]; /* segment-local arc length */
static float start[BASE_SEGMENTS + 1], length, y0;
static float coef[BASE_SEGMENTS][3][4];         /* x, y, z: c0 + c1 t + c2 t^2 + c3 t^3 */
static float dcoef[BASE_SEGMENTS][3][4];        /* c1, 2 c2, 3 c3, 6 c3 */
static int count;
static unsigned char lift[BASE_SEGMENTS];
static float lift_speed[BASE_SEGMENTS];
static coaster_section sec[BASE_SEGMENTS][COASTER_SECTIONS];
static float g, friction, drag_per_kg, dt, chain_speed, start_speed;

static void coefficients(const coaster_vec3 *p, int s)
{
    int k;
    for (k = 0; k < 3; k++) {
        float a = (&p[0].x)[k], b = (&p[1].x)[k], c = (&p[2].x)[k], d = (&p[3].x)[k];
        coef[s][k][0] = a;
        coef[s][k][1] = 3.0f * (b - a);
        coef[s][k][2] = 3.0f * (c - 2.0f * b + a);
        coef[s][k][3] = d - a + 3.0f * (b - c);
        dcoef[s][k][0] = coef[s][k][1];
        dcoef[s][k][1] = 2.0f * coef[s][k][2];
        dcoef[s][k][2] = 3.0f * coef[s][k][3];
        dcoef[s][k][3] = 6.0f * coef[s][k][3];
    }
}

void base_setup(const coaster_track *tr, const coaster_ride_desc *desc)
{
    coaster_ride_desc d = coaster_ride_desc_resolve(desc);
    int s, i;
    count = tr->count;
    for (s = 0; s < count; s++) {
        coaster_table tb;
        coaster_track_table(tr, s, &tb, NULL);
        for (i = 0; i < BASE_STEPS; i++) {
            base_x[s][i] = tb.x[i], base_y[s][i] = tb.y[i], base_z[s][i] = tb.z[i];
            base_tx[s][i] = tb.tx[i], base_ty[s][i] = tb.ty[i], base_tz[s][i] = tb.tz[i];
            arc[s][i] = tb.arc[i];
            base_dist[s][i] = tb.start + tb.arc[i];
        }
        start[s] = tb.start;
        coefficients(tr->cp[s], s);
        lift[s] = tr->lift[s];
        lift_speed[s] = tr->lift_speed[s];
        memcpy(sec[s], tr->section[s], sizeof sec[s]);
    }
    length = coaster_track_length(tr);
    start[count] = length;
    y0 = tr->cp[0][0].y;
    g = d.gravity, friction = d.friction, drag_per_kg = d.drag / d.mass, dt = 1.0f / d.rate;
    chain_speed = d.lift_speed, start_speed = d.start_speed;
}

/* Position and unit tangent by Horner. */
static inline void horner(int s, float t, coaster_point *out)
{
    float(*c)[4] = coef[s], (*e)[4] = dcoef[s];
    float dx = e[0][0] + t * (e[0][1] + t * e[0][2]), dy = e[1][0] + t * (e[1][1] + t * e[1][2]),
          dz = e[2][0] + t * (e[2][1] + t * e[2][2]);
    float inv = 1.0f / sqrtf(dx * dx + dy * dy + dz * dz);
    out->pos.x = c[0][0] + t * (c[0][1] + t * (c[0][2] + t * c[0][3]));
    out->pos.y = c[1][0] + t * (c[1][1] + t * (c[1][2] + t * c[1][3]));
    out->pos.z = c[2][0] + t * (c[2][1] + t * (c[2][2] + t * c[2][3]));
    out->tangent.x = dx * inv, out->tangent.y = dy * inv, out->tangent.z = dz * inv;
}

BENCH_NOINLINE void base_eval(int seg, float t, coaster_point *out)
{
    float f = t * (float)BASE_LAST, fr;
    int i = (int)f;
    if (i >= BASE_LAST) i = BASE_LAST - 1;
    fr = f - (float)i;
    horner(seg, t, out);
    out->distance = start[seg] + arc[seg][i] + (arc[seg][i + 1] - arc[seg][i]) * fr;
}

/* t within sample span i of segment s (arc[i] <= local < arc[i + 1]). */
static inline float span_t(int s, int i, float local)
{
    float span = arc[s][i + 1] - arc[s][i];
    return ((float)i + (span > 0.0f ? (local - arc[s][i]) / span : 0.0f)) * (1.0f / (float)BASE_LAST);
}

BENCH_NOINLINE void base_at_distance(float d, coaster_point *out)
{
    int lo = 0, hi = count, a = 0, b = BASE_LAST;
    float local, t;
    if (d >= length) d -= length;
    if (d < 0.0f) d += length;
    while (hi - lo > 1) { /* start[lo] <= d < start[hi] */
        int mid = (lo + hi) >> 1;
        if (start[mid] <= d) lo = mid; else hi = mid;
    }
    local = d - start[lo];
    while (b - a > 1) { /* arc[a] <= local < arc[b] */
        int mid = (a + b) >> 1;
        if (arc[lo][mid] <= local) a = mid; else b = mid;
    }
    t = span_t(lo, a, local);
    horner(lo, t < 1.0f ? t : 1.0f, out);
    out->distance = d;
}

/* ---- the physics tick ---------------------------------------------------------------- */
/* Height, unit tangent and curvature vector (held to a 1 mm radius) at the car. */
static inline float sense(base_ride *r)
{
    float(*c)[4] = coef[r->seg], (*e)[4] = dcoef[r->seg];
    const float t = r->t;
    float d1[3], d2[3], inv, inv2, dk, km;
    int k;
    for (k = 0; k < 3; k++) {
        d1[k] = e[k][0] + t * (e[k][1] + t * e[k][2]);
        d2[k] = e[k][1] + t * e[k][3];
    }
    inv = 1.0f / sqrtf(d1[0] * d1[0] + d1[1] * d1[1] + d1[2] * d1[2]);
    inv2 = inv * inv;
    r->tan.x = d1[0] * inv, r->tan.y = d1[1] * inv, r->tan.z = d1[2] * inv;
    dk = d2[0] * r->tan.x + d2[1] * r->tan.y + d2[2] * r->tan.z;
    r->curv.x = (d2[0] - r->tan.x * dk) * inv2;
    r->curv.y = (d2[1] - r->tan.y * dk) * inv2;
    r->curv.z = (d2[2] - r->tan.z * dk) * inv2;
    km = r->curv.x * r->curv.x + r->curv.y * r->curv.y + r->curv.z * r->curv.z;
    if (km > 1e6f) {
        float f = 1000.0f / sqrtf(km);
        r->curv.x *= f, r->curv.y *= f, r->curv.z *= f;
    }
    return (c[1][0] - y0) + t * (c[1][1] + t * (c[1][2] + t * c[1][3]));
}

/* The cursor: next segments while past their start, then samples while past their end. */
static inline void locate(base_ride *r)
{
    float local;
    if (r->dist < start[r->seg]) r->seg = 0, r->i = 0; /* wrapped over the seam */
    while (r->seg + 1 < count && r->dist >= start[r->seg + 1]) r->seg++, r->i = 0;
    local = (float)(r->dist - start[r->seg]);
    if (local <= 0.0f) { r->i = 0; r->t = 0.0f; return; }
    if (local >= arc[r->seg][BASE_LAST]) { r->i = BASE_LAST - 1; r->t = 1.0f; return; }
    while (arc[r->seg][r->i + 1] <= local) r->i++;
    r->t = span_t(r->seg, r->i, local);
}

/* The section covering (s, t): its kind and speed (the kind's default resolved). */
static int section_at(int s, float t, float *speed)
{
    int k;
    for (k = 0; k < COASTER_SECTIONS; k++) {
        const coaster_section *q = &sec[s][k];
        if (q->kind && t >= q->from && (t < q->to || q->to >= 1.0f)) {
            *speed = q->speed > 0.0f ? q->speed : q->kind == COASTER_SECTION_STATION ? COASTER_STATION_SPEED : COASTER_BRAKE_SPEED;
            return q->kind;
        }
    }
    return COASTER_SECTION_NONE;
}

/* v^2 after the chain, station tyres, launches and brakes (the library's rules, docs/reference.md). */
static float powered(const base_ride *r, float v2, float ds)
{
    float sp = 0.0f, pf = 0.0f, drive = r->speed + COASTER_DRIVE_G * g * dt;
    int kind;
    if (!lift[r->seg] && !sec[r->seg][0].kind) return v2;
    kind = section_at(r->seg, r->t, &sp);
    if (kind == COASTER_SECTION_NONE && lift[r->seg]) pf = lift_speed[r->seg] > 0.0f ? lift_speed[r->seg] : chain_speed;
    if (kind == COASTER_SECTION_STATION) pf = sp;
    if (kind == COASTER_SECTION_LAUNCH && v2 < sp * sp) {
        float up = (v2 > 0.0f ? v2 : 0.0f) + COASTER_LAUNCH_G * g * 2.0f * ds;
        v2 = up < sp * sp ? up : sp * sp;
    }
    if (pf > 0.0f && !(v2 >= pf * pf)) {
        float w = drive >= pf ? pf : drive;
        if (!(v2 >= w * w)) v2 = w * w;
    }
    if ((kind == COASTER_SECTION_BRAKE || kind == COASTER_SECTION_STATION) && v2 > sp * sp) {
        float dn = v2 - COASTER_BRAKE_G * g * 2.0f * ds;
        v2 = dn > sp * sp ? dn : sp * sp;
    }
    return v2;
}

void base_ride_start(base_ride *r)
{
    float y, v2;
    memset(r, 0, sizeof *r);
    y = sense(r);
    r->speed = start_speed;
    v2 = powered(r, start_speed * start_speed, 0.0f);
    r->energy = 0.5f * start_speed * start_speed + g * y;
    if (v2 != start_speed * start_speed) r->energy = 0.5f * v2 + g * y;
    r->speed = sqrtf(v2);
}

BENCH_NOINLINE void base_tick(base_ride *r)
{
    const float v = r->speed, ds = v * dt;
    const coaster_vec3 tn = r->tan, k = r->curv;
    const float vv = v * v; /* the library's order of operations, so both round alike */
    float nx = k.x * vv - g * tn.y * tn.x, ny = k.y * vv + (g - g * tn.y * tn.y), nz = k.z * vv - g * tn.y * tn.z;
    float loss = friction * sqrtf(nx * nx + ny * ny + nz * nz) + drag_per_kg * v * v, y, v2, w;
    r->energy -= loss * ds;
    r->dist += ds;
    if (r->dist >= length) r->dist -= length;
    locate(r);
    y = sense(r);
    v2 = (float)(2.0 * (r->energy - g * y));
    w = powered(r, v2, ds);
    if (w != v2) r->energy = 0.5f * w + g * y;
    if (!(w >= 0.0f)) r->stalled = 1, w = 0.0f;
    r->speed = sqrtf(w);
}
