/* scenery.h - what surrounds the track: the sky, the ground to the horizon, the station at
 * the foot of the lift, the car's shadow (scenery.c). */
#ifndef COASTER_SCENERY_H
#define COASTER_SCENERY_H
#include "scene.h"

/* The colour the sky has at the horizon: the fog's, so the far ground melts into it. */
extern const GLfloat scenery_horizon[4];
/* A dome of sky about the eye, zenith to horizon, drawn first without depth. */
void scenery_sky(coaster_vec3 eye);
/* Ground out to the far plane, one mesh without T-junctions (they let the sky through in single
 * pixels); a grid that fades out before it could shimmer. */
void scenery_ground(void);
/* A platform and a roof where the first chain lift begins (or at the start). */
void scenery_station(const coaster_track *tr);
/* A few trees around the layout, 9 m clear of the track's centreline, the same for the same track. */
void scenery_trees(const coaster_track *tr);
/* A soft dark blob on the ground under the car, fainter the higher it is. */
void scenery_shadow(coaster_vec3 car);
#endif
