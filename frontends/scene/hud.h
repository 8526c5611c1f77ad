/* hud.h - the heads-up display drawn over the scene (see hud.c). */
#ifndef COASTER_HUD_H
#define COASTER_HUD_H
#include <stdio.h>
#include "coaster.h"

struct scene;

#define HUD_LIMITS_COMFORT 0    /* hud_info.limits (the values of CLI_LIMITS_*) */
#define HUD_LIMITS_ASTM 1

/* hud_info.layout: how much the HUD shows (coaster-render --hud, coaster-view's U key) */
#define HUD_COMPACT 0           /* the default (zeroed): speed, height, loads, the verdict, a small chart */
#define HUD_FULL 1              /* the panel: mode, bank, camera, time, the larger chart, loads so far, margins */
#define HUD_OFF 2               /* nothing but the message line and the help overlay, when asked for */
#define HUD_LAYOUTS 3
int hud_layout_parse(const char *name); /* full | compact | off; -1 for anything else */

typedef struct hud_info {
    int layout;                 /* HUD_COMPACT, HUD_FULL, HUD_OFF */
    const char *camera;
    const char *bank;           /* the track's bank mode */
    const coaster_meter_report *meter; /* what the ride met so far (the verdict, the loads, the margins), or NULL */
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
                                   0 comfort's box (the default, zeroed: the meter's limits, else
                                   coaster_limits_default's), 1 astm's by duration (coaster_limit_astm,
                                   per axis at 0.2 s, pale, and 12 s, deeper) */
    int stats;                  /* 1: the meter's statistics and ratings in a panel (bottom left) */
    const char *note;           /* the program's own line under the readouts (the viewer's edit mode), or NULL */
    FILE *print;                /* non-NULL: each text line drawn is also written here (--print-hud) */
} hud_info;

/* Draw the HUD over the scene s's w x h frame. */
void hud_draw(const struct scene *s, const coaster_ride_state *st, int w, int h, const hud_info *hud);
#endif
