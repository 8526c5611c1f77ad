/* scene.c - see scene.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include "hud.h"
#include "scene.h"
#include "train.h"
#include "scene_mesh.h"
#include "scenery.h"
#include "vec.h"

#define TEAPOT_SCALE 0.42f
#define FOVY CAM_FOVY_DEG /* degrees (camera.h: the free camera frames the track by it); scene_project, which the viewer's picking uses, reads the same matrices */
#define ZNEAR 0.1
#define ZFAR 1200.0


/* ---- frame ------------------------------------------------------------------------ */

void scene_init(scene *s, const teapot *pot)
{
    memset(s, 0, sizeof *s);
    s->pot = pot;
    s->track_dirty = 1;
    s->show_hud = 1;
    s->train = 1;
    s->sel_seg = s->sel_pt = -1;
}

void scene_track_changed(scene *s) { s->track_dirty = 1; }

void scene_free(scene *s)
{
    if (s->teapot_list) glDeleteLists(s->teapot_list, 1);
    if (s->track_list) glDeleteLists(s->track_list, 1);
    if (s->ground_list) glDeleteLists(s->ground_list, 1);
    if (s->car_list[0]) glDeleteLists(s->car_list[0], 1);
    if (s->car_list[1]) glDeleteLists(s->car_list[1], 1);
    s->teapot_list = s->track_list = s->ground_list = s->car_list[0] = s->car_list[1] = 0;
}

void scene_history(scene *s, const coaster_ride_state *st)
{
    scene_sample *p = &s->hist[s->hist_head];
    if (st->time_s + 1e-9 < s->hist_next) return;
    s->hist_next = st->time_s + SCENE_HISTORY_DT;
    p->g_vert = st->g_vert;
    p->g_lat = st->g_lat;
    p->g_long = st->g_long;
    p->segment = st->segment;
    p->lap = (unsigned long long)st->lap;
    s->hist_head = (s->hist_head + 1) % SCENE_HISTORY;
    if (s->hist_count < SCENE_HISTORY) s->hist_count++;
}

static void look_at(const view *v)
{
    coaster_vec3 f = vec_unit(vec_sub(v->target, v->eye)), sd = vec_unit(vec_cross(f, v->up)), u = vec_cross(sd, f);
    GLfloat m[16] = {sd.x, u.x, -f.x, 0, sd.y, u.y, -f.y, 0, sd.z, u.z, -f.z, 0, 0, 0, 0, 1};
    glMultMatrixf(m);
    glTranslatef(-v->eye.x, -v->eye.y, -v->eye.z);
}

/* Geometry drawn as the report did (every vertex every frame, s->immediate: the benchmark
 * baseline) or through a display list built once and again whenever *dirty is set. */
static void cached(const scene *s, GLuint *list, int *dirty, void (*emit)(const void *), const void *arg)
{
    if (s->immediate) { emit(arg); return; }
    if (!*list || (dirty && *dirty)) {
        if (!*list) *list = glGenLists(1);
        glNewList(*list, GL_COMPILE);
        emit(arg);
        glEndList();
        if (dirty) *dirty = 0;
    }
    glCallList(*list);
}

static void emit_teapot(const void *pot) { mesh_teapot(pot); }
typedef struct track_arg { const coaster_track *tr; int trees; } track_arg;
static void emit_track(const void *arg)
{
    const track_arg *a = arg;
    mesh_track(a->tr);
    scenery_station(a->tr);
    if (a->trees) scenery_trees(a->tr);
}
static void emit_ground(const void *unused) { (void)unused; scenery_ground(); }

static void emit_car(const void *front) { train_mesh_car(*(const int *)front); }

/* The train: each car at its own distance behind the lead car (the ride's point), in the track's
 * frame there. */
static void draw_train(scene *s, const coaster_track *tr, const coaster_ride_state *st)
{
    static const int kind[2] = {0, 1};
    int i;
    for (i = 0; i < TRAIN_CARS; i++) {
        coaster_point p;
        train_place(tr, st->distance, i, &p);
        glPushMatrix();
        train_transform(&p);
        cached(s, &s->car_list[i == 0], NULL, emit_car, &kind[i == 0]);
        glPopMatrix();
    }
}

static void draw_car(scene *s, const coaster_track *tr, const coaster_ride_state *st)
{
    const coaster_vec3 t = st->tangent, u = st->up, l = st->lateral;
    GLfloat m[16] = {t.x, t.y, t.z, 0, u.x, u.y, u.z, 0, l.x, l.y, l.z, 0, 0, 0, 0, 1};
    static const GLfloat diffuse[4] = {1.0f, 0.36f, 0.08f, 1}, spec[4] = {0.9f, 0.9f, 0.85f, 1};
    if (s->train) { draw_train(s, tr, st); return; }
    glPushMatrix();
    glTranslatef(st->pos.x + u.x * 0.25f, st->pos.y + u.y * 0.25f, st->pos.z + u.z * 0.25f);
    glMultMatrixf(m);
    glScalef(TEAPOT_SCALE, TEAPOT_SCALE, TEAPOT_SCALE);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 48.0f);
    cached(s, &s->teapot_list, NULL, emit_teapot, s->pot); /* tessellated once, or every frame when immediate */
    {
        static const GLfloat none[4] = {0, 0, 0, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
    }
    glEnable(GL_COLOR_MATERIAL);
    glPopMatrix();
}

