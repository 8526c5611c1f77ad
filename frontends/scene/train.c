/* train.c - see train.h. A car is built of boxes in its own frame (x forward, y up, z to the
 * rider's right) once into a display list; each car is drawn at its own loop distance with the
 * track's frame there, so the train bends over crests and through turns as it follows the
 * lead car. */
#include <string.h>
#include "cli.h"
#include "scene_mesh.h"
#include "train.h"
#include "vec.h"

static void box(float x, float y, float z, float hx, float hy, float hz)
{
    mesh_box(vec_make(x, y, z), vec_make(hx, 0, 0), vec_make(0, hy, 0), vec_make(0, 0, hz));
}

/* Two seats across, one row: base and back, dark, with a yellow lap bar in front. */
static void seat_row(float x)
{
    glColor3f(0.12f, 0.12f, 0.14f);
    box(x, 0.62f, 0.0f, 0.28f, 0.07f, 0.55f);
    box(x - 0.26f, 0.95f, 0.0f, 0.05f, 0.32f, 0.55f);
    glColor3f(0.95f, 0.78f, 0.1f);
    box(x + 0.3f, 0.9f, 0.0f, 0.03f, 0.03f, 0.5f);
}

static void car(int front)
{
    const float half = 0.5f * TRAIN_CAR_LENGTH;
    glBegin(GL_QUADS);
    glColor3f(0.35f, 0.35f, 0.38f); /* the running gear over each rail */
    box(half - 0.35f, 0.32f, -0.55f, 0.2f, 0.08f, 0.08f);
    box(half - 0.35f, 0.32f, 0.55f, 0.2f, 0.08f, 0.08f);
    box(-half + 0.35f, 0.32f, -0.55f, 0.2f, 0.08f, 0.08f);
    box(-half + 0.35f, 0.32f, 0.55f, 0.2f, 0.08f, 0.08f);
    glColor3f(0.1f, 0.3f, 0.75f); /* the tub: floor, two sides, back, front */
    box(0.0f, 0.47f, 0.0f, half, 0.07f, 0.68f);
    box(0.0f, 0.75f, -0.66f, half, 0.25f, 0.03f);
    box(0.0f, 0.75f, 0.66f, half, 0.25f, 0.03f);
    box(-half + 0.03f, 0.75f, 0.0f, 0.03f, 0.25f, 0.64f);
    box(half - 0.03f, 0.64f, 0.0f, 0.03f, 0.14f, 0.64f); /* low at the front: the front row sees over it */
    seat_row(0.35f);
    seat_row(-0.55f);
    if (front) { /* a nose ahead of the first row */
        glColor3f(0.95f, 0.78f, 0.1f);
        box(half + 0.25f, 0.5f, 0.0f, 0.25f, 0.1f, 0.6f);
    }
    glEnd();
}

void train_mesh_car(int front) { car(front); }

int train_or_die(const char *flag, const char *name)
{
    if (strcmp(name, "train") == 0) return 1;
    if (strcmp(name, "teapot") != 0) cli_die(EXIT_USAGE, "%s: '%s' is not train or teapot", flag, name);
    return 0;
}

float train_distance(float lead, int i)
{
    return lead - (float)i * (TRAIN_CAR_LENGTH + TRAIN_CAR_GAP);
}

void train_place(const coaster_track *tr, float lead, int i, coaster_point *out)
{
    coaster_track_point(tr, COASTER_BY_DISTANCE, train_distance(lead, i), COASTER_POINT_ALL, out, NULL);
}

void train_transform(const coaster_point *p)
{
    const coaster_vec3 t = p->tangent, u = p->up, l = p->lateral;
    GLfloat m[16] = {t.x, t.y, t.z, 0, u.x, u.y, u.z, 0, l.x, l.y, l.z, 0, p->pos.x, p->pos.y, p->pos.z, 1};
    glMultMatrixf(m);
}
