/* obj.c - see obj.h. trackmesh.c hands over the renderer's primitives one call at a time;
 * they are written as they come (no mesh in memory): "v" per vertex, "vn" per normal, "f"
 * per quad, an "o" group per part. A rail strip's quads share their edges' vertices, and its
 * closing pair (the first sample again) is the first pair's. Each face is wound
 * counter-clockwise seen from its normal's side, whatever order the renderer drew it in
 * (a tie's axes are left-handed: GL does not care, a slicer does). */
#include <stdio.h>
#include <string.h>
#include "obj.h"
#include "trackmesh.h"
#include "vec.h"

typedef struct vert { coaster_vec3 p, n; long v, vn; } vert;

typedef struct objw {
    outfile *o;
    obj_counts c;
    const char *group, *pending; /* the "o" written last; the one to write before the next "v" */
    trackmesh_prim prim;
    coaster_vec3 n;              /* the current normal */
    long vn;                     /* its index, 0 until written */
    int k;                       /* vertices since begin */
    vert first[2], last[4];      /* a strip's first pair; the last four vertices (last[k % 4]) */
} objw;

/* 5 decimals (10 microns) for points, 6 for unit normals; + 0.0f prints -0 as 0. */
static void put3(objw *w, const char *tag, int digits, coaster_vec3 a)
{
    outfile_printf(w->o, "%s %.*f %.*f %.*f\n", tag, digits, (double)(a.x + 0.0f), digits, (double)(a.y + 0.0f), digits,
                   (double)(a.z + 0.0f));
}

static void on_part(void *ctx, trackmesh_part part)
{
    objw *w = ctx;
    w->pending = part == TRACKMESH_RAILS ? "rails" : part == TRACKMESH_TIES ? "ties" : "supports";
}

static void on_begin(void *ctx, trackmesh_prim prim)
{
    objw *w = ctx;
    w->prim = prim;
    w->k = 0;
}

static void on_normal(void *ctx, coaster_vec3 n)
{
    objw *w = ctx;
    w->n = n;
    w->vn = 0; /* written with the first vertex that needs it */
}

static int same(coaster_vec3 a, coaster_vec3 b) { return a.x == b.x && a.y == b.y && a.z == b.z; }

/* One quad from four vertices in order round it: reversed if its turn disagrees with the
 * normals (a degenerate quad keeps its order). */
static void quad(objw *w, const vert *a, const vert *b, const vert *c, const vert *d)
{
    coaster_vec3 turn = vec_cross(vec_sub(c->p, a->p), vec_sub(d->p, b->p));
    coaster_vec3 nsum = vec_add(vec_add(a->n, b->n), vec_add(c->n, d->n));
    if (vec_dot(turn, nsum) < 0.0f) { const vert *t = b; b = d; d = t; }
    outfile_printf(w->o, "f %ld//%ld %ld//%ld %ld//%ld %ld//%ld\n", a->v, a->vn, b->v, b->vn, c->v, c->vn, d->v, d->vn);
    w->c.faces++;
}

/* A new vertex (and the current normal, if not yet written); a strip's closing pair reuses
 * its first pair. */
static void add_vertex(objw *w, int k, vert *at, coaster_vec3 p)
{
    const vert *f = &w->first[k & 1];
    if (w->prim == TRACKMESH_STRIP && k >= 2 && same(p, f->p) && same(w->n, f->n)) {
        *at = *f;
        return;
    }
    if (w->pending != w->group) {
        outfile_printf(w->o, "o %s\n", w->pending);
        w->group = w->pending;
    }
    if (!w->vn) {
        put3(w, "vn", 6, w->n);
        w->vn = ++w->c.normals;
    }
    put3(w, "v", 5, p);
    at->p = p;
    at->n = w->n;
    at->v = ++w->c.vertices;
    at->vn = w->vn;
}

static void on_vertex(void *ctx, coaster_vec3 p)
{
    objw *w = ctx;
    int k = w->k++;
    vert *at = &w->last[k % 4];
    add_vertex(w, k, at, p);
    if (w->prim == TRACKMESH_STRIP) {
        if (k < 2) w->first[k] = *at;
        if (k >= 3 && (k & 1)) /* pairs (a, b) then (a', b'): the quad a b b' a' */
            quad(w, &w->last[(k - 3) % 4], &w->last[(k - 2) % 4], at, &w->last[(k - 1) % 4]);
    } else if (k % 4 == 3) {
        quad(w, &w->last[0], &w->last[1], &w->last[2], &w->last[3]);
    }
}

static void on_end(void *ctx) { (void)ctx; }

int obj_export(const coaster_track *tr, outfile *o, obj_counts *counts, char *err, size_t errlen)
{
    static objw w; /* static: a strip's state is small, but keep the stack free of it anyway */
    trackmesh_sink s;
    if (coaster_track_length(tr) <= 0.0f) {
        snprintf(err, errlen, "export --obj: the track is not built");
        return -1;
    }
    memset(&w, 0, sizeof w);
    w.o = o;
    w.group = w.pending = "";
    s.ctx = &w;
    s.part = on_part;
    s.begin = on_begin;
    s.normal = on_normal;
    s.vertex = on_vertex;
    s.end = on_end;
    outfile_printf(o, "# coaster-track %s: rails, ties, supports; y up, metres\n", COASTER_VERSION);
    trackmesh_track(tr, &s);
    if (counts) *counts = w.c;
    if (o->err) {
        outfile_error(o, o->is_stdout ? "stdout" : o->path, err, errlen);
        return -1;
    }
    return 0;
}
