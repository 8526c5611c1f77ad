/* stats.c - what a ride did, tick by tick: the figures a coaster's sign shows (docs/ride.md,
 * "Statistics and ratings"). + - * and comparisons only: the same states give the same bits. */
#include <string.h>
#include "internal.h"

#define UP_BAND 0.1f   /* up.y must pass +-0.1 (about 6 deg either side of sideways) to change side */
#define LAT_BAND 0.1f  /* g: the lateral load must pass +-0.1 g to change side */
#define AIR_BAND 0.1f  /* g: a moment of airtime ends when the vertical load is back above +0.1 g */

void coaster_priv_stats_init(coaster_stats *stats, float length)
{
    memset(stats, 0, sizeof *stats);
    stats->length = length;
    stats->lap_start_ = -1.0;
}

/* The side (-1, +1) x is on beyond +-band, or 0 inside it. Returns the new side when x has
 * passed from one side to the other (the first side taken is no change), else 0. */
static int side_change(int *side, float x, float band)
{
    int now = x > band ? 1 : x < -band ? -1 : 0, was = *side;
    if (now == 0 || now == was) return 0;
    *side = now;
    return was != 0 ? now : 0;
}

/* The first state: the extremes start at it; a ride that starts at the loop's start (within its
 * first tick of time 0, at lap 0, no further along than that tick can carry it) makes its start
 * the first lap boundary. */
static void first_state(coaster_stats *x, const coaster_ride_state *s, double dt)
{
    float reach = 2.0f * s->speed * (float)s->time_s + 1e-3f;
    x->height_max = x->height_min = x->crest_ = s->height;
    x->lap_ = s->lap;
    if (s->time_s <= dt + 1e-9 && s->lap == 0 && s->distance >= 0.0f && s->distance <= reach) x->lap_start_ = 0.0;
    x->any_ = 1;
}

static void heights(coaster_stats *x, float h)
{
    if (h > x->height_max) x->height_max = h;
    if (h < x->height_min) x->height_min = h;
    if (h > x->crest_) x->crest_ = h;
    if (x->crest_ - h > x->drop_max) x->drop_max = x->crest_ - h;
}

/* A lap boundary is the lap count passing its highest so far (a car rolling back over the seam
 * and forward again makes none); the first whole lap runs between the first two. The counts
 * start again at the first boundary (what came before it was part of a lap) and stop at the
 * second. */
static void laps(coaster_stats *x, const coaster_ride_state *s)
{
    if (s->lap <= x->lap_) return;
    x->lap_ = s->lap;
    if (x->lap_time > 0.0) return;
    if (x->lap_start_ >= 0.0) {
        x->lap_time = s->time_s - x->lap_start_;
        return;
    }
    x->lap_start_ = s->time_s;
    x->inversions = x->air_moments = x->direction_changes = 0;
    x->airtime = 0.0;
}

static void loads(coaster_stats *x, const coaster_ride_state *s)
{
    float *m = x->load_max;
    if (s->g_vert > m[COASTER_AXIS_UP]) m[COASTER_AXIS_UP] = s->g_vert;
    if (-s->g_vert > m[COASTER_AXIS_AIR]) m[COASTER_AXIS_AIR] = -s->g_vert;
    if (s->g_lat > m[COASTER_AXIS_SIDE]) m[COASTER_AXIS_SIDE] = s->g_lat;
    if (-s->g_lat > m[COASTER_AXIS_SIDE]) m[COASTER_AXIS_SIDE] = -s->g_lat;
    if (s->g_long > m[COASTER_AXIS_BACK]) m[COASTER_AXIS_BACK] = s->g_long;
    if (-s->g_long > m[COASTER_AXIS_FRONT]) m[COASTER_AXIS_FRONT] = -s->g_long;
}

/* Airtime: the time below 0 g; a moment begins below 0 g and ends once the load is back above
 * AIR_BAND, so a load that wobbles about 0 g is one moment. */
static void airtime(coaster_stats *x, float g, double dt, int count)
{
    if (g < 0.0f) {
        if (count) x->airtime += dt;
        if (!x->air_ && count) x->air_moments++;
        x->air_ = 1;
    } else if (g > AIR_BAND) {
        x->air_ = 0;
    }
}

void coaster_priv_stats_add(coaster_stats *stats, const coaster_ride_state *s, double dt)
{
    int count;
    if (!(dt >= 0.0)) return;
    if (!stats->any_) first_state(stats, s, dt);
    heights(stats, s->height);
    if (s->speed > stats->speed_max) stats->speed_max = s->speed;
    laps(stats, s);
    count = !(stats->lap_time > 0.0); /* the counts cover the first whole lap */
    if (side_change(&stats->up_side_, s->up.y, UP_BAND) < 0 && count) stats->inversions++;
    if (side_change(&stats->lat_side_, s->g_lat, LAT_BAND) != 0 && count) stats->direction_changes++;
    airtime(stats, s->g_vert, dt, count);
    loads(stats, s);
    stats->seconds += dt;
}
