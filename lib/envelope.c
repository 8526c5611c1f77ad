/* envelope.c - the force report: the loads a ride met, against comfort limits. */
#include <string.h>
#include "internal.h"

coaster_limits coaster_limits_default(void)
{
    coaster_limits l;
    l.vert_min = -1.0f;
    l.vert_max = 4.5f;
    l.lat_max = 0.5f;
    l.hold_s = 0.2f;
    return l;
}

void coaster_priv_envelope_init(coaster_envelope *env, const coaster_limits *limits)
{
    memset(env, 0, sizeof *env);
    env->limits = limits ? *limits : coaster_limits_default();
}

static float absf(float x) { return x < 0.0f ? -x : x; }

/* The longest excursion past a limit: this tick's axis most past its limit (a load that is not a
 * number passes none), the excursion under way, and the longest so far (this one, growing). */
static void excursion(coaster_envelope *e, const coaster_ride_state *s, float lat, double dt)
{
    const coaster_limits *l = &e->limits;
    float over = 0.0f, load = 0.0f, limit = 0.0f;
    int axis = 0;
    if (s->g_vert > l->vert_max) axis = 1, over = s->g_vert - l->vert_max, load = s->g_vert, limit = l->vert_max;
    if (s->g_vert < l->vert_min && l->vert_min - s->g_vert > over)
        axis = 2, over = l->vert_min - s->g_vert, load = s->g_vert, limit = l->vert_min;
    if (lat > l->lat_max && lat - l->lat_max > over) axis = 3, over = lat - l->lat_max, load = lat, limit = l->lat_max;
    if (!axis) {
        e->xrun_axis_ = 0;
        e->xrun_s_ = 0.0;
        return;
    }
    if (!e->xrun_axis_) e->xrun_at_ = s->distance, e->xrun_over_ = -1.0f;
    e->xrun_s_ += dt;
    if (over > e->xrun_over_) e->xrun_axis_ = axis, e->xrun_over_ = over, e->xrun_load_ = load, e->xrun_limit_ = limit;
    if (e->xrun_s_ >= e->over_s) {
        e->over_axis = e->xrun_axis_;
        e->over_load = e->xrun_load_;
        e->over_limit = e->xrun_limit_;
        e->over_s = e->xrun_s_;
        e->over_at = e->xrun_at_;
    }
}

void coaster_priv_envelope_add(coaster_envelope *env, const coaster_ride_state *s, double dt)
{
    const coaster_limits *l;
    float lat;
    if (!(dt >= 0.0)) return;
    l = &env->limits;
    lat = absf(s->g_lat);
    if (!env->any_) {
        env->vert_min = env->vert_max = s->g_vert;
        env->lat_max = lat;
        env->any_ = 1;
    } else {
        /* the change of the load vector (vertical, lateral) between ticks, as a magnitude */
        float dv = s->g_vert - env->last_vert_, dl = s->g_lat - env->last_lat_, step = COASTER_SQRTF(dv * dv + dl * dl);
        if (step > env->step_max) { env->step_max = step; env->step_at = s->distance; }
        if (s->g_vert < env->vert_min) env->vert_min = s->g_vert;
        if (s->g_vert > env->vert_max) env->vert_max = s->g_vert;
        if (lat > env->lat_max) env->lat_max = lat;
    }
    env->last_vert_ = s->g_vert;
    env->last_lat_ = s->g_lat;
    env->seconds += dt;
    if (s->g_vert < 0.0f) env->airtime += dt;
    if (s->g_vert < l->vert_min || s->g_vert > l->vert_max || lat > l->lat_max || !f_finite(s->g_vert + lat)) {
        env->run_ += dt;
        if (env->run_ > env->held_max) env->held_max = env->run_;
        if (env->run_ >= (double)l->hold_s - 1e-9) env->outside = 1;
    } else {
        env->run_ = 0.0;
    }
    excursion(env, s, lat, dt);
}
