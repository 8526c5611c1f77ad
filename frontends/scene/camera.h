/* camera.h - the three cameras of the report: free fly, third-person follow, first-person ride. */
#ifndef COASTER_CAMERA_H
#define COASTER_CAMERA_H
#include "coaster.h"

typedef enum cam_mode { CAM_FREE, CAM_FOLLOW, CAM_RIDE, CAM_COUNT } cam_mode;

#define CAM_FOVY_DEG 60.0f      /* the scene's vertical field of view (scene.c's FOVY) */
#define CAM_TEAPOT_AHEAD 1.4f   /* the teapot's rider (camera_init's seat): ahead of its point, clear of the spout */
#define CAM_TEAPOT_UP 1.5f      /* and above it */

typedef struct camera {
    cam_mode mode;
    coaster_vec3 pos;    /* free: eye */
    float yaw, pitch;    /* free: radians; yaw 0 looks along -z */
    coaster_vec3 follow; /* follow: the smoothed eye */
    int follow_valid;
    coaster_vec3 look;   /* ride: the smoothed direction the rider's head looks in */
    int look_valid;
    const coaster_track *track; /* the track ridden (camera_init's), for the ride camera's look ahead */
    float seat_ahead, seat_up;  /* ride: the eye from the car's point, along its tangent and up
                                   (camera_init: clear of the teapot; camera_seat for a train) */
    float follow_back;          /* follow: metres behind the car's point (behind the whole train) */
} camera;

typedef struct view { coaster_vec3 eye, target, up; } view;

const char *camera_name(cam_mode m);
int camera_parse(const char *s, cam_mode *m);
/* Set up for the track (kept by pointer: it must outlive the camera), the free camera framing it
 * in a 16:9 view. */
void camera_init(camera *c, cam_mode mode, const coaster_track *track);
/* The car's size to the cameras: the ride camera's eye `ahead` and `up` metres from the car's
 * point in its frame, and the follow camera `length` metres further back (a train's length). */
void camera_seat(camera *c, float ahead, float up, float length);
/* Place the free camera, from the south-east and above, as near as lets the whole track (its
 * centreline and the ground under it) fit a view of this aspect (width / height) with a margin. */
void camera_frame(camera *c, const coaster_track *track, float aspect);
/* Follow camera: move the eye towards its goal behind and above the car; ride camera: turn the
 * head towards the track ahead (both frame-rate independent; dt 0 jumps there). */
void camera_update(camera *c, const coaster_ride_state *s, float dt);
void camera_view(const camera *c, const coaster_ride_state *s, view *v);
/* Free camera movement in its own axes: forward, right, up (metres), and look (radians). */
void camera_move(camera *c, float forward, float right, float up);
void camera_look(camera *c, float dyaw, float dpitch);
#endif
