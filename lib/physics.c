/* physics.c - constant speed along arc length, and the energy ride. */
#include <math.h>
#include "internal.h"

/* Advance the loop distance by d >= 0, counting laps. */
double coaster_priv_wrap_add(coaster_ride *ride, const coaster_track *tr, double d)
{
    double s = ride->distance_ + d, len = (double)tr->length_;
    if (s >= len) { /* any number of laps in one step, in bounded time */
        double laps = floor(s / len);
        ride->laps_ += (uint64_t)laps;
        s -= laps * len;
        if (s >= len) { s -= len; ride->laps_++; }
    }
    if (!(s >= 0.0)) s = 0.0;
    return s;
}

/* The common case of the above inline: the step stays within the lap. */
COASTER_HOT_INLINE double advance(coaster_ride *ride, const coaster_track *tr, double d)
{
    double s = ride->distance_ + d;
    return s < (double)tr->length_ && s >= 0.0 ? s : coaster_priv_wrap_add(ride, tr, d);
}

/* Move the cursor to the car's distance: a step forward within the segment is
 * the common case (a few samples per tick); anything else takes the general walk. */
COASTER_HOT_INLINE void locate(coaster_ride *ride, const coaster_track *tr)
{
    int seg = ride->cursor_.segment, i = ride->cursor_.sample;
    if (seg >= 0 && seg < tr->count && i >= 0 && i < COASTER_STEPS - 1) {
        const float *arc = tr->arc_[seg];
        float local = (float)(ride->distance_ - (double)tr->seg_start_[seg]);
        if (local >= arc[i] && local < arc[COASTER_STEPS - 1]) {
            while (arc[i + 1] <= local) i++;
            ride->cursor_.sample = i;
            ride->segment_ = seg;
            ride->t_ = coaster_priv_span_t(arc, i, local);
            return;
        }
    }
    coaster_cursor_find(tr, &ride->cursor_, ride->distance_, &ride->segment_, &ride->t_);
}

void coaster_priv_tick_constant(coaster_ride *ride, const coaster_track *tr)
{
    float dt = ride->dt_;
    ride->speed_ = ride->desc_.speed;
    ride->distance_ = advance(ride, tr, (double)ride->speed_ * dt);
    locate(ride, tr);
}

/* Height, unit tangent and curvature vector at the car's (segment, t). */
COASTER_HOT_INLINE float sense(coaster_ride *ride, const coaster_track *tr)
{
    const float t = ride->t_;
    float s2;
    vec3 d1, d2;
    coaster_priv_eval_raw(tr, ride->segment_, t, NULL, &d1, &d2);
    s2 = v_dot(d1, d1);
    if (s2 > 1e-12f) {
        float inv = 1.0f / sqrtf(s2);
        ride->tangent_ = v_scale(d1, inv);
        ride->curvature_ = coaster_priv_curvature_inv(d2, ride->tangent_, inv * inv);
    } else {
        ride->tangent_ = coaster_priv_unit_tangent(tr, ride->segment_, t);
        ride->curvature_ = v3(0, 0, 0);
    }
    return coaster_priv_height(tr, ride->segment_, t);
}

/* Energy added by a chain lift or the speed floor, flagged. */
static inline void floor_speed(coaster_ride *ride, const coaster_track *tr, float y, double v2)
{
    float floor_v = coaster_priv_floor_speed(tr, ride->segment_, &ride->desc_);
    if (!(v2 >= (double)floor_v * floor_v)) {
        v2 = (double)floor_v * floor_v;
        ride->energy_ = 0.5 * v2 + (double)ride->desc_.gravity * y;
        ride->lift_ = 1;
    }
    ride->speed_ = (float)sqrt(v2);
}

void coaster_priv_physics_place(coaster_ride *ride, const coaster_track *tr)
{
    float y = sense(ride, tr);
    float v = ride->speed_ > 0.0f ? ride->speed_ : ride->desc_.start_speed;
    ride->energy_ = 0.5 * v * v + (double)ride->desc_.gravity * y;
    floor_speed(ride, tr, y, (double)v * v);
    ride->lift_ = 0;
}

void coaster_priv_tick_physics(coaster_ride *ride, const coaster_track *tr)
{
    const float dt = ride->dt_;
    float v = ride->speed_, ds = v * dt, y;
    ride->energy_ -= (double)coaster_priv_loss_per_m(&ride->desc_, ride->drag_per_kg_, ride->tangent_, ride->curvature_, v) * ds;
    ride->distance_ = advance(ride, tr, ds);
    locate(ride, tr);
    y = sense(ride, tr);
    floor_speed(ride, tr, y, 2.0 * (ride->energy_ - (double)ride->desc_.gravity * y));
}
