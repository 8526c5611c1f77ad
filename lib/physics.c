/* physics.c - constant speed along arc length, and the energy ride. */
#include <math.h>
#include "internal.h"


/* Move the cursor to the car's distance: a step forward within the segment is
 * the common case (a few samples per tick); anything else takes the general walk. */
static inline void locate(coaster_ride *ride, const coaster_track *tr)
{
    int seg = ride->cursor.segment, i = ride->cursor.sample;
    if (seg >= 0 && seg < tr->count && i >= 0 && i < COASTER_STEPS - 1) {
        const float *arc = tr->arc[seg];
        float local = (float)(ride->distance - (double)tr->seg_start[seg]);
        if (local >= arc[i] && local < arc[COASTER_STEPS - 1]) {
            float span;
            while (arc[i + 1] <= local) i++;
            span = arc[i + 1] - arc[i];
            ride->cursor.sample = i;
            ride->segment = seg;
            ride->t = ((float)i + (span > 0.0f ? (local - arc[i]) / span : 0.0f)) * (1.0f / (float)(COASTER_STEPS - 1));
            return;
        }
    }
    coaster_cursor_find(tr, &ride->cursor, ride->distance, &ride->segment, &ride->t);
}

void coaster_priv_tick_constant(coaster_ride *ride, const coaster_track *tr)
{
    float dt = 1.0f / ride->desc.rate;
    ride->speed = ride->desc.speed;
    ride->distance = coaster_priv_wrap_add(ride, tr, (double)ride->speed * dt);
    locate(ride, tr);
}

/* Height, unit tangent and curvature vector at the car's (segment, t). */
static inline float sense(coaster_ride *ride, const coaster_track *tr)
{
    const float t = ride->t;
    float s2;
    vec3 d1, d2;
    coaster_priv_eval_raw(tr, ride->segment, t, NULL, &d1, &d2);
    s2 = v_dot(d1, d1);
    if (s2 > 1e-12f) {
        ride->tangent = v_scale(d1, 1.0f / sqrtf(s2));
        ride->curvature = coaster_priv_curvature(d1, d2, ride->tangent);
    } else {
        ride->tangent = coaster_priv_unit_tangent(tr, ride->segment, t);
        ride->curvature = v3(0, 0, 0);
    }
    return coaster_priv_height(tr, ride->segment, t);
}

/* Energy added by a chain lift or the speed floor, flagged. */
static inline void floor_speed(coaster_ride *ride, const coaster_track *tr, float y, double v2)
{
    float floor_v = coaster_priv_floor_speed(tr, ride->segment, &ride->desc);
    if (!(v2 >= (double)floor_v * floor_v)) {
        v2 = (double)floor_v * floor_v;
        ride->energy = 0.5 * v2 + (double)ride->desc.gravity * y;
        ride->lift = 1;
    }
    ride->speed = (float)sqrt(v2);
}

void coaster_priv_physics_place(coaster_ride *ride, const coaster_track *tr)
{
    float y = sense(ride, tr);
    float v = ride->speed > 0.0f ? ride->speed : ride->desc.start_speed;
    ride->energy = 0.5 * v * v + (double)ride->desc.gravity * y;
    floor_speed(ride, tr, y, (double)v * v);
    ride->lift = 0;
}

void coaster_priv_tick_physics(coaster_ride *ride, const coaster_track *tr)
{
    const float dt = 1.0f / ride->desc.rate;
    float v = ride->speed, ds = v * dt, y;
    ride->energy -= (double)coaster_priv_loss_per_m(&ride->desc, ride->tangent, ride->curvature, v) * ds;
    ride->distance = coaster_priv_wrap_add(ride, tr, ds);
    locate(ride, tr);
    y = sense(ride, tr);
    floor_speed(ride, tr, y, 2.0 * (ride->energy - (double)ride->desc.gravity * y));
}