void scene_draw(scene *s, const coaster_track *tr, const coaster_ride_state *st, const view *v, int w, int h,
                const hud_info *hud)
{
    static const GLfloat light_dir[4] = {0.35f, 1.0f, 0.45f, 0}, white[4] = {0.85f, 0.85f, 0.82f, 1},
                         amb[4] = {0.32f, 0.32f, 0.36f, 1};
    double top = ZNEAR * tan(FOVY * 3.14159265358979 / 360.0), right = top * (double)w / (double)(h > 0 ? h : 1);
    glViewport(0, 0, w, h);
    glClearColor(scenery_horizon[0], scenery_horizon[1], scenery_horizon[2], 1.0f);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    {   /* a jittered pass moves the whole image by a part of a pixel */
        double jx = 2.0 * right * s->jitter_x / (double)(w > 0 ? w : 1), jy = 2.0 * top * s->jitter_y / (double)(h > 0 ? h : 1);
        glFrustum(-right - jx, right - jx, -top - jy, top - jy, ZNEAR, ZFAR);
    }
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    look_at(v);
    glGetDoublev(GL_MODELVIEW_MATRIX, s->model);
    glGetDoublev(GL_PROJECTION_MATRIX, s->proj);
    glGetIntegerv(GL_VIEWPORT, s->vp);
    glLightfv(GL_LIGHT0, GL_POSITION, light_dir); /* directional, fixed in the world */
    glLightfv(GL_LIGHT0, GL_DIFFUSE, white);
    glLightfv(GL_LIGHT0, GL_SPECULAR, white);
    glLightModelfv(GL_LIGHT_MODEL_AMBIENT, amb);
    glEnable(GL_LIGHT0);
    glEnable(GL_LIGHTING);
    glColorMaterial(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE);
    glEnable(GL_COLOR_MATERIAL);
    glDisable(GL_LIGHTING);
    scenery_sky(v->eye);
    glEnable(GL_LIGHTING);
    glFogi(GL_FOG_MODE, GL_LINEAR); /* into the horizon's colour by the far plane: no edge to the ground */
    glFogfv(GL_FOG_COLOR, scenery_horizon);
    glFogf(GL_FOG_START, 150.0f);
    glFogf(GL_FOG_END, (float)ZFAR * 0.92f);
    glEnable(GL_FOG);

    cached(s, &s->ground_list, NULL, emit_ground, NULL);
    scenery_shadow(st->pos);
    {
        track_arg ta;
        ta.tr = tr;
        ta.trees = !s->no_scenery;
        cached(s, &s->track_list, &s->track_dirty, emit_track, &ta);
    }
    glDisable(GL_LIGHTING);
    if (s->show_curve) mesh_curve(tr);
    if (s->show_controls) {
        glDisable(GL_DEPTH_TEST); /* the overlay stays visible through the track */
        mesh_controls(s, tr);
        glEnable(GL_DEPTH_TEST);
    }
    glEnable(GL_LIGHTING);
    draw_car(s, tr, st);
    scene_draw_hud(s, st, w, h, hud);
}

void scene_draw_hud(scene *s, const coaster_ride_state *st, int w, int h, const hud_info *hud)
{
    if (s->show_hud && hud) hud_draw(s, st, w, h, hud);
}

static float halton(int i, int base)
{
    float f = 1.0f, r = 0.0f;
    for (; i > 0; i /= base) {
        f /= (float)base;
        r += f * (float)(i % base);
    }
    return r;
}

void scene_aa_offset(int k, int n, float *dx, float *dy)
{
    if (n <= 1) { *dx = *dy = 0.0f; return; }
    *dx = halton(k + 1, 2) - 0.5f;
    *dy = halton(k + 1, 3) - 0.5f;
}

int scene_project(const scene *s, coaster_vec3 p, float *x, float *y)
{
    double in[4] = {p.x, p.y, p.z, 1}, eye[4], clip[4];
    int r, c;
    for (r = 0; r < 4; r++) {
        eye[r] = 0;
        for (c = 0; c < 4; c++) eye[r] += s->model[c * 4 + r] * in[c];
    }
    for (r = 0; r < 4; r++) {
        clip[r] = 0;
        for (c = 0; c < 4; c++) clip[r] += s->proj[c * 4 + r] * eye[c];
    }
    if (clip[3] <= 1e-9) { /* behind the eye: no position on the image */
        *x = *y = 0.0f;
        return 0;
    }
    *x = (float)(s->vp[0] + (clip[0] / clip[3] * 0.5 + 0.5) * s->vp[2]);
    *y = (float)(s->vp[3] - (s->vp[1] + (clip[1] / clip[3] * 0.5 + 0.5) * s->vp[3]));
    return 1;
}
