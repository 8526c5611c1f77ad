/* ride.c - the ride: the fixed-step clock, the state query, mode changes (its desc: desc.c). */
#include <math.h>
#include <string.h>
#include "physics.h"

/* A built track (the track's check first: a track of other capacities says so) and an
 * initialised ride (a zeroed one has no rate or mass and is refused). */
static coaster_result ready(const coaster_ride *ride, const coaster_track *tr, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(tr, COASTER_BUILT_TABLE, st);
    if (r != COASTER_OK) return r;
    if (!ride || !ride->ok_) return coaster_priv_error(st, COASTER_EINVAL, "ride not set up (coaster_ride_init)");
    return COASTER_OK;
}

double coaster_ride_tick_seconds(const coaster_ride *ride)
{
    if (!ride || !ride->ok_) return 0.0; /* a zeroed ride has no rate */
    return ride->desc_.mode == COASTER_MODE_CLASSIC ? 1.0 / COASTER_CLASSIC_RATE : 1.0 / ride->desc_.rate;
}

/* The clock for the mode's tick length: 2^33 x ticks per second (one bit more than the
 * fixed point, for rounding), nothing owed, and the longest feed as the bits of a double. */
static void clock_start(coaster_ride *ride)
{
    /* in float, the doubles made from bits: a firmware that never feeds time links no double code */
    float per_s = ride->desc_.mode == COASTER_MODE_CLASSIC ? COASTER_CLASSIC_RATE : ride->desc_.rate;
    float max_f = ((float)COASTER_MAX_ADVANCE_TICKS + 2.0f) / per_s;
    ride->rate_q33_ = per_s * 8589934592.0f; /* exact: a power of two */
    ride->owed_ = 0;
    ride->max_seconds_ = coaster_priv_double_bits(max_f > 1e9f ? 1e9f : max_f);
}

/* Place the car at its distance (after init, a mode change or a track change). */
static void place(coaster_ride *ride, const coaster_track *tr)
{
    ride->cursor_.segment = -1;
    coaster_priv_cursor_find(tr, &ride->cursor_.segment, &ride->cursor_.sample, ride->distance_, &ride->segment_, &ride->t_);
    ride->track_length_ = tr->length_;
    ride->track_count_ = tr->count;
    if (ride->place_) ride->place_(ride, tr); /* physics: the energy; classic: its rule */
}

/* The track changed under the car (an edit or a morph): keep the car's fraction of
 * the loop by arc length, in every mode (segment numbers may change in a morph). */
static void follow_track(coaster_ride *ride, const coaster_track *tr)
{
    float f = ride->track_length_ > 0.0f ? tr->length_ / ride->track_length_ : 1.0f;
    ride->distance_ = (ride->distance_ + ride->distance_lo_) * f;
    ride->distance_lo_ = 0.0f;
    ride->prev_distance_ *= f;
    if (!(ride->distance_ < tr->length_)) ride->distance_ = 0.0f;
    if (!(ride->prev_distance_ < tr->length_)) ride->prev_distance_ = ride->distance_;
    ride->at_rest_ = ride->reversed_ = 0; /* a new shape: a car at rest on the old one may roll */
    place(ride, tr);
}

static int track_changed(const coaster_ride *ride, const coaster_track *tr)
{
    return ride->track_length_ != tr->length_ || ride->track_count_ != tr->count;
}

/* The mode's tick. Only coaster_ride_init and _set_mode name all three: a program that starts
 * its rides with coaster_ride_init_physics links no other mode. */
static coaster_priv_tick_fn mode_tick(coaster_mode mode)
{
    return mode == COASTER_MODE_CLASSIC ? coaster_priv_tick_classic
           : mode == COASTER_MODE_CONSTANT ? coaster_priv_tick_constant : coaster_priv_tick_physics;
}

static coaster_priv_tick_fn mode_place(coaster_mode mode)
{
    return mode == COASTER_MODE_CLASSIC ? coaster_priv_classic_place
           : mode == COASTER_MODE_CONSTANT ? (coaster_priv_tick_fn)0 : coaster_priv_physics_place;
}

