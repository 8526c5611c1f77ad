/* scene.c - see scene.h. */
#include <math.h>
#include <stdio.h>
#include <string.h>
#include <stb/stb_easy_font.h>
#include "scene.h"

#define TEAPOT_STEPS 10
#define TEAPOT_SCALE 0.42f
#define RAIL_HALF 0.55f
#define RAIL_SIZE 0.07f
#define SAMPLE_STEP 0.5f
#define RAIL_SAMPLES_MAX 20000 /* per rail strip: 160k vertices at most */
#define TIES_MAX 10000
#define FOVY 60.0
#define ZNEAR 0.1
#define ZFAR 1200.0

static const GLfloat sky[4] = {0.55f, 0.72f, 0.92f, 1.0f};

typedef coaster_vec3 v3;
static v3 mk(float x, float y, float z) { v3 r; r.x = x; r.y = y; r.z = z; return r; }
static v3 add(v3 a, v3 b) { return mk(a.x + b.x, a.y + b.y, a.z + b.z); }
static v3 sub(v3 a, v3 b) { return mk(a.x - b.x, a.y - b.y, a.z - b.z); }
static v3 mul(v3 a, float s) { return mk(a.x * s, a.y * s, a.z * s); }
static v3 cross(v3 a, v3 b) { return mk(a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x); }
static float len(v3 a) { return sqrtf(a.x * a.x + a.y * a.y + a.z * a.z); }
static v3 unit(v3 a) { float l = len(a); return l > 1e-12f ? mul(a, 1.0f / l) : mk(0, 1, 0); }
static void vtx(v3 p) { glVertex3f(p.x, p.y, p.z); }
static void nrm(v3 n) { glNormal3f(n.x, n.y, n.z); }

/* ---- the teapot: bicubic patches through the library's de Casteljau ---------- */

/* z-up data into the y-up world: (x, y, z) -> (x, z, -y); spout along +x. */
static v3 yup(v3 p) { return mk(p.x, p.z, -p.y); }

static void patch_point(const coaster_vec3 *cp, float u, float v, v3 *p, v3 *n)
{
    v3 du, dv, c;
    coaster_patch_eval(cp, u, v, p, &du, &dv);
    c = cross(du, dv);
    if (len(c) < 1e-6f) { /* a collapsed edge (the lid's tip, the bottom's centre): look just inside */
        float uu = u < 0.5f ? u + 0.01f : u - 0.01f, vv = v < 0.5f ? v + 0.01f : v - 0.01f;
        v3 q;
        coaster_patch_eval(cp, uu, vv, &q, &du, &dv);
        c = cross(du, dv);
    }
    *p = yup(*p);
    *n = yup(unit(c));
}

static void emit_teapot(const teapot *pot)
{
    int i, a, b;
    glBegin(GL_TRIANGLES);
    for (i = 0; i < pot->count; i++)
        for (a = 0; a < TEAPOT_STEPS; a++)
            for (b = 0; b < TEAPOT_STEPS; b++) {
                float u0 = (float)a / TEAPOT_STEPS, u1 = (float)(a + 1) / TEAPOT_STEPS;
                float v0 = (float)b / TEAPOT_STEPS, v1 = (float)(b + 1) / TEAPOT_STEPS;
                v3 p[4], n[4];
                patch_point(pot->cp[i], u0, v0, &p[0], &n[0]);
                patch_point(pot->cp[i], u1, v0, &p[1], &n[1]);
                patch_point(pot->cp[i], u1, v1, &p[2], &n[2]);
                patch_point(pot->cp[i], u0, v1, &p[3], &n[3]);
                nrm(n[0]); vtx(p[0]); nrm(n[1]); vtx(p[1]); nrm(n[2]); vtx(p[2]);
                nrm(n[0]); vtx(p[0]); nrm(n[2]); vtx(p[2]); nrm(n[3]); vtx(p[3]);
            }
    glEnd();
}

/* ---- the track ---------------------------------------------------------------- */

static void box_face(v3 c, v3 a, v3 b, v3 n) /* quad centred at c spanning +-a, +-b, facing n */
{
    nrm(n);
    vtx(sub(sub(c, a), b)); vtx(sub(add(c, a), b)); vtx(add(add(c, a), b)); vtx(add(sub(c, a), b));
}

