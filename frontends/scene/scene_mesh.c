/* scene_mesh.c - the scene's geometry in OpenGL 1.x immediate calls, for display lists:
 * the teapot from its patches, the track (trackmesh.c's rails, ties, posts), the report's line strip,
 * the control polygon (the surroundings are scenery.c). */
#include <math.h>
#include "scene_mesh.h"
#include "trackmesh.h"
#include "vec.h"

#define TEAPOT_STEPS 10

static void vtx(coaster_vec3 p) { glVertex3f(p.x, p.y, p.z); }
static void nrm(coaster_vec3 n) { glNormal3f(n.x, n.y, n.z); }

/* ---- the teapot: bicubic patches through the library's de Casteljau ---------- */

/* z-up data into the y-up world: (x, y, z) -> (x, z, -y); spout along +x. */
static coaster_vec3 yup(coaster_vec3 p) { return vec_make(p.x, p.z, -p.y); }

static void patch_point(const coaster_vec3 *cp, float u, float v, coaster_vec3 *p, coaster_vec3 *n)
{
    coaster_vec3 du, dv, c;
    coaster_patch_eval(cp, u, v, p, &du, &dv, NULL);
    c = vec_cross(du, dv);
    if (vec_len(c) < 1e-6f) { /* a collapsed edge (the lid's tip, the bottom's centre): look just inside */
        float uu = u < 0.5f ? u + 0.01f : u - 0.01f, vv = v < 0.5f ? v + 0.01f : v - 0.01f;
        coaster_vec3 q;
        coaster_patch_eval(cp, uu, vv, &q, &du, &dv, NULL);
        c = vec_cross(du, dv);
    }
    *p = yup(*p);
    *n = yup(vec_unit(c));
}

void mesh_teapot(const teapot *pot)
{
    int i, a, b;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < pot->count; i++)
        for (a = 0; a < TEAPOT_STEPS; a++)
            for (b = 0; b < TEAPOT_STEPS; b++) {
                float u0 = (float)a / TEAPOT_STEPS, u1 = (float)(a + 1) / TEAPOT_STEPS;
                float v0 = (float)b / TEAPOT_STEPS, v1 = (float)(b + 1) / TEAPOT_STEPS;
                coaster_vec3 p[4], n[4];
                patch_point(pot->cp[i], u0, v0, &p[0], &n[0]);
                patch_point(pot->cp[i], u1, v0, &p[1], &n[1]);
                patch_point(pot->cp[i], u1, v1, &p[2], &n[2]);
                patch_point(pot->cp[i], u0, v1, &p[3], &n[3]);
                nrm(n[0]); vtx(p[0]); nrm(n[1]); vtx(p[1]); nrm(n[2]); vtx(p[2]);
                nrm(n[0]); vtx(p[0]); nrm(n[2]); vtx(p[2]); nrm(n[3]); vtx(p[3]);
            }
    glEnd();
}

/* ---- the track: trackmesh.c's geometry, as GL calls ------------------------------- */

static void gl_part(void *ctx, trackmesh_part part)
{
    (void)ctx;
    switch (part) {
    case TRACKMESH_RAILS: glColor3f(0.75f, 0.1f, 0.12f); break; /* red rails */
    case TRACKMESH_TIES: glColor3f(0.45f, 0.32f, 0.22f); break;
    case TRACKMESH_POSTS: glColor3f(0.6f, 0.6f, 0.63f); break;
    case TRACKMESH_FOOTINGS: glColor3f(0.72f, 0.7f, 0.66f); break;
    }
}
static void gl_begin(void *ctx, trackmesh_prim prim) { (void)ctx; glBegin(prim == TRACKMESH_STRIP ? GL_QUAD_STRIP : GL_QUADS); }
static void gl_normal(void *ctx, coaster_vec3 n) { (void)ctx; nrm(n); }
static void gl_vertex(void *ctx, coaster_vec3 p) { (void)ctx; vtx(p); }
static void gl_end(void *ctx) { (void)ctx; glEnd(); }
static const trackmesh_sink gl_sink = {NULL, gl_part, gl_begin, gl_normal, gl_vertex, gl_end};

void mesh_box(coaster_vec3 c, coaster_vec3 ax, coaster_vec3 ay, coaster_vec3 az) /* half-extent axes */
{
    trackmesh_box(&gl_sink, c, ax, ay, az);
}

void mesh_track(const coaster_track *tr) { trackmesh_track(tr, &gl_sink); }

void mesh_curve(const coaster_track *tr)
{
    int s, i;
    glColor3f(1.0f, 0.9f, 0.2f);
    for (s = 0; s < tr->count; s++) { /* as the report drew it: the table's 1000 steps per segment */
        coaster_table tab;
        if (coaster_track_table(tr, s, &tab, NULL) != COASTER_OK) continue;
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < tab.count; i++) glVertex3f(tab.x[i], tab.y[i], tab.z[i]);
        glEnd();
    }
}

void mesh_controls(const scene *sc, const coaster_track *tr)
{
    int s, i;
    glColor3f(0.3f, 0.3f, 0.35f);
    for (s = 0; s < tr->count; s++) {
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < 4; i++) vtx(tr->cp[s][i]);
        glEnd();
    }
    glPointSize(7.0f);
    glBegin(GL_POINTS);
    for (s = 0; s < tr->count; s++)
        for (i = 0; i < 4; i++) {
            int sel = s == sc->sel_seg && i == sc->sel_pt;
            if (i == 0 || i == 3) glColor3f(0.1f, 0.1f, 0.9f); /* joints */
            else glColor3f(0.1f, 0.7f, 0.9f);                  /* handles */
            if (sel) glColor3f(1.0f, 1.0f, 1.0f);
            vtx(tr->cp[s][i]);
        }
    glEnd();
}

/* Tiles and short line pieces, not one huge quad: fog and light are per vertex. */