static coaster_result init_with(coaster_ride *ride, const coaster_track *track, const coaster_ride_desc *desc,
                                coaster_priv_tick_fn tick, coaster_priv_tick_fn place_fn, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(track, COASTER_BUILT_TABLE, st);
    if (r != COASTER_OK) return r;
    if (!ride) return coaster_priv_error(st, COASTER_EINVAL, "NULL ride");
    if ((r = coaster_ride_desc_check(desc, st)) != COASTER_OK) return r;
    memset(ride, 0, sizeof *ride);
    ride->desc_ = coaster_ride_desc_resolve(desc);
    ride->distance_ = coaster_priv_wrap_float(ride->desc_.start_distance, track->length_);
    ride->prev_distance_ = ride->distance_;
    ride->speed_ = ride->desc_.mode == COASTER_MODE_CONSTANT ? ride->desc_.speed : ride->desc_.start_speed;
    ride->step_ = COASTER_CLASSIC_START_STEP;
    ride->drag_per_kg_ = ride->desc_.drag / ride->desc_.mass; /* divided once, not per tick */
    ride->dt_ = 1.0f / ride->desc_.rate;
    clock_start(ride);
    ride->tick_ = tick;
    ride->place_ = place_fn;
    ride->dir_ = 1.0f;
    ride->ok_ = 1;
    place(ride, track);
    if (ride->desc_.mode == COASTER_MODE_CLASSIC && ride->classic_const_) ride->speed_ = ride->desc_.speed;
    return COASTER_OK;
}

coaster_result coaster_ride_init(coaster_ride *ride, const coaster_track *track, const coaster_ride_desc *desc, coaster_status *st)
{
    coaster_mode mode = desc ? desc->mode : COASTER_MODE_PHYSICS;
    return init_with(ride, track, desc, mode_tick(mode), mode_place(mode), st);
}

coaster_result coaster_ride_init_physics(coaster_ride *ride, const coaster_track *track, const coaster_ride_desc *desc, coaster_status *st)
{
    coaster_result r = coaster_priv_check_track(track, COASTER_BUILT_TABLE, st);
    if (r != COASTER_OK) return r;
    if (desc && desc->mode != COASTER_MODE_DEFAULT && desc->mode != COASTER_MODE_PHYSICS)
        return coaster_priv_error(st, COASTER_EINVAL, "desc.mode: coaster_ride_init_physics starts physics rides only");
    return init_with(ride, track, desc, coaster_priv_tick_physics, coaster_priv_physics_place, st);
}

/* A tick's common case, checked inline: a set-up ride on the built track it was placed on (the
 * count was checked when it was placed there); anything else takes the full check. */
static int same_track(const coaster_ride *ride, const coaster_track *tr)
{
    return ride && tr && ride->ok_ && tr->magic_ == COASTER_PRIV_MAGIC && tr->built_ >= COASTER_BUILT_TABLE &&
           !track_changed(ride, tr);
}

coaster_result coaster_ride_tick(coaster_ride *ride, const coaster_track *track, coaster_status *st)
{
    if (!same_track(ride, track)) {
        coaster_result r = ready(ride, track, st);
        if (r != COASTER_OK) return r;
        follow_track(ride, track);
    }
    ride->prev_u_ = ride->dir_ * ride->speed_; /* the acceleration is made of it when asked for */
    ride->prev_distance_ = ride->distance_ + ride->distance_lo_;
    ride->lift_ = 0;
    ride->tick_(ride, track);
    ride->ticks_++;
    return COASTER_OK;
}

/* The clock counts time fed in ticks, fixed point 32.32, each frame rounded to 2^-32 of a tick:
 * adding is exact, so the ticks run hardly depend on how the time was cut. A tick due within
 * 2^-16 of a tick counts as due: that absorbs the frames' rounding (1/144 s at 120 Hz is short
 * by a third of 2^-32 every frame; 2^-16 takes 190,000 such frames). */
#define DUE_SLACK 65536

/* seconds x owed_per_s_, truncated, in integers: the double's 53-bit mantissa times the
 * float's 24-bit one, shifted (a core without a double unit would spend a soft multiply and a
 * conversion). seconds is finite, >= 0 and at most max_seconds_, so the result fits. */
static int64_t owed_for(const coaster_ride *ride, uint64_t bits)
{
    uint32_t rb;
    uint64_t ms = (bits & 0xfffffffffffffu) | 0x10000000000000u, mr, lo, hi;
    int sh;
    float r = ride->rate_q33_;
    if ((bits >> 52) == 0) return 0; /* zero or subnormal: far below a tick */
    memcpy(&rb, &r, sizeof rb);
    mr = (rb & 0x7fffffu) | 0x800000u;
    sh = 1075 - (int)(bits >> 52) + 150 - (int)(rb >> 23); /* product = ms mr 2^-sh */
    lo = (ms & 0xffffffffu) * mr;
    hi = (ms >> 32) * mr + (lo >> 32); /* product = hi 2^32 + (lo mod 2^32) */
    if (sh >= 96) return 0;
    if (sh >= 32) return (int64_t)(hi >> (sh - 32));
    return (int64_t)((hi << (32 - sh)) | ((lo & 0xffffffffu) >> sh)); /* sh >= 17 below max_seconds_ */
}

