/* physics.c - constant speed along arc length, and the energy ride. */
#include <math.h>
#include "physics.h"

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
        ride->laps_ += coaster_priv_count(coaster_priv_floor_nonneg((d - rest) / len + 0.5f));
        ride->distance_ = rest;
        ride->distance_lo_ = 0.0f;
    }
    if (d < 0.0f && d >= -len) { /* rolled back over the seam */
        ride->distance_ += len;
        if (ride->laps_) ride->laps_--;
        coaster_priv_pair_add(&ride->distance_, &ride->distance_lo_, 0.0f);
    }
    if (!(ride->distance_ + ride->distance_lo_ >= 0.0f)) ride->distance_ = ride->distance_lo_ = 0.0f;
}

/* Move the car d along the loop; the common case (within the lap) inline. */
COASTER_HOT_INLINE void advance(coaster_ride *ride, const coaster_track *tr, float d)
{
    coaster_priv_pair_add(&ride->distance_, &ride->distance_lo_, d);
    if (!(ride->distance_ < tr->length_ && ride->distance_ >= 0.0f)) coaster_priv_wrap(ride, tr);
}

/* Onto segment s from the one before it, with what coaster_cursor_find would find there (the
 * same distance, rounded as it rounds it) but without its checks, wrapping and walking: on a
 * track of many short segments the car changes segment every few ticks. 0 where that is not
 * plainly so (the seam, a distance on a joint or past the segment), for the general walk. */
static int into_next(coaster_ride *ride, const coaster_track *tr, int s)
{
    float d = ride->distance_ + ride->distance_lo_, local;
    const float *arc;
    int i;
    if (s >= tr->count || !(d >= tr->seg_start_[s] && d < tr->seg_start_[s + 1])) return 0;
    arc = coaster_priv_arc(tr, s);
    local = d - tr->seg_start_[s];
    if (!(local > 0.0f && local < arc[tr->steps_ - 1])) return 0;
    i = coaster_priv_span_from(arc, tr->steps_ - 1, 0, local);
    ride->cursor_.segment = ride->segment_ = s;
    ride->cursor_.sample = i;
    ride->t_ = coaster_priv_span_t(tr, arc, i, local);
    return 1;
}

/* Move the cursor to the car's distance: a step forward within the segment is
 * the common case (a few samples per tick); anything else takes the general walk. */
