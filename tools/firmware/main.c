/* A tiny bare-metal program: build a track from a constant string, ride ten
 * simulated seconds, no OS. Links with newlib-nano and nosys; `make cross`
 * fails if the link map pulls in malloc. */
#include "coaster.h"

static const char track_text[] =
    "lift\n"
    "0 1 0\n 20 1 0\n 30 12 0\n 40 12 0\n"
    "40 12 0\n 60 12 0\n 40 1 -40\n 20 1 -40\n"
    "20 1 -40\n 0 1 -40\n -20 1 0\n 0 1 0\n";

/* The track's arrays in static storage, sized for its three segments at the default steps and
 * frame keys (about 94 KB; the build's working rows included). */
static const coaster_track_desc sizes = {3, COASTER_STEPS, COASTER_FRAME_KEYS};
static unsigned char mem[COASTER_TRACK_BYTES(3, COASTER_STEPS, COASTER_FRAME_KEYS)];
static coaster_track track;
static coaster_ride ride;
volatile float coaster_fw_speed; /* visible to a debugger */

int main(void)
{
    coaster_ride_desc desc = {COASTER_MODE_PHYSICS, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, COASTER_CLASSIC_AUTO};
    coaster_ride_state s;
    if (coaster_track_init(&track, mem, sizeof mem, &sizes, NULL) != COASTER_OK) return 4;
    if (coaster_track_parse(&track, "fw", track_text, sizeof track_text - 1, 0) != COASTER_OK) return 1;
    coaster_track_close(&track, NULL);
    if (coaster_track_build(&track, 0) != COASTER_OK) return 2;
    coaster_ride_init(&ride, &track, &desc, NULL);
    coaster_ride_advance(&ride, &track, 10.0, 0, NULL);
    coaster_ride_query(&ride, &track, 0.0f, &s, NULL);
    coaster_fw_speed = s.speed;
    return s.speed > 0.0f ? 0 : 3;
}
