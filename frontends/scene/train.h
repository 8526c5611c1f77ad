/* train.h - the train: TRAIN_CARS cars with seats, the first with a nose. The cars follow the
 * lead car's distance along the track, each at its own point and frame; the ride's physics
 * is the lead car's (a point mass: docs/ride.md says what that leaves out). */
#ifndef COASTER_TRAIN_H
#define COASTER_TRAIN_H
#include <GL/gl.h>
#include "coaster.h"

#define TRAIN_CARS 4
#define TRAIN_CAR_LENGTH 2.2f   /* metres, a car's tub */
#define TRAIN_CAR_GAP 0.5f      /* metres between cars */
/* The front row's eyes in the lead car's frame: a little behind its point, over the seat. */
#define TRAIN_EYE_AHEAD 0.25f
#define TRAIN_EYE_UP 1.5f
/* From the lead car's point to the last car's tail. */
#define TRAIN_LENGTH ((TRAIN_CARS - 1) * (TRAIN_CAR_LENGTH + TRAIN_CAR_GAP) + 0.5f * TRAIN_CAR_LENGTH)

/* --car: "train" (1) or "teapot" (0, the report's car); exit 2 naming the flag for another word. */
int train_or_die(const char *flag, const char *name);
/* One car's geometry in immediate GL calls (for a display list), in its frame: x forward, y up,
 * z the rider's right, the origin on the centreline under its middle. */
void train_mesh_car(int front);
/* Car i's loop distance (0: the lead car, at `lead`), and its point and frame on the track. */
float train_distance(float lead, int i);
void train_place(const coaster_track *tr, float lead, int i, coaster_point *out);
/* Multiply the modelview matrix by the point's frame (x tangent, y up, z lateral). */
void train_transform(const coaster_point *p);
#endif