static coaster_result too_many(coaster_status *st)
{
    return coaster_priv_error(st, COASTER_ERANGE, "more than COASTER_MAX_ADVANCE_TICKS ticks in one call: feed it in parts");
}

coaster_result coaster_ride_advance(coaster_ride *ride, const coaster_track *track, double seconds, float *alpha, coaster_status *st)
{
    uint64_t bits;
    int64_t owed, n;
    coaster_result r = ready(ride, track, st);
    if (r != COASTER_OK) return r;
    memcpy(&bits, &seconds, sizeof bits); /* for a double >= +0 the bits order as the values */
    if (bits == 0x8000000000000000u) bits = 0; /* -0 */
    if (bits > ride->max_seconds_)
        return bits <= coaster_priv_double_bits(1e9f) ? too_many(st)
               : coaster_priv_error(st, COASTER_EINVAL, "seconds negative or not a number");
    owed = ride->owed_ + ((owed_for(ride, bits) + 1) >> 1); /* rounded to 2^-32 of a tick */
    n = (owed + DUE_SLACK) >> 32;
    if (n > COASTER_MAX_ADVANCE_TICKS) return too_many(st);
    ride->owed_ = owed - (n << 32);
    while (n-- > 0) coaster_ride_tick(ride, track, NULL);
    if (alpha) *alpha = ride->owed_ <= 0 ? 0.0f : (float)(uint32_t)ride->owed_ * (1.0f / 4294967296.0f);
    return COASTER_OK;
}

/* The read-only views: 0 (or the default mode) for NULL or a ride coaster_ride_init never set up. */
double coaster_ride_time(const coaster_ride *ride)
{
    return ride && ride->ok_ ? ride->time0_ + (double)ride->ticks_ * coaster_ride_tick_seconds(ride) : 0.0;
}
uint64_t coaster_ride_laps(const coaster_ride *ride) { return ride && ride->ok_ ? ride->laps_ : 0; }
coaster_mode coaster_ride_mode(const coaster_ride *ride) { return ride && ride->ok_ ? ride->desc_.mode : COASTER_MODE_DEFAULT; }
float coaster_ride_speed(const coaster_ride *ride) { return ride && ride->ok_ ? ride->speed_ : 0.0f; }

coaster_result coaster_ride_set_mode(coaster_ride *ride, const coaster_track *track, coaster_mode mode, coaster_status *st)
{
    coaster_result r = ready(ride, track, st);
    if (r != COASTER_OK) return r;
    if (!coaster_priv_known_mode(mode)) return coaster_priv_error(st, COASTER_EINVAL, "not a coaster_mode");
    if (mode == COASTER_MODE_DEFAULT) mode = COASTER_MODE_PHYSICS;
    if (track_changed(ride, track)) follow_track(ride, track);
    /* restart the clock run at the current simulated time, in the new tick length */
    ride->time0_ += (double)ride->ticks_ * coaster_ride_tick_seconds(ride);
    ride->ticks_ = 0;
    if (mode == COASTER_MODE_CLASSIC && ride->desc_.mode != COASTER_MODE_CLASSIC) {
        /* carry the speed over as a parameter step */
        float seglen = coaster_priv_arc(track, ride->segment_)[track->steps_ - 1];
        ride->step_ = seglen > 0.0f ? ride->speed_ / COASTER_CLASSIC_RATE / seglen : COASTER_CLASSIC_START_STEP;
        if (!(ride->step_ > 1e-6f)) ride->step_ = 1e-6f;
        if (ride->step_ > 0.01f) ride->step_ = 0.01f;
    }
    ride->desc_.mode = mode;
    ride->tick_ = mode_tick(mode);
    ride->place_ = mode_place(mode);
    ride->dir_ = 1.0f; /* a new run: forwards, nothing rolled back yet */
    ride->reversed_ = ride->rolled_back_ = ride->at_rest_ = 0;
    clock_start(ride);
    if (mode == COASTER_MODE_CONSTANT) ride->speed_ = ride->desc_.speed;
    if (!(ride->speed_ > 0.0f)) ride->speed_ = ride->desc_.min_speed;
    place(ride, track);
    return COASTER_OK;
}

