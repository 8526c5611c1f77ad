/* scene.h - the report's 3D scene in fixed-function OpenGL 1.x: the track as a
 * line strip and as a coaster (rails, ties, posts), the lit teapot riding it,
 * ground, sky, fog and a HUD. Compiled into each program against its own GL. */
#ifndef COASTER_SCENE_H
#define COASTER_SCENE_H
#include <GL/gl.h>
#include "camera.h"
#include "teapot.h"
#include "hud.h"

#define SCENE_HISTORY 240       /* the HUD chart's samples */
#define SCENE_HISTORY_DT 0.05   /* seconds per sample: 12 s of history */

/* One sample of the HUD chart: the loads, and where the car was (laps and joints are marked). */
typedef struct scene_sample {
    float g_vert, g_lat, g_long;
    int segment;
    unsigned long long lap;
} scene_sample;


typedef struct scene {
    const teapot *pot;
    GLuint teapot_list, track_list, ground_list, car_list[2]; /* car_list: a car, the front car */
    int train;                  /* the car: 1 the train (train.h), 0 the report's teapot */
    int no_scenery;             /* --no-scenery: no trees */
    float jitter_x, jitter_y;   /* the projection moved by this part of a pixel (anti-aliasing passes) */
    int track_dirty;
    int immediate;              /* draw as the report did: every vertex every frame (benchmark baseline) */
    int show_curve;             /* the report's line strip of the table's samples */
    int show_controls;          /* control polygon and points */
    int show_hud;
    int sel_seg, sel_pt;        /* selected control point, -1 if none */
    scene_sample hist[SCENE_HISTORY];
    int hist_count, hist_head;
    double hist_next;
    /* last frame's matrices, for projecting points to pixels */
    GLdouble model[16], proj[16];
    GLint vp[4];
} scene;

void scene_init(scene *s, const teapot *pot);
void scene_track_changed(scene *s);
void scene_free(scene *s);
/* Record the ride's state for the HUD chart (call every tick: one sample per SCENE_HISTORY_DT). */
void scene_history(scene *s, const coaster_ride_state *st);
/* Draw everything into the current GL context's w x h viewport. */
void scene_draw(scene *s, const coaster_track *tr, const coaster_ride_state *st, const view *v, int w, int h,
                const hud_info *hud);
/* The HUD alone over what is drawn (after scene_draw with hud NULL: the anti-aliased passes). */
void scene_draw_hud(scene *s, const coaster_ride_state *st, int w, int h, const hud_info *hud);
/* Sub-pixel offset k of n for anti-aliasing passes (a Halton sequence, centred: -0.5..0.5). */
void scene_aa_offset(int k, int n, float *dx, float *dy);
/* Where a world point lands in the last frame, in pixels from the top-left; 0 (and x = y = 0) if
 * behind the eye. */
int scene_project(const scene *s, coaster_vec3 p, float *x, float *y);
#endif