static void box(v3 c, v3 ax, v3 ay, v3 az) /* half-extent axes */
{
    box_face(add(c, ax), ay, az, unit(ax)); box_face(sub(c, ax), az, ay, unit(mul(ax, -1)));
    box_face(add(c, ay), az, ax, unit(ay)); box_face(sub(c, ay), ax, az, unit(mul(ay, -1)));
    box_face(add(c, az), ax, ay, unit(az)); box_face(sub(c, az), ay, ax, unit(mul(az, -1)));
}

/* Samples along the track: one per `step` metres, but never more than `cap`, so any valid
 * track (up to 1e6 m across) draws in bounded time and memory; a huge track is drawn
 * coarser, which at its size no screen can tell. */
static int samples(const coaster_track *tr, float step, int cap)
{
    float n = ceilf(coaster_track_length(tr) / step);
    return n < 1.0f ? 1 : n > (float)cap ? cap : (int)n;
}

static void emit_rails(const coaster_track *tr)
{
    int n = samples(tr, SAMPLE_STEP, RAIL_SAMPLES_MAX), i, side, k;
    for (side = -1; side <= 1; side += 2) {
        /* a square tube: four strips, each following the track frame */
        for (k = 0; k < 4; k++) {
            glBegin(GL_QUAD_STRIP);
            for (i = 0; i <= n; i++) {
                coaster_point p;
                v3 c, d1, d2, nn;
                float a0 = (float)k * 1.5707963f + 0.7853982f, a1 = a0 + 1.5707963f;
                coaster_track_at_distance(tr, (float)(i % n) * coaster_track_length(tr) / (float)n, &p);
                c = add(add(p.pos, mul(p.lateral, side * RAIL_HALF)), mul(p.up, 0.2f));
                d1 = add(mul(p.up, cosf(a0) * RAIL_SIZE), mul(p.lateral, sinf(a0) * RAIL_SIZE));
                d2 = add(mul(p.up, cosf(a1) * RAIL_SIZE), mul(p.lateral, sinf(a1) * RAIL_SIZE));
                nn = unit(add(d1, d2));
                nrm(nn);
                vtx(add(c, d1));
                vtx(add(c, d2));
            }
            glEnd();
        }
    }
}

static void emit_ties_and_posts(const coaster_track *tr)
{
    int nties = coaster_track_length(tr) > (float)TIES_MAX ? TIES_MAX : (int)floorf(coaster_track_length(tr)), i; /* a tie a metre */
    glBegin(GL_QUADS);
    glColor3f(0.45f, 0.32f, 0.22f);
    for (i = 0; i < nties; i++) {
        coaster_point p;
        coaster_track_at_distance(tr, (float)i * coaster_track_length(tr) / (float)nties, &p);
        box(add(p.pos, mul(p.up, 0.1f)), mul(p.lateral, RAIL_HALF + 0.15f), mul(p.up, 0.05f), mul(p.tangent, 0.12f));
    }
    glColor3f(0.6f, 0.6f, 0.63f);
    for (i = 0; i < nties; i += 6) {
        coaster_point p;
        coaster_track_at_distance(tr, (float)i * coaster_track_length(tr) / (float)nties, &p);
        if (p.pos.y > 1.5f && p.up.y > 0.3f) { /* high parts that face up stand on a post */
            float top = p.pos.y + 0.05f * p.up.y;
            box(mk(p.pos.x, top * 0.5f, p.pos.z), mk(0.14f, 0, 0), mk(0, top * 0.5f, 0), mk(0, 0, 0.14f));
        }
    }
    glEnd();
}

static void emit_track(const coaster_track *tr)
{
    glColor3f(0.75f, 0.1f, 0.12f); /* red rails */
    emit_rails(tr);
    emit_ties_and_posts(tr);
}

static void emit_curve(const coaster_track *tr)
{
    int s, i;
    glColor3f(1.0f, 0.9f, 0.2f);
    for (s = 0; s < tr->count; s++) { /* as the report drew it: the table's 1000 steps per segment */
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < COASTER_STEPS; i++) {
            coaster_point p;
            coaster_track_sample(tr, s, i, &p);
            vtx(p.pos);
        }
        glEnd();
    }
}