COASTER_HOT_INLINE void locate(coaster_ride *ride, const coaster_track *tr)
{
    int seg = ride->cursor_.segment, i = ride->cursor_.sample, last = tr->steps_ - 1;
    if (seg >= 0 && seg < tr->count && i >= 0 && i < last) {
        const float *arc = coaster_priv_arc(tr, seg);
        float local = (ride->distance_ - tr->seg_start_[seg]) + ride->distance_lo_;
        if (local >= arc[i] && local < arc[last]) {
            if (arc[i + 1] <= local && arc[++i + 1] <= local) i = coaster_priv_span_from(arc, last, i + 1, local);
            ride->cursor_.sample = i;
            ride->segment_ = seg;
            ride->t_ = coaster_priv_span_t(tr, arc, i, local);
            return;
        }
        if (local >= arc[last] && into_next(ride, tr, seg + 1)) return;
    }
    coaster_priv_cursor_find(tr, &ride->cursor_.segment, &ride->cursor_.sample, ride->distance_ + ride->distance_lo_,
                             &ride->segment_, &ride->t_);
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

/* What the sections do to v2 (coaster_priv_powered_v2): energy set from it where they acted,
 * flagged where they added; a car they carry goes forwards. */
static float powered(coaster_ride *ride, const coaster_track *tr, float y, float v2, float ds)
{
    int added = 0;
    /* a car already at the chain's speed is held there; a slower one is pulled up at COASTER_DRIVE_G */
    float drive = ride->speed_ + COASTER_DRIVE_G * ride->desc_.gravity * ride->dt_;
    float w = coaster_priv_powered_v2(tr, ride->segment_, ride->t_, &ride->desc_, v2, ds, drive, &added);
    if (w != v2) {
        ride->energy_ = 0.5f * w + ride->desc_.gravity * y;
        ride->energy_lo_ = 0.0f;
    }
    if (added) {
        ride->lift_ = 1;
        ride->dir_ = 1.0f;
    }
    return w;
}

/* Most of a ride runs on track with no section, no chain and no floor: nothing to do there. */
COASTER_HOT_INLINE float sections(coaster_ride *ride, const coaster_track *tr, float y, float v2, float ds)
{
    if (coaster_priv_unpowered(tr, ride->segment_, &ride->desc_)) return v2;
    return powered(ride, tr, y, v2, ds);
}

void coaster_priv_physics_place(coaster_ride *ride, const coaster_track *tr)
{
    float y = sense(ride, tr);
    float v = ride->speed_ > 0.0f ? ride->speed_ : ride->desc_.start_speed;
    ride->energy_ = 0.5f * v * v + ride->desc_.gravity * y;
    ride->energy_lo_ = 0.0f;
    ride->speed_ = COASTER_SQRTF(sections(ride, tr, y, v * v, 0.0f));
    ride->lift_ = 0;
}

/* Where the car was before a tick, to go back to when it cannot get further (the place it
 * was at is found again from the distance). */
typedef struct before {
    float distance, distance_lo, energy, energy_lo;
    uint64_t laps;
} before;

static void come_to_rest(coaster_ride *ride)
{
    ride->at_rest_ = 1;
    ride->speed_ = 0.0f;
    ride->rest_at_ = ride->distance_ + ride->distance_lo_;
    ride->rest_tick_ = ride->ticks_ + 1;
}

/* Below this a speed is lost in the energy's rounding (float e ~ 100 J/kg, ulp 1e-5): the car
 * is at its turning point, and whether it stays there is friction's call, not the energy's. */
#define CREEP_SPEED 0.05f

/* Rolling friction can hold a car standing on a slope of unit tangent y component ty. */
static int held(const coaster_ride *ride, float ty)
{
    return (ty < 0.0f ? -ty : ty) <= ride->desc_.friction * COASTER_SQRTF(1.0f - ty * ty);
}

/* Turn the car to travel dir (+1 forwards); the first time it goes backwards is the roll-back. */
static void set_dir(coaster_ride *ride, float dir)
{
    if (dir < 0.0f && !ride->rolled_back_) {
        ride->rolled_back_ = 1;
        ride->back_at_ = ride->distance_ + ride->distance_lo_;
        ride->back_tick_ = ride->ticks_ + 1; /* in ticks: a firmware's tick links no double code */
    }
    ride->dir_ = dir;
}

/* The car could not reach where it was going: it turns round where it was, with the energy it
 * had (its turning point is within a tick's travel of there). */
static void turn_round(coaster_ride *ride, const coaster_track *tr, const before *b)
{
    ride->distance_ = b->distance; ride->distance_lo_ = b->distance_lo;
    ride->energy_ = b->energy; ride->energy_lo_ = b->energy_lo;
    ride->laps_ = b->laps;
    coaster_priv_cursor_find(tr, &ride->cursor_.segment, &ride->cursor_.sample, ride->distance_ + ride->distance_lo_, &ride->segment_, &ride->t_);
    sense(ride, tr);
    set_dir(ride, -ride->dir_);
    ride->reversed_ = 1;
}

/* Below CREEP_SPEED the energy's rounding is larger than the car's kinetic energy: move it by
 * its net acceleration instead (gravity along the track, friction against the motion) until it
 * is faster, stops where friction holds it, or turns downhill. */
static void creep(coaster_ride *ride, const coaster_track *tr)
{
    const float g = ride->desc_.gravity, ty = ride->tangent_.y, dt = ride->dt_;
    float v = ride->speed_, a, w, ds, y;
    if (!(v > 0.0f)) {
        if (held(ride, ty)) { come_to_rest(ride); return; }
        set_dir(ride, ty > 0.0f ? -1.0f : 1.0f);
        v = 0.0f;
    }
    a = -g * ty * ride->dir_ - ride->desc_.friction * g * COASTER_SQRTF(1.0f - ty * ty);
    w = v + a * dt;
    if (!(w > 0.0f)) w = 0.0f; /* it stops within the tick, a / 2 dt^2 or less on */
    ds = 0.5f * (v + w) * dt;
    advance(ride, tr, ride->dir_ * ds);
    locate(ride, tr);
    y = sense(ride, tr);
    ride->speed_ = COASTER_SQRTF(sections(ride, tr, y, w * w, ds));
    ride->energy_ = 0.5f * ride->speed_ * ride->speed_ + g * y;
    ride->energy_lo_ = 0.0f;
    ride->reversed_ = 0;
}

void coaster_priv_tick_physics(coaster_ride *ride, const coaster_track *tr)
{
    const float dt = ride->dt_;
    float v = ride->speed_, ds = v * dt, y, v2;
    before b;
    if (ride->at_rest_) return;
    if (!(v >= CREEP_SPEED)) {
        creep(ride, tr);
        return;
    }
    b.distance = ride->distance_; b.distance_lo = ride->distance_lo_; b.energy = ride->energy_;
    b.energy_lo = ride->energy_lo_; b.laps = ride->laps_;
    coaster_priv_pair_add(&ride->energy_, &ride->energy_lo_,
                          -coaster_priv_loss_per_m(&ride->desc_, ride->drag_per_kg_, ride->tangent_, ride->curvature_, v) * ds);
    advance(ride, tr, ride->dir_ * ds);
    locate(ride, tr);
    y = sense(ride, tr);
    v2 = sections(ride, tr, y, 2.0f * ((ride->energy_ - ride->desc_.gravity * y) + ride->energy_lo_), ds);
    if (!(v2 >= 0.0f)) {
        turn_round(ride, tr, &b);
        return;
    }
    ride->reversed_ = 0;
    ride->speed_ = COASTER_SQRTF(v2);
}
