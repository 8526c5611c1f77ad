/* scenery.c - see scenery.h. Fixed-function OpenGL 1.x, immediate calls (the ground and the
 * station go into the scene's display lists). */
#include <math.h>
#include <stdint.h>
#include "scene_mesh.h"
#include "scenery.h"
#include "vec.h"

#define PI_F 3.14159265f
#define GROUND_EXT 1150 /* metres: just inside the far plane */
#define GRID_EXT 120       /* the grid fades out by here */
#define ROOF 6.5f          /* the station's roof above the track: over the follow camera (4 m up) */

const GLfloat scenery_horizon[4] = {0.8f, 0.87f, 0.94f, 1.0f};
static const GLfloat zenith[3] = {0.27f, 0.47f, 0.8f};

void scenery_sky(coaster_vec3 eye)
{
    const int seg = 24, ring = 6;
    const float r = 900.0f;
    int i, j;
    glDepthMask(GL_FALSE);
    for (j = 0; j < ring; j++) { /* elevation bands, horizon (j = 0) to zenith */
        float e0 = (float)j / ring * 0.5f * PI_F, e1 = (float)(j + 1) / ring * 0.5f * PI_F;
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i <= seg; i++) {
            float a = (float)i / seg * 2.0f * PI_F;
            int k;
            for (k = 0; k < 2; k++) {
                float e = k ? e1 : e0, f = sqrtf(sinf(e)); /* the blue deepens fast above the horizon */
                glColor3f(scenery_horizon[0] + (zenith[0] - scenery_horizon[0]) * f,
                          scenery_horizon[1] + (zenith[1] - scenery_horizon[1]) * f,
                          scenery_horizon[2] + (zenith[2] - scenery_horizon[2]) * f);
                glVertex3f(eye.x + r * cosf(e) * cosf(a), eye.y + r * sinf(e) - (j == 0 && !k ? 60.0f : 0.0f),
                           eye.z + r * cosf(e) * sinf(a));
            }
        }
        glEnd();
    }
    glDepthMask(GL_TRUE);
}

/* The ground's grid lines along one axis, in metres: every NEAR_TILE within NEAR_EXT (per-vertex
 * fog and light stay smooth near the track), every FAR_TILE out to GROUND_EXT. */
#define NEAR_TILE 10
#define NEAR_EXT 200
#define FAR_TILE 50
#define FAR_LINES ((GROUND_EXT - NEAR_EXT) / FAR_TILE)
#define GROUND_LINES (2 * FAR_LINES + 2 * NEAR_EXT / NEAR_TILE + 1)

static int ground_lines(float *at)
{
    int n = 0, k;
    for (k = FAR_LINES; k > 0; k--) at[n++] = (float)(-NEAR_EXT - k * FAR_TILE);
    for (k = -NEAR_EXT; k <= NEAR_EXT; k += NEAR_TILE) at[n++] = (float)k;
    for (k = 1; k <= FAR_LINES; k++) at[n++] = (float)(NEAR_EXT + k * FAR_TILE);
    return n;
}

void scenery_ground(void)
{
    float at[GROUND_LINES];
    int n = ground_lines(at), i, j;
    glNormal3f(0, 1, 0);
    glColor3f(0.36f, 0.52f, 0.3f);
    /* One grid of rows that share every vertex: fine tiles beside coarse ones would leave
     * T-junctions along |x|, |z| = NEAR_EXT, and the rasterizer's rounding opened single
     * pixels of sky there. */
    for (j = 0; j + 1 < n; j++) {
        glBegin(GL_QUAD_STRIP);
        for (i = 0; i < n; i++) {
            glVertex3f(at[i], 0, at[j]);
            glVertex3f(at[i], 0, at[j + 1]);
        }
        glEnd();
    }
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glBegin(GL_LINES); /* 5 m grid, fading out with distance before its lines get denser than pixels */
    for (i = -GRID_EXT; i <= GRID_EXT; i += 5)
        for (j = -GRID_EXT; j < GRID_EXT; j += 5) {
            float a0 = 0.5f * (1.0f - sqrtf((float)(i * i + j * j)) / GRID_EXT);
            float a1 = 0.5f * (1.0f - sqrtf((float)(i * i + (j + 5) * (j + 5))) / GRID_EXT);
            if (a0 < 0.0f) a0 = 0.0f;
            if (a1 < 0.0f) a1 = 0.0f;
            glColor4f(0.2f, 0.33f, 0.18f, a0); glVertex3f((float)i, 0.02f, (float)j);
            glColor4f(0.2f, 0.33f, 0.18f, a1); glVertex3f((float)i, 0.02f, (float)(j + 5));
            glColor4f(0.2f, 0.33f, 0.18f, a0); glVertex3f((float)j, 0.02f, (float)i);
            glColor4f(0.2f, 0.33f, 0.18f, a1); glVertex3f((float)(j + 5), 0.02f, (float)i);
        }
    glEnd();
    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);
}

