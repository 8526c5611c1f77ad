/* camera.c - see camera.h. */
#include <math.h>
#include <string.h>
#include "camera.h"
#include "vec.h"

#define FOLLOW_BACK 9.0f
#define FOLLOW_UP 4.0f
#define FOLLOW_TAU 0.35f /* seconds: how quickly the follow camera catches up */
#define RIDE_AHEAD_S 0.6f    /* seconds of track ahead a rider looks at */
#define RIDE_AHEAD_MIN 8.0f  /* metres */
#define RIDE_AHEAD_MAX 18.0f
#define RIDE_TAU 0.15f       /* seconds: how quickly the head turns */


const char *camera_name(cam_mode m)
{
    return m == CAM_FREE ? "free" : m == CAM_FOLLOW ? "follow" : "ride";
}

int camera_parse(const char *s, cam_mode *m)
{
    if (strcmp(s, "free") == 0) *m = CAM_FREE;
    else if (strcmp(s, "follow") == 0) *m = CAM_FOLLOW;
    else if (strcmp(s, "ride") == 0) *m = CAM_RIDE;
    else return -1;
    return 0;
}

void camera_init(camera *c, cam_mode mode, const coaster_track *track)
{
    memset(c, 0, sizeof *c);
    c->mode = mode;
    c->track = track;
    camera_seat(c, CAM_TEAPOT_AHEAD, CAM_TEAPOT_UP, 0.0f);
    camera_frame(c, track, 16.0f / 9.0f);
}

void camera_seat(camera *c, float ahead, float up, float length)
{
    c->seat_ahead = ahead;
    c->seat_up = up;
    c->follow_back = FOLLOW_BACK + length;
}

/* The points that must be in view: the centreline every few metres and the ground beneath. */
#define FRAME_POINTS 400
#define FRAME_MARGIN 0.9f /* of the half-view: 5% clear at each edge */

/* Distance from the centre `mid` along -f at which point p fits the view (tx, ty: tangents of
 * the half-angles); the largest over the points frames them all. */
static float fit_distance(coaster_vec3 p, coaster_vec3 mid, coaster_vec3 f, coaster_vec3 r, coaster_vec3 u, float tx, float ty)
{
    coaster_vec3 d = vec_sub(p, mid);
    float x = fabsf(vec_dot(d, r)), y = fabsf(vec_dot(d, u)), z = vec_dot(d, f);
    return fmaxf(x / tx, y / ty) - z;
}

void camera_frame(camera *c, const coaster_track *track, float aspect)
{
    coaster_vec3 lo, hi, mid, f = vec_unit(vec_make(-0.55f, -0.5f, -0.75f)), r, u;
    float ty = tanf(0.5f * CAM_FOVY_DEG * 3.14159265f / 180.0f) * FRAME_MARGIN, tx = ty * (aspect > 0.1f ? aspect : 1.0f);
    float len = coaster_track_length(track), dist = 1.0f;
    int i;
    coaster_track_bounds(track, &lo, &hi);
    mid = vec_scale(vec_add(lo, hi), 0.5f);
    mid.y = 0.5f * (hi.y + fminf(lo.y, 0.0f)); /* the ground under the track is in the picture too */
    r = vec_unit(vec_cross(f, vec_make(0, 1, 0)));
    u = vec_cross(r, f);
    for (i = 0; i < FRAME_POINTS && len > 0.0f; i++) {
        coaster_point s;
        if (coaster_track_point(track, COASTER_BY_DISTANCE, len * (float)i / FRAME_POINTS, 0, &s, NULL) != COASTER_OK) continue;
        dist = fmaxf(dist, fit_distance(s.pos, mid, f, r, u, tx, ty));
        s.pos.y = fminf(lo.y, 0.0f);
        dist = fmaxf(dist, fit_distance(s.pos, mid, f, r, u, tx, ty));
    }
    c->pos = vec_sub(mid, vec_scale(f, dist));
    c->yaw = atan2f(f.x, -f.z);
    c->pitch = asinf(f.y);
}

static coaster_vec3 follow_goal(const camera *c, const coaster_ride_state *s)
{
    /* behind the car along its direction of travel, above it in world up (so loops do not spin the view) */
    coaster_vec3 back = s->tangent;
    float h = vec_len_xz(back);
    coaster_vec3 g;
    if (h > 1e-3f) { back.x /= h; back.z /= h; } else { back.x = 0; back.z = 1; }
    g.x = s->pos.x - back.x * c->follow_back;
    g.y = s->pos.y + FOLLOW_UP;
    g.z = s->pos.z - back.z * c->follow_back;
    return g;
}

