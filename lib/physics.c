/* physics.c - constant speed along arc length, and the energy ride. */
#include <math.h>
#include "internal.h"

/* Bring the loop distance into [0, length), counting laps. */
void coaster_priv_wrap(coaster_ride *ride, const coaster_track *tr)
{
    const float len = tr->length_;
    float d = ride->distance_ + ride->distance_lo_;
    if (d >= len && d < 2.0f * len) { /* a lap: hi - len is exact (Sterbenz) */
        ride->distance_ -= len;
        ride->laps_++;
        coaster_priv_pair_add(&ride->distance_, &ride->distance_lo_, 0.0f);
    } else if (d >= len) { /* many laps in one step, in bounded time */
        float rest = coaster_priv_wrap_float(d, len);
        ride->laps_ += coaster_priv_count(floorf((d - rest) / len + 0.5f));
        ride->distance_ = rest;
        ride->distance_lo_ = 0.0f;
    }
    if (!(ride->distance_ + ride->distance_lo_ >= 0.0f)) ride->distance_ = ride->distance_lo_ = 0.0f;
}

/* Move the car d >= 0 along the loop; the common case (within the lap) inline. */
COASTER_HOT_INLINE void advance(coaster_ride *ride, const coaster_track *tr, float d)
{
    coaster_priv_pair_add(&ride->distance_, &ride->distance_lo_, d);
    if (!(ride->distance_ < tr->length_ && ride->distance_ >= 0.0f)) coaster_priv_wrap(ride, tr);
}

/* Move the cursor to the car's distance: a step forward within the segment is
 * the common case (a few samples per tick); anything else takes the general walk. */
COASTER_HOT_INLINE void locate(coaster_ride *ride, const coaster_track *tr)
{
    int seg = ride->cursor_.segment, i = ride->cursor_.sample;
    if (seg >= 0 && seg < tr->count && i >= 0 && i < COASTER_STEPS - 1) {
        const float *arc = tr->arc_[seg];
        float local = (ride->distance_ - tr->seg_start_[seg]) + ride->distance_lo_;
        if (local >= arc[i] && local < arc[COASTER_STEPS - 1]) {
            while (arc[i + 1] <= local) i++;
            ride->cursor_.sample = i;
            ride->segment_ = seg;
            ride->t_ = coaster_priv_span_t(arc, i, local);
            return;
        }
    }
    coaster_cursor_find(tr, &ride->cursor_, ride->distance_ + ride->distance_lo_, &ride->segment_, &ride->t_);
}

void coaster_priv_tick_constant(coaster_ride *ride, const coaster_track *tr)
{
    float dt = ride->dt_;
    ride->speed_ = ride->desc_.speed;
    advance(ride, tr, ride->speed_ * dt);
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
        float inv = 1.0f / COASTER_SQRTF(s2);
        ride->tangent_ = v_scale(d1, inv);
        ride->curvature_ = coaster_priv_curvature_inv(d2, ride->tangent_, inv * inv);
    } else {
        ride->tangent_ = coaster_priv_unit_tangent(tr, ride->segment_, t);
        ride->curvature_ = v3(0, 0, 0);
    }
    return coaster_priv_height(tr, ride->segment_, t);
}

/* Energy added by a chain lift or the speed floor, flagged. */
static inline void floor_speed(coaster_ride *ride, const coaster_track *tr, float y, float v2)
{
    float floor_v = coaster_priv_floor_speed(tr, ride->segment_, &ride->desc_);
    if (!(v2 >= floor_v * floor_v)) {
        v2 = floor_v * floor_v;
        ride->energy_ = 0.5f * v2 + ride->desc_.gravity * y;
        ride->energy_lo_ = 0.0f;
        ride->lift_ = 1;
    }
    ride->speed_ = COASTER_SQRTF(v2);
}

void coaster_priv_physics_place(coaster_ride *ride, const coaster_track *tr)
{
    float y = sense(ride, tr);
    float v = ride->speed_ > 0.0f ? ride->speed_ : ride->desc_.start_speed;
    ride->energy_ = 0.5f * v * v + ride->desc_.gravity * y;
    ride->energy_lo_ = 0.0f;
    floor_speed(ride, tr, y, v * v);
    ride->lift_ = 0;
}

void coaster_priv_tick_physics(coaster_ride *ride, const coaster_track *tr)
{
    const float dt = ride->dt_;
    float v = ride->speed_, ds = v * dt, y;
    coaster_priv_pair_add(&ride->energy_, &ride->energy_lo_,
                          -coaster_priv_loss_per_m(&ride->desc_, ride->drag_per_kg_, ride->tangent_, ride->curvature_, v) * ds);
    advance(ride, tr, ds);
    locate(ride, tr);
    y = sense(ride, tr);
    floor_speed(ride, tr, y, 2.0f * ((ride->energy_ - ride->desc_.gravity * y) + ride->energy_lo_));
}
