/* hud.h - the heads-up display drawn over the scene (see hud.c). */
#ifndef COASTER_HUD_H
#define COASTER_HUD_H
#include "coaster.h"

struct scene;

#define HUD_LIMITS_COMFORT 0    /* hud_info.limits (the values of CLI_LIMITS_*) */
#define HUD_LIMITS_ASTM 1

typedef struct hud_info {
    const char *camera;
    const char *bank;           /* the track's bank mode */
    const coaster_envelope *envelope; /* loads met so far, shown under the chart, or NULL */
    float fps;                  /* < 0: not shown */
    const char *message;        /* a line for the user (saved file, screenshot...), or NULL */
    const char *help;           /* the help overlay's text, or NULL */
    int paused;
    float time_scale;
    int seeded;                 /* the track is a random one: say its seed */
    unsigned long long seed;
    const coaster_valley *valley; /* the ride's roll-back and rest (coaster_ride_valley), or NULL */
    coaster_classic classic;    /* coaster_ride_classic_rule: COASTER_CLASSIC_CONSTANT says so */
    int limits;                 /* the limits the chart shades behind the loads (the program's --limits):
                                   0 comfort's box (the default, zeroed: the envelope's limits, else
                                   coaster_limits_default's), 1 astm's by duration (coaster_limit_astm,
                                   per axis at 0.2 s, pale, and 12 s, deeper) */
    const coaster_judge *judge; /* astm: each axis's margin so far, green to red, under the chart; or NULL */
    const coaster_stats *stats; /* the statistics and ratings panel (bottom left), or NULL: not shown */
    const char *note;           /* the program's own line under the readouts (the viewer's edit mode), or NULL */
} hud_info;

/* Draw the HUD over the scene s's w x h frame. */
void hud_draw(const struct scene *s, const coaster_ride_state *st, int w, int h, const hud_info *hud);
#endif