/* The last tick's acceleration along the track's direction; a turn round is gravity's pull
 * there, not a bounce. */
static float accel_along(const coaster_ride *ride)
{
    float per_s = ride->desc_.mode == COASTER_MODE_CLASSIC ? COASTER_CLASSIC_RATE : ride->desc_.rate;
    if (ride->at_rest_ || ride->ticks_ == 0) return 0.0f;
    if (ride->reversed_) return -ride->desc_.gravity * ride->tangent_.y;
    return (ride->dir_ * ride->speed_ - ride->prev_u_) * per_s;
}

coaster_result coaster_ride_query(const coaster_ride *ride, const coaster_track *track, float alpha,
                                  coaster_ride_state *out, coaster_status *st)
{
    coaster_point pt;
    float scale, d, g, v;
    vec3 a;
    unsigned parts; /* a track built without frames gives no up, lateral or loads */
    coaster_result r = ready(ride, track, st);
    if (r != COASTER_OK) return r;
    if (!out || !(alpha >= 0.0f && alpha <= 1.0f)) return coaster_priv_error(st, COASTER_EINVAL, "NULL output or alpha outside [0, 1]");
    parts = track->built_ == COASTER_BUILT_FRAMES ? COASTER_POINT_ALL : COASTER_POINT_ALL & ~COASTER_POINT_FRAME;
    scale = ride->track_length_ > 0.0f ? track->length_ / ride->track_length_ : 1.0f;
    if (alpha == 0.0f && !track_changed(ride, track)) {
        coaster_priv_fill_point(track, ride->segment_, ride->t_, parts, &pt);
        pt.distance = ride->distance_ + ride->distance_lo_;
    } else {
        /* alpha of a tick past the current one, along the last tick's motion: 0 is exactly now */
        float from = ride->prev_distance_ * scale, to = (ride->distance_ + ride->distance_lo_) * scale;
        if (to < from) from -= track->length_; /* crossed the seam this tick */
        d = to + (to - from) * alpha;
        coaster_priv_point_at_distance(track, d, parts, &pt);
    }
    g = ride->desc_.gravity;
    v = ride->speed_;
    memset(out, 0, sizeof *out);
    out->time_s = coaster_ride_time(ride);
    out->lap = ride->laps_;
    out->segment = pt.segment;
    out->t = pt.t >= 1.0f ? 0.99999994f : pt.t;
    out->distance = pt.distance;
    out->pos = pt.pos;
    out->speed = v;
    out->height = pt.pos.y;
    out->slope_k = pt.slope_k;
    out->pitch = pt.pitch;
    /* felt acceleration: centripetal v^2 kappa plus the reaction to gravity */
    a = v_add(v_scale(pt.curvature, v * v), v3(0.0f, g, 0.0f));
    out->g_vert = v_dot(a, pt.up) / g;
    out->g_lat = v_dot(a, pt.lateral) / g;
    out->kinetic = 0.5f * ride->desc_.mass * v * v;
    out->potential = ride->desc_.mass * g * pt.pos.y;
    out->lift = ride->lift_;
    out->tangent = pt.tangent;
    out->up = pt.up;
    out->lateral = pt.lateral;
    out->mode = ride->desc_.mode;
    out->g_long = (accel_along(ride) + g * pt.tangent.y) / g;
    return COASTER_OK;
}

int coaster_ride_valley(const coaster_ride *ride, coaster_valley *out)
{
    if (out) memset(out, 0, sizeof *out);
    if (!ride || !ride->ok_) return 0;
    if (out) {
        out->rolled_back = ride->rolled_back_;
        out->at_rest = ride->at_rest_;
        out->back_at = ride->back_at_;
        out->rest_at = ride->rest_at_;
        out->back_time = ride->time0_ + (double)ride->back_tick_ * coaster_ride_tick_seconds(ride);
        out->rest_time = ride->time0_ + (double)ride->rest_tick_ * coaster_ride_tick_seconds(ride);
    }
    return ride->rolled_back_ || ride->at_rest_;
}

coaster_classic coaster_ride_classic_rule(const coaster_ride *ride)
{
    if (!ride || !ride->ok_ || ride->desc_.mode != COASTER_MODE_CLASSIC) return COASTER_CLASSIC_AUTO;
    return ride->classic_const_ ? COASTER_CLASSIC_CONSTANT : COASTER_CLASSIC_BANDS;
}