/* The rider's eye: seated in the front car, its up the banked frame's. */
static coaster_vec3 ride_eye(const camera *c, const coaster_ride_state *s)
{
    return vec_add(vec_add(s->pos, vec_scale(s->up, c->seat_up)), vec_scale(s->tangent, c->seat_ahead));
}

/* Where a rider looks: at the track RIDE_AHEAD_S seconds ahead (RIDE_AHEAD_MIN..MAX metres), so
 * at a crest the head drops with the track instead of staring at the sky. */
static coaster_vec3 ride_goal(const camera *c, const coaster_ride_state *s)
{
    coaster_point ahead;
    float d = fminf(fmaxf(s->speed * RIDE_AHEAD_S, RIDE_AHEAD_MIN), RIDE_AHEAD_MAX);
    if (!c->track || coaster_track_point(c->track, COASTER_BY_DISTANCE, s->distance + d, 0, &ahead, NULL) != COASTER_OK) return s->tangent;
    /* mostly the track ahead, a little the way the car points: a head leads the body */
    return vec_unit(vec_add(vec_scale(vec_unit(vec_sub(ahead.pos, ride_eye(c, s))), 3.0f), s->tangent));
}

void camera_update(camera *c, const coaster_ride_state *s, float dt)
{
    coaster_vec3 g = follow_goal(c, s), l = ride_goal(c, s);
    float a = 1.0f - expf(-dt / FOLLOW_TAU), b = 1.0f - expf(-dt / RIDE_TAU); /* the report's lerp, made independent of the frame rate */
    if (!c->follow_valid || dt <= 0.0f) { c->follow = g; c->follow_valid = 1; }
    else c->follow = vec_add(c->follow, vec_scale(vec_sub(g, c->follow), a));
    if (!c->look_valid || dt <= 0.0f) { c->look = l; c->look_valid = 1; }
    else c->look = vec_unit(vec_add(c->look, vec_scale(vec_sub(l, c->look), b)));
}

void camera_view(const camera *c, const coaster_ride_state *s, view *v)
{
    coaster_vec3 wup = {0, 1, 0};
    switch (c->mode) {
    case CAM_FREE: {
        coaster_vec3 f = {sinf(c->yaw) * cosf(c->pitch), sinf(c->pitch), -cosf(c->yaw) * cosf(c->pitch)};
        v->eye = c->pos;
        v->target = vec_add(c->pos, f);
        v->up = wup;
        return;
    }
    case CAM_FOLLOW:
        v->eye = c->follow_valid ? c->follow : follow_goal(c, s);
        v->target = vec_add(s->pos, vec_scale(wup, 1.0f));
        v->up = wup;
        return;
    default: {
        /* in the seat: up the frame's up (banks and loops with it), the head turned to the track ahead */
        coaster_vec3 look = c->look_valid ? c->look : ride_goal(c, s);
        v->eye = ride_eye(c, s);
        v->target = vec_add(v->eye, look);
        v->up = vec_unit(vec_sub(s->up, vec_scale(look, vec_dot(s->up, look))));
        return;
    }
    }
}

#define CAMERA_MIN_HEIGHT 1.5f /* metres: eye height of someone standing by the track */

void camera_move(camera *c, float forward, float right, float up)
{
    coaster_vec3 f = {sinf(c->yaw) * cosf(c->pitch), sinf(c->pitch), -cosf(c->yaw) * cosf(c->pitch)};
    coaster_vec3 r = {cosf(c->yaw), 0, sinf(c->yaw)};
    c->pos = vec_add(c->pos, vec_add(vec_scale(f, forward), vec_add(vec_scale(r, right), (coaster_vec3){0, up, 0})));
    if (c->pos.y < CAMERA_MIN_HEIGHT) c->pos.y = CAMERA_MIN_HEIGHT; /* the free camera stays above the ground */
}

void camera_look(camera *c, float dyaw, float dpitch)
{
    c->yaw += dyaw;
    c->pitch += dpitch;
    if (c->pitch > 1.5f) c->pitch = 1.5f;
    if (c->pitch < -1.5f) c->pitch = -1.5f;
}