static void emit_controls(const scene *sc, const coaster_track *tr)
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
static void emit_ground(void)
{
    const int ext = 400, tile = 20;
    int i, j;
    glBegin(GL_QUADS);
    glNormal3f(0, 1, 0);
    glColor3f(0.36f, 0.52f, 0.3f);
    for (i = -ext; i < ext; i += tile)
        for (j = -ext; j < ext; j += tile) {
            glVertex3f((float)i, 0, (float)j); glVertex3f((float)i, 0, (float)(j + tile));
            glVertex3f((float)(i + tile), 0, (float)(j + tile)); glVertex3f((float)(i + tile), 0, (float)j);
        }
    glEnd();
    glDisable(GL_LIGHTING);
    glColor3f(0.28f, 0.42f, 0.24f);
    glBegin(GL_LINES);
    for (i = -200; i <= 200; i += 5)
        for (j = -200; j < 200; j += tile) {
            glVertex3f((float)i, 0.02f, (float)j); glVertex3f((float)i, 0.02f, (float)(j + tile));
            glVertex3f((float)j, 0.02f, (float)i); glVertex3f((float)(j + tile), 0.02f, (float)i);
        }
    glEnd();
    glEnable(GL_LIGHTING);
}

/* ---- frame ------------------------------------------------------------------------ */

void scene_init(scene *s, const teapot *pot)
{
    memset(s, 0, sizeof *s);
    s->pot = pot;
    s->track_dirty = 1;
    s->show_hud = 1;
    s->sel_seg = s->sel_pt = -1;
}

void scene_track_changed(scene *s) { s->track_dirty = 1; }

void scene_free(scene *s)
{
    if (s->teapot_list) glDeleteLists(s->teapot_list, 1);
    if (s->track_list) glDeleteLists(s->track_list, 1);
    if (s->ground_list) glDeleteLists(s->ground_list, 1);
    s->teapot_list = s->track_list = s->ground_list = 0;
}

void scene_history(scene *s, double time_s, float speed)
{
    if (time_s + 1e-9 < s->hist_next) return;
    s->hist_next = time_s + SCENE_HISTORY_DT;
    s->hist[s->hist_head] = speed;
    s->hist_head = (s->hist_head + 1) % SCENE_HISTORY;
    if (s->hist_count < SCENE_HISTORY) s->hist_count++;
}

static void look_at(const view *v)
{
    v3 f = unit(sub(v->target, v->eye)), sd = unit(cross(f, v->up)), u = cross(sd, f);
    GLfloat m[16] = {sd.x, u.x, -f.x, 0, sd.y, u.y, -f.y, 0, sd.z, u.z, -f.z, 0, 0, 0, 0, 1};
    glMultMatrixf(m);
    glTranslatef(-v->eye.x, -v->eye.y, -v->eye.z);
}

static void draw_car(scene *s, const coaster_ride_state *st)
{
    const coaster_vec3 t = st->tangent, u = st->up, l = st->lateral;
    GLfloat m[16] = {t.x, t.y, t.z, 0, u.x, u.y, u.z, 0, l.x, l.y, l.z, 0, 0, 0, 0, 1};
    static const GLfloat diffuse[4] = {1.0f, 0.36f, 0.08f, 1}, spec[4] = {0.9f, 0.9f, 0.85f, 1};
    glPushMatrix();
    glTranslatef(st->pos.x + u.x * 0.25f, st->pos.y + u.y * 0.25f, st->pos.z + u.z * 0.25f);
    glMultMatrixf(m);
    glScalef(TEAPOT_SCALE, TEAPOT_SCALE, TEAPOT_SCALE);
    glDisable(GL_COLOR_MATERIAL);
    glMaterialfv(GL_FRONT_AND_BACK, GL_AMBIENT_AND_DIFFUSE, diffuse);
    glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, spec);
    glMaterialf(GL_FRONT_AND_BACK, GL_SHININESS, 48.0f);
    if (s->immediate) {
        emit_teapot(s->pot); /* re-tessellated every frame, as the report's glutSolidTeapot-era code did */
    } else {
        if (!s->teapot_list) { /* tessellated once */
            s->teapot_list = glGenLists(1);
            glNewList(s->teapot_list, GL_COMPILE);
            emit_teapot(s->pot);
            glEndList();
        }
        glCallList(s->teapot_list);
    }
    {
        static const GLfloat none[4] = {0, 0, 0, 1};
        glMaterialfv(GL_FRONT_AND_BACK, GL_SPECULAR, none);
    }
    glEnable(GL_COLOR_MATERIAL);
    glPopMatrix();
}