/* Loop distance where the first chain lift begins, 0 if there is none. */
static float lift_foot(const coaster_track *tr)
{
    int s, n = tr->count;
    coaster_point p;
    for (s = 0; s < n; s++)
        if (tr->lift[s] && !tr->lift[(s + n - 1) % n] && coaster_track_point(tr, s, 0.0f, 0, &p, NULL) == COASTER_OK)
            return p.distance;
    return 0.0f;
}

#define PILLAR_CLEAR 1.8f /* metres from a pillar's axis to the track's centreline: the car passes */

/* The centreline every metre (at most CENTRE_MAX samples), taken once per build of the
 * station or the trees: each pillar and tree candidate is then tested against the samples,
 * not against the track evaluated again. */
#define CENTRE_MAX 10001
static struct { coaster_vec3 p[CENTRE_MAX]; int n; } centre;

static void sample_centre(const coaster_track *tr)
{
    float len = coaster_track_length(tr), step = len > 10000.0f ? len / 10000.0f : 1.0f, d;
    centre.n = 0;
    for (d = 0.0f; d < len && centre.n < CENTRE_MAX; d += step) {
        coaster_point s;
        if (coaster_track_point(tr, COASTER_BY_DISTANCE, d, 0, &s, NULL) == COASTER_OK) centre.p[centre.n++] = s.pos;
    }
}

/* How near the sampled centreline comes to the vertical line through (x, z) between the
 * heights lo and hi. */
static float nearest_track(float x, float z, float lo, float hi)
{
    float best = 1e30f;
    int i;
    for (i = 0; i < centre.n; i++) {
        coaster_vec3 q = centre.p[i];
        float dx = q.x - x, dz = q.z - z;
        if (q.y < lo - 2.0f || q.y > hi + 2.0f) continue;
        if (dx * dx + dz * dz < best) best = dx * dx + dz * dz;
    }
    return sqrtf(best);
}

/* A pillar at c, moved out along `out` (0.5 m at a time, 8 m at most) until the track passes
 * clear of it: a station on a curve must not stand a pillar in the car's way. */
static coaster_vec3 clear_pillar(coaster_vec3 c, coaster_vec3 out, float top)
{
    int i;
    for (i = 0; i < 16 && nearest_track(c.x, c.z, 0.0f, top) < PILLAR_CLEAR; i++) c = vec_add(c, vec_scale(out, 0.5f));
    return c;
}

void scenery_station(const coaster_track *tr)
{
    const float len = 16.0f, foot = lift_foot(tr);
    coaster_point a, b, m;
    coaster_vec3 side, along, up = vec_make(0, 1, 0);
    float half, y;
    sample_centre(tr);
    coaster_track_point(tr, COASTER_BY_DISTANCE, foot - len, COASTER_POINT_ALL, &a, NULL);
    coaster_track_point(tr, COASTER_BY_DISTANCE, foot - 1.0f, COASTER_POINT_ALL, &b, NULL);
    coaster_track_point(tr, COASTER_BY_DISTANCE, foot - 0.5f * len, COASTER_POINT_ALL, &m, NULL);
    along = vec_sub(b.pos, a.pos);
    along.y = 0.0f;
    half = 0.5f * vec_len(along);
    along = vec_scale(vec_unit(along), half);
    side = vec_unit(vec_cross(along, up)); /* to the rider's right on the level */
    y = m.pos.y;
    glBegin(GL_QUADS);
    glColor3f(0.62f, 0.6f, 0.56f); /* the platform, beside the track at car-floor height */
    mesh_box(vec_add(vec_make(m.pos.x, 0.5f * y, m.pos.z), vec_scale(side, 2.6f)), along, vec_make(0, 0.5f * y, 0),
             vec_scale(side, 1.6f));
    glColor3f(0.3f, 0.22f, 0.18f); /* four pillars and a roof over track and platform */
    {
        int k;
        for (k = 0; k < 4; k++) {
            coaster_vec3 c = vec_add(vec_make(m.pos.x, y + 0.5f * ROOF, m.pos.z),
                                     vec_add(vec_scale(along, k & 1 ? 0.95f : -0.95f), vec_scale(side, k & 2 ? 3.9f : -1.4f)));
            c = clear_pillar(c, vec_scale(side, k & 2 ? 1.0f : -1.0f), y + ROOF);
            mesh_box(c, vec_make(0.12f, 0, 0), vec_make(0, 0.5f * ROOF, 0), vec_make(0, 0, 0.12f));
        }
    }
    glColor3f(0.55f, 0.18f, 0.14f);
    mesh_box(vec_add(vec_make(m.pos.x, y + ROOF, m.pos.z), vec_scale(side, 1.25f)), vec_scale(along, 1.1f),
             vec_make(0, 0.12f, 0), vec_scale(side, 3.2f));
    glEnd();
}

