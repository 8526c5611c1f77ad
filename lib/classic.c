/* classic.c - the report's slope-banded stepping (CheckSlope), faithfully. */
#include <float.h>
#include <math.h>
#include "physics.h"

/* The report's bands in its order: (lo, hi) strict, target step, PE (0) or KE (1). */
static const coaster_band bands[] = {
    {2.5f, FLT_MAX, 0.000001f, 0},  {2.3f, 2.5f, 0.0000005f, 0}, {2.0f, 2.3f, 0.0000003f, 0},
    {1.8f, 2.0f, 0.0000002f, 0},      {1.7f, 1.8f, 0.00000015f, 0}, {1.6f, 1.7f, 0.0000001f, 0},
    {1.4f, 1.6f, 0.00000009f, 0},     {1.2f, 1.4f, 0.00000001f, 0}, {1.0f, 1.1f, 0.0005f, 1},
    {0.8f, 1.0f, 0.0006f, 1},         {0.6f, 0.8f, 0.0009f, 1},     {0.4f, 0.6f, 0.0007f, 1},
    {0.2f, 0.4f, 0.002f, 1},          {-FLT_MAX, 0.2f, 0.0007f, 1},
};

const coaster_band *coaster_classic_bands(int *count)
{
    if (count) *count = (int)(sizeof bands / sizeof bands[0]);
    return bands;
}

float coaster_classic_step(float step, float k, float mass, float gravity, float dt)
{
    int i;
    /* the bands are disjoint, so any order gives the report's answer; from the flat end first,
     * where most of a ride is */
    for (i = (int)(sizeof bands / sizeof bands[0]) - 1; i >= 0; i--) {
        if (k > bands[i].lo && k < bands[i].hi) {
            float gain = (bands[i].kinetic ? 1.0f : 0.5f) * mass * gravity * 0.01f * dt;
            return step + (bands[i].target - step) * gain; /* lerp(step, target, gain) */
        }
    }
    return step; /* in a gap or on a boundary: the report's if-chain does nothing */
}

/* The default track's control points (data/track-1..3.txt, closed): the curve the bands ride. */
static const float default_cp[3][4][3] = {
    {{-20, 1, 0}, {35, 1, 0}, {26, 19, 0}, {50, 19, 0}},
    {{50, 19, 0}, {74, 19, 0}, {12, 2, -50}, {-20, 2, -50}},
    {{-20, 2, -50}, {-52, 2, -50}, {-75, 1, 0}, {-20, 1, 0}},
};

int coaster_track_is_default(const coaster_track *tr)
{
    int s, i;
    if (coaster_priv_check_track(tr, 0, NULL) != COASTER_OK || tr->count != 3) return 0;
    for (s = 0; s < 3; s++)
        for (i = 0; i < 4; i++)
            if (tr->cp[s][i].x != default_cp[s][i][0] || tr->cp[s][i].y != default_cp[s][i][1] ||
                tr->cp[s][i].z != default_cp[s][i][2])
                return 0;
    return 1;
}

int coaster_priv_classic_constant(const coaster_track *tr, const coaster_ride_desc *d)
{
    return d->classic == COASTER_CLASSIC_CONSTANT || (d->classic == COASTER_CLASSIC_AUTO && !coaster_track_is_default(tr));
}

/* Whether this classic ride takes the report's constant velocity: decided where it is placed, and
 * only by a classic ride (a physics firmware links none of it). */
void coaster_priv_classic_place(coaster_ride *ride, const coaster_track *tr)
{
    ride->classic_const_ = coaster_priv_classic_constant(tr, &ride->desc_);
}

/* Constant velocity at the desc's speed, by arc length, at classic's 60 ticks a second. */
static void classic_constant(coaster_ride *ride, const coaster_track *tr)
{
    float d;
    ride->speed_ = ride->desc_.speed;
    d = coaster_priv_wrap_float(ride->distance_ + ride->speed_ * (1.0f / COASTER_CLASSIC_RATE), tr->length_);
    if (d < ride->distance_) ride->laps_++;
    ride->distance_ = d;
    ride->distance_lo_ = 0.0f;
    coaster_priv_cursor_find(tr, &ride->cursor_.segment, &ride->cursor_.sample, d, &ride->segment_, &ride->t_);
}

void coaster_priv_tick_classic(coaster_ride *ride, const coaster_track *tr)
{
    const float dt = 1.0f / COASTER_CLASSIC_RATE;
    const float floor_v = ride->desc_.min_speed > 0.0f ? ride->desc_.min_speed : 1.5f;
    int seg = ride->segment_, i;
    float k, moved, advance, dist, pspeed;
    vec3 d1;
    if (ride->classic_const_) { /* off the tuned curve: the report's constant velocity */
        classic_constant(ride, tr);
        return;
    }
    /* k of the fixed-step table sample under the car */
    i = (int)(ride->t_ * tr->last_);
    coaster_priv_eval_raw(tr, seg, (float)i / tr->last_, NULL, &d1, NULL);
    k = coaster_priv_slope(d1);
    ride->step_ = coaster_classic_step(ride->step_, k, ride->desc_.mass, ride->desc_.gravity, dt);
    /* Where the bands would leave the car stopped (a climb steeper than they were tuned
     * for), do what the report did off its default curve: constant velocity, here the
     * floor speed, until the bands move the car faster again. Flagged like a lift. */
    advance = ride->step_;
    /* the report's lerp overshoots when its gain passes 1 (a huge mass): at most a segment a tick */
    if (!(advance >= 0.0f)) advance = 0.0f;
    if (advance > 1.0f) advance = 1.0f;
    pspeed = coaster_priv_len(d1); /* metres per unit t at the sample */
    if (pspeed > 0.0f && advance * pspeed < floor_v * dt) {
        advance = floor_v * dt / pspeed;
        if (advance > 0.01f) advance = 0.01f;
        ride->lift_ = 1;
    }
    /* the report's parameter position: segment and t, t carried over from one curve to the next */
    ride->t_ += advance;
    while (ride->t_ >= 1.0f) {
        ride->t_ -= 1.0f;
        if (++seg >= tr->count) { seg = 0; ride->laps_++; }
    }
    ride->segment_ = seg;
    dist = coaster_priv_distance_of(tr, seg, ride->t_);
    ride->distance_ = dist;
    ride->distance_lo_ = 0.0f;
    moved = ride->distance_ - ride->prev_distance_;
    if (moved < 0.0f) moved += tr->length_;
    ride->speed_ = moved / dt;
}