/* stb_easy_font needs ~270 bytes of quads per character: draw line by line. */
static void text(float x, float y, float sc, const char *str, float r, float g, float b)
{
    static char buf[200000];
    char line[512];
    int row = 0;
    glColor3f(r, g, b);
    glEnableClientState(GL_VERTEX_ARRAY);
    while (*str) {
        size_t n = strcspn(str, "\n"), i;
        int quads;
        if (n >= sizeof line) n = sizeof line - 1;
        memcpy(line, str, n);
        line[n] = '\0';
        /* the font has glyphs for 32..126 only: anything else (UTF-8, a tab) shows as '?' */
        for (i = 0; i < n; i++)
            if ((unsigned char)line[i] < 32 || (unsigned char)line[i] > 126) line[i] = '?';
        quads = stb_easy_font_print(0, 0, line, NULL, buf, sizeof buf);
        glPushMatrix();
        glTranslatef(x, y + (float)row * 11.0f * sc, 0);
        glScalef(sc, sc, 1);
        glVertexPointer(2, GL_FLOAT, 16, buf);
        glDrawArrays(GL_QUADS, 0, quads * 4);
        glPopMatrix();
        str += n;
        if (*str == '\n') str++;
        row++;
    }
    glDisableClientState(GL_VERTEX_ARRAY);
}

static void panel(float x0, float y0, float x1, float y1)
{
    glColor4f(0.05f, 0.07f, 0.1f, 0.6f);
    glBegin(GL_QUADS);
    glVertex2f(x0, y0); glVertex2f(x1, y0); glVertex2f(x1, y1); glVertex2f(x0, y1);
    glEnd();
}

static void draw_hud(const scene *s, const coaster_ride_state *st, int w, int h, const hud_info *hud)
{
    char line[512];
    float sc = h >= 600 ? 2.0f : 1.0f, lh = 11.0f * sc, x = 10, y = 10;
    int i;
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glOrtho(0, w, h, 0, -1, 1);
    glMatrixMode(GL_MODELVIEW);
    glLoadIdentity();
    glDisable(GL_LIGHTING);
    glDisable(GL_DEPTH_TEST);
    glDisable(GL_FOG);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    panel(x - 6, y - 6, x + 300 * sc, y + lh * (hud->envelope ? 6 : 5) + 50 * sc + 8);
    snprintf(line, sizeof line, "mode %s  bank %s  camera %s%s", coaster_mode_name(st->mode),
             hud->bank ? hud->bank : "auto", hud->camera, hud->paused ? "  PAUSED" : "");
    text(x, y, sc, line, 1, 1, 1);
    /* lift: a chain or the floor speed adds energy; in classic, the report's constant velocity */
    snprintf(line, sizeof line, "speed %5.1f m/s  %5.1f km/h%s", st->speed, st->speed * 3.6f,
             !st->lift ? "" : st->mode == COASTER_MODE_CLASSIC ? "  constant v" : "  lift");
    text(x, y + lh, sc, line, 1, 0.9f, 0.5f);
    snprintf(line, sizeof line, "height %5.1f m   lap %llu", st->height, (unsigned long long)st->lap);
    text(x, y + 2 * lh, sc, line, 1, 1, 1);
    snprintf(line, sizeof line, "g vertical %+5.2f  lateral %+5.2f", st->g_vert, st->g_lat);
    text(x, y + 3 * lh, sc, line, 0.7f, 1, 0.7f);
    if (hud->fps >= 0) snprintf(line, sizeof line, "%.0f fps   time x%.2g   H: help", hud->fps, hud->time_scale);
    else snprintf(line, sizeof line, "t = %.2f s", st->time_s);
    text(x, y + 4 * lh, sc, line, 0.8f, 0.8f, 0.9f);
    /* speed over the last seconds */
    {
        float cx = x, cy = y + 5 * lh + 4, cw = 290 * sc, ch = 44 * sc, top = 1.0f;
        for (i = 0; i < s->hist_count; i++) if (s->hist[i] > top) top = s->hist[i];
        glColor4f(1, 1, 1, 0.25f);
        glBegin(GL_LINE_LOOP);
        glVertex2f(cx, cy); glVertex2f(cx + cw, cy); glVertex2f(cx + cw, cy + ch); glVertex2f(cx, cy + ch);
        glEnd();
        glColor3f(1, 0.85f, 0.3f);
        glBegin(GL_LINE_STRIP);
        for (i = 0; i < s->hist_count; i++) {
            int k = (s->hist_head - s->hist_count + i + SCENE_HISTORY) % SCENE_HISTORY;
            glVertex2f(cx + cw * (float)i / (SCENE_HISTORY - 1), cy + ch - ch * s->hist[k] / top);
        }
        glEnd();
        snprintf(line, sizeof line, "%.0f m/s", top);
        text(cx + cw + 4, cy, 1, line, 1, 0.85f, 0.3f);
    }
    if (hud->envelope && hud->envelope->seconds > 0) {
        const coaster_envelope *e = hud->envelope;
        snprintf(line, sizeof line, "g %+.1f..%+.1f  lat %.2f  air %.1fs %s", e->vert_min, e->vert_max, e->lat_max,
                 e->airtime, e->outside ? "OUTSIDE" : "ok");
        text(x, y + 5 * lh + 50 * sc + 2, sc, line, e->outside ? 1.0f : 0.7f, e->outside ? 0.5f : 1.0f, 0.7f);
    }
    if (hud->message && *hud->message) {
        panel(x - 6, (float)h - lh - 16, x + (float)strlen(hud->message) * 6 * sc + 6, (float)h - 4);
        text(x, (float)h - lh - 10, sc, hud->message, 1, 1, 0.6f);
    }
    if (hud->help) {
        int lines = 1;
        const char *p;
        for (p = hud->help; *p; p++) lines += *p == '\n';
        panel((float)w * 0.5f - 240 * sc, 40, (float)w * 0.5f + 240 * sc, 52 + lines * lh);
        text((float)w * 0.5f - 232 * sc, 48, sc, hud->help, 1, 1, 1);
    }
    glDisable(GL_BLEND);
    glEnable(GL_DEPTH_TEST);
    glEnable(GL_LIGHTING);
}