void scenery_shadow(coaster_vec3 car)
{
    const int n = 20;
    float a = 0.45f * (1.0f - car.y / 40.0f), r = 1.1f + car.y * 0.02f;
    int i;
    if (a <= 0.02f) return;
    glDisable(GL_LIGHTING);
    glEnable(GL_BLEND);
    glBlendFunc(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA);
    glDepthMask(GL_FALSE);
    glBegin(GL_TRIANGLE_FAN);
    glColor4f(0.05f, 0.08f, 0.04f, a);
    glVertex3f(car.x, 0.04f, car.z);
    glColor4f(0.05f, 0.08f, 0.04f, 0.0f); /* soft edge */
    for (i = 0; i <= n; i++) glVertex3f(car.x + r * cosf(2.0f * PI_F * i / n), 0.04f, car.z + r * sinf(2.0f * PI_F * i / n));
    glEnd();
    glDepthMask(GL_TRUE);
    glDisable(GL_BLEND);
    glEnable(GL_LIGHTING);
}

/* ---- trees: a few, around the layout and clear of it ----------------------------------- */
#define TREES_MAX 90
#define TREE_CLEAR 9.0f   /* metres from the track's centreline (and so from its supports' arms) */
#define TREE_RING 45.0f   /* trees stand within this of the track's bounds */

/* One tree: a trunk and an eight-sided cone of leaves, lit by its faces' normals. */
static void tree(float x, float z, float h)
{
    int k;
    glBegin(GL_QUADS);
    glColor3f(0.36f, 0.25f, 0.16f);
    mesh_box(vec_make(x, 0.25f * h, z), vec_make(0.18f, 0, 0), vec_make(0, 0.25f * h, 0), vec_make(0, 0, 0.18f));
    glEnd();
    glBegin(GL_TRIANGLES);
    glColor3f(0.16f, 0.38f, 0.16f);
    for (k = 0; k < 8; k++) {
        float a0 = (float)k * PI_F / 4.0f, a1 = a0 + PI_F / 4.0f, am = 0.5f * (a0 + a1), r = 0.32f * h;
        coaster_vec3 n = vec_unit(vec_make(cosf(am), 0.45f, sinf(am)));
        glNormal3f(n.x, n.y, n.z);
        glVertex3f(x + r * cosf(a0), 0.35f * h, z + r * sinf(a0));
        glVertex3f(x, h, z);
        glVertex3f(x + r * cosf(a1), 0.35f * h, z + r * sinf(a1));
    }
    glEnd();
}

void scenery_trees(const coaster_track *tr)
{
    coaster_vec3 lo, hi;
    uint32_t r = 2463534242u; /* the same trees for the same track, on every run */
    int i, placed = 0;
    coaster_track_bounds(tr, &lo, &hi);
    sample_centre(tr);
    for (i = 0; i < 4 * TREES_MAX && placed < TREES_MAX; i++) {
        float x, z, h;
        r ^= r << 13; r ^= r >> 17; r ^= r << 5;
        x = lo.x - TREE_RING + (hi.x - lo.x + 2.0f * TREE_RING) * (float)(r & 0xffff) / 65535.0f;
        z = lo.z - TREE_RING + (hi.z - lo.z + 2.0f * TREE_RING) * (float)(r >> 16) / 65535.0f;
        h = 5.0f + 4.0f * (float)((r >> 8) & 255) / 255.0f;
        if (nearest_track(x, z, 0.0f, h + 2.0f) < TREE_CLEAR) continue;
        tree(x, z, h);
        placed++;
    }
}

