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
        float local = ride->distance - tr->seg_start[seg];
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
    ride->distance = coaster_priv_wrap_add(ride, tr, ride->speed * dt);
    locate(ride, tr);
}

/* Height, unit tangent and curvature vector at the car's (segment, t). */
static inline float sense(coaster_ride *ride, const coaster_track *tr)
{
    const float t = ride->t;
    float s2;
    vec3 p, d1, d2;
    coaster_priv_eval_raw(tr, ride->segment, t, &p, &d1, &d2);
    s2 = v_dot(d1, d1);
    if (s2 > 1e-12f) {
        float inv = 1.0f / s2, il = sqrtf(inv);
        vec3 tan = v_scale(d1, il);
        vec3 k = v_scale(v_sub(d2, v_scale(tan, v_dot(d2, tan))), inv);
        float km = v_dot(k, k);
        if (km > 1e6f) k = v_scale(k, 1000.0f / sqrtf(km)); /* cusp: 1 mm radius at most */
        ride->tangent = tan;
        ride->curvature = k;
    } else {
        ride->tangent = coaster_priv_unit_tangent(tr, ride->segment, t);
        ride->curvature = v3(0, 0, 0);
    }
    return p.y;
}

/* Energy added by a chain lift or the speed floor, flagged. */
static inline void floor_speed(coaster_ride *ride, const coaster_track *tr, float y, float v2)
{
    const float g = ride->desc.gravity;
    int seg = ride->segment;
    float floor_v = ride->desc.min_speed;
    if (tr->lift[seg]) {
        float ls = tr->lift_speed[seg] > 0.0f ? tr->lift_speed[seg] : ride->desc.lift_speed;
        if (ls > floor_v) floor_v = ls;
    }
    if (!(v2 >= floor_v * floor_v)) {
        v2 = floor_v * floor_v;
        ride->energy = 0.5f * v2 + g * y;
        ride->lift = 1;
    }
    ride->speed = sqrtf(v2);
}

void coaster_priv_physics_place(coaster_ride *ride, const coaster_track *tr)
{
    float y = sense(ride, tr);
    float v = ride->speed > 0.0f ? ride->speed : ride->desc.start_speed;
    ride->energy = 0.5f * v * v + ride->desc.gravity * y;
    floor_speed(ride, tr, y, v * v);
    ride->lift = 0;
}

void coaster_priv_tick_physics(coaster_ride *ride, const coaster_track *tr)
{
    const float dt = 1.0f / ride->desc.rate, g = ride->desc.gravity;
    float v = ride->speed, ds = v * dt, y, loss;
    vec3 t = ride->tangent;
    /* normal load per unit mass: centripetal plus gravity's part across the track */
    vec3 n = v_add(v_scale(ride->curvature, v * v), v3(-g * t.y * t.x, g - g * t.y * t.y, -g * t.y * t.z));
    loss = (ride->desc.friction * sqrtf(v_dot(n, n)) + ride->desc.drag / ride->desc.mass * v * v) * ds;
    ride->energy -= loss;
    ride->distance = coaster_priv_wrap_add(ride, tr, ds);
    locate(ride, tr);
    y = sense(ride, tr);
    floor_speed(ride, tr, y, 2.0f * (ride->energy - g * y));
}