void scene_draw(scene *s, const coaster_track *tr, const coaster_ride_state *st, const view *v, int w, int h,
                const hud_info *hud)
{
    static const GLfloat light_dir[4] = {0.35f, 1.0f, 0.45f, 0}, white[4] = {0.85f, 0.85f, 0.82f, 1},
                         amb[4] = {0.32f, 0.32f, 0.36f, 1};
    double top = ZNEAR * tan(FOVY * 3.14159265358979 / 360.0), right = top * (double)w / (double)(h > 0 ? h : 1);
    glViewport(0, 0, w, h);
    glClearColor(sky[0], sky[1], sky[2], sky[3]);
    glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
    glEnable(GL_DEPTH_TEST);
    glShadeModel(GL_SMOOTH);
    glEnable(GL_NORMALIZE);
    glMatrixMode(GL_PROJECTION);
    glLoadIdentity();
    glFrustum(-right, right, -top, top, ZNEAR, ZFAR);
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
    glFogi(GL_FOG_MODE, GL_LINEAR);
    glFogfv(GL_FOG_COLOR, sky);
    glFogf(GL_FOG_START, 120.0f);
    glFogf(GL_FOG_END, 700.0f);
    glEnable(GL_FOG);

    if (s->immediate) {
        emit_ground();
    } else {
        if (!s->ground_list) {
            s->ground_list = glGenLists(1);
            glNewList(s->ground_list, GL_COMPILE);
            emit_ground();
            glEndList();
        }
        glCallList(s->ground_list);
    }
    if (s->immediate) {
        emit_track(tr);
    } else {
        if (s->track_dirty || !s->track_list) {
            if (!s->track_list) s->track_list = glGenLists(1);
            glNewList(s->track_list, GL_COMPILE);
            emit_track(tr);
            glEndList();
            s->track_dirty = 0;
        }
        glCallList(s->track_list);
    }
    glDisable(GL_LIGHTING);
    if (s->show_curve) emit_curve(tr);
    if (s->show_controls) {
        glDisable(GL_DEPTH_TEST); /* the overlay stays visible through the track */
        emit_controls(s, tr);
        glEnable(GL_DEPTH_TEST);
    }
    glEnable(GL_LIGHTING);
    draw_car(s, st);
    if (s->show_hud && hud) draw_hud(s, st, w, h, hud);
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
    if (clip[3] <= 1e-9) return 0;
    *x = (float)(s->vp[0] + (clip[0] / clip[3] * 0.5 + 0.5) * s->vp[2]);
    *y = (float)(s->vp[3] - (s->vp[1] + (clip[1] / clip[3] * 0.5 + 0.5) * s->vp[3]));
    return 1;
}
